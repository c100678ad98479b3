// Lesson lookup and the lesson runner.
#include "lang/eval/lessons.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "lang/parser.hpp"

namespace qc::lang {

// lesson_texts.cpp (generated); lesson_names() is defined there too, as a constant array, so that
// the table of commands may take its span during static initialisation.
std::span<const Lesson> lesson_table();

std::span<const Lesson> lessons() { return lesson_table(); }

const Lesson* find_lesson(std::string_view name) {
  for (const Lesson& l : lessons())
    if (l.name == name) return &l;
  return nullptr;
}

std::string unknown_lesson(std::string_view name) {
  std::string names;
  for (std::string_view l : lesson_names()) names.append(names.empty() ? "" : ", ").append(l);
  return "no lesson '" + std::string(name) + "'; the lessons are " + names;
}

std::string lesson_title(const Lesson& lesson) {
  std::string_view first = lesson.text.substr(0, lesson.text.find('\n'));
  if (first.starts_with("# ")) first.remove_prefix(2);
  return std::string(first);
}

std::string lessons_text() {
  std::size_t column = 0;
  for (const Lesson& l : lessons()) column = std::max(column, l.name.size() + 2);
  std::string s = "Lessons (quatcalc --lesson NAME, or :lesson NAME here; Enter shows the next statement):\n";
  for (const Lesson& l : lessons())
    s += "  " + std::string(l.name) + std::string(column - l.name.size(), ' ') + lesson_title(l) + "\n";
  return s;
}

namespace {

// A line as the class sees it: a statement line gets "> ", its "# expect…" notes go; a comment
// line stays; a "# step:" or "# expect" line alone, and a blank line, go.
std::string shown(std::string_view line) {
  std::size_t first = line.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  std::string_view body = line.substr(first);
  if (body.starts_with("# expect") || body.starts_with("# step:")) return {};
  if (body.starts_with("#")) return std::string(body) + "\n";
  if (std::size_t note = line.find("# expect"); note != std::string_view::npos) line = line.substr(0, note);
  if (std::size_t note = line.find("# step:"); note != std::string_view::npos) line = line.substr(0, note);
  while (!line.empty() && (line.back() == ' ' || line.back() == '\t' || line.back() == '\r')) line.remove_suffix(1);
  return "> " + std::string(line) + "\n";
}

// The lesson as it runs: its "# step:" lines blank and its "# expect…" notes cut, line numbers
// kept, so that a diagnostic's excerpt shows the statement as the class sees it.
std::string without_notes(std::string_view text) {
  std::string out;
  while (!text.empty()) {
    std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    std::size_t first = line.find_first_not_of(" \t");
    if (first != std::string_view::npos && line.substr(first).starts_with("# step:")) line = {};
    if (std::size_t note = line.find("# expect"); note != std::string_view::npos) {
      line = line.substr(0, note);
      while (!line.empty() && (line.back() == ' ' || line.back() == '\t')) line.remove_suffix(1);
    }
    out.append(line);
    if (end == std::string_view::npos) break;
    out += '\n';
    text.remove_prefix(end + 1);
  }
  return out;
}

std::string shown_lines(std::string_view text) {
  std::string out;
  while (!text.empty()) {
    std::size_t end = text.find('\n');
    out += shown(text.substr(0, end));
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
  }
  return out;
}

}  // namespace

std::optional<std::string> read_source_file(const std::string& path, std::string& text) {
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::string(errno != 0 ? std::strerror(errno) : "cannot be opened");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) return std::string(errno != 0 ? std::strerror(errno) : "read error");
  text = buffer.str();
  return std::nullopt;
}

RunResult run_lesson(Session& session, const Lesson& lesson, Output& out) {
  std::string name(lesson.name);
  if (!name.ends_with(".qc")) name += ".qc";  // a built-in lesson's name, not a teacher's FILE.qc
  auto source = std::make_shared<const diag::Source>(std::move(name), without_notes(lesson.text));
  ParseResult parsed = parse(*source);
  std::string_view text = source->text();
  RunResult total;
  std::size_t shown_to = 0;  // the text before it has been shown
  for (std::size_t i = 0; i < parsed.statements.size(); ++i) {
    Stmt& stmt = parsed.statements[i];
    // from where the last statement's line ended to the end of this statement's line
    std::size_t end = text.find('\n', stmt.span.end);
    end = end == std::string_view::npos ? text.size() : end + 1;
    if (end > shown_to) {
      std::string lines = shown_lines(text.substr(shown_to, end - shown_to));
      if (!lines.empty()) out.text(lines);
      shown_to = end;
    }
    std::vector<Stmt> one;
    one.push_back(std::move(stmt));
    total.errors += run(session, source, one, out).errors;
    if (session.quit_requested || out.failed()) break;
    if (interrupted(session)) break;
    if (i + 1 < parsed.statements.size() && session.lesson_pause) {
      std::optional<std::string> typed = session.lesson_pause();
      if (!typed) break;
      if (!typed->empty()) {
        // a question from the class, run in the lesson's session; the lesson's own text is next
        out.text("> " + *typed + "\n");
        auto asked = std::make_shared<const diag::Source>("<pause>", *typed);
        total.errors += run(session, asked, out).errors;
        if (session.quit_requested || out.failed()) break;
      }
    }
  }
  record_trailing_comments(session, source);
  return total;
}

}  // namespace qc::lang
