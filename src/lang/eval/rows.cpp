// --rows: reading a row (CSV after RFC 4180 on one line, or one flat JSON object), binding its
// columns, running the program and showing its last value with the row's number.
#include "lang/eval/rows.hpp"

#include <cctype>

#include "lang/eval/builtins.hpp"
#include "lang/lexer.hpp"
#include "lang/parser.hpp"

namespace qc::lang {

namespace {

// What the program's statements show while a row runs: values are kept (the last is the row's),
// and an error is said at the row (FILE:LINE:1) with a note at the statement that failed. Text
// (:help) and everything else go through.
class RowOutput : public Output {
 public:
  RowOutput(Output& out, const diag::Source& row, long number) : out_(out), row_(row), number_(number) {}

  std::optional<Value> last;
  int errors = 0;

  void value(const Value& v) override { last = v; }
  void named_value(const std::string& name, const Value& v) override { out_.named_value(name, v); }
  void text(std::string_view text) override { out_.text(text); }
  void diagnostic(const diag::Source& source, const diag::Diagnostic& d) override {
    if (d.severity != diag::Severity::error) {
      out_.diagnostic(source, d);
      return;
    }
    ++errors;
    const auto whole = static_cast<std::uint32_t>(row_.text().size());
    out_.diagnostic(row_, diag::Diagnostic{diag::Severity::error, diag::Span{0, whole},
                                           d.message + " (row " + std::to_string(number_) + ")"});
    out_.diagnostic(source, diag::Diagnostic{diag::Severity::note, d.span, "in this statement, with the row's values"});
  }
  bool failed() const override { return out_.failed(); }

 private:
  Output& out_;
  const diag::Source& row_;
  long number_;
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// A JSON value of a row: a number (its text kept, so that 0.1 is exactly 1/10), a string, true or
// false, or an array of them. `error` is set at the first thing that is not JSON.
struct JsonValue {
  enum class Type { number, string, boolean, array } type = Type::number;
  std::string text;  // a number's digits, a string's characters
  bool truth = false;
  std::vector<JsonValue> items;
  std::uint32_t begin = 0, end = 0;
};

class JsonReader {
 public:
  explicit JsonReader(std::string_view text) : s_(text) {}
  std::string error;
  std::uint32_t error_at = 0;
  std::size_t i = 0;

  void space() {
    while (i < s_.size() && (s_[i] == ' ' || s_[i] == '\t' || s_[i] == '\r')) ++i;
  }
  bool expect(char c) {
    space();
    if (i < s_.size() && s_[i] == c) {
      ++i;
      return true;
    }
    return fail(std::string("expected '") + c + "'");
  }
  bool fail(std::string why) {
    if (error.empty()) {
      error = std::move(why);
      error_at = static_cast<std::uint32_t>(i);
    }
    return false;
  }
  bool at(char c) {
    space();
    return i < s_.size() && s_[i] == c;
  }
  bool done() {
    space();
    return i == s_.size();
  }

  bool string(std::string& out) {
    if (!expect('"')) return false;
    while (i < s_.size() && s_[i] != '"') {
      char c = s_[i++];
      if (c != '\\') {
        out += c;
        continue;
      }
      if (i >= s_.size()) break;
      char e = s_[i++];
      switch (e) {
        case 'n': out += '\n'; break;
        case 't': out += '\t'; break;
        case '"': case '\\': case '/': out += e; break;
        default: return fail("a string escape other than \\n \\t \\\" \\\\ \\/");
      }
    }
    if (i >= s_.size()) return fail("unterminated string");
    ++i;
    return true;
  }

  bool value(JsonValue& v) {
    space();
    v.begin = static_cast<std::uint32_t>(i);
    if (i >= s_.size()) return fail("expected a value");
    char c = s_[i];
    if (c == '"') {
      v.type = JsonValue::Type::string;
      if (!string(v.text)) return false;
    } else if (c == '[') {
      v.type = JsonValue::Type::array;
      ++i;
      if (!at(']')) {
        do {
          JsonValue item;
          if (!value(item)) return false;
          v.items.push_back(std::move(item));
        } while (at(',') && ++i);
      }
      if (!expect(']')) return false;
    } else if (s_.substr(i, 4) == "true" || s_.substr(i, 5) == "false") {
      v.type = JsonValue::Type::boolean;
      v.truth = c == 't';
      i += v.truth ? 4 : 5;
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      std::size_t from = i;
      if (c == '-') ++i;
      while (i < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[i])) || s_[i] == '.' || s_[i] == 'e' ||
                               s_[i] == 'E' || s_[i] == '+' || s_[i] == '-'))
        ++i;
      v.type = JsonValue::Type::number;
      v.text = std::string(s_.substr(from, i - from));
    } else {
      return fail("expected a number, a string, true, false or an array");
    }
    v.end = static_cast<std::uint32_t>(i);
    return true;
  }

 private:
  std::string_view s_;
};

// A number cell: an optional sign, then a decimal as the language writes it (12, 3.25, .5, 1e-3).
Number cell_number(Session& session, std::string_view text) {
  bool negative = false;
  if (!text.empty() && (text[0] == '-' || text[0] == '+')) {
    negative = text[0] == '-';
    text.remove_prefix(1);
  }
  if (text.empty() || text[0] == '-' || text[0] == '+') throw number::NumberError("");
  Number n = session.settings.approximate ? Number::parse_double(session.context, text)
                                          : Number::parse_decimal(session.context, text);
  return negative ? -n : n;
}

// A JSON array of numbers: 3 a vector, 4 a quaternion in the session's order, 8 a dual
// quaternion (two quaternions in that order), arrays of arrays a matrix by rows.
Value json_to_value(Session& session, const JsonValue& v) {
  using T = JsonValue::Type;
  switch (v.type) {
    case T::number: return cell_number(session, v.text);
    case T::string: return Text{v.text};
    case T::boolean: return Boolean{v.truth};
    case T::array: break;
  }
  const auto& items = v.items;
  const bool rows = !items.empty() && std::all_of(items.begin(), items.end(), [](const JsonValue& x) {
    return x.type == T::array;
  });
  if (rows) {
    const std::size_t columns = items[0].items.size();
    if (items.size() > 4 || columns == 0 || columns > 4) throw TypeError("a matrix has 1 to 4 rows and columns");
    Matrix m(static_cast<Eigen::Index>(items.size()), static_cast<Eigen::Index>(columns));
    for (std::size_t r = 0; r < items.size(); ++r) {
      if (items[r].items.size() != columns) throw TypeError("the rows of a matrix have different lengths");
      for (std::size_t c = 0; c < columns; ++c) {
        if (items[r].items[c].type != T::number) throw TypeError("a matrix entry must be a number");
        m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = cell_number(session, items[r].items[c].text);
      }
    }
    return m;
  }
  std::vector<Number> n;
  for (const JsonValue& x : items) {
    if (x.type != T::number) throw TypeError("an array is of numbers (3: a vector, 4: a quaternion, 8: a dual "
                                             "quaternion) or of arrays (a matrix)");
    n.push_back(cell_number(session, x.text));
  }
  const bool last = session.settings.order == Order::xyzw;
  auto quaternion = [&](std::size_t at) {
    return last ? Quaternion::from_components(n[at + 3], n[at], n[at + 1], n[at + 2])
                : Quaternion::from_components(n[at], n[at + 1], n[at + 2], n[at + 3]);
  };
  if (n.size() == 3) return algebra::make_vector(n[0], n[1], n[2]);
  if (n.size() == 4) return quaternion(0);
  if (n.size() == 8) return DualQuaternion(quaternion(0), quaternion(4));
  throw TypeError("an array of " + std::to_string(n.size()) +
                  " numbers has no meaning: 3 is a vector, 4 a quaternion, 8 a dual quaternion");
}

}  // namespace

RowFormat row_format(std::string_view path, std::string_view first_line) {
  if (path.ends_with(".jsonl") || path.ends_with(".ndjson")) return RowFormat::jsonl;
  if (path == "-" && trim(first_line).starts_with('{')) return RowFormat::jsonl;
  return RowFormat::csv;
}

RowRunner::RowRunner(Session& session, std::string file, RowFormat format,
                     std::vector<std::shared_ptr<const diag::Source>> program, Output& out)
    : session_(session), file_(std::move(file)), format_(format), program_(std::move(program)), out_(out) {
  for (const auto& source : program_) {
    ParseResult parsed = parse(*source);
    for (Stmt& stmt : parsed.statements) {
      if (auto* bad = std::get_if<Invalid>(&stmt.node)) {
        out_.diagnostic(*source, bad->diagnostic);
        ++errors_;
        stopped_ = true;
      }
      if (std::holds_alternative<FunctionDef>(stmt.node)) reparse_ = true;
    }
    parsed_.push_back(std::move(parsed.statements));
  }
}

void RowRunner::fail(const diag::Source& row, std::uint32_t begin, std::uint32_t end, std::string message) {
  out_.diagnostic(row, diag::Diagnostic{diag::Severity::error, diag::Span{begin, std::max(end, begin + 1)},
                                        std::move(message)});
}

void RowRunner::line(std::string text) {
  ++line_;
  if (stopped_ || out_.failed()) return;
  if (line_ == 1 && text.starts_with("\xEF\xBB\xBF")) text.erase(0, 3);
  if (trim(text).empty()) return;  // a blank line is no row
  auto source = std::make_shared<const diag::Source>(file_, std::move(text), line_);
  if (format_ == RowFormat::csv && names_.empty()) {
    header(source);
    return;
  }
  row(source);
}

bool RowRunner::check_name(const diag::Source& row, const Cell& cell) {
  diag::Source name("", cell.name);
  std::vector<Token> tokens = lex(name);
  bool identifier = tokens.size() == 2 && tokens[0].kind == TokenKind::identifier &&
                    tokens[1].kind == TokenKind::end_of_input && tokens[0].text == cell.name;
  std::string why;
  if (!identifier) why = "the column name '" + cell.name + "' is not a name the language can use";
  else if (find_constant(cell.name) != nullptr || cell.name == "ans")
    why = "the column name '" + cell.name + "' is a constant";
  else if (find_builtin(cell.name) != nullptr)
    why = "the column name '" + cell.name + "' is a built-in function";
  if (why.empty()) return true;
  fail(row, cell.begin, cell.end, why);
  return false;
}

void RowRunner::header(const std::shared_ptr<const diag::Source>& row) {
  std::vector<Cell> cells;
  if (!csv_cells(*row, cells)) {
    ++errors_;
    stopped_ = true;
    return;
  }
  bool ok = true;
  for (Cell& c : cells) {
    c.name = std::string(trim(c.text));
    ok = check_name(*row, c) && ok;
    names_.push_back(c.name);
  }
  if (!ok) {
    ++errors_;
    stopped_ = true;
  }
}

// The cells of a CSV line: separated by commas, each maybe in double quotes ("" is a quote).
bool RowRunner::csv_cells(const diag::Source& row, std::vector<Cell>& cells) {
  const std::string& s = row.text();
  std::size_t i = 0;
  for (;;) {
    Cell c;
    c.begin = static_cast<std::uint32_t>(i);
    while (i < s.size() && s[i] == ' ') ++i;
    if (i < s.size() && s[i] == '"') {
      ++i;
      for (;;) {
        if (i >= s.size()) {
          fail(row, c.begin, static_cast<std::uint32_t>(s.size()), "this quoted cell has no closing quote");
          return false;
        }
        if (s[i] == '"' && i + 1 < s.size() && s[i + 1] == '"') {
          c.text += '"';
          i += 2;
        } else if (s[i] == '"') {
          ++i;
          break;
        } else {
          c.text += s[i++];
        }
      }
      while (i < s.size() && s[i] != ',') {
        if (s[i] != ' ' && s[i] != '\r') {
          fail(row, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(i + 1),
               "expected ',' after a quoted cell");
          return false;
        }
        ++i;
      }
    } else {
      std::size_t from = i;
      while (i < s.size() && s[i] != ',') ++i;
      c.text = std::string(s.substr(from, i - from));
    }
    c.end = static_cast<std::uint32_t>(i);
    cells.push_back(std::move(c));
    if (i >= s.size()) break;
    ++i;  // the comma
  }
  return true;
}

// The members of a JSON object, each a column.
bool RowRunner::json_cells(const diag::Source& row, std::vector<Cell>& cells) {
  JsonReader r(row.text());
  auto failed = [&] {
    fail(row, r.error_at, r.error_at + 1, "not a JSON object: " + r.error);
    return false;
  };
  if (!r.expect('{')) return failed();
  if (!r.at('}')) {
    do {
      Cell c;
      r.space();
      c.begin = static_cast<std::uint32_t>(r.i);
      if (!r.string(c.name)) return failed();
      c.end = static_cast<std::uint32_t>(r.i);
      if (!check_name(row, c)) return false;
      if (!r.expect(':')) return failed();
      JsonValue v;
      if (!r.value(v)) return failed();
      try {
        c.value = json_to_value(session_, v);
      } catch (const std::exception& e) {
        const std::string why = e.what();
        fail(row, v.begin, v.end,
             why.empty() ? "'" + row.text().substr(v.begin, v.end - v.begin) + "' is not a number" : why);
        return false;
      }
      c.begin = v.begin;
      c.end = v.end;
      cells.push_back(std::move(c));
    } while (r.at(',') && ++r.i);
  }
  if (!r.expect('}')) return failed();
  if (!r.done()) {
    r.fail("text after the object");
    return failed();
  }
  return true;
}

// Binds each cell to its column's name: CSV cells are numbers.
bool RowRunner::bind(const diag::Source& row, std::vector<Cell>& cells) {
  if (format_ == RowFormat::csv && cells.size() != names_.size()) {
    fail(row, 0, static_cast<std::uint32_t>(row.text().size()),
         "this row has " + std::to_string(cells.size()) + " cells, the header " + std::to_string(names_.size()));
    return false;
  }
  for (std::size_t i = 0; i < cells.size(); ++i) {
    Cell& c = cells[i];
    if (!c.value) {
      std::string_view t = trim(c.text);
      try {
        c.value = cell_number(session_, t);
      } catch (const number::NumberError&) {
        fail(row, c.begin, c.end, "'" + std::string(t) + "' is not a number (column '" + names_[i] + "')");
        return false;
      }
    }
  }
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const std::string& name = format_ == RowFormat::csv ? names_[i] : cells[i].name;
    session_.functions.erase(name);
    session_.variables.insert_or_assign(name, std::move(*cells[i].value));
  }
  return true;
}

void RowRunner::row(const std::shared_ptr<const diag::Source>& row) {
  const long number = ++rows_;
  std::vector<Cell> cells;
  bool ok = format_ == RowFormat::csv ? csv_cells(*row, cells) : json_cells(*row, cells);
  if (!ok || !bind(*row, cells)) {
    ++errors_;
    return;
  }
  RowOutput capture(out_, *row, number);
  for (std::size_t i = 0; i < program_.size(); ++i) {
    if (reparse_) {
      ParseResult parsed = parse(*program_[i]);
      run(session_, program_[i], parsed.statements, capture);
    } else {
      run(session_, program_[i], parsed_[i], capture);
    }
    if (session_.quit_requested || out_.failed()) break;
  }
  if (capture.errors > 0) {
    ++errors_;
    return;
  }
  if (capture.last) {
    session_.index = number;
    out_.value(*capture.last);
  }
}

}  // namespace qc::lang
