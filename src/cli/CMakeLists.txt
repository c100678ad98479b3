# The command line and the quatcalc executable.
add_library(quatcalc_cli STATIC cli.cpp options.cpp completion_scripts.cpp serve.cpp)
target_include_directories(quatcalc_cli PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(quatcalc_cli PUBLIC quatcalc_print quatcalc_repl PRIVATE CLI11::CLI11)
# the one version: project(VERSION) in the top CMakeLists.txt (the man page's .TH is checked against it)
target_compile_definitions(quatcalc_cli PRIVATE QUATCALC_VERSION="${PROJECT_VERSION}")

add_executable(quatcalc ${PROJECT_SOURCE_DIR}/src/main.cpp)
target_link_libraries(quatcalc PRIVATE quatcalc_cli)
set_target_properties(quatcalc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
