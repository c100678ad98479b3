# Catch2 v2 unit tests, one executable per stage, plus golden and CLI tests.
include(Catch)
add_library(quatcalc_catch_main STATIC catch_main.cpp)
target_link_libraries(quatcalc_catch_main PUBLIC Catch2::Catch2)

# A temporary directory, and a scope that works in one: tests write files only there.
add_library(quatcalc_test_scratch STATIC support/temp_dir.cpp)
target_include_directories(quatcalc_test_scratch PUBLIC support)

# Runs the real binary as a child process (CLI, golden and REPL tests).
add_library(quatcalc_test_support STATIC support/subprocess.cpp)
target_include_directories(quatcalc_test_support PUBLIC support)
target_compile_definitions(quatcalc_test_support PUBLIC QUATCALC_BINARY="$<TARGET_FILE:quatcalc>"
                           QUATCALC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           QUATCALC_VERSION="${PROJECT_VERSION}")

function(quatcalc_unit_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE quatcalc_catch_main ${ARG_LIBS})
  catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES TIMEOUT 120)
endfunction()

foreach(part number algebra syntax eval cli repl golden man fuzz style completion package kernel teaching draw rows)
  add_subdirectory(${part})
endforeach()
