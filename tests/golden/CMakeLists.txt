# Golden tests: every examples/*.qc runs through the real binary against the expectations in its
# own comments.
add_executable(run_example run_example.cpp)
target_link_libraries(run_example PRIVATE quatcalc_test_support)
add_dependencies(run_example quatcalc)

file(GLOB examples CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.qc)
foreach(example ${examples})
  get_filename_component(name ${example} NAME_WE)
  add_test(NAME "golden: ${name}" COMMAND run_example ${example})
  set_tests_properties("golden: ${name}" PROPERTIES TIMEOUT 120)
endforeach()
