# Golden tests: every examples/*.qc runs through the real binary against the expectations in its
# own comments.
add_executable(run_example run_example.cpp)
target_link_libraries(run_example PRIVATE quatcalc_test_support)
add_dependencies(run_example quatcalc)

file(GLOB_RECURSE examples CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.qc)
foreach(example ${examples})
  # examples/symbols/products.qc is the test "golden: symbols/products"
  file(RELATIVE_PATH name ${PROJECT_SOURCE_DIR}/examples ${example})
  string(REGEX REPLACE "\\.qc$" "" name ${name})
  add_test(NAME "golden: ${name}" COMMAND run_example ${example})
  set_tests_properties("golden: ${name}" PROPERTIES TIMEOUT 120)
endforeach()
