# The command line and the quatcalc executable.
add_library(quatcalc_cli STATIC cli.cpp options.cpp completion_scripts.cpp serve.cpp viewer.cpp)
target_include_directories(quatcalc_cli PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(quatcalc_cli PUBLIC quatcalc_print quatcalc_repl PRIVATE CLI11::CLI11)
# the one version: project(VERSION) in the top CMakeLists.txt (the man page's .TH is checked against it)
target_compile_definitions(quatcalc_cli PRIVATE QUATCALC_VERSION="${PROJECT_VERSION}")

add_executable(quatcalc ${PROJECT_SOURCE_DIR}/src/main.cpp)
target_link_libraries(quatcalc PRIVATE quatcalc_cli)
set_target_properties(quatcalc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The shell completion scripts, written by the binary from its option table each time it is
# linked (installed by the top-level install rules and the .deb).
set(QUATCALC_COMPLETION_DIR ${PROJECT_BINARY_DIR}/completions CACHE INTERNAL "the generated completion scripts")
add_custom_command(TARGET quatcalc POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E make_directory ${QUATCALC_COMPLETION_DIR}
  COMMAND sh -c "\"$1\" --completion bash > \"$2/quatcalc\" && \"$1\" --completion zsh > \"$2/_quatcalc\" && \"$1\" --completion fish > \"$2/quatcalc.fish\""
          sh $<TARGET_FILE:quatcalc> ${QUATCALC_COMPLETION_DIR}
  COMMENT "Writing the bash, zsh and fish completion scripts"
  VERBATIM)
