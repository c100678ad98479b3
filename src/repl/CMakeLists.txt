# The interactive REPL: the loop, the history file, Tab completion, signals, and the two line
# readers. Only this library links GNU readline, and only readline_reader.cpp includes it.
add_library(quatcalc_repl STATIC repl.cpp history.cpp completion.cpp signals.cpp plain_reader.cpp
                                 readline_reader.cpp pager.cpp)
target_include_directories(quatcalc_repl PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_include_directories(quatcalc_repl SYSTEM PRIVATE ${READLINE_INCLUDE_DIR})
target_link_libraries(quatcalc_repl PUBLIC quatcalc_print PRIVATE ${READLINE_LIBRARY})
