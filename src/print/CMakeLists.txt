# Printers: numbers (and, as the language lands, values) to unicode, ascii and LaTeX text. They
# format and never evaluate.
add_library(quatcalc_print STATIC scalar.cpp)
target_include_directories(quatcalc_print PUBLIC ${PROJECT_SOURCE_DIR}/src)
