// The option table. The help lines are what `quatcalc --help` prints; the man page's OPTIONS
// section documents each visible row (tests/man checks it against --help).
#include "cli/options.hpp"

#include "lang/eval/choices.hpp"
#include "lang/eval/lessons.hpp"

namespace qc::cli {

namespace {

// A setting's words, from the table the :commands read too (lang/eval/choices.hpp).
template <typename T, std::size_t N>
std::vector<std::string> words(const lang::Choice<T> (&choices)[N]) {
  std::vector<std::string> out;
  for (const auto& c : choices) out.emplace_back(c.name);
  return out;
}

}  // namespace

std::vector<std::string> OptionSpec::flags() const {
  std::vector<std::string> out;
  std::size_t from = 0;
  while (from <= names.size()) {
    std::size_t comma = names.find(',', from);
    if (comma == std::string::npos) comma = names.size();
    if (comma > from) out.push_back(names.substr(from, comma - from));
    from = comma + 1;
  }
  return out;
}

std::string OptionSpec::value_text() const {
  if (!choices.empty()) {
    std::string out;
    for (const std::string& c : choices) out += (out.empty() ? "" : "|") + c;
    return or_file ? out + "|FILE.qc" : out;
  }
  if (max > min) return value_name + " (" + std::to_string(min) + " to " + std::to_string(max) + ")";
  return value_name;
}

const std::vector<std::string>& completion_shells() {
  static const std::vector<std::string> shells{"bash", "zsh", "fish"};
  return shells;
}

const std::vector<OptionSpec>& option_table() {
  static const std::vector<OptionSpec> table = [] {
    std::vector<OptionSpec> t;
    auto row = [&t](std::string names, Field field, std::string help) -> OptionSpec& {
      OptionSpec& r = t.emplace_back();
      r.names = std::move(names);
      r.field = field;
      r.help = std::move(help);
      return r;
    };
    row("-h,--help", Builtin::help, "print this help and exit");
    row("--version", Builtin::version, "print the version of quatcalc and of its number library, and exit");
    row("-e,--expression", &Options::expressions, "evaluate STMTS (repeatable; run before FILEs)").value_name = "STMTS";
    {
      OptionSpec& r = row("FILE", &Options::files, "script files to run in order, after the -e strings (- is stdin)");
      r.value_name = "...";
      r.completes = Completes::scripts;
    }
    row("--format", &Options::format, "output format").choices = words(lang::k_formats);
    {
      OptionSpec& r = row("--rows", &Options::rows,
                          "run the -e statements once for each row of FILE (CSV with a header, or JSON Lines; - is "
                          "stdin), its columns bound as variables, and show each row's last value");
      r.value_name = "FILE";
    }
    row("--order", &Options::order, "quaternions in tuples, CSV and JSON as (w, x, y, z) or scalar-last (x, y, z, w)")
        .choices = words(lang::k_orders);
    row("--no-wrap", &Options::no_wrap, "write each value on one line (the default when stdout is not a terminal)");
    row("--approx", &Options::approx, "compute in balls (proven decimals) instead of exactly");
    row("--exact", &Options::exact, "exact work within the budget, or exact however long it takes").choices =
        words(lang::k_exactness);
    {
      OptionSpec& r = row("--digits", &Options::digits, "significant digits of decimals, all correct (default 15)");
      r.value_name = "N";
      r.min = 1;
      r.max = 1000;
    }
    row("--notation", &Options::notation, "quaternions as (a, (x, y, z)) or as a + x i + y j + z k").choices =
        words(lang::k_notations);
    row("--angles", &Options::angles, "print the angles of euler, angle, rotvec and screw in radians or degrees")
        .choices = words(lang::k_angle_units);
    row("--rationalize", &Options::rationalize, "print √2/2 rather than the document's 1/√2");
    row("--steps", &Options::steps, "show each statement's worked steps in the document's notation");
    row("--cost", &Options::cost, "show after each value the real operations its formulas used");
    row("--open", &Options::open, "hand each picture drawn to the desktop's viewer (xdg-open), as :show does");
    {
      OptionSpec& r = row("--lesson", &Options::lesson,
                          "run a lesson, or your own FILE.qc, waiting for Enter between statements on a terminal");
      for (std::string_view name : lang::lesson_names()) r.choices.emplace_back(name);
      r.or_file = true;
    }
    row("--export", &Options::export_page,
        "after the run, write its page (comments, inputs, steps, results, pictures) to FILE.html, as :export")
        .value_name = "FILE.html";
    row("--no-history", &Options::no_history, "do not read or write the REPL's history file");
    row("--serve", &Options::serve,
        "answer JSON requests on stdin, one a line (the Jupyter kernel's protocol; see quatcalc(1))");
    row("--completion", &Options::completion, "print the shell's completion script and exit").choices =
        completion_shells();
    row("--dump-ast", &Options::dump_ast, "print parse trees as S-expressions instead of evaluating").hidden = true;
    row("--interactive", &Options::interactive, "run the REPL loop on standard input even if it is not a terminal")
        .hidden = true;
    for (OptionSpec& r : t)
      if (!r.choices.empty()) r.completes = Completes::choices;
    return t;
  }();
  return table;
}

}  // namespace qc::cli
