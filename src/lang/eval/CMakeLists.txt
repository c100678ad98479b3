# The evaluator: values and promotion, built-ins, :commands, statement execution.
add_library(quatcalc_eval STATIC value.cpp builtins.cpp evaluator.cpp commands.cpp interpreter.cpp rows.cpp symbols.cpp pictures.cpp files.cpp
                              steps.cpp teaching.cpp lessons.cpp ${CMAKE_CURRENT_BINARY_DIR}/lesson_texts.cpp)
target_include_directories(quatcalc_eval PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(quatcalc_eval PUBLIC quatcalc_syntax quatcalc_algebra)

# The lessons, built in: lesson_texts.cpp is written from examples/lessons/*.qc.
file(GLOB lesson_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/lessons/*.qc)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/lesson_texts.cpp
  COMMAND ${CMAKE_COMMAND} -DLESSON_DIR=${PROJECT_SOURCE_DIR}/examples/lessons
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/lesson_texts.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_lessons.cmake
  DEPENDS ${lesson_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_lessons.cmake
  COMMENT "Embedding the lessons")
