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

# The lessons (run as they are above) under --steps too (their "# step:" lines), and the lecture's
# two examples under --steps, which reproduce its slides step by step.
file(GLOB lessons CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/lessons/*.qc)
foreach(example ${lessons})
  get_filename_component(name ${example} NAME_WE)
  add_test(NAME "golden steps: lessons/${name}" COMMAND run_example ${example} --steps)
  set_tests_properties("golden steps: lessons/${name}" PROPERTIES TIMEOUT 120)
endforeach()
foreach(name document-example-1 document-example-2 worked-steps)
  add_test(NAME "golden steps: ${name}" COMMAND run_example ${PROJECT_SOURCE_DIR}/examples/${name}.qc --steps)
  set_tests_properties("golden steps: ${name}" PROPERTIES TIMEOUT 120)
endforeach()
