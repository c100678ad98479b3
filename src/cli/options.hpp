// The command line's one table of options. Each row says an option once — its names, the field of
// Options it sets, its help line, the words it takes — and everything else reads the rows: the
// CLI11 set-up and so `--help` (and the man-page check, which reads `--help`), and the bash, zsh
// and fish completion scripts that `--completion SHELL` writes. An option added here is parsed,
// listed and completed, with its value words, without another line anywhere.
#pragma once

#include <string>
#include <variant>
#include <vector>

namespace qc::cli {

struct Options {
  std::vector<std::string> expressions;
  std::vector<std::string> files;
  std::string format = "unicode";
  std::string notation = "pair";
  std::string angles = "rad";
  int digits = 15;
  std::string exact = "budget";
  bool approx = false;
  bool rationalize = false;
  bool no_history = false;
  bool serve = false;
  std::string completion;  // the shell whose script to print, if any
  bool dump_ast = false;
  bool interactive = false;
  bool steps = false;
  bool cost = false;
  bool open = false;
  std::string lesson;
  std::string export_page;  // --export FILE.html: the run's page, as :export writes it
  std::string rows;  // --rows FILE: the data file the program runs over, a row at a time
  std::string order = "wxyz";
  bool no_wrap = false;
};

// What CLI11 itself does with a row instead of setting a field: print the help or the version.
enum class Builtin { help, version };

using Field = std::variant<Builtin, std::vector<std::string> Options::*, std::string Options::*, int Options::*,
                           bool Options::*>;

// What a shell offers for an option's value (a flag takes none).
enum class Completes {
  nothing,  // free text (-e STMTS) or a number (--digits N)
  choices,  // one of `choices`
  scripts,  // a FILE: directories and *.qc files
};

struct OptionSpec {
  std::string names;       // CLI11's spelling: "-e,--expression", "--format", "FILE" (positional)
  Field field;             // what it sets
  std::string help;        // the line of --help
  std::string value_name;  // "STMTS", "N"; empty for a flag or an option of `choices`
  std::vector<std::string> choices;  // the words its value can be (checked, listed, completed)
  int min = 0, max = 0;              // an integer's range, when max > min
  bool hidden = false;               // parsed but left out of --help, the man page and completion
  bool or_file = false;              // the choices are offered, and a FILE.qc is taken as well
  Completes completes = Completes::nothing;

  bool takes_value() const {
    return !std::holds_alternative<bool Options::*>(field) && !std::holds_alternative<Builtin>(field);
  }
  bool positional() const { return !names.empty() && names[0] != '-'; }
  bool repeatable() const { return std::holds_alternative<std::vector<std::string> Options::*>(field); }
  // "-e,--expression" as {"-e", "--expression"}
  std::vector<std::string> flags() const;
  // What --help shows after the names: "unicode|ascii|latex|json", "N (1 to 1000)", "STMTS".
  std::string value_text() const;
};

// The rows, in the order of --help. Built on first use (not a static initialiser), so a row may
// read its choices from a registry of its own (the names of the lessons, say).
const std::vector<OptionSpec>& option_table();

// The shells `--completion` writes a script for.
const std::vector<std::string>& completion_shells();

// The completion script for `shell` (one of completion_shells()), read from option_table().
std::string completion_script(const std::string& shell);

}  // namespace qc::cli
