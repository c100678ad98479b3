// --rows: a program run once for every row of a data file (CSV with a header, or JSON Lines),
// each row's columns bound as variables, the last value shown as one output row. The rows come
// one line at a time as the caller reads them (a pipe is answered row by row), and a row that
// fails reports FILE:LINE:COLUMN and leaves the others running.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "diag/source.hpp"
#include "lang/eval/interpreter.hpp"
#include "lang/eval/session.hpp"

namespace qc::lang {

enum class RowFormat { csv, jsonl };

// The format of a data file by its name (.jsonl, .ndjson: JSON Lines; anything else CSV); for
// standard input ("-"), by its first line (an object: JSON Lines).
RowFormat row_format(std::string_view path, std::string_view first_line);

class RowRunner {
 public:
  // `program`: the sources of the statements run for every row (the -e strings and FILEs), in
  // order. A parse error in them is reported once, and then no row runs.
  RowRunner(Session& session, std::string file, RowFormat format,
            std::vector<std::shared_ptr<const diag::Source>> program, Output& out);

  // One line of the data file as it arrived, without its newline (the first is line 1).
  void line(std::string text);
  // Rows that failed (and the program's parse errors), for the exit status.
  int errors() const { return errors_; }
  // The program could not run at all (its parse errors, or a CSV header that binds no names).
  bool stopped() const { return stopped_; }

 private:
  struct Cell {
    std::string name;
    std::string text;
    std::uint32_t begin = 0, end = 0;  // its bytes in the line
    std::optional<Value> value;        // a JSON value already read (a number keeps its text)
  };
  void header(const std::shared_ptr<const diag::Source>& row);
  void row(const std::shared_ptr<const diag::Source>& row);
  bool csv_cells(const diag::Source& row, std::vector<Cell>& cells);
  bool json_cells(const diag::Source& row, std::vector<Cell>& cells);
  bool bind(const diag::Source& row, std::vector<Cell>& cells);
  void fail(const diag::Source& row, std::uint32_t begin, std::uint32_t end, std::string message);
  bool check_name(const diag::Source& row, const Cell& cell);

  Session& session_;
  std::string file_;
  RowFormat format_;
  std::vector<std::shared_ptr<const diag::Source>> program_;
  // the program parsed once, when it defines no function (a definition's body is moved out when
  // it runs, so a program that defines one is parsed again for every row)
  std::vector<std::vector<Stmt>> parsed_;
  bool reparse_ = false;
  Output& out_;
  std::vector<std::string> names_;  // the CSV header
  int line_ = 0;
  long rows_ = 0;
  int errors_ = 0;
  bool stopped_ = false;
};

}  // namespace qc::lang
