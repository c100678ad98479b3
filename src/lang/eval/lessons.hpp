// Lessons: the runnable lessons of examples/lessons/, built into the binary (lesson_texts.cpp is
// generated from those files by CMake), so that `quatcalc --lesson NAME` and `:lesson NAME` need no
// files at run time and :help lessons lists exactly what the tests run.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "lang/eval/interpreter.hpp"

namespace qc::lang {

struct Lesson {
  std::string_view name;  // the file's name without .qc: "multiplication-table"
  std::string_view text;  // the file; its first line is "# TITLE"
};

std::span<const Lesson> lessons();  // by name
const Lesson* find_lesson(std::string_view name);
// Their names, for Tab completion of :lesson.
std::span<const std::string_view> lesson_names();
// "no lesson 'NAME'; the lessons are advantages, double-cover, …", for an unknown NAME.
std::string unknown_lesson(std::string_view name);
// The lesson's first line without its "# ".
std::string lesson_title(const Lesson& lesson);
// "  multiplication-table   The multiplication table of 1, i, j, k …\n" for each lesson.
std::string lessons_text();

// Runs a lesson statement by statement, as a class sees it: the comments and the statement
// (prefixed "> ", without its # expect: notes), then what it prints; between statements it calls
// Session::lesson_pause when that is set: a line typed there runs as a statement of its own (shown
// after "> " as the lesson's are), then the lesson goes on; nullopt stops it.
RunResult run_lesson(Session& session, const Lesson& lesson, Output& out);

// A teacher's own lesson or script, FILE.qc: its text, or the reason it cannot be read (for
// --lesson FILE, :lesson FILE and :load FILE).
std::optional<std::string> read_source_file(const std::string& path, std::string& text);
// Files nest at most this deep (:load inside a loaded file, …).
inline constexpr int max_loading_depth = 16;

}  // namespace qc::lang
