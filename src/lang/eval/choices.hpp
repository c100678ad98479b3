// The words a setting can be, each with its meaning, written once: the command-line options
// (--format, --notation, --exact, --angles), the :commands that set the same things, their usage
// lines, Tab completion and the printers all read these tables.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace qc::lang {

enum class Notation { pair, sum };
enum class OutputFormat { unicode, ascii, latex, json, csv };
// The order of a quaternion's components in tuples, CSV and JSON: the lecture's (w, v), or
// scalar-last (x, y, z, w) as ROS, SciPy, Eigen's coeffs() and Unity hold them.
enum class Order { wxyz, xyzw };

template <typename T>
struct Choice {
  std::string_view name;
  T value;
};

inline constexpr Choice<OutputFormat> k_formats[] = {
    {"unicode", OutputFormat::unicode}, {"ascii", OutputFormat::ascii}, {"latex", OutputFormat::latex},
    {"json", OutputFormat::json}, {"csv", OutputFormat::csv}};
inline constexpr Choice<Order> k_orders[] = {{"wxyz", Order::wxyz}, {"xyzw", Order::xyzw}};
inline constexpr Choice<Notation> k_notations[] = {{"pair", Notation::pair}, {"sum", Notation::sum}};
inline constexpr Choice<bool> k_modes[] = {{"exact", false}, {"approx", true}};       // approximate?
inline constexpr Choice<bool> k_exactness[] = {{"budget", false}, {"strict", true}};  // strict?
inline constexpr Choice<bool> k_angle_units[] = {{"rad", false}, {"deg", true}};      // degrees?
inline constexpr Choice<bool> k_switch[] = {{"on", true}, {"off", false}};

// The names alone, in order (for completion and CLI11's IsMember).
template <typename T, std::size_t N>
constexpr std::array<std::string_view, N> names_of(const Choice<T> (&choices)[N]) {
  std::array<std::string_view, N> names{};
  for (std::size_t i = 0; i < N; ++i) names[i] = choices[i].name;
  return names;
}

// "unicode|ascii|latex|json"
template <typename T>
std::string choice_list(std::span<const Choice<T>> choices) {
  std::string out;
  for (const auto& c : choices) out += (out.empty() ? "" : "|") + std::string(c.name);
  return out;
}

template <typename T>
std::optional<T> find_choice(std::span<const Choice<T>> choices, std::string_view name) {
  for (const auto& c : choices)
    if (c.name == name) return c.value;
  return std::nullopt;
}

// The name of a value (the first that has it).
template <typename T>
std::string_view choice_name(std::span<const Choice<T>> choices, T value) {
  for (const auto& c : choices)
    if (c.value == value) return c.name;
  return {};
}

}  // namespace qc::lang
