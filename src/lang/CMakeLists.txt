# The language front end: lexer, AST, parser and AST dump. It never sees Calcium (number literals
# stay text), so its tests build without FLINT. The evaluator lives in eval/.
add_library(quatcalc_syntax STATIC lexer.cpp ast.cpp parser.cpp dump.cpp)
target_include_directories(quatcalc_syntax PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(quatcalc_syntax PUBLIC quatcalc_diag)

add_subdirectory(eval)
