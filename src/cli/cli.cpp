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
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <functional>
#include <optional>

#include "cli/options.hpp"
#include "cli/serve.hpp"
#include "cli/viewer.hpp"
#include "print/picture.hpp"
#include "print/stream_output.hpp"
#include "lang/dump.hpp"
#include "lang/eval/commands.hpp"
#include "lang/eval/interpreter.hpp"
#include "lang/eval/picture.hpp"
#include "lang/eval/lessons.hpp"
#include "lang/eval/rows.hpp"
#include "lang/parser.hpp"
#include "repl/repl.hpp"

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

// Reads `f` a line at a time (without the newline), each passed on as soon as it has arrived,
// so that a producer on a pipe that waits for each answer gets it; false on a read error.
bool each_line(std::FILE* f, const std::function<bool(std::string)>& each) {
  char* buffer = nullptr;
  std::size_t size = 0;
  for (;;) {
    errno = 0;
    const ssize_t n = ::getline(&buffer, &size, f);
    if (n < 0 && errno == EINTR && std::ferror(f) != 0) {
      std::clearerr(f);
      continue;
    }
    if (n < 0) break;
    std::string line(buffer, static_cast<std::size_t>(n));
    if (!line.empty() && line.back() == '\n') line.pop_back();
    if (!each(std::move(line))) break;
  }
  std::free(buffer);
  return std::ferror(f) == 0;
}

// --rows FILE: the program (the -e strings, then FILEs) for every row; -1 for a usage error.
int run_rows(const Options& opt, lang::Session& session, lang::Output& out) {
  std::vector<std::shared_ptr<const diag::Source>> program;
  for (const auto& e : opt.expressions) program.push_back(std::make_shared<const diag::Source>("-e", e));
  for (const auto& f : opt.files) {
    std::string text;
    if (std::optional<std::string> why = read_file(f, text)) {
      std::cerr << "quatcalc: cannot read '" << f << "': " << *why << "\n";
      return -1;
    }
    program.push_back(std::make_shared<const diag::Source>(f == "-" ? "<stdin>" : f, std::move(text)));
  }
  if (program.empty()) {
    std::cerr << "quatcalc: --rows needs the statements to run for each row: -e 'STATEMENTS' or a FILE\n"
                 "Try 'quatcalc --help'.\n";
    return -1;
  }
  std::FILE* data = opt.rows == "-" ? stdin : std::fopen(opt.rows.c_str(), "re");
  if (data == nullptr) {
    std::cerr << "quatcalc: cannot read '" << opt.rows << "': " << std::strerror(errno) << "\n";
    return -1;
  }
  const std::string name = opt.rows == "-" ? "<stdin>" : opt.rows;
  std::optional<lang::RowRunner> runner;
  const bool read = each_line(data, [&](std::string line) {
    if (!runner) runner.emplace(session, name, lang::row_format(opt.rows, line), program, out);
    runner->line(std::move(line));
    return !runner->stopped() && !out.failed() && !session.quit_requested;
  });
  const int read_error = errno;
  if (data != stdin) std::fclose(data);
  if (!read) {
    std::cerr << "quatcalc: cannot read '" << opt.rows << "': " << std::strerror(read_error) << "\n";
    return -1;
  }
  return runner ? runner->errors() : 0;
}

// A script on standard input, run a statement at a time as its lines arrive: a line is held
// while the statement it begins is incomplete (an open bracket, a trailing operator).
int run_stdin(lang::Session& session, lang::Output& out, bool& read_failed) {
  int errors = 0;
  std::string pending;
  int first_line = 1, line_number = 0;
  auto run_pending = [&] {
    auto source = std::make_shared<const diag::Source>("<stdin>", std::move(pending), first_line);
    pending.clear();
    errors += lang::run(session, source, out).errors;
    first_line = line_number + 1;
  };
  read_failed = !each_line(stdin, [&](std::string line) {
    ++line_number;
    pending += line;
    pending += '\n';
    if (lang::parse(diag::Source("<stdin>", pending)).incomplete) return true;
    run_pending();
    return !session.quit_requested && !out.failed();
  });
  if (!pending.empty() && !session.quit_requested && !out.failed()) run_pending();
  return errors;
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
std::optional<std::string> wait_for_enter(const lang::Session& session) {
  std::FILE* terminal = isatty(STDOUT_FILENO) != 0 ? stdout : stderr;
  std::fputs("-- Enter: next statement, q: stop, or a statement to run --", terminal);
  std::fflush(terminal);
  std::string line;
  for (;;) {
    // the REPL's SIGINT handler restarts reads, so Ctrl-C is seen through the flag it sets
    if (lang::interrupted(session)) return std::nullopt;
    pollfd input{STDIN_FILENO, POLLIN, 0};
    const int ready = ::poll(&input, 1, 100);
    if (ready < 0 && errno != EINTR) return std::nullopt;
    if (ready <= 0) continue;
    char c;
    const ssize_t n = ::read(STDIN_FILENO, &c, 1);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return std::nullopt;
    if (c == '\n') break;
    line += c;
  }
  // the prompt (and what was typed after it) is erased: the line above, the terminal echoed Enter
  std::fputs("\033[1A\r\033[K", terminal);
  std::fflush(terminal);
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.pop_back();
  line.erase(0, std::min(line.find_first_not_of(" \t"), line.size()));
  if (line == "q") return std::nullopt;
  return line;
}

// --export FILE.html: the page of the run, written as :export writes it (its title the first
// heading); false, said on stderr, if it cannot be.
bool export_run(lang::Session& session, const std::string& path) {
  class Quiet : public lang::Output {  // no "wrote FILE" line among a script's values
   public:
    void value(const lang::Value&) override {}
    void named_value(const std::string&, const lang::Value&) override {}
    void text(std::string_view) override {}
    void diagnostic(const diag::Source&, const diag::Diagnostic&) override {}
  } quiet;
  try {
    lang::export_command(session, {path}, quiet);
    return true;
  } catch (const lang::CommandError& e) {
    std::cerr << "quatcalc: --export: " << e.what() << "\n";
    return false;
  }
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
      if (!o.choices.empty() && !o.or_file) added->check(CLI::IsMember(o.choices));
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
  session.open_file = open_in_viewer;
  session.open_pictures = opt.open;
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
  session.settings.order = chosen(lang::k_orders, opt.order);
  session.settings.wrap = !opt.no_wrap;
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
    // a built-in lesson's name, or a teacher's own FILE.qc
    const lang::Lesson* lesson = lang::find_lesson(opt.lesson);
    std::string text;
    lang::Lesson own{opt.lesson, {}};
    if (lesson == nullptr) {
      if (!opt.lesson.ends_with(".qc")) {
        std::cerr << "quatcalc: --lesson: " << lang::unknown_lesson(opt.lesson) << ", or a FILE.qc of your own\n";
        return k_exit_usage;
      }
      if (std::optional<std::string> why = read_file(opt.lesson, text)) {
        std::cerr << "quatcalc: cannot read '" << opt.lesson << "': " << *why << "\n";
        return k_exit_usage;
      }
      own.text = text;
      lesson = &own;
    }
    errors += lang::run_lesson(session, *lesson, out).errors;
    if (out.failed()) return k_exit_usage;
    if (!opt.export_page.empty() && !export_run(session, opt.export_page)) return k_exit_usage;
    return written(errors > 0 ? 1 : 0);
  }
  if (!opt.rows.empty()) {
    const int row_errors = run_rows(opt, session, out);
    if (row_errors < 0) return k_exit_usage;
    if (out.failed()) return k_exit_usage;
    return written(row_errors > 0 ? 1 : 0);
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
    if (f == "-" && !opt.dump_ast) {
      bool read_failed = false;
      errors += run_stdin(session, out, read_failed);
      if (read_failed) {
        std::cerr << "quatcalc: cannot read '-': " << std::strerror(errno) << "\n";
        return k_exit_usage;
      }
      continue;
    }
    std::string text;
    if (std::optional<std::string> why = read_file(f, text)) {
      std::cerr << "quatcalc: cannot read '" << f << "': " << *why << "\n";
      return k_exit_usage;
    }
    execute(f == "-" ? "<stdin>" : f, std::move(text));
  }
  if (out.failed()) return k_exit_usage;  // StreamOutput has said why
  if (!opt.export_page.empty() && !export_run(session, opt.export_page)) return k_exit_usage;
  return written(errors > 0 ? 1 : 0);
}

}  // namespace qc::cli
