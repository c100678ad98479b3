// Teaching: the worked steps the evaluator records on the Session, the operation counts of
// cost(expr) and :cost on, compare(), the lessons, and the formula printers.
#include <catch2/catch.hpp>

#include <cctype>

#include "capture.hpp"
#include "lang/eval/builtins.hpp"
#include "lang/eval/commands.hpp"
#include "lang/eval/lessons.hpp"
#include "lang/parser.hpp"
#include "print/steps.hpp"

using qc::test::eval1;
using qc::test::eval_in;

namespace {

// The steps of the last statement of `text`, as "formula = value" (unicode, pair notation), each
// indented by two spaces a level.
std::vector<std::string> steps_of(const std::string& text, bool steps_on = true) {
  qc::lang::Session s;
  s.settings.steps = steps_on;
  std::vector<std::string> errors;
  eval_in(s, text, &errors);
  REQUIRE(errors.empty());
  std::vector<std::string> out;
  for (const qc::lang::Step& step : s.trace.steps) {
    std::string line = std::string(2 * static_cast<std::size_t>(step.depth), ' ') +
                       qc::print::format_formula(step.formula, qc::print::Flavour::unicode);
    if (step.value) line += " = " + qc::print::format_value(*step.value, qc::print::style_for(s.settings));
    out.push_back(line);
  }
  return out;
}

}  // namespace

TEST_CASE("steps: the Hamilton product in pair form, each part on its own line", "[eval][steps]") {
  // (1, (2, 3, 4))(5, (6, 7, 8)): ⟨v, u⟩ = 12 + 21 + 32 = 65, v × u = (−4, 8, −4),
  // ab − ⟨v, u⟩ = 5 − 65 = −60, a u + b v + v × u = (6, 7, 8) + (10, 15, 20) + (−4, 8, −4) = (12, 30, 24)
  CHECK(steps_of("(1, 2, 3, 4) * (5, 6, 7, 8)") ==
        std::vector<std::string>{"(1, 2, 3, 4) = (a, v) = (1, (2, 3, 4))", "(5, 6, 7, 8) = (b, u) = (5, (6, 7, 8))",
                                 "⟨v, u⟩ = 65", "v × u = (-4, 8, -4)", "a b - ⟨v, u⟩ = -60",
                                 "a u + b v + v × u = (12, 30, 24)",
                                 "(a, v)(b, u) = (a b - ⟨v, u⟩, a u + b v + v × u) = (-60, (12, 30, 24))"});
  // the operands named as written, and the letters changed where the user has a v or a u
  CHECK(steps_of("v = [1, 0, 0]\nq = (1, 2, 3, 4)\nq v").front() == "q = (a₁, v₁) = (1, (2, 3, 4))");
  CHECK(steps_of("v = [1, 0, 0]\nq = (1, 2, 3, 4)\nq v").back() ==
        "q v = (a₁, v₁)(a₂, v₂) = (a₁ a₂ - ⟨v₁, v₂⟩, a₁ v₂ + a₂ v₁ + v₁ × v₂) = (-2, (1, 4, -3))");
  // units by the table
  CHECK(steps_of("i * j") == std::vector<std::string>{"i j (multiplication table) = (0, (0, 0, 1))"});
  CHECK(steps_of("k * -j") == std::vector<std::string>{"k -j (multiplication table) = (0, (1, 0, 0))"});
}

TEST_CASE("steps: Example 1 reproduces the lecture's slides", "[eval][steps]") {
  const std::string setup = "q = rot([1/√2, 0, 1/√2], π/2)\nx = (0, [1, 0, 0])\n";
  CHECK(steps_of(setup + "inv(q)") == std::vector<std::string>{"q̄ = (1/√2, (-1/2, 0, -1/2))", "‖q‖² = 1",
                                                               "q⁻¹ = q̄ / ‖q‖² = (1/√2, (-1/2, 0, -1/2))"});
  CHECK(steps_of(setup + "R(q, x)") ==
        std::vector<std::string>{"q⁻¹ = q̄ / ‖q‖² = (1/√2, (-1/2, 0, -1/2))", "q x = (-1/2, (1/√2, 1/2, 0))",
                                 "q x q⁻¹ = (0, (1/2, 1/√2, 1/2))", "R_q(x) = q x q⁻¹ = (0, (1/2, 1/√2, 1/2))"});
  // a vector is the quaternion (0, x); the formula's letters become the user's expressions
  CHECK(steps_of(setup + "R(q, [1, 0, 0])") ==
        std::vector<std::string>{"(0, [1, 0, 0]) = (0, (1, 0, 0))", "q⁻¹ = q̄ / ‖q‖² = (1/√2, (-1/2, 0, -1/2))",
                                 "q [1, 0, 0] = (-1/2, (1/√2, 1/2, 0))", "q [1, 0, 0] q⁻¹ = (0, (1/2, 1/√2, 1/2))",
                                 "R_q([1, 0, 0]) = q [1, 0, 0] q⁻¹ = (1/2, 1/√2, 1/2)"});
  // an assignment's steps end with its own name
  CHECK(steps_of("p = rot([0, 0, 1], π)").back() == "p = (0, (0, 0, 1))");
  std::vector<std::string> rot = steps_of("rot([1/√2, 0, 1/√2], π/2)");
  CHECK(rot == std::vector<std::string>{"‖v‖ = √⟨v, v⟩ = 1", "v̂ = v / ‖v‖ = (1/√2, 0, 1/√2)", "θ/2 = π/4",
                                        "cos(θ/2) = 1/√2", "sin(θ/2) = 1/√2",
                                        "q = (cos(θ/2), sin(θ/2) v̂) = (1/√2, (1/2, 0, 1/2))"});
  // a call short enough names its value instead of the formula's q
  CHECK(steps_of("rot([0, 0, 1], π/2)").back() ==
        "rot([0, 0, 1], π/2) = (cos(θ/2), sin(θ/2) v̂) = (1/√2, (0, 0, 1/√2))");
}

TEST_CASE("steps: Example 2 with dual quaternions, and the conjugate F uses", "[eval][steps]") {
  CHECK(steps_of("F(trans([0, 2, 4]), [3, 1, 0])") ==
        std::vector<std::string>{
            "q̌_T = (1, 0, 0, T/2) = (1, 0, 0, (0, 1, 2))", "(1, 0, 0, [3, 1, 0]) = (1, 0, 0, (3, 1, 0))",
            "trans([0, 2, 4])̄ = (1, 0, 0, (0, 1, 2))", "trans([0, 2, 4]) (1, 0, 0, [3, 1, 0]) = (1, 0, 0, (3, 2, 2))",
            "trans([0, 2, 4]) (1, 0, 0, [3, 1, 0]) trans([0, 2, 4])̄ = (1, 0, 0, (3, 3, 4))",
            "F(trans([0, 2, 4]), [3, 1, 0]) = trans([0, 2, 4]) (1, 0, 0, [3, 1, 0]) "
            "trans([0, 2, 4])̄ = (1, 0, 0, (3, 3, 4))"});
  // the lecture's names: x̌ = (1, 0, 0, x) is the point, q̌̄ the combined conjugate
  CHECK(steps_of("q̌ = trans([0, 2, 4])\nx = [3, 1, 0]\nF(q̌, x)") ==
        std::vector<std::string>{"(1, 0, 0, x) = (1, 0, 0, (3, 1, 0))", "q̌̄ = (1, 0, 0, (0, 1, 2))",
                                 "q̌ (1, 0, 0, x) = (1, 0, 0, (3, 2, 2))", "q̌ (1, 0, 0, x) q̌̄ = (1, 0, 0, (3, 3, 4))",
                                 "F(q̌, x) = q̌ (1, 0, 0, x) q̌̄ = (1, 0, 0, (3, 3, 4))"});
  // (1, 0, 0, T/2)(1, 0, 0, x) = (1, 0, 0, x + T/2)
  CHECK(steps_of("trans([0, 2, 4]) * point([3, 1, 0])").back() ==
        "(q, q_ε)(t, t_ε) = (q t, q t_ε + q_ε t) = (1, 0, 0, (3, 2, 2))");
  CHECK(steps_of("qconj((1, [2, 3, 4], 5, [6, 7, 8]))") ==
        std::vector<std::string>{
            "(q̄, q̄_ε) (the quaternion conjugate of both parts) = (1, (-2, -3, -4), 5, (-6, -7, -8))"});
  CHECK(steps_of("dconj((1, [2, 3, 4], 5, [6, 7, 8]))") ==
        std::vector<std::string>{"(q, -q_ε) (the dual conjugate) = (1, (2, 3, 4), -5, (-6, -7, -8))"});
}

TEST_CASE("steps: sums, scalar multiples, norm, unit, nested calls in order, user functions indented",
          "[eval][steps]") {
  CHECK(steps_of("(1, 2, 3, 4) + (5, 6, 7, 8)").back() == "(a, v) + (b, u) = (a + b, v + u) = (6, (8, 10, 12))");
  CHECK(steps_of("2 * (1, 2, 3, 4)") == std::vector<std::string>{"2 * (1, 2, 3, 4) = (2, (4, 6, 8))"});
  // T/2 as written, one step
  CHECK(steps_of("T = [0, 2, 4]\nT/2") == std::vector<std::string>{"T/2 = (0, 1, 2)"});
  CHECK(steps_of("norm((1, 1, 1, 1))") ==
        std::vector<std::string>{"‖(1, 1, 1, 1)‖² = 4", "‖(1, 1, 1, 1)‖ = √(a² + ⟨v, v⟩) = 2"});
  CHECK(steps_of("unit([3, 0, 4])") ==
        std::vector<std::string>{"‖[3, 0, 4]‖ = 5", "[3, 0, 4] / ‖[3, 0, 4]‖ = (3/5, 0, 4/5)"});
  // the inner call's steps come first, in evaluation order
  std::vector<std::string> nested = steps_of("norm(i * j)");
  REQUIRE(nested.size() == 3);
  CHECK(nested[0] == "i j (multiplication table) = (0, (0, 0, 1))");
  CHECK(nested[2] == "‖(i * j)‖ = √(a² + ⟨v, v⟩) = 1");
  CHECK(steps_of("f(x) = x * j\nf(i)") ==
        std::vector<std::string>{"f(x)", "  i j (multiplication table) = (0, (0, 0, 1))", "f(x) = (0, (0, 0, 1))"});
  // q⁻¹ in the lecture's notation is the inverse
  CHECK(steps_of("q = (1, 1, 0, 0)\nq⁻¹") ==
        std::vector<std::string>{"q̄ = (1, (-1, 0, 0))", "‖q‖² = 2", "q⁻¹ = q̄ / ‖q‖² = (1/2, (-1/2, 0, 0))"});
  CHECK(steps_of("k^3") == std::vector<std::string>{"n = 3", "k^3 = xⁿ = (0, (0, 0, -1))"});
  // arithmetic of numbers and comparisons show nothing
  CHECK(steps_of("1/√2 + 3").empty());
  CHECK(steps_of("i == j").empty());
  // off, nothing is recorded; steps(expr) records its argument only
  CHECK(steps_of("i * j", false).empty());
  CHECK(steps_of("steps(i * j) * k", false) == std::vector<std::string>{"i j (multiplication table) = (0, (0, 0, 1))"});
}

TEST_CASE("steps: values print in the session's notation and format", "[eval][steps]") {
  CHECK(steps_of(":notation sum\nj * k") == std::vector<std::string>{"j k (multiplication table) = i"});
  CHECK(steps_of(":notation sum\n(1, 2, 3, 4) * (5, 6, 7, 8)").back() ==
        "(a, v)(b, u) = (a b - ⟨v, u⟩, a u + b v + v × u) = -60 + 12 i + 30 j + 24 k");
  qc::lang::Session s;
  s.settings.steps = true;
  s.settings.format = qc::lang::OutputFormat::latex;
  eval_in(s, "q = (1, 1, 0, 0)");
  eval_in(s, "inv(q)");
  std::string block = qc::print::format_steps_latex(s.trace, qc::print::style_for(s.settings));
  CHECK(block ==
        "\\begin{aligned}&\\text{1.}\\kern1em \\bar{q} = \\left(1, \\left(-1, 0, 0\\right)\\right) \\\\ "
        "&\\text{2.}\\kern1em \\|q\\|^{2} = 2 \\\\ "
        "&\\text{3.}\\kern1em q^{-1} = \\bar{q} / \\|q\\|^{2} = \\left(\\frac{1}{2}, \\left(-\\frac{1}{2}, 0, "
        "0\\right)\\right)"
        "\\end{aligned}");
}

TEST_CASE("steps: a statement keeps at most k_max_steps of them and says how many it left out", "[eval][steps]") {
  qc::lang::Session s;
  s.settings.steps = true;
  // f3 makes 2³ = 8 calls of f0, each a product (one step) inside a call (two steps)
  eval_in(s,
          "f0(x) = x * j\nf1(x) = f0(x) + f0(x)\nf2(x) = f1(x) + f1(x)\nf3(x) = f2(x) + f2(x)\n"
          "f4(x) = f3(x) + f3(x)\nf5(x) = f4(x) + f4(x)\nf6(x) = f5(x) + f5(x)\nf7(x) = f6(x) + f6(x)\n"
          "f8(x) = f7(x) + f7(x)\nf8(i)");
  CHECK(s.trace.steps.size() == qc::lang::StatementTrace::k_max_steps);
  CHECK(s.trace.omitted > 0);
  std::string text = qc::print::format_steps_text(s.trace, qc::print::style_for(s.settings));
  CHECK(text.substr(text.size() - 40).find(std::to_string(s.trace.omitted) + " more steps not shown\n") !=
        std::string::npos);
}

TEST_CASE("steps: slerp, matrix and dh show their parts", "[eval][steps]") {
  std::vector<std::string> s = steps_of("slerp(1, rot([0, 0, 1], π/2), 1/2)");
  CHECK(std::find(s.begin(), s.end(), "Ω = π/4") != s.end());
  CHECK(s.back() == "slerp = q₀ (q₀⁻¹ q₁)ᵗ = w₀ q₀ + w₁ q₁ = (√(2+√2)/2, (0, 0, √(2-√2)/2))");
  std::vector<std::string> m = steps_of("matrix(k)");
  REQUIRE(m.size() == 5);
  CHECK(m[1] == "(a² + b² - c² - d², 2(b c - a d), 2(b d + a c)) / ‖q‖² = (-1, 0, 0)");
  std::vector<std::string> d = steps_of("dh(π/2, 0, 1, 0)");
  REQUIRE(d.size() == 5);
  CHECK(d[2] == "Trans_x(a) = (1, 0, 0, (a/2, 0, 0)) = (1, 0, 0, (1/2, 0, 0))");
}

TEST_CASE("cost: counts of the algebra's formulas, by hand", "[eval][cost]") {
  CHECK(eval1("cost((1, 2, 3, 4) * (5, 6, 7, 8))") == "(mul: 16, add: 12, div: 0, sqrt: 0, trig: 0)");
  CHECK(eval1("cost([[1, 2, 3], [4, 5, 6], [7, 8, 9]] * [[1, 0, 0], [0, 1, 0], [0, 0, 1]])") ==
        "(mul: 27, add: 18, div: 0, sqrt: 0, trig: 0)");
  CHECK(eval1("cost([[1, 2, 3], [4, 5, 6], [7, 8, 9]] * [1, 2, 3])") == "(mul: 9, add: 6, div: 0, sqrt: 0, trig: 0)");
  CHECK(eval1("cost((1, [2, 3, 4], 5, [6, 7, 8]) * (1, [2, 3, 4], 5, [6, 7, 8]))") ==
        "(mul: 48, add: 40, div: 0, sqrt: 0, trig: 0)");
  CHECK(eval1("cost(inv((1, 2, 3, 4)))") == "(mul: 4, add: 3, div: 4, sqrt: 0, trig: 0)");
  CHECK(eval1("cost([1, 2, 3] + [4, 5, 6])") == "(mul: 0, add: 3, div: 0, sqrt: 0, trig: 0)");
  // numbers' own arithmetic, comparisons: nothing
  CHECK(eval1("cost(1/√2 + cos(π/4))") == "(mul: 0, add: 0, div: 0, sqrt: 0, trig: 0)");
  CHECK(eval1("cost(i == j)") == "(mul: 0, add: 0, div: 0, sqrt: 0, trig: 0)");
  // steps cost nothing
  CHECK(eval1("cost(steps(i * j))") == "(mul: 16, add: 12, div: 0, sqrt: 0, trig: 0)");
}

TEST_CASE("cost: :cost on puts the statement's counts on the trace, sessions do not share them", "[eval][cost]") {
  qc::lang::Session a, b;
  eval_in(a, ":cost on\ni * j");
  REQUIRE(a.trace.cost);
  CHECK(*a.trace.cost == qc::algebra::OpCounts{16, 12, 0, 0, 0});
  eval_in(a, "[[1, 0], [0, 1]] * [[1, 0], [0, 1]]");  // 2×2: 8 mul, 4 add
  CHECK(*a.trace.cost == qc::algebra::OpCounts{8, 4, 0, 0, 0});
  eval_in(b, "i * j");
  CHECK_FALSE(b.trace.cost);  // b never asked, and a's counts are not b's
  eval_in(a, ":cost off\ni * j");
  CHECK_FALSE(a.trace.cost);
  // a counter left open by nobody
  CHECK(qc::algebra::detail::active_counts() == nullptr);
}

TEST_CASE("compare: the advantages slide, measured", "[eval][cost]") {
  CHECK(eval1("compare(\"storage\")") == "(quaternion: 4, matrix: 9, dual: 8, matrix3x4: 12, matrix4x4: 16)");
  CHECK(eval1("compare(\"compose\")") == "(quaternion: (mul: 16, add: 12), matrix: (mul: 27, add: 18))");
  CHECK(eval1("compare(\"rotate\")") ==
        "(sandwich: (mul: 36, add: 27, div: 4), expanded: (mul: 18, add: 12), matrix: (mul: 9, add: 6), "
        "tomatrix: (mul: 20, add: 18))");
  CHECK(eval1("compare(\"invert\")") ==
        "(conj: 0, transpose: 0, quaternion: (mul: 4, add: 3, div: 4), matrix: (mul: 21, add: 11, div: 9))");
  CHECK(eval1("compare(\"normalize\")") ==
        "(quaternion: (mul: 4, add: 3, div: 4, sqrt: 1), matrix: (mul: 27, add: 21, div: 9, sqrt: 3))");
  // five products: 5 × (48 mul, 40 add) against 5 × (64 mul, 48 add)
  CHECK(eval1("compare(\"chain\")") == "(dual: (mul: 240, add: 200), matrix: (mul: 320, add: 240))");
  CHECK(eval1("cost(compare(\"chain\"))") == "(mul: 0, add: 0, div: 0, sqrt: 0, trig: 0)");
  CHECK(eval1("compare(\"speed\")") ==
        "error: compare: 'speed' is not a task; the tasks are storage, compose, rotate, invert, normalize, chain");
}

TEST_CASE("lessons: built in, listed by :help lessons, each starting with its title", "[eval][lessons]") {
  auto all = qc::lang::lessons();
  REQUIRE(all.size() >= 7);
  std::string help = qc::lang::help_text("lessons");
  for (const auto& l : all) {
    INFO(l.name);
    CHECK(l.text.starts_with("# "));
    CHECK(help.find("  " + std::string(l.name) + " ") != std::string::npos);
    CHECK(qc::lang::find_lesson(l.name) == &l);
  }
  CHECK(qc::lang::find_lesson("rotation") != nullptr);
  CHECK(qc::lang::find_lesson("nonsense") == nullptr);
  // a lesson runs against a session and shows its statements
  qc::lang::Session s;
  qc::test::Capture c(s);
  int pauses = 0;
  // Enter, then a statement typed (3 + 4), then stop
  s.lesson_pause = [&]() -> std::optional<std::string> {
    ++pauses;
    if (pauses == 3) return std::nullopt;
    return pauses == 2 ? "3 + 4" : "";
  };
  qc::lang::RunResult r = qc::lang::run_lesson(s, *qc::lang::find_lesson("multiplication-table"), c);
  CHECK(r.errors == 0);
  CHECK(pauses == 3);
  // :notation sum, i i = -1, the typed 3 + 4, j j = -1
  CHECK(c.values == std::vector<std::string>{"-1", "7", "-1"});
  CHECK(c.texts.find("> i * i\n") != std::string::npos);
  CHECK(c.texts.find("> 3 + 4\n") != std::string::npos);
  CHECK(c.texts.find("# expect") == std::string::npos);
}

TEST_CASE("formulas: ASCII and LaTeX spellings", "[print][steps]") {
  using qc::print::Flavour;
  using qc::print::format_formula;
  CHECK(format_formula("q⁻¹ = q̄ / ‖q‖²", Flavour::latex) == "q^{-1} = \\bar{q} / \\|q\\|^{2}");
  CHECK(format_formula("(a, b, c) = atan2", Flavour::latex) == "(a, b, c) = \\mathop{\\mathrm{atan2}}");
  CHECK(format_formula("‖q‖ = √(a² + ⟨v, v⟩)", Flavour::latex) == "\\|q\\| = \\sqrt{a^{2} + \\langle v, v\\rangle }");
  CHECK(format_formula("F_q̌(x̌) = q̌ x̌ q̌̄", Flavour::latex) ==
        "F_{\\check{q}}(\\check{x}) = \\check{q} \\check{x} \\bar{\\check{q}}");
  CHECK(format_formula("(A B)ᵢⱼ = Σₖ Aᵢₖ Bₖⱼ", Flavour::latex) == "(A B)_{ij} = \\sum_{k} A_{ik} B_{kj}");
  CHECK(format_formula("i j " + qc::lang::formula_words("(table)"), Flavour::latex) == "i j \\ \\text{(table)}");
  CHECK(format_formula(qc::lang::formula_name("my_f") + "(θ)", Flavour::latex) == "\\mathrm{my\\_f}(\\theta)");
  CHECK(format_formula("q⁻¹ = q̄ / ‖q‖²", Flavour::ascii) == "q^-1 = q' / |q|^2");
  CHECK(format_formula("‖v‖ = √⟨v, v⟩", Flavour::ascii) == "|v| = sqrt(<v, v>)");
  CHECK(format_formula(qc::lang::formula_name("f") + "(x)", Flavour::unicode) == "f(x)");
}

TEST_CASE("steps: every formula and value they print reads back, in unicode and in ascii", "[eval][steps][read-back]") {
  // The statements of the lecture's operations; each step's formula, cut at " = ", must parse as
  // expressions (the formulas are the lecture's, so they are typed as written), and each value must
  // evaluate back to itself.
  const std::vector<std::string> statements = {"(1, 2, 3, 4) * (5, 6, 7, 8)",
                                               "v = [1, 0, 0]\nq = (1, 2, 3, 4)\nq v",
                                               "i * j",
                                               "(1, 2, 3, 4) + (5, 6, 7, 8)",
                                               "[1, 2, 3] - [0, 1, 0]",
                                               "T = [0, 2, 4]\nT/2",
                                               "q = rot([1/√2, 0, 1/√2], π/2)\nx = (0, [1, 0, 0])\nq x q⁻¹",
                                               "q = rot([1/√2, 0, 1/√2], π/2)\nx = (0, [1, 0, 0])\nR(q, x)",
                                               "rot([0, 0, 1], π/2)",
                                               "q̌ = trans([0, 2, 4])\nx = [3, 1, 0]\nF(q̌, x)",
                                               "trans([0, 2, 4]) * point([3, 1, 0])",
                                               "(1, 0, 0, (0, 1, 2)) + (1, 0, 0, (3, 1, 0))",
                                               "q = (1, 1, 0, 0)\nq⁻¹",
                                               "q = (1, 1, 0, 0)\nq̄",
                                               "norm((1, 1, 1, 1))",
                                               "unit([3, 0, 4])",
                                               "inv((1, 1, 0, 0))",
                                               "fromvectors([1, 0, 0], [0, 1, 0])",
                                               "lmatrix((1, (2, 3, 4)))",
                                               "exp((0, [0, 0, π/2]))",
                                               "cross([1, 0, 0], [0, 1, 0])",
                                               "p = rot([0, 0, 1], π)"};
  int formulas = 0, values = 0;
  for (const std::string& text : statements) {
    qc::lang::Session s;
    s.settings.steps = true;
    std::vector<std::string> errors;
    eval_in(s, text, &errors);
    REQUIRE(errors.empty());
    REQUIRE_FALSE(s.trace.steps.empty());
    const qc::lang::StatementTrace trace = s.trace;
    for (const qc::lang::Step& step : trace.steps) {
      for (qc::print::Flavour flavour : {qc::print::Flavour::unicode, qc::print::Flavour::ascii}) {
        // words ("(multiplication table)", marked \x03…\x04) are prose, not formula
        std::string raw = step.formula;
        for (std::size_t w; (w = raw.find('\x03')) != std::string::npos;) {
          const std::size_t end = raw.find('\x04', w);
          raw.erase(w > 0 && raw[w - 1] == ' ' ? w - 1 : w, end + 1 - (w > 0 && raw[w - 1] == ' ' ? w - 1 : w));
        }
        const std::string formula = qc::print::format_formula(raw, flavour);
        for (std::size_t from = 0;;) {
          const std::size_t to = formula.find(" = ", from);
          const std::string piece = formula.substr(from, to == std::string::npos ? std::string::npos : to - from);
          // ASCII has no cross operator: v × u is spelt v x u, which reads as a product of names
          if (flavour == qc::print::Flavour::ascii && piece.find(" x ") != std::string::npos) {
            if (to == std::string::npos) break;
            from = to + 3;
            continue;
          }
          const qc::lang::ParseResult parsed = qc::lang::parse(qc::diag::Source("<step>", piece));
          INFO(text << ": step " << formula << ", piece " << piece);
          REQUIRE(parsed.statements.size() == 1);
          CHECK_FALSE(std::holds_alternative<qc::lang::Invalid>(parsed.statements[0].node));
          ++formulas;
          if (to == std::string::npos) break;
          from = to + 3;
        }
      }
      if (!step.value) continue;
      for (const char* format : {"unicode", "ascii"}) {
        // the value printed in the format, read in the same session, is the same value
        eval_in(s, std::string(":format ") + format);
        const std::string printed = qc::print::format_value(*step.value, qc::print::style_for(s.settings));
        if (printed.find('[') != std::string::npos) continue;  // a matrix prints by rows, read as [[…], …]
        INFO(text << ": value " << printed);
        eval_in(s, "__printed = " + printed + "\n:format unicode", &errors);
        CHECK(errors.empty());
        errors.clear();
        CHECK(qc::lang::compare_equal(s.variables.at("__printed"), *step.value));
        ++values;
      }
    }
  }
  CHECK(formulas > 150);
  CHECK(values > 80);
}
