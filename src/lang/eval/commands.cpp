// :commands and the help system.
#include "lang/eval/commands.hpp"

#include <algorithm>
#include <cctype>
#include <utility>

#include "lang/eval/builtins.hpp"
#include "lang/eval/interpreter.hpp"
#include "lang/eval/picture.hpp"
#include "lang/eval/session.hpp"

namespace qc::lang {

namespace {

void expect_args(const std::vector<std::string>& args, std::size_t min, std::size_t max, std::string_view usage) {
  if (args.size() < min || args.size() > max)
    throw CommandError("usage: " + std::string(usage), args.size() > max ? static_cast<int>(max) : -1);
}

void cmd_help(Session& s, const std::vector<std::string>& args, Output& out) {
  expect_args(args, 0, 1, ":help [TOPIC]");
  std::string text = help_text(args.empty() ? "" : args[0], s.settings.format == OutputFormat::ascii);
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
  s.context.set_digits(n);
}

void cmd_exact(Session& s, const std::vector<std::string>& args, Output&) {
  expect_args(args, 1, 1, ":exact budget|strict");
  s.context.limits.strict = pick<bool>(args[0], {{"budget", false}, {"strict", true}}, ":exact budget|strict");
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

void cmd_angles(Session& s, const std::vector<std::string>& args, Output&) {
  expect_args(args, 1, 1, ":angles rad|deg");
  s.settings.degrees = pick<bool>(args[0], {{"rad", false}, {"deg", true}}, ":angles rad|deg");
}

void cmd_rationalize(Session& s, const std::vector<std::string>& args, Output&) {
  expect_args(args, 1, 1, ":rationalize on|off");
  s.settings.rationalize = pick<bool>(args[0], {{"on", true}, {"off", false}}, ":rationalize on|off");
}

constexpr std::string_view k_mode_values[] = {"exact", "approx"};
constexpr std::string_view k_exact_values[] = {"budget", "strict"};
constexpr std::string_view k_notation_values[] = {"pair", "sum"};
constexpr std::string_view k_format_values[] = {"unicode", "ascii", "latex", "json"};
constexpr std::string_view k_on_off[] = {"on", "off"};
constexpr std::string_view k_angle_values[] = {"rad", "deg"};

const CommandSpec k_commands[] = {
    {"help", ":help [TOPIC]", "list the help topics, or explain a function, constant, command or topic", {}, cmd_help},
    {"quit", ":quit", "leave quatcalc (Ctrl-D on an empty line does too)", {}, cmd_quit},
    {"vars", ":vars", "list the variables and user functions with their values", {}, cmd_vars},
    {"clear", ":clear", "forget every variable, user function and ans", {}, cmd_clear},
    {"mode", ":mode exact|approx", "compute exactly where it is cheap (the default), or in balls throughout",
     k_mode_values, cmd_mode},
    {"exact", ":exact budget|strict", "keep exact work within the budget (the default), or exact however long it takes",
     k_exact_values, cmd_exact},
    {"digits", ":digits N", "significant digits of decimals, all of them correct (1 to 1000)", {}, cmd_digits},
    {"notation", ":notation pair|sum", "print quaternions as (a, (x, y, z)) or as a + x i + y j + z k",
     k_notation_values, cmd_notation},
    {"format", ":format unicode|ascii|latex|json", "the output format", k_format_values, cmd_format},
    {"rationalize", ":rationalize on|off", "print √2/2 rather than the document's 1/√2", k_on_off, cmd_rationalize},
    {"angles", ":angles rad|deg", "print the angles of euler, angle, rotvec and screw in radians or degrees",
     k_angle_values, cmd_angles},
    {"draw", ":draw FILE.svg EXPR", "write the picture of EXPR's value to FILE.svg, as draw(EXPR, \"FILE.svg\")", {},
     draw_command},
    {"export", ":export FILE.html", "write the session so far (inputs, results, pictures) as one HTML page", {},
     export_command},
};

const char* k_overview =
    "quatcalc — exact quaternions and dual quaternions.\n"
    "\n"
    "Topics (:help TOPIC):\n"
    "  syntax       numbers, operators, precedence, statements\n"
    "  types        scalars, vectors, quaternions, dual quaternions and promotion\n"
    "  conventions  Hamilton product, active rotations, the three conjugates\n"
    "  exact        exact numbers, the budget, balls and their digits\n"
    "  functions    the built-in functions (:help NAME explains one)\n"
    "  constants    pi, i, j, k, eps, deg\n"
    "  commands     the :commands\n";

const char* k_syntax =
    "Numbers are exact: 12, 3.25, .5, 1e-3 (= 1/1000). pi or π; √x or sqrt(x); 90deg or 90°.\n"
    "Operators, loosest first: == != ~= (true or false; q ~= p: the same rotation, q = ±p);\n"
    "+ -; * · / × (and implicit multiplication right after a number: 2i, 3√2, 2(1+i), 90deg;\n"
    "4k is 4·k, never 4000; and after π before a root: π√2 is π·√2); unary - +; ^ (right-\n"
    "associative, -1^2 = -1); postfix ° (of a vector too: [90, 0, 45]°); prefix √x ∛x ∜x; components\n"
    "v.x v.y v.z, q.w q.x q.y q.z, screw(d).angle.\n"
    "p / q is right division p·q⁻¹; v × u takes vectors or pure quaternions (i × j = k).\n"
    "Vectors [x, y, z] or (x, y, z); quaternions (a, v), (a, 0), (w, x, y, z) or a + b i + c j + d k;\n"
    "dual quaternions (a, v, aε, vε) (a 0 in a vector slot is the zero vector), (q, qε), eight\n"
    "scalars, or q + ε*p.\n"
    "Statements end at ';' or a newline outside brackets; inside ( ) and [ ], and after an\n"
    "operator (1 + at a line's end), a newline is a space.\n"
    "name = expr assigns (prints nothing); f(x) = expr defines a function; ans is the last value;\n"
    "# starts a comment; a line starting with ':' is a command.\n"
    "One statement may take 10000000 steps and nest 2000 levels deep, through user functions too.\n";

const char* k_types =
    "A scalar is a real number. A vector is in ℝ³. A quaternion is the pair (a, v).\n"
    "A dual quaternion is q + ε qε with ε² = 0, written (a, v, aε, vε).\n"
    "Promotion: a scalar is the real quaternion (s, 0); a vector becomes the pure quaternion (0, v)\n"
    "when it meets a quaternion (and vector*vector is the product of pure quaternions); a\n"
    "quaternion becomes the dual quaternion (q, 0) when it meets a dual quaternion. A scalar times\n"
    "anything scales it. A comparison gives a truth value, true or false.\n";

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

const char* k_exact =
    "Exact where it is cheap, proven decimals where it is not.\n"
    "Exact: rationals (0.1 is 1/10), square roots, π, and sin, cos, tan of rational multiples of π,\n"
    "which live in the field Q(cos(π/N)) of degree φ(2N)/2 (N = q for pπ/q with q even, else 2q).\n"
    "The budget: an exact operation whose field would have degree above 32 (the product of its\n"
    "generators' degrees, decided before the work from the operands) is done in balls instead,\n"
    "from the exact operands. So rotations by multiples of 3°, 5°, 7.5°, 15°, 18°, 22.5°, and two\n"
    "such families together, stay exact; 1° or 17° (degree 96) are balls, in milliseconds. Also\n"
    "balls: √ of a rational of over 256 bits that is not a square, powers of irrationals past\n"
    "the 256th. :exact strict (--exact=strict) lifts the budget: exact however long it takes.\n"
    "Balls: an approximate number is a midpoint and a radius proven to hold the value, at the\n"
    "working precision of :digits N (default 15) plus 32 guard bits. It prints only the digits it\n"
    "guarantees (≈0 when the ball holds 0); a function of an exact argument gets full precision\n"
    "however large the argument (sin(10^100)). approx(x), --approx and :mode approx make balls.\n"
    "An approximate operand gives an approximate result. Decisions on a ball (division, a zero\n"
    "vector, gimbal lock, frommatrix's checks) take a ball that holds 0 as 0: the tolerance is\n"
    "its radius, about 10^-digits relative to the operands.\n"
    "An exact value prints as an integer, fraction, radical, cos(pπ/q) or sin(pπ/q), or a multiple\n"
    "of π; with no such form it prints as a ≈ decimal, and JSON says \"exact\": false for it.\n";

}  // namespace

std::span<const CommandSpec> commands() { return k_commands; }

const CommandSpec* find_command(std::string_view name) {
  for (const auto& c : k_commands)
    if (c.name == name) return &c;
  return nullptr;
}

namespace {
constexpr std::string_view k_topics[] = {"syntax", "types", "conventions", "exact", "functions", "constants", "commands"};
}  // namespace

std::span<const std::string_view> help_topics() { return k_topics; }

std::string ascii_text(std::string_view text) {
  // longest spellings first: "⁻¹" before "⁻", "ℝ³" before "ℝ"
  static const std::pair<std::string_view, std::string_view> spellings[] = {
      {"⁻¹", "^-1"}, {"ℝ³", "R^3"}, {"°", "deg"},   {"±", "+-"},     {"²", "^2"},  {"³", "^3"},  {"·", "*"},
      {"¹", "1"},    {"×", "x"},    {"\u0302", "^"}, {"\u0304", "'"}, {"\u030C", ""},  {"α", "alpha"},
      {"ε", "eps"},  {"θ", "theta"}, {"π", "pi"},   {"ᵀ", "^T"},     {"ᵃ", "^a"},  {"ᵗ", "^t"},  {"–", "-"},
      {"—", "-"},    {"‖", "|"},    {"…", "..."},   {"⁻", "^-"},     {"ℝ", "R"},   {"↦", "->"},  {"−", "-"},
      {"≈", "~"},    {"≥", ">="},   {"⟨", "<"},     {"⟩", ">"},     {"φ", "phi"},
  };
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      out += text[i++];
      continue;
    }
    std::string_view rest = text.substr(i);
    const bool cube = rest.starts_with("∛"), fourth = rest.starts_with("∜");
    if (rest.starts_with("√") || cube || fourth) {
      // √x is sqrt(x); √(…) is sqrt(…); ∛x and ∜x are x^(1/3) and x^(1/4), as --format ascii prints them
      i += std::string_view("√").size();  // ∛ and ∜ are three bytes too
      const char* power = cube ? "^(1/3)" : fourth ? "^(1/4)" : nullptr;
      if (power == nullptr) out += "sqrt";
      if (power == nullptr && i < text.size() && text[i] == '(') continue;
      std::string operand;
      while (i < text.size()) {
        std::string_view r = text.substr(i);
        if (r.starts_with("π")) {
          operand += "pi";
          i += std::string_view("π").size();
        } else if (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '.') {
          operand += text[i++];
        } else {
          break;
        }
      }
      if (power == nullptr)
        out += "(" + operand + ")";
      else
        out += (operand.empty() ? std::string("x") : operand) + power;
      continue;
    }
    bool found = false;
    for (const auto& [glyph, ascii] : spellings) {
      if (rest.starts_with(glyph)) {
        out += ascii;
        i += glyph.size();
        found = true;
        break;
      }
    }
    if (found) continue;
    out += '?';
    ++i;
    while (i < text.size() && (static_cast<unsigned char>(text[i]) & 0xC0) == 0x80) ++i;
  }
  return out;
}


namespace {

// The column the summaries of :help commands and :help constants start in.
constexpr std::size_t k_column = 34;

// What a terminal shows: code points, less combining marks (the ̌ of q̌).
std::size_t display_width(std::string_view text) {
  std::size_t w = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    auto c = static_cast<unsigned char>(text[i]);
    bool continuation = (c & 0xC0) == 0x80;
    bool combining = c == 0xCC || (c == 0xCD && i + 1 < text.size() &&
                                   static_cast<unsigned char>(text[i + 1]) < 0xB0);  // U+0300–U+036F
    if (!continuation && !combining) ++w;
  }
  return w;
}

}  // namespace

std::string help_text(std::string_view topic, bool ascii) {
  // the cells of the tables are spelt first, so that their columns line up in ASCII too
  auto spelt = [&](std::string_view text) { return ascii ? ascii_text(text) : std::string(text); };
  if (!topic.empty() && topic[0] == ':') topic.remove_prefix(1);
  if (ascii) {
    std::string text = help_text(topic, false);
    bool table = topic == "functions" || topic == "constants" || topic == "commands";
    if (!table) return ascii_text(text);
  }
  if (topic.empty()) return k_overview;
  if (topic == "syntax") return k_syntax;
  if (topic == "types") return k_types;
  if (topic == "conventions") return k_conventions;
  if (topic == "exact") return k_exact;
  if (topic == "functions") {
    // by topic, the columns aligned by what a terminal shows
    std::size_t column = 0;
    for (const auto& b : builtins()) column = std::max(column, display_width(spelt(b.signature)) + 2);
    std::string s;
    for (const BuiltinLibrary& library : builtin_libraries()) {
      if (!s.empty()) s += '\n';
      s.append(library.title).append(":\n");
      for (const Builtin& b : builtins()) {
        if (b.library != library.title) continue;
        std::string signature = spelt(b.signature);
        s += "  " + signature + std::string(column - display_width(signature), ' ') + spelt(b.summary) + "\n";
      }
    }
    return s;
  }
  if (topic == "constants") {
    std::size_t column = 5;  // "ans" and two spaces
    for (const auto& c : constants()) column = std::max(column, display_width(c.name) + 2);
    std::string s;
    for (const auto& c : constants()) {
      if (ascii && spelt(c.name) != c.name) continue;  // π and ε: pi and eps are listed
      s += "  " + std::string(c.name) + std::string(column - display_width(c.name), ' ') + spelt(c.summary) + "\n";
    }
    return s + "  ans" + std::string(column - 3, ' ') + "the value of the last expression\n";
  }
  if (topic == "commands") {
    std::string s;
    for (const auto& c : k_commands) {
      std::string usage(c.usage);
      s += "  " + usage + std::string(usage.size() < k_column ? k_column - usage.size() : 1, ' ') +
           spelt(c.summary) + "\n";
    }
    return s;
  }
  if (const Builtin* b = find_builtin(topic)) {
    // a result of several lines (a matrix) keeps its rows under its first one
    const std::string indent(14, ' ');
    std::string result;
    for (char c : b->result) {
      result += c;
      if (c == '\n') result += indent;
    }
    std::string takes;
    for (const Parameter& p : b->params)
      takes += (takes.empty() ? "" : "; ") + p.name + (p.optional ? " (optional)" : p.variadic ? " (any number)" : "") +
               ", " + kinds_text(p.accepts);
    return b->signature + " — " + std::string(b->summary) + "\n  arguments:  " + takes + "\n  definition: " +
           std::string(b->definition) + "\n  example:    " + std::string(b->example) + "\n" + indent + result + "\n";
  }
  if (const Constant* c = find_constant(topic)) return std::string(c->name) + " — " + std::string(c->summary) + "\n";
  if (topic == "ans") return "ans — the value of the last expression statement\n";
  if (const CommandSpec* c = find_command(topic)) return std::string(c->usage) + " — " + std::string(c->summary) + "\n";
  return {};
}

}  // namespace qc::lang
