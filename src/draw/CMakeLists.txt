# Pictures: the geometry of a drawing (an oblique orthographic view, arcs, frames) and a
# deterministic SVG writer, in doubles. It knows no quatcalc value: the printers hand it numbers
# and label texts (src/print/picture.cpp), so it depends on nothing of ours.
add_library(quatcalc_draw STATIC geometry.cpp svg.cpp figures.cpp)
target_include_directories(quatcalc_draw PUBLIC ${PROJECT_SOURCE_DIR}/src)
