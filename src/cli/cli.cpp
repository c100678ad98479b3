// Option parsing and dispatch: CLI11 set up from the option table (cli/options.hpp), then
// --completion, --serve, -e strings, FILEs, stdin or the REPL. Usage errors (CLI11's own codes
// are 100–127) all exit 2; -- ends the options, so a file named like an option can still be run.
#include "cli/cli.hpp"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <optional>

#include "cli/options.hpp"
#include "cli/serve.hpp"
#include "print/picture.hpp"
#include "print/stream_output.hpp"
#include "lang/dump.hpp"
#include "lang/eval/interpreter.hpp"
#include "lang/eval/lessons.hpp"
#include "lang/parser.hpp"
#include "repl/repl.hpp"
#include "print/stream_output.hpp"

namespace qc::cli {

namespace {

constexpr int k_exit_usage = 2;  // also a FILE that cannot be read, or output that cannot be written
constexpr const char* k_version = QUATCALC_VERSION;  // from CMake's project(VERSION)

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

// The meaning of a word CLI11 has checked against the option table's choices.
template <typename T, std::size_t N>
T chosen(const lang::Choice<T> (&choices)[N], const std::string& name) {
  return *lang::find_choice(std::span<const lang::Choice<T>>(choices), name);
}

// Between the statements of a lesson on a terminal: a prompt, then a line from stdin (read byte by
// byte, so that nothing typed ahead is taken from readline's buffer). "q" or the end of input
// stops the lesson; so does Ctrl-C in the REPL (the session's interrupt flag, looked at every 0.1 s).
bool wait_for_enter(const lang::Session& session) {
  std::FILE* terminal = isatty(STDOUT_FILENO) != 0 ? stdout : stderr;
  std::fputs("-- Enter: next statement, q: stop --", terminal);
  std::fflush(terminal);
  std::string line;
  for (;;) {
    // the REPL's SIGINT handler restarts reads, so Ctrl-C is seen through the flag it sets
    if (lang::interrupted(session)) return false;
    pollfd input{STDIN_FILENO, POLLIN, 0};
    const int ready = ::poll(&input, 1, 100);
    if (ready < 0 && errno != EINTR) return false;
    if (ready <= 0) continue;
    char c;
    const ssize_t n = ::read(STDIN_FILENO, &c, 1);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    if (c == '\n') break;
    line += c;
  }
  return line.find('q') == std::string::npos;
}

// --dump-ast: the parse tree of every statement, one S-expression a line.
int dump(const std::shared_ptr<const diag::Source>& source, bool color) {
  lang::ParseResult parsed = lang::parse(*source);
  int errors = 0;
  lang::ErrorsPerLine per_line;
  for (const auto& stmt : parsed.statements) {
    if (const auto* bad = std::get_if<lang::Invalid>(&stmt.node)) {
      if (std::optional<diag::Diagnostic> shown = per_line.shown(*source, bad->diagnostic))
        std::fputs(diag::render(*source, *shown, color).c_str(), stderr);
      ++errors;
    } else {
      std::puts(lang::dump(stmt).c_str());
    }
  }
  return errors;
}

// The CLI11 options, one for each row of option_table().
void set_up(CLI::App& app, Options& opt) {
  for (const OptionSpec& o : option_table()) {
    CLI::Option* added = nullptr;
    if (const Builtin* b = std::get_if<Builtin>(&o.field)) {
      if (*b == Builtin::help) {
        added = app.set_help_flag(o.names, o.help);
      } else {
        // the number library's version is asked for only when it is shown
        added = app.set_version_flag(
            o.names, [] { return std::string("quatcalc ") + k_version + " (" + number::engine_version() + ")"; },
            o.help);
      }
    } else if (auto flag = std::get_if<bool Options::*>(&o.field)) {
      added = app.add_flag(o.names, opt.*(*flag), o.help);
    } else {
      std::visit(
          [&](auto field) {
            if constexpr (!std::is_same_v<decltype(field), Builtin> &&
                          !std::is_same_v<decltype(field), bool Options::*>)
              added = app.add_option(o.names, opt.*field, o.help);
          },
          o.field);
      if (!o.choices.empty()) added->check(CLI::IsMember(o.choices));
      if (o.max > o.min) {
        // a decimal integer only: CLI11 alone would read 0x10 as 16 and 015 as 13 (octal), and
        // call 15x "not in range"; the text it converts is the number without leading zeros
        added->transform(CLI::Validator(
            [o](std::string& text) -> std::string {
              const bool decimal = !text.empty() && text.size() <= 9 &&
                                   text.find_first_not_of("0123456789") == std::string::npos;
              if (decimal && std::stol(text) >= o.min && std::stol(text) <= o.max) {
                text = std::to_string(std::stol(text));
                return {};
              }
              return "takes a decimal integer from " + std::to_string(o.min) + " to " + std::to_string(o.max) +
                     ", not '" + text + "'";
            },
            o.value_text()));
      }
      if (!o.choices.empty() || o.max > o.min || o.positional())
        added->option_text(o.value_text());
      else
        added->type_name(o.value_name);
      if (o.repeatable() && !o.positional()) added->allow_extra_args(false);
    }
    if (o.hidden) added->group("");
  }
}

}  // namespace

int run(int argc, char** argv) {
  Options opt;
  CLI::App app{"quatcalc — an exact calculator for quaternions and dual quaternions", "quatcalc"};
  set_up(app, opt);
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

  if (!opt.completion.empty()) {
    std::cout << completion_script(opt.completion);
    return written(0);
  }

  lang::Session session;
  session.painter = &print::painter();
  session.settings.approximate = opt.approx;
  session.settings.digits = opt.digits;
  session.context.set_digits(opt.digits);
  session.context.limits.strict = chosen(lang::k_exactness, opt.exact);
  session.settings.rationalize = opt.rationalize;
  session.settings.degrees = chosen(lang::k_angle_units, opt.angles);
  session.settings.steps = opt.steps;
  session.settings.cost = opt.cost;
  session.settings.notation = chosen(lang::k_notations, opt.notation);
  session.settings.format = chosen(lang::k_formats, opt.format);
  if (opt.serve) {
    if (!opt.expressions.empty() || !opt.files.empty() || opt.dump_ast || opt.interactive) {
      std::cerr << "quatcalc: --serve reads its requests from standard input and takes no -e, FILE or other mode\n"
                   "Try 'quatcalc --help'.\n";
      return k_exit_usage;
    }
    return serve(session);
  }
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
  // a lesson waits for Enter only where someone can press it
  if (stdin_terminal && !opt.interactive) session.lesson_pause = [&session] { return wait_for_enter(session); };
  if (!opt.lesson.empty()) {
    // the option table's choices are the lessons' names, so CLI11 has refused any other
    errors += lang::run_lesson(session, *lang::find_lesson(opt.lesson), out).errors;
    if (out.failed()) return k_exit_usage;
    return written(errors > 0 ? 1 : 0);
  }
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
