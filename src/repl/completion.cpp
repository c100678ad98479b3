// Completion candidates from the registries and the session; readline_reader.cpp hands them to
// readline.
#include "repl/completion.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <vector>

#include "lang/eval/builtins.hpp"
#include "lang/eval/commands.hpp"
#include "lang/greek.hpp"
#include "lang/lexer.hpp"

namespace qc::repl {

namespace {

bool is_ascii_name(std::string_view name) {
  if (name.empty()) return false;
  for (unsigned char c : name)
    if (c >= 0x80) return false;
  return true;
}

bool starts_name(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }

enum class Kind { value, function, command, topic, sequence };

// Whether the word being completed is inside a string: nullopt if not; otherwise whether that
// string opens right before the word as an argument of euler or fromeuler.
std::optional<bool> sequence_string(std::string_view before) {
  if (std::count(before.begin(), before.end(), '"') % 2 == 0) return std::nullopt;
  if (before.empty() || before.back() != '"') return false;
  // the innermost '(' still open before the quote, outside strings, and the name in front of it
  std::vector<std::size_t> open;
  bool in_string = false;
  for (std::size_t i = 0; i + 1 < before.size(); ++i) {
    char c = before[i];
    if (c == '"') in_string = !in_string;
    if (in_string) continue;
    if (c == '(' || c == '[') open.push_back(c == '(' ? i : std::string_view::npos);
    if ((c == ')' || c == ']') && !open.empty()) open.pop_back();
  }
  if (open.empty() || open.back() == std::string_view::npos) return false;
  std::string_view head = before.substr(0, open.back());
  while (!head.empty() && (head.back() == ' ' || head.back() == '\t')) head.remove_suffix(1);
  std::size_t name = head.size();
  while (name > 0 && (starts_name(head[name - 1]) || (head[name - 1] >= '0' && head[name - 1] <= '9'))) --name;
  std::string_view callee = head.substr(name);
  return callee == "euler" || callee == "fromeuler";
}

void add_names(const lang::Session& session, std::map<std::string, Kind>& names) {
  for (const auto& b : lang::builtins())
    if (is_ascii_name(b.name)) names.emplace(b.name, Kind::function);
  for (const auto& [name, fn] : session.functions) names.emplace(name, Kind::function);
  for (const auto& c : lang::constants())
    if (is_ascii_name(c.name)) names.emplace(c.name, Kind::value);
  for (const auto& [name, value] : session.variables) names.emplace(name, Kind::value);
  if (session.ans) names.emplace("ans", Kind::value);
}

}  // namespace

const std::string& word_break_characters() {
  static const std::string characters = [] {
    std::string s;
    for (int c = 1; c < 256; ++c) {
      bool word = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == ':' ||
                  c == '\\';  // \theta, complete_backslash
      // the lead bytes of the Greek letters and combining marks (U+0300 to U+03FF), and every
      // continuation byte (readline tests a character's first byte; without multibyte support,
      // each byte): complete() finds the name's own start in what readline gives it
      word = word || (c >= 0xCC && c <= 0xCF) || (c >= 0x80 && c <= 0xBF);
      if (!word) s += static_cast<char>(c);
    }
    return s;
  }();
  return characters;
}

std::size_t word_start(std::string_view line, std::size_t end) {
  line = line.substr(0, std::min(end, line.size()));
  std::size_t start = lang::trailing_word_start(line);
  // a backslash is a word character, as for readline (\theta, q\bar: complete_backslash)
  while (start > 0 && line[start - 1] == '\\') start = lang::trailing_word_start(line.substr(0, start - 1));
  return start;
}

namespace {

struct Spelling {
  std::string_view name, character;
};

// The \names complete_backslash knows besides the Greek letters' LaTeX names.
constexpr Spelling k_backslash_names[] = {
    {"bar", "\u0304"}, {"check", "\u030C"}, {"hat", "\u0302"}, {"inv", "⁻¹"},   {"sqrt", "√"},     {"cbrt", "∛"},
    {"times", "×"},    {"cdot", "·"},       {"langle", "⟨"},   {"rangle", "⟩"}, {"norm", "‖"},     {"deg", "°"},
    {"minus", "−"},    {"pi", "π"},         {"epsilon", "ε"},  {"phi", "φ"},    {"supminus", "⁻"}, {"sup0", "⁰"},
    {"sup1", "¹"},     {"sup2", "²"},       {"sup3", "³"},     {"sup4", "⁴"},   {"sup5", "⁵"},     {"sup6", "⁶"},
    {"sup7", "⁷"},     {"sup8", "⁸"},       {"sup9", "⁹"},     {"_0", "₀"},     {"_1", "₁"},       {"_2", "₂"},
    {"_3", "₃"},       {"_4", "₄"},         {"_5", "₅"},       {"_6", "₆"},     {"_7", "₇"},       {"_8", "₈"},
    {"_9", "₉"},
};

}  // namespace

std::optional<Completion> complete_backslash(std::string_view word) {
  const std::size_t slash = word.rfind('\\');
  if (slash == std::string_view::npos) return std::nullopt;
  const std::string_view kept = word.substr(0, slash), name = word.substr(slash + 1);
  std::map<std::string, std::string> spellings;
  for (const lang::GreekLetter& l : lang::k_greek_letters) spellings.emplace(l.latex.substr(1), l.glyph);
  for (const Spelling& s : k_backslash_names) spellings.emplace(s.name, s.character);
  Completion result;
  if (auto exact = spellings.find(std::string(name)); exact != spellings.end()) {
    result.matches.push_back(std::string(kept) + exact->second);
    return result;
  }
  for (const auto& [spelt, character] : spellings)
    if (std::string_view(spelt).starts_with(name)) result.matches.push_back(std::string(kept) + "\\" + spelt);
  return result;
}

Completion complete(const lang::Session& session, std::string_view line, std::size_t start, std::size_t end) {
  Completion result;
  if (start > end || end > line.size()) return result;
  std::string_view text = line.substr(start, end - start);
  if (auto backslash = complete_backslash(text)) return *backslash;
  std::string_view before = line.substr(0, start);
  std::size_t first = before.find_first_not_of(" \t");

  std::map<std::string, Kind> names;
  std::string_view head;  // kept in front of every match
  std::string_view word = text;
  if (!text.empty() && text[0] == ':') {
    // a :command's name
    if (first != std::string_view::npos) return result;
    for (const auto& c : lang::commands()) names.emplace(c.name, Kind::command);
    head = ":";
    word.remove_prefix(1);
  } else if (first != std::string_view::npos && before[first] == ':') {
    // the argument of a :command: :help's topics, or the words a command takes (:format ascii)
    std::string_view command = before.substr(first + 1);
    command = command.substr(0, command.find_first_of(" \t"));
    if (before.find_first_not_of(" \t", first + 1 + command.size()) != std::string_view::npos) return result;
    const lang::CommandSpec* spec = lang::find_command(command);
    if (command != "help") {
      if (spec == nullptr || spec->values.empty()) return result;
      for (std::string_view v : spec->values) names.emplace(v, Kind::topic);
    } else {
      for (const auto& b : lang::builtins())
        if (is_ascii_name(b.name)) names.emplace(b.name, Kind::topic);
      for (const auto& c : lang::constants())
        if (is_ascii_name(c.name)) names.emplace(c.name, Kind::topic);
      for (const auto& c : lang::commands()) names.emplace(c.name, Kind::topic);
      for (std::string_view t : lang::help_topics()) names.emplace(t, Kind::topic);
    }
  } else if (auto quote = sequence_string(before); quote) {
    // the axis sequence of euler(q, "ZYX") or fromeuler("ZYX", …), inside its quotes
    if (!*quote) return result;
    for (std::string_view seq : lang::euler_sequences()) names.emplace(seq, Kind::sequence);
  } else {
    // A name in an expression, perhaps right after a number (implicit multiplication: 2pi). The word
    // readline gives may begin with what is no part of the name (the rest of √ in "√wi", or all of
    // it): that stays, as the number does. The name may start with a Greek letter (θ₁).
    std::size_t kept = word_start(text, text.size());
    while (kept < text.size() && ((text[kept] >= '0' && text[kept] <= '9') || text[kept] == '.')) ++kept;
    head = text.substr(0, kept);
    word = text.substr(kept);
    if (!head.empty() && word.empty()) return result;
    if (!word.empty() && !starts_name(word[0]) && static_cast<unsigned char>(word[0]) < 0x80) return result;
    add_names(session, names);
  }

  Kind kind = Kind::value;
  for (const auto& [name, k] : names) {
    if (!std::string_view(name).starts_with(word)) continue;
    result.matches.push_back(std::string(head) + name);
    kind = k;
  }
  if (result.matches.size() == 1) {
    bool bracket_follows = end < line.size() && line[end] == '(';
    if (kind == Kind::function && !bracket_follows) result.append = '(';
    if (kind == Kind::command) result.append = ' ';
    if (kind == Kind::sequence && !(end < line.size() && line[end] == '"')) result.append = '"';
  }
  return result;
}

}  // namespace qc::repl
