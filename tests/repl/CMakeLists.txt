# REPL tests. Unit tests of the history file and of completion (no terminal needed); the loop over a
# plain stream (--interactive); and the real binary on a pseudo-terminal for readline's prompt,
# history, Tab, Ctrl-C and Ctrl-D.
add_library(quatcalc_test_terminal STATIC terminal.cpp)
target_include_directories(quatcalc_test_terminal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quatcalc_test_terminal PUBLIC util quatcalc_test_scratch)

quatcalc_unit_test(test_repl_units SOURCES test_history.cpp test_completion.cpp
                   LIBS quatcalc_repl quatcalc_test_terminal)
quatcalc_unit_test(test_repl SOURCES test_repl_stream.cpp test_repl_terminal.cpp
                   LIBS quatcalc_test_support quatcalc_test_terminal)
add_dependencies(test_repl quatcalc)
