# Printers: numbers and values to unicode, ascii, LaTeX and JSON text. They format and never
# evaluate. The scalar printer needs only number::Form; the value printer needs lang's values; the
# painter (picture.cpp) gives draw's pictures their labels, and writes the :export page in MathML.
add_library(quatcalc_print STATIC scalar.cpp value.cpp stream_output.cpp steps.cpp mathml.cpp picture.cpp)
target_include_directories(quatcalc_print PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(quatcalc_print PUBLIC quatcalc_eval quatcalc_draw)
