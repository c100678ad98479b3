# The shell completion scripts the build writes from the option table, driven in the real shells
# (bash through bash-completion; zsh and fish parse them and fish is asked for its candidates).
foreach(shell bash zsh fish)
  add_test(NAME "completion: ${shell}"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check-completion.sh ${shell} $<TARGET_FILE:quatcalc>
                   ${QUATCALC_COMPLETION_DIR})
  set_tests_properties("completion: ${shell}" PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77)
endforeach()

# the option table against --help, the scripts and the parser
quatcalc_unit_test(test_options SOURCES test_options.cpp LIBS quatcalc_cli quatcalc_test_support)
add_dependencies(test_options quatcalc)
