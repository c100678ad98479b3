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

struct CommandSpec {
  std::string_view name;
  std::string_view usage;    // ":digits N"
  std::string_view summary;  // one line
  // The words its argument can be, for Tab completion (empty: any, or none).
  std::span<const std::string_view> values;
  void (*run)(Session& session, const std::vector<std::string>& args, Output& out);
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
