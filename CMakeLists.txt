# quatcalc: an exact calculator for quaternions and dual quaternions.
# One static library per stage under src/ (number, algebra, diag, lang, print, repl, cli); the
# dependencies point one way, and only src/number sees Calcium, only src/repl sees readline and
# only src/cli sees CLI11.
cmake_minimum_required(VERSION 3.25)
project(quatcalc VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(QUATCALC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(QUATCALC_FUZZ "Build the libFuzzer target (needs clang)" OFF)
option(QUATCALC_TESTS "Build the tests (they need Catch2 and zlib; scripts/run turns them off)" ON)
option(QUATCALC_BENCH "Build the benchmarks of bench/ (bench/run and scripts/test turn them on)" OFF)

option(QUATCALC_WERROR "Treat warnings as errors (the developers' and CI's builds: scripts/test, scripts/run)" OFF)

add_compile_options(-Wall -Wextra)
if(QUATCALC_WERROR)
  add_compile_options(-Werror)
endif()
if(QUATCALC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

if(QUATCALC_FUZZ)
  # coverage feedback for libFuzzer in every library; only the fuzz target links the fuzzer
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(cmake/Dependencies.cmake)

add_subdirectory(src)
if(QUATCALC_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(QUATCALC_BENCH)
  add_subdirectory(bench)
endif()

# ---- install rules (cmake --install, and the Debian packages of the CPack section) ----------
# Two components: quatcalc (the calculator; a rule without COMPONENT lands here) and jupyter
# (the kernel, with its own package so that the calculator does not pull in Jupyter).
include(GNUInstallDirs)
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME quatcalc)
set(CMAKE_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
    WORLD_READ WORLD_EXECUTE)
set(QUATCALC_PYTHON_DIR lib/python3/dist-packages CACHE STRING
    "Where the kernel's python3 module is installed, under the prefix (Debian's python3 reads /usr/lib/python3/dist-packages)")
set(quatcalc_doc ${CMAKE_INSTALL_DATADIR}/doc/quatcalc)
install(TARGETS quatcalc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT quatcalc)
install(FILES ${PROJECT_BINARY_DIR}/packaging/quatcalc.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT quatcalc)
install(FILES ${QUATCALC_COMPLETION_DIR}/quatcalc DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        COMPONENT quatcalc)
install(FILES ${QUATCALC_COMPLETION_DIR}/_quatcalc DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/vendor-completions
        COMPONENT quatcalc)
install(FILES ${QUATCALC_COMPLETION_DIR}/quatcalc.fish DESTINATION ${CMAKE_INSTALL_DATADIR}/fish/vendor_completions.d
        COMPONENT quatcalc)
install(DIRECTORY examples/ DESTINATION ${quatcalc_doc}/examples COMPONENT quatcalc)
install(FILES README.md ${PROJECT_BINARY_DIR}/packaging/copyright ${PROJECT_BINARY_DIR}/packaging/changelog.gz
        DESTINATION ${quatcalc_doc} COMPONENT quatcalc)
# the kernel: its module, its command and man page, and the kernel spec, written at install time
# by the module itself for the prefix installed to (/usr for the package: /usr/bin/quatcalc)
install(DIRECTORY kernel/quatcalc_kernel DESTINATION ${QUATCALC_PYTHON_DIR} COMPONENT jupyter
        FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
install(PROGRAMS kernel/quatcalc-kernel DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT jupyter)
install(FILES ${PROJECT_BINARY_DIR}/packaging/quatcalc-kernel.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1
        COMPONENT jupyter)
install(FILES ${PROJECT_BINARY_DIR}/packaging/copyright ${PROJECT_BINARY_DIR}/packaging/changelog.gz
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/quatcalc-jupyter COMPONENT jupyter)
find_program(QUATCALC_INSTALL_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
install(CODE "
  set(spec_dir \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/jupyter/kernels/quatcalc\")
  file(MAKE_DIRECTORY \"\${spec_dir}\")
  execute_process(COMMAND ${QUATCALC_INSTALL_PYTHON3} -m quatcalc_kernel spec --python /usr/bin/python3
                          --binary \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/quatcalc\"
                  WORKING_DIRECTORY \"${PROJECT_SOURCE_DIR}/kernel\"
                  OUTPUT_FILE \"\${spec_dir}/kernel.json\" COMMAND_ERROR_IS_FATAL ANY)
  message(STATUS \"Installing: \${spec_dir}/kernel.json\")
" COMPONENT jupyter)

# ---- the Debian packages (CPack) -------------------------------------------------------------
include(packaging/package.cmake)
