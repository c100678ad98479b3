# Writes lesson_texts.cpp: every examples/lessons/*.qc as a Lesson {name, text}, sorted by name.
# Run by the build (cmake -P) whenever a lesson changes. Arguments: LESSON_DIR, OUTPUT.
file(GLOB lessons "${LESSON_DIR}/*.qc")
list(SORT lessons)
set(out "// Generated from examples/lessons/*.qc by embed_lessons.cmake; do not edit.\n")
string(APPEND out "#include \"lang/eval/lessons.hpp\"\n\nnamespace qc::lang {\n\nnamespace {\nconst Lesson k_lessons[] = {\n")
foreach(f ${lessons})
  get_filename_component(name "${f}" NAME_WE)
  file(READ "${f}" text)
  string(APPEND out "    {\"${name}\", R\"qclesson(${text})qclesson\"},\n")
endforeach()
string(APPEND out "};\n}  // namespace\n\nstd::span<const Lesson> lesson_table() { return k_lessons; }\n\n}  // namespace qc::lang\n")
file(WRITE "${OUTPUT}" "${out}")
