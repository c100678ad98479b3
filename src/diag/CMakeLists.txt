# Diagnostics: source text, spans, locations and the one renderer. A leaf: it depends on nothing of
# ours, so the lexer, the parser and the evaluator all report through it.
add_library(quatcalc_diag STATIC source.cpp diagnostic.cpp events.cpp)
target_include_directories(quatcalc_diag PUBLIC ${PROJECT_SOURCE_DIR}/src)
