# The evaluator: values and promotion, built-ins, :commands, statement execution.
add_library(quatcalc_eval STATIC value.cpp builtins.cpp pictures.cpp evaluator.cpp commands.cpp interpreter.cpp)
target_include_directories(quatcalc_eval PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(quatcalc_eval PUBLIC quatcalc_syntax quatcalc_algebra)
