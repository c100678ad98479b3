# The fuzz target, replayed over its corpus in every test run.
add_executable(fuzz_replay fuzz_eval.cpp replay_main.cpp)
target_link_libraries(fuzz_replay PRIVATE quatcalc_cli)
add_test(NAME "fuzz: replay corpus" COMMAND fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties("fuzz: replay corpus" PROPERTIES TIMEOUT 300)

if(QUATCALC_FUZZ)
  add_executable(fuzz_eval fuzz_eval.cpp)
  target_compile_options(fuzz_eval PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_eval PRIVATE quatcalc_cli -fsanitize=fuzzer)
endif()
