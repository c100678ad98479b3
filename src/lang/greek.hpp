// The Greek letters a name may hold and their spellings: the glyph the lecture writes (θ), the
// ASCII word --format ascii prints and the parser reads as that letter (theta), and LaTeX's
// command (\theta). The one table the printers, the parser and the REPL's \theta completion read.
#pragma once

#include <string>
#include <string_view>

namespace qc::lang {

struct GreekLetter {
  std::string_view glyph, ascii, latex;
};

inline constexpr GreekLetter k_greek_letters[] = {
    {"α", "alpha", "\\alpha"},    {"β", "beta", "\\beta"},       {"γ", "gamma", "\\gamma"},   {"δ", "delta", "\\delta"},
    {"ε", "eps", "\\varepsilon"}, {"ζ", "zeta", "\\zeta"},       {"η", "eta", "\\eta"},       {"θ", "theta", "\\theta"},
    {"ι", "iota", "\\iota"},      {"κ", "kappa", "\\kappa"},     {"λ", "lambda", "\\lambda"}, {"μ", "mu", "\\mu"},
    {"ν", "nu", "\\nu"},          {"ξ", "xi", "\\xi"},           {"ρ", "rho", "\\rho"},       {"σ", "sigma", "\\sigma"},
    {"τ", "tau", "\\tau"},        {"υ", "upsilon", "\\upsilon"}, {"φ", "phi", "\\varphi"},    {"χ", "chi", "\\chi"},
    {"ψ", "psi", "\\psi"},        {"ω", "omega", "\\omega"},     {"Γ", "Gamma", "\\Gamma"},   {"Δ", "Delta", "\\Delta"},
    {"Θ", "Theta", "\\Theta"},    {"Λ", "Lambda", "\\Lambda"},   {"Ξ", "Xi", "\\Xi"},         {"Σ", "Sigma", "\\Sigma"},
    {"Φ", "Phi", "\\Phi"},        {"Ψ", "Psi", "\\Psi"},         {"Ω", "Omega", "\\Omega"},
};

// The letter an ASCII word spells (theta: θ), or empty; pi is π, the constant.
constexpr std::string_view greek_glyph(std::string_view ascii) {
  if (ascii == "pi") return "π";
  for (const GreekLetter& l : k_greek_letters)
    if (l.ascii == ascii) return l.glyph;
  return {};
}

// A name as --format ascii spells a letter of a formula, read back as the letter: theta is θ,
// v1 is v₁ (a letter or a Greek word, then digits), aeps is aε and qeps0 is qε₀ (a dual part).
// Any other name is itself: x_1, atan2, rate2 stay as written.
inline std::string canonical_name(std::string_view name) {
  if (name == "pi" || name == "eps") return std::string(name);  // constants of their own
  std::size_t digits = name.size();
  while (digits > 0 && name[digits - 1] >= '0' && name[digits - 1] <= '9') --digits;
  std::string_view stem = name.substr(0, digits);
  for (char c : stem)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'))) return std::string(name);
  std::string base;
  if (!greek_glyph(stem).empty()) {
    base = greek_glyph(stem);
  } else if (stem.size() > 3 && stem.ends_with("eps")) {
    std::string_view head = stem.substr(0, stem.size() - 3);
    if (head.size() != 1 && greek_glyph(head).empty()) return std::string(name);
    base = std::string(head.size() == 1 ? head : greek_glyph(head)) + "ε";
  } else if (stem.size() == 1 && digits < name.size()) {
    base = std::string(stem);
  } else {
    return std::string(name);
  }
  static constexpr std::string_view subscripts[] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};
  for (char c : name.substr(digits)) base += subscripts[c - '0'];
  return base;
}

}  // namespace qc::lang
