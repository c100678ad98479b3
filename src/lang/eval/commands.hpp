// The :commands of a session (:help, :vars, :mode, …): a table of their own, read by the
// interpreter, :help and tab completion.
#pragma once

#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace qc::lang {

class Session;
class Output;

// A bad command line; `arg` is the index of the offending argument, or -1 for the command name.
struct CommandError : std::runtime_error {
  CommandError(const std::string& message, int arg) : std::runtime_error(message), arg(arg) {}
  int arg;
};

// A command declares its arguments once, as a built-in does: how many words it takes and, for a
// setting, the words its argument can be (lang/eval/choices.hpp). The interpreter checks both
// before `run`, and the usage line, :help and Tab completion are made from the same fields.
struct CommandSpec {
  std::string_view name;
  std::string_view argument;  // "N", "[TOPIC]": how the usage line names a free argument
  std::string_view summary;   // one line
  // The words its argument can be (empty: any word, or none).
  std::span<const std::string_view> values;
  int min_args;
  int max_args;
  void (*run)(Session& session, const std::vector<std::string>& args, Output& out);

  // ":digits N", ":format unicode|ascii|latex|json", ":assume unit NAME", ":lesson NAME", ":quit"
  std::string usage() const;
  // A command of one argument with a name and values (:lesson NAME): the usage line names it, and
  // the values (too many to list there) are for Tab completion and the message of a wrong one.
  bool values_named() const { return !argument.empty() && max_args == 1 && !values.empty(); }
  // An argument that may also be a FILE (:lesson NAME|FILE.qc): its values are offered, not required.
  bool takes_file() const { return argument.find("FILE") != std::string_view::npos; }
};

std::span<const CommandSpec> commands();
const CommandSpec* find_command(std::string_view name);

// The :help topics that are not the name of a function, constant or command.
std::span<const std::string_view> help_topics();

// The text of :help TOPIC (empty topic: the overview); empty if there is no such topic. With
// `ascii`, in ASCII only (--format ascii), the tables' columns still aligned.
std::string help_text(std::string_view topic, bool ascii = false);

// Text in ASCII only: √x as sqrt(x), π as pi, ε as eps, θ as theta, ⁻¹ as ^-1, − and — as -, ⟨ ⟩
// as < >, and so on; a character without a spelling becomes '?'.
std::string ascii_text(std::string_view text);

}  // namespace qc::lang
