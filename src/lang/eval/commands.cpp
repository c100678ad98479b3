// :commands and the help system.
#include "lang/eval/commands.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <utility>

#include "lang/eval/builtins.hpp"
#include "lang/eval/interpreter.hpp"
#include "lang/eval/lessons.hpp"
#include "lang/eval/picture.hpp"
#include "lang/eval/session.hpp"
#include "lang/eval/symbols.hpp"

namespace qc::lang {

namespace {

// The runner has checked the number of words and, for a command with values, that the word is
// one of them (Runner::run(Command)), so a body reads its arguments directly.

void cmd_help(Session& s, const std::vector<std::string>& args, Output& out) {
  std::string text = help_text(args.empty() ? "" : args[0], s.settings.format == OutputFormat::ascii);
  if (text.empty()) throw CommandError("no help for '" + args[0] + "'; :help lists the topics", 0);
  out.text(text);
}

void cmd_quit(Session& s, const std::vector<std::string>&, Output&) { s.quit_requested = true; }

void cmd_vars(Session& s, const std::vector<std::string>&, Output& out) {
  if (s.variables.empty() && s.functions.empty()) out.text("no variables\n");
  // the symbols apart, as they were declared, and the relations assumed about them
  auto is_symbol = [&](const std::string& name) {
    return std::any_of(s.symbols.begin(), s.symbols.end(), [&](const auto& sym) { return sym.first == name; });
  };
  for (const auto& [name, kind] : s.symbols) out.text("sym " + name + (kind.empty() ? "" : " : " + kind) + "\n");
  for (const std::string& a : s.assumptions) out.text("assumed " + a + "\n");
  for (const auto& [name, value] : s.variables)
    if (!is_symbol(name)) out.named_value(name, value);
  for (const auto& [name, fn] : s.functions) {
    std::string params;
    for (std::size_t i = 0; i < fn.params.size(); ++i) params += (i ? ", " : "") + fn.params[i];
    out.text(name + "(" + params + ") = " +
             std::string(fn.source->text().substr(fn.body->span.begin, fn.body->span.end - fn.body->span.begin)) +
             "\n");
  }
}

void cmd_clear(Session& s, const std::vector<std::string>&, Output&) {
  s.variables.clear();
  s.functions.clear();
  s.ans.reset();
  s.symbols.clear();
  s.assumptions.clear();
  number::clear_assumptions(s.context);
}

void cmd_assume(Session& s, const std::vector<std::string>& args, Output&) {
  auto it = s.variables.find(args[1]);
  if (it == s.variables.end())
    throw CommandError("no variable '" + args[1] + "': declare it first (sym " + args[1] + " : quaternion)", 1);
  try {
    assume_unit(s, it->second);
  } catch (const std::runtime_error& e) {
    throw CommandError(e.what(), 1);
  }
}

// The meaning of a word the runner has checked is one of the choices.
template <typename T, std::size_t N>
T chosen(const Choice<T> (&choices)[N], const std::string& word) {
  return *find_choice(std::span<const Choice<T>>(choices), word);
}

void cmd_mode(Session& s, const std::vector<std::string>& args, Output&) {
  s.settings.approximate = chosen(k_modes, args[0]);
}

void cmd_digits(Session& s, const std::vector<std::string>& args, Output&) {
  const std::string& w = args[0];
  bool digits_only =
      !w.empty() && w.size() <= 4 && std::all_of(w.begin(), w.end(), [](char c) { return c >= '0' && c <= '9'; });
  int n = digits_only ? std::stoi(w) : 0;
  if (n < 1 || n > 1000) throw CommandError("the number of digits must be a whole number from 1 to 1000", 0);
  s.settings.digits = n;
  s.context.set_digits(n);
}

void cmd_exact(Session& s, const std::vector<std::string>& args, Output&) {
  s.context.limits.strict = chosen(k_exactness, args[0]);
}

void cmd_notation(Session& s, const std::vector<std::string>& args, Output&) {
  s.settings.notation = chosen(k_notations, args[0]);
}

void cmd_format(Session& s, const std::vector<std::string>& args, Output&) {
  s.settings.format = chosen(k_formats, args[0]);
}

void cmd_order(Session& s, const std::vector<std::string>& args, Output&) {
  s.settings.order = chosen(k_orders, args[0]);
}

void cmd_angles(Session& s, const std::vector<std::string>& args, Output&) {
  s.settings.degrees = chosen(k_angle_units, args[0]);
}

void cmd_rationalize(Session& s, const std::vector<std::string>& args, Output&) {
  s.settings.rationalize = chosen(k_switch, args[0]);
}

void cmd_steps(Session& s, const std::vector<std::string>& args, Output&) {
  s.settings.steps = chosen(k_switch, args[0]);
}

void cmd_cost(Session& s, const std::vector<std::string>& args, Output&) {
  s.settings.cost = chosen(k_switch, args[0]);
}

// The text of FILE for :load and :lesson FILE, within the nesting limit.
std::string file_text(Session& s, const std::string& path) {
  if (s.loading >= max_loading_depth)
    throw CommandError("files nest at most " + std::to_string(max_loading_depth) + " deep (does '" + path +
                           "' load itself?)",
                       0);
  std::string text;
  if (std::optional<std::string> why = read_source_file(path, text))
    throw CommandError("cannot read '" + path + "': " + *why, 0);
  return text;
}

// A built-in lesson by name, or a teacher's own FILE.qc.
void cmd_lesson(Session& s, const std::vector<std::string>& args, Output& out) {
  const Lesson* lesson = find_lesson(args[0]);
  std::string text;
  Lesson own{args[0], {}};
  if (lesson == nullptr) {
    if (!args[0].ends_with(".qc")) throw CommandError(unknown_lesson(args[0]) + ", or a FILE.qc of your own", 0);
    text = file_text(s, args[0]);
    own.text = text;
    lesson = &own;
  }
  ++s.loading;
  RunResult r = run_lesson(s, *lesson, out);
  --s.loading;
  if (r.errors > 0)
    throw CommandError("the lesson '" + args[0] + "' had " + std::to_string(r.errors) + " error" +
                           (r.errors == 1 ? "" : "s"),
                       0);
}

// FILE run in the session as a script: its definitions stay.
void cmd_load(Session& s, const std::vector<std::string>& args, Output& out) {
  auto source = std::make_shared<const diag::Source>(args[0], file_text(s, args[0]));
  ++s.loading;
  RunResult r = run(s, source, out);
  --s.loading;
  if (r.errors > 0)
    throw CommandError("'" + args[0] + "' had " + std::to_string(r.errors) + " error" + (r.errors == 1 ? "" : "s"), 0);
}

constexpr auto k_mode_values = names_of(k_modes);
constexpr auto k_exact_values = names_of(k_exactness);
constexpr auto k_notation_values = names_of(k_notations);
constexpr auto k_format_values = names_of(k_formats);
constexpr auto k_on_off = names_of(k_switch);
constexpr auto k_order_values = names_of(k_orders);
constexpr auto k_angle_values = names_of(k_angle_units);
constexpr std::string_view k_assume_values[] = {"unit"};

const CommandSpec k_commands[] = {
    {"help", "[TOPIC]", "list the help topics, or explain a function, constant, command or topic", {}, 0, 1, cmd_help},
    {"quit", "", "leave quatcalc (Ctrl-D on an empty line does too)", {}, 0, 0, cmd_quit},
    {"vars", "", "list the variables and user functions with their values", {}, 0, 0, cmd_vars},
    {"clear", "", "forget every variable, symbol, assumption, user function and ans", {}, 0, 0, cmd_clear},
    {"assume", "NAME", "NAME (a vector or quaternion of symbols) is a unit: ‖NAME‖² = 1 in what follows",
     k_assume_values, 2, 2, cmd_assume},
    {"mode", "", "compute exactly where it is cheap (the default), or in balls throughout", k_mode_values, 1, 1,
     cmd_mode},
    {"exact", "", "keep exact work within the budget (the default), or exact however long it takes", k_exact_values,
     1, 1, cmd_exact},
    {"digits", "N", "significant digits of decimals, all of them correct (1 to 1000)", {}, 1, 1, cmd_digits},
    {"notation", "", "print quaternions as (a, (x, y, z)) or as a + x i + y j + z k", k_notation_values, 1, 1,
     cmd_notation},
    {"format", "", "the output format", k_format_values, 1, 1, cmd_format},
    {"order", "", "quaternions in tuples, CSV and JSON as (w, x, y, z), the lecture's, or scalar-last (x, y, z, w)",
     k_order_values, 1, 1, cmd_order},
    {"rationalize", "", "print √2/2 rather than the document's 1/√2", k_on_off, 1, 1, cmd_rationalize},
    {"angles", "", "print the angles of euler, angle, rotvec and screw in radians or degrees", k_angle_values, 1, 1,
     cmd_angles},
    {"steps", "", "show each statement's worked steps in the document's notation before its value", k_on_off, 1, 1,
     cmd_steps},
    {"cost", "", "show after each value the real operations its formulas used (mul, add, div, sqrt, trig)", k_on_off,
     1, 1, cmd_cost},
    {"lesson", "NAME|FILE.qc",
     "run a lesson (:help lessons) or your own FILE.qc statement by statement, Enter between them", lesson_names(), 1,
     1, cmd_lesson},
    {"load", "FILE", "run FILE in this session as a script: its variables and functions stay", {}, 1, 1, cmd_load},
    {"draw", "[force] [FILE.svg] EXPR, ...",
     "write the picture of the values to FILE.svg, as draw(EXPR, ..., \"FILE.svg\"); force: over a read-only file",
     {}, 1, 1 << 20, draw_command},
    {"show", "", "hand the last picture to the desktop's viewer (xdg-open), or print its file", {}, 0, 0,
     show_command},
    {"export", "[force] FILE.html [\"TITLE\"]",
     "write the session so far (comments, inputs, steps, results, pictures) as one HTML page; force: over a "
     "read-only file",
     {}, 1, 1 << 20, export_command},
};

const char* k_syntax =
    "Numbers are exact: 12, 3.25, .5, 1e-3 (= 1/1000). pi or π; √x or sqrt(x); 90deg or 90°.\n"
    "Operators, loosest first: == != ~= (true or false; q ~= p: the same rotation, q = ±p);\n"
    "+ -; * · / × (and implicit multiplication right after a number: 2i, 3√2, 2(1+i), 90deg;\n"
    "4k is 4·k, never 4000; after π before a root: π√2 is π·√2; after a closing bracket before a\n"
    "name or an opening one: (a, v)(b, u), sin(θ/2) v; never two names: q x is an error); unary\n"
    "- +; ^ (right-associative, -1^2 = -1); postfix ° (of a vector too: [90, 0, 45]°); prefix √x ∛x\n"
    "∜x; components v.x v.y v.z, q.w q.x q.y q.z, screw(d).angle; superscripts q⁻¹ i² as powers.\n"
    "As the lecture writes them: names θ, α₁, v̂, qε; ‖q‖ is norm(q), ⟨v, u⟩ is dot(v, u); − is -.\n"
    "p / q is right division p·q⁻¹; v × u takes vectors or pure quaternions (i × j = k).\n"
    "Vectors [x, y, z] or (x, y, z); quaternions (a, v), (a, 0), (w, x, y, z) or a + b i + c j + d k;\n"
    "dual quaternions (a, v, aε, vε) (a 0 in a vector slot is the zero vector), (q, qε), eight\n"
    "scalars, or q + ε*p.\n"
    "Statements end at ';' or a newline outside brackets; inside ( ) and [ ], and after an\n"
    "operator (1 + at a line's end), a newline is a space.\n"
    "name = expr assigns (prints nothing); f(x) = expr defines a function; ans is the last value;\n"
    "sym a b, sym v : vector declare symbols (:help symbols);\n"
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
    "vector, gimbal lock, atan2, frommatrix's checks) take a ball that holds 0 as 0: the tolerance\n"
    "is its radius, about 10^-digits relative to the operands. A ball that lost its digits (one\n"
    "around 0 wider than 10^-digits, or one with no correct digit) is an error where it is made.\n"
    "Exact work in fields with π stops at 1024 for the product of the operands' term counts.\n"
    "An exact value prints as an integer, fraction, radical (1 + ∛2, (4+√2+√6)/8), cos(pπ/q) or\n"
    "sin(pπ/q), a sum of cosines (1/2 + cos(2π/7)/2), or a multiple of π; a form longer than 80\n"
    "characters (or none) prints as a ≈ decimal, and JSON says \"exact\": false for it;\n"
    ":exact strict prints the long forms too.\n";

const char* k_symbols_help =
    "Symbols: the lecture's formulas in letters.\n"
    "  sym a b θ             scalar symbols\n"
    "  sym v u : vector      v = (v₁, v₂, v₃), u = (u₁, u₂, u₃)\n"
    "  sym q : quaternion    q = (q₀, (q₁, q₂, q₃))\n"
    "  sym Q : dual          Q = (Q₀, (Q₁, Q₂, Q₃), Qε₀, (Qε₁, Qε₂, Qε₃))\n"
    "A symbolic value is a polynomial in the symbols with exact coefficients (1/2, √2, π,\n"
    "cos(π/8)), or a fraction of two where a formula divides (inv, unit, R, matrix). It prints\n"
    "with like terms collected, terms in degree-lexicographic order of the declarations, a\n"
    "common factor once in front (2(v₂u₃ - v₃u₂)): (a, v)*(b, u) gives the product formula,\n"
    "(a, v)*(b, u) - (b, u)*(a, v) leaves 2 v × u, matrix(q) the rotation matrix in q₀…q₃.\n"
    "cos(θ/2) and sin(θ/2) of a symbolic angle are atoms with cos² + sin² = 1, and √x of a\n"
    "symbolic x an atom with (√x)² = x. :assume unit q (or assume(q)) adds ‖q‖² = 1:\n"
    "matrix(q) then has 1 - 2(q₂² + q₃²) on its diagonal. Where a formula needs a sign or a\n"
    "branch it is an error: \"euler needs numbers: q₀ is a symbol\". p == q is true when the two\n"
    "are the same rational function (an identity). A vector whose components are one expression\n"
    "in vector symbols prints by their names: F(trans(T), point(x)) is (1, 0, 0, x + T), and\n"
    "conj((a, v, aε, vε)) is (a, -v, -aε, vε); expand(x) shows the components.\n"
    "subs(x, a = 1/2, v = [1, 0, 0]) puts values in and evaluates exactly; expand(x) multiplies\n"
    "out; factor(x) factors over the rationals; coeff(x, a, n) is the coefficient of aⁿ.\n"
    "Assigning a name (a = 2) ends its symbol; :vars lists symbols and assumptions apart;\n"
    ":clear forgets them all.\n";
const char* k_teaching =
    "\n"
    "Worked steps: :steps on (--steps), or steps(expr) for one expression, shows before each value\n"
    "its derivation in the document's notation, numbered; a user function's steps are indented under\n"
    "its call. The operations with steps of their own: the product (a, v)(b, u) with ⟨v, u⟩ and v × u\n"
    "on their own lines (i j by the multiplication table), sums, scalar multiples, conj, qconj,\n"
    "dconj, norm, norm2, unit, inv, dot, cross, rot, R, F, trans, point, the dual-quaternion product,\n"
    "matrix, slerp, dh, mdh, exp, log and euler; any other function shows its value.\n"
    "Operation counts: :cost on (--cost) shows after each value the real operations its formulas\n"
    "used (cost: 16 mul, 12 add); cost(expr) is the record (mul, add, div, sqrt, trig). They are\n"
    "counted where the algebra applies its formulas, by the formula: (a, v)(b, u) is 16 mul + 12 add,\n"
    "a 3×3 matrix product 27 mul + 18 add. Arithmetic of plain numbers (1/√2, θ/2, cos x), comparisons\n"
    "and printing count nothing; trig also counts exp and ln.\n"
    "compare(\"storage\"), compare(\"compose\"), \"rotate\", \"invert\", \"normalize\", \"chain\": the\n"
    "lecture's advantages slide, quaternion against matrix, measured (the lesson advantages).\n";

}  // namespace

std::span<const CommandSpec> commands() { return k_commands; }

std::string CommandSpec::usage() const {
  // appended piece by piece: g++ 12 warns falsely (-Wrestrict) on "literal" + std::string
  std::string out(":");
  out.append(name);
  if (!values_named())
    for (std::size_t i = 0; i < values.size(); ++i) out.append(i == 0 ? " " : "|").append(values[i]);
  if (!argument.empty()) out.append(" ").append(argument);
  return out;
}

const CommandSpec* find_command(std::string_view name) {
  for (const auto& c : k_commands)
    if (c.name == name) return &c;
  return nullptr;
}



std::string ascii_text(std::string_view text) {
  // longest spellings first: "⁻¹" before "⁻", "ℝ³" before "ℝ"
  static const std::pair<std::string_view, std::string_view> spellings[] = {
      {"⁻¹", "^-1"}, {"ℝ³", "R^3"}, {"°", "deg"},   {"±", "+-"},     {"²", "^2"},  {"³", "^3"},  {"·", "*"},
      {"¹", "1"},    {"×", "x"},    {"\u0302", "hat"}, {"\u0304", "'"}, {"\u030C", ""},  {"α", "alpha"},
      {"ε", "eps"},  {"θ", "theta"}, {"π", "pi"},   {"ᵀ", "^T"},     {"ᵃ", "^a"},  {"ᵗ", "^t"},  {"–", "-"},
      {"—", "-"},    {"‖", "|"},    {"…", "..."},   {"⁻", "^-"},     {"ℝ", "R"},   {"↦", "->"},  {"−", "-"},
      {"≈", "~"},    {"≥", ">="},   {"⟨", "<"},     {"⟩", ">"},     {"φ", "phi"},
      {"₀", "0"},    {"₁", "1"},    {"₂", "2"},     {"₃", "3"},     {"ⁿ", "^n"},  {"ₖ", "k"},  {"ⱼ", "j"},
      {"ᵢ", "i"},    {"ₙ", "n"},    {"ᵏ", "^k"},    {"Σ", "sum"},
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

using diag::display_width;

// The cells of a table are spelt first, so that its columns line up in ASCII too.
std::string spelt(std::string_view text, bool ascii) { return ascii ? ascii_text(text) : std::string(text); }

std::string functions_table(bool ascii) {
  // by library, the columns aligned by what a terminal shows
  std::size_t column = 0;
  for (const auto& b : builtins()) column = std::max(column, display_width(spelt(b.signature, ascii)) + 2);
  std::string s;
  for (const BuiltinLibrary& library : builtin_libraries()) {
    if (!s.empty()) s += '\n';
    s.append(library.title).append(":\n");
    for (const Builtin& b : builtins()) {
      if (b.library != library.title) continue;
      std::string signature = spelt(b.signature, ascii);
      s += "  " + signature + std::string(column - display_width(signature), ' ') + spelt(b.summary, ascii) + "\n";
    }
  }
  return s;
}

std::string constants_table(bool ascii) {
  std::size_t column = 5;  // "ans" and two spaces
  for (const auto& c : constants()) column = std::max(column, display_width(c.name) + 2);
  std::string s;
  for (const auto& c : constants()) {
    if (ascii && spelt(c.name, ascii) != c.name) continue;  // π and ε: pi and eps are listed
    s += "  " + std::string(c.name) + std::string(column - display_width(c.name), ' ') + spelt(c.summary, ascii) + "\n";
  }
  return s + "  ans" + std::string(column - 3, ' ') + "the value of the last expression\n";
}

std::string commands_table(bool ascii) {
  std::string s;
  for (const auto& c : k_commands) {
    std::string usage = c.usage();
    s += "  " + usage + std::string(usage.size() < k_column ? k_column - usage.size() : 1, ' ') +
         spelt(c.summary, ascii) + "\n";
  }
  return s;
}

std::string lessons_help(bool ascii) { return spelt(lessons_text() + k_teaching, ascii); }

// The topics of :help, in the overview's order: a fixed text, or a table made from a registry
// (spelt in ASCII by the table itself, so its columns stay aligned).
struct HelpTopic {
  std::string_view name;
  std::string_view summary;
  const char* text;                  // or
  std::string (*table)(bool ascii);  // when text is null
};

const HelpTopic k_help_topics[] = {
    {"syntax", "numbers, operators, precedence, statements", k_syntax, nullptr},
    {"types", "scalars, vectors, quaternions, dual quaternions and promotion", k_types, nullptr},
    {"conventions", "Hamilton product, active rotations, the three conjugates", k_conventions, nullptr},
    {"exact", "exact numbers, the budget, balls and their digits", k_exact, nullptr},
    {"symbols", "sym a, sym q : quaternion; formulas in symbols", k_symbols_help, nullptr},
    {"lessons", "the lessons for a class, and worked steps and operation counts", nullptr, lessons_help},
    {"functions", "the built-in functions (:help NAME explains one)", nullptr, functions_table},
    {"constants", "pi, i, j, k, eps, deg", nullptr, constants_table},
    {"commands", "the :commands", nullptr, commands_table},
};

const auto k_help_topic_names = [] {
  std::array<std::string_view, std::size(k_help_topics)> names{};
  for (std::size_t i = 0; i < names.size(); ++i) names[i] = k_help_topics[i].name;
  return names;
}();

std::string overview() {
  std::string s = "quatcalc — exact quaternions and dual quaternions.\n\nTopics (:help TOPIC):\n";
  std::size_t column = 0;
  for (const HelpTopic& t : k_help_topics) column = std::max(column, t.name.size() + 2);
  for (const HelpTopic& t : k_help_topics)
    s += "  " + std::string(t.name) + std::string(column - t.name.size(), ' ') + std::string(t.summary) + "\n";
  return s;
}

}  // namespace

std::span<const std::string_view> help_topics() { return k_help_topic_names; }

std::string help_text(std::string_view topic, bool ascii) {
  if (!topic.empty() && topic[0] == ':') topic.remove_prefix(1);
  for (const HelpTopic& t : k_help_topics)
    if (t.name == topic) return t.table != nullptr ? t.table(ascii) : spelt(t.text, ascii);
  if (ascii) return ascii_text(help_text(topic, false));
  if (topic.empty()) return overview();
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
  if (const CommandSpec* c = find_command(topic)) return c->usage() + " — " + std::string(c->summary) + "\n";
  return {};
}

}  // namespace qc::lang
