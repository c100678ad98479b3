// :commands and the help system.
#include "lang/eval/commands.hpp"

#include <algorithm>

#include "lang/eval/builtins.hpp"
#include "lang/eval/interpreter.hpp"
#include "lang/eval/session.hpp"

namespace qc::lang {

namespace {

void expect_args(const std::vector<std::string>& args, std::size_t min, std::size_t max, std::string_view usage) {
  if (args.size() < min || args.size() > max)
    throw CommandError("usage: " + std::string(usage), args.size() > max ? static_cast<int>(max) : -1);
}

void cmd_help(Session&, const std::vector<std::string>& args, Output& out) {
  expect_args(args, 0, 1, ":help [TOPIC]");
  std::string text = help_text(args.empty() ? "" : args[0]);
  if (text.empty()) throw CommandError("no help for '" + args[0] + "'; :help lists the topics", 0);
  out.text(text);
}

void cmd_quit(Session& s, const std::vector<std::string>& args, Output&) {
  expect_args(args, 0, 0, ":quit");
  s.quit_requested = true;
}

void cmd_vars(Session& s, const std::vector<std::string>& args, Output& out) {
  expect_args(args, 0, 0, ":vars");
  if (s.variables.empty() && s.functions.empty()) out.text("no variables\n");
  for (const auto& [name, value] : s.variables) out.named_value(name, value);
  for (const auto& [name, fn] : s.functions) {
    std::string params;
    for (std::size_t i = 0; i < fn.params.size(); ++i) params += (i ? ", " : "") + fn.params[i];
    out.text(name + "(" + params + ") = " + std::string(fn.source->text().substr(fn.body->span.begin, fn.body->span.end - fn.body->span.begin)) + "\n");
  }
}

void cmd_clear(Session& s, const std::vector<std::string>& args, Output&) {
  expect_args(args, 0, 0, ":clear");
  s.variables.clear();
  s.functions.clear();
  s.ans.reset();
}

template <typename T>
T pick(const std::string& word, std::initializer_list<std::pair<const char*, T>> choices, std::string_view usage) {
  for (const auto& [name, value] : choices)
    if (word == name) return value;
  throw CommandError("'" + word + "' is not one of the choices: usage: " + std::string(usage), 0);
}

void cmd_mode(Session& s, const std::vector<std::string>& args, Output&) {
  expect_args(args, 1, 1, ":mode exact|approx");
  s.settings.approximate = pick<bool>(args[0], {{"exact", false}, {"approx", true}}, ":mode exact|approx");
}

void cmd_digits(Session& s, const std::vector<std::string>& args, Output&) {
  expect_args(args, 1, 1, ":digits N");
  const std::string& w = args[0];
  bool digits_only = !w.empty() && w.size() <= 4 && std::all_of(w.begin(), w.end(), [](char c) { return c >= '0' && c <= '9'; });
  int n = digits_only ? std::stoi(w) : 0;
  if (n < 1 || n > 1000) throw CommandError("the number of digits must be a whole number from 1 to 1000", 0);
  s.settings.digits = n;
}

void cmd_notation(Session& s, const std::vector<std::string>& args, Output&) {
  expect_args(args, 1, 1, ":notation pair|sum");
  s.settings.notation = pick<Notation>(args[0], {{"pair", Notation::pair}, {"sum", Notation::sum}}, ":notation pair|sum");
}

void cmd_format(Session& s, const std::vector<std::string>& args, Output&) {
  expect_args(args, 1, 1, ":format unicode|ascii|latex|json");
  s.settings.format = pick<OutputFormat>(
      args[0],
      {{"unicode", OutputFormat::unicode}, {"ascii", OutputFormat::ascii}, {"latex", OutputFormat::latex}, {"json", OutputFormat::json}},
      ":format unicode|ascii|latex|json");
}

void cmd_rationalize(Session& s, const std::vector<std::string>& args, Output&) {
  expect_args(args, 1, 1, ":rationalize on|off");
  s.settings.rationalize = pick<bool>(args[0], {{"on", true}, {"off", false}}, ":rationalize on|off");
}

const CommandSpec k_commands[] = {
    {"help", ":help [TOPIC]", "list the help topics, or explain a function, constant, command or topic", cmd_help},
    {"quit", ":quit", "leave quatcalc (Ctrl-D on an empty line does too)", cmd_quit},
    {"vars", ":vars", "list the variables and user functions with their values", cmd_vars},
    {"clear", ":clear", "forget every variable, user function and ans", cmd_clear},
    {"mode", ":mode exact|approx", "compute exactly (the default) or in double precision", cmd_mode},
    {"digits", ":digits N", "significant digits of decimals (1 to 1000; doubles show at most 17)", cmd_digits},
    {"notation", ":notation pair|sum", "print quaternions as (a, (x, y, z)) or as a + x i + y j + z k", cmd_notation},
    {"format", ":format unicode|ascii|latex|json", "the output format", cmd_format},
    {"rationalize", ":rationalize on|off", "print √2/2 rather than the document's 1/√2", cmd_rationalize},
};

const char* k_overview =
    "quatcalc — exact quaternions and dual quaternions.\n"
    "\n"
    "Topics (:help TOPIC):\n"
    "  syntax       numbers, operators, precedence, statements\n"
    "  types        scalars, vectors, quaternions, dual quaternions and promotion\n"
    "  conventions  Hamilton product, active rotations, the three conjugates\n"
    "  functions    the built-in functions (:help NAME explains one)\n"
    "  constants    pi, i, j, k, eps, deg\n"
    "  commands     the :commands\n";

const char* k_syntax =
    "Numbers are exact: 12, 3.25, .5, 1e-3 (= 1/1000). pi or π; √x or sqrt(x); 90deg or 90°.\n"
    "Operators, loosest first: + -; * · / × (and implicit multiplication right after a number:\n"
    "2i, 3√2, 2(1+i), 90deg; 4k is 4·k, never 4000); unary - +; ^ (right-associative, -1^2 = -1);\n"
    "postfix °; prefix √ ∛ ∜ (π√2 is π·√2). p / q is right division p·q⁻¹.\n"
    "Vectors [x, y, z] or (x, y, z); quaternions (a, v), (w, x, y, z) or a + b i + c j + d k;\n"
    "dual quaternions (a, v, aε, vε) (a 0 in a vector slot is the zero vector), (q, qε), eight\n"
    "scalars, or q + ε*p.\n"
    "Statements end at ';' or a newline outside brackets; inside ( ) and [ ] a newline is a space.\n"
    "name = expr assigns (prints nothing); f(x) = expr defines a function; ans is the last value;\n"
    "# starts a comment; a line starting with ':' is a command.\n"
    "One statement may take 10000000 steps and nest 2000 levels deep, through user functions too.\n";

const char* k_types =
    "A scalar is a real number. A vector is in ℝ³. A quaternion is the pair (a, v).\n"
    "A dual quaternion is q + ε qε with ε² = 0, written (a, v, aε, vε).\n"
    "Promotion: a scalar is the real quaternion (s, 0); a vector becomes the pure quaternion (0, v)\n"
    "when it meets a quaternion (and vector*vector is the product of pure quaternions); a\n"
    "quaternion becomes the dual quaternion (q, 0) when it meets a dual quaternion. A scalar times\n"
    "anything scales it.\n";

const char* k_conventions =
    "Hamilton's product: i j = k, j k = i, k i = j, i² = j² = k² = −1;\n"
    "(a, v)(b, u) = (ab − ⟨v, u⟩, a u + b v + v × u).\n"
    "Rotations are active: R_q(x) = q x q⁻¹ turns the point x (not the frame), counter-clockwise\n"
    "about the axis by the right-hand rule; rot(axis, θ) = (cos θ/2, sin θ/2 v̂).\n"
    "Dual quaternions have three conjugates, named apart:\n"
    "  conj(q̌)  = (a, −v, −aε, vε)  the document's conjugate, used by F(q̌, x) = q̌ x̌ conj(q̌)\n"
    "  qconj(q̌) = (q̄, q̄ε)           the quaternion conjugate of both parts\n"
    "  dconj(q̌) = (q, −qε)           the dual conjugate\n"
    "A point is (1, 0, 0, x); a translation by T is trans(T) = (1, 0, 0, T/2).\n";

}  // namespace

std::span<const CommandSpec> commands() { return k_commands; }

const CommandSpec* find_command(std::string_view name) {
  for (const auto& c : k_commands)
    if (c.name == name) return &c;
  return nullptr;
}

namespace {
constexpr std::string_view k_topics[] = {"syntax", "types", "conventions", "functions", "constants", "commands"};
}  // namespace

std::span<const std::string_view> help_topics() { return k_topics; }

std::string help_text(std::string_view topic) {
  if (!topic.empty() && topic[0] == ':') topic.remove_prefix(1);
  if (topic.empty()) return k_overview;
  if (topic == "syntax") return k_syntax;
  if (topic == "types") return k_types;
  if (topic == "conventions") return k_conventions;
  if (topic == "functions") {
    // columns by what a terminal shows: code points, less combining marks (the ̌ of q̌)
    auto width = [](std::string_view text) {
      std::size_t w = 0;
      for (std::size_t i = 0; i < text.size(); ++i) {
        auto c = static_cast<unsigned char>(text[i]);
        bool continuation = (c & 0xC0) == 0x80;
        bool combining = c == 0xCC || (c == 0xCD && i + 1 < text.size() &&
                                       static_cast<unsigned char>(text[i + 1]) < 0xB0);  // U+0300–U+036F
        if (!continuation && !combining) ++w;
      }
      return w;
    };
    std::size_t column = 0;
    for (const auto& b : builtins()) column = std::max(column, width(b.signature) + 2);
    std::string s;
    for (const auto& b : builtins())
      s += "  " + std::string(b.signature) + std::string(column - width(b.signature), ' ') + std::string(b.summary) + "\n";
    return s;
  }
  if (topic == "constants") {
    std::string s;
    for (const auto& c : constants()) s += "  " + std::string(c.name) + "\t" + std::string(c.summary) + "\n";
    return s + "  ans\tthe value of the last expression\n";
  }
  if (topic == "commands") {
    std::string s;
    for (const auto& c : k_commands) {
      std::string usage(c.usage);
      s += "  " + usage + std::string(usage.size() < 34 ? 34 - usage.size() : 1, ' ') + std::string(c.summary) + "\n";
    }
    return s;
  }
  if (const Builtin* b = find_builtin(topic)) {
    return std::string(b->signature) + " — " + std::string(b->summary) + "\n  definition: " +
           std::string(b->definition) + "\n  example:    " + std::string(b->example) + "\n              " +
           std::string(b->result) + "\n";
  }
  if (const Constant* c = find_constant(topic)) return std::string(c->name) + " — " + std::string(c->summary) + "\n";
  if (topic == "ans") return "ans — the value of the last expression statement\n";
  if (const CommandSpec* c = find_command(topic)) return std::string(c->usage) + " — " + std::string(c->summary) + "\n";
  return {};
}

}  // namespace qc::lang
