# The exact number engine: the only code that includes Calcium.
add_library(quatcalc_number STATIC number.cpp number_form.cpp)
target_include_directories(quatcalc_number PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(quatcalc_number PUBLIC quatcalc_diag PRIVATE quatcalc_calcium)
