# The interactive REPL.
add_library(quatcalc_repl STATIC repl.cpp)
target_include_directories(quatcalc_repl PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(quatcalc_repl PUBLIC quatcalc_print)
