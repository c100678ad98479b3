// Option parsing and dispatch. Usage errors (CLI11's own codes are 100–127) all exit 2; --
// ends the options, so a file named like an option can still be run.
#include "cli/cli.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <optional>

#include "print/picture.hpp"
#include "print/stream_output.hpp"
#include "lang/dump.hpp"
#include "lang/eval/interpreter.hpp"
#include "lang/parser.hpp"
#include "repl/repl.hpp"

namespace qc::cli {

namespace {

constexpr int k_exit_usage = 2;  // also a FILE that cannot be read, or output that cannot be written
constexpr const char* k_version = QUATCALC_VERSION;  // from CMake's project(VERSION)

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
  bool dump_ast = false;
  bool interactive = false;
};

// Colour only on a terminal, and never when NO_COLOR is set to anything but the empty string
// (no-color.org).
bool color_wanted(int fd) {
  const char* no_color = std::getenv("NO_COLOR");
  return isatty(fd) != 0 && (no_color == nullptr || *no_color == '\0');
}

// The whole of a FILE ("-": standard input); on failure the reason, from errno ("Is a directory").
std::optional<std::string> read_file(const std::string& path, std::string& text) {
  const int fd = path == "-" ? STDIN_FILENO : ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::strerror(errno);
  text.clear();
  char buffer[65536];
  int error = 0;
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) error = errno;
    if (n <= 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  if (fd != STDIN_FILENO) ::close(fd);
  if (error != 0) return std::strerror(error);
  return std::nullopt;
}

// `status`, unless what went to stdout outside a StreamOutput (--help, --version, --dump-ast)
// could not be written: then that is said on stderr, and the status is 2.
int written(int status) {
  std::cout.flush();
  if (std::fflush(stdout) == 0 && std::ferror(stdout) == 0 && std::cout.good()) return status;
  std::fprintf(stderr, "quatcalc: cannot write to standard output: %s\n", std::strerror(errno));
  return k_exit_usage;
}

// An option whose value is one of a setting's words (lang/eval/choices.hpp), checked by CLI11 and
// shown in --help as "unicode|ascii|latex|json".
template <typename T, std::size_t N>
void choice_option(CLI::App& app, const char* name, std::string& into, const lang::Choice<T> (&choices)[N],
                   const char* description) {
  std::vector<std::string> names;
  for (const auto& c : choices) names.emplace_back(c.name);
  app.add_option(name, into, description)
      ->check(CLI::IsMember(names))
      ->option_text(lang::choice_list(std::span<const lang::Choice<T>>(choices)));
}

template <typename T, std::size_t N>
T chosen(const lang::Choice<T> (&choices)[N], const std::string& name) {
  return *lang::find_choice(std::span<const lang::Choice<T>>(choices), name);
}

// --dump-ast: the parse tree of every statement, one S-expression a line.
int dump(const std::shared_ptr<const diag::Source>& source, bool color) {
  lang::ParseResult parsed = lang::parse(*source);
  int errors = 0;
  for (const auto& stmt : parsed.statements) {
    if (const auto* bad = std::get_if<lang::Invalid>(&stmt.node)) {
      std::fputs(diag::render(*source, bad->diagnostic, color).c_str(), stderr);
      ++errors;
    } else {
      std::puts(lang::dump(stmt).c_str());
    }
  }
  return errors;
}

}  // namespace

int run(int argc, char** argv) {
  Options opt;
  CLI::App app{"quatcalc — an exact calculator for quaternions and dual quaternions", "quatcalc"};
  app.set_version_flag("--version", std::string("quatcalc ") + k_version + " (" + number::engine_version() + ")");
  app.add_option("-e,--expression", opt.expressions, "evaluate STMTS (repeatable; run before FILEs)")
      ->type_name("STMTS")
      ->allow_extra_args(false);
  app.add_option("FILE", opt.files, "script files to run in order, after the -e strings (- is stdin)")
      ->option_text("...");
  choice_option(app, "--format", opt.format, lang::k_formats, "output format");
  app.add_flag("--approx", opt.approx, "compute in balls (proven decimals) instead of exactly");
  choice_option(app, "--exact", opt.exact, lang::k_exactness,
                "exact work within the budget, or exact however long it takes");
  app.add_option("--digits", opt.digits, "significant digits of decimals, all correct (default 15)")
      ->check(CLI::Range(1, 1000))
      ->option_text("N (1 to 1000)");
  choice_option(app, "--notation", opt.notation, lang::k_notations,
                "quaternions as (a, (x, y, z)) or as a + x i + y j + z k");
  choice_option(app, "--angles", opt.angles, lang::k_angle_units,
                "print the angles of euler, angle, rotvec and screw in radians or degrees");
  app.add_flag("--rationalize", opt.rationalize, "print √2/2 rather than the document's 1/√2");
  app.add_flag("--no-history", opt.no_history, "do not read or write the REPL's history file");
  app.add_flag("--dump-ast", opt.dump_ast, "print parse trees as S-expressions instead of evaluating")->group("");
  app.add_flag("--interactive", opt.interactive, "run the REPL loop on standard input even if it is not a terminal")
      ->group("");
  app.footer(
      "With neither -e nor FILE, a terminal starts the interactive REPL and any other standard input is "
      "read as a script.\n"
      "Exit status: 0 if every statement succeeded, 1 if any failed, 2 for a usage error (an unreadable FILE\n"
      "included) or when stdout cannot be written; an interactive session exits 0.\n"
      "Example: quatcalc -e 'q = rot([1/√2, 0, 1/√2], π/2); R(q, [1, 0, 0])'   prints (1/2, 1/√2, 1/2)\n"
      "See quatcalc(1) and, inside quatcalc, :help.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    std::cout << app.help();
    return written(0);
  } catch (const CLI::CallForVersion& e) {
    std::cout << e.what() << "\n";
    return written(0);
  } catch (const CLI::ParseError& e) {
    std::cerr << "quatcalc: " << e.what() << "\nTry 'quatcalc --help'.\n";
    return k_exit_usage;
  }

  lang::Session session;
  session.painter = &print::painter();
  session.settings.approximate = opt.approx;
  session.settings.digits = opt.digits;
  session.context.set_digits(opt.digits);
  session.context.limits.strict = chosen(lang::k_exactness, opt.exact);
  session.settings.rationalize = opt.rationalize;
  session.settings.degrees = chosen(lang::k_angle_units, opt.angles);
  session.settings.notation = chosen(lang::k_notations, opt.notation);
  session.settings.format = chosen(lang::k_formats, opt.format);
  bool color = color_wanted(STDERR_FILENO);
  print::StreamOutput out(session, stdout, stderr, color);

  int errors = 0;
  auto execute = [&](std::string name, std::string text) {
    auto source = std::make_shared<const diag::Source>(std::move(name), std::move(text));
    if (opt.dump_ast) {
      errors += dump(source, color);
      return;
    }
    errors += lang::run(session, source, out).errors;
  };

  bool stdin_terminal = isatty(STDIN_FILENO) != 0;
  if (opt.expressions.empty() && opt.files.empty()) {
    if (stdin_terminal || opt.interactive) {
      repl::Options ro;
      ro.history = !opt.no_history && !opt.interactive;
      ro.line_editing = stdin_terminal && !opt.interactive;
      ro.color = color_wanted(STDOUT_FILENO);
      // a person at a terminal gets the banner; stdout redirected to a file gets values only
      if (stdin_terminal && isatty(STDOUT_FILENO) != 0)
        ro.banner =
            std::string("quatcalc ") + k_version + ", exact quaternions. :help for help, :quit or Ctrl-D to leave.";
      return repl::run(session, ro);
    }
    opt.files.push_back("-");
  }
  for (auto& e : opt.expressions) {
    if (session.quit_requested || out.failed()) break;
    execute("-e", e);
  }
  for (auto& f : opt.files) {
    if (session.quit_requested || out.failed()) break;
    std::string text;
    if (std::optional<std::string> why = read_file(f, text)) {
      std::cerr << "quatcalc: cannot read '" << f << "': " << *why << "\n";
      return k_exit_usage;
    }
    execute(f == "-" ? "<stdin>" : f, std::move(text));
  }
  if (out.failed()) return k_exit_usage;  // StreamOutput has said why
  return written(errors > 0 ? 1 : 0);
}

}  // namespace qc::cli
