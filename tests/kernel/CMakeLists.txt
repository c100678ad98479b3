# The Jupyter kernel (kernel/quatcalc_kernel): its mapping of replies to outputs, on the replies
# of this build's quatcalc --serve, and notebooks executed by nbclient against the built binary.
# Label kernel: `ctest -LE 'browser|kernel|package'` runs the core suite without them (README).
# Debian's python3 (/usr/bin), whose python3-ipykernel and python3-nbclient scripts/install-deps
# installs, not whatever python3 comes first on PATH.
find_program(QUATCALC_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT QUATCALC_PYTHON3)
  set(QUATCALC_PYTHON3 python3)
endif()
add_test(NAME "kernel: replies"
         COMMAND ${QUATCALC_PYTHON3} -m unittest -v test_replies
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME "kernel: notebooks"
         COMMAND ${QUATCALC_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/run_notebooks.py $<TARGET_FILE:quatcalc>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties("kernel: replies" PROPERTIES TIMEOUT 60 LABELS kernel
                     ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/kernel;PYTHONDONTWRITEBYTECODE=1;\
QUATCALC_BINARY=$<TARGET_FILE:quatcalc>")
set_tests_properties("kernel: notebooks" PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77 LABELS kernel
                     ENVIRONMENT "PYDEVD_DISABLE_FILE_VALIDATION=1;PYTHONDONTWRITEBYTECODE=1")

# the protocol under the kernel, through the real binary
quatcalc_unit_test(test_serve SOURCES test_serve.cpp LIBS quatcalc_test_support quatcalc_test_terminal)
add_dependencies(test_serve quatcalc)
