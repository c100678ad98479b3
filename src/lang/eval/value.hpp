// The values a quatcalc expression can have: a closed variant, so that a kind forgotten in an
// operator or a printer is a compile error (std::visit), and the promotion rules of the language
// in one place.
//
// Promotion, as the language reference states it: a scalar is a real quaternion (s, 0); a vector
// is the pure quaternion (0, v) as soon as it meets a quaternion; a quaternion is a dual quaternion
// with zero dual part (q, 0) as soon as it meets a dual quaternion. Matrices meet only scalars
// (scaling), vectors (M x) and matrices; strings and records meet nothing.
#pragma once

#include <initializer_list>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "algebra/algebra.hpp"

namespace qc::lang {

using algebra::DualQuaternion;
using algebra::Quaternion;
using algebra::Vector3;
using number::Number;

// A matrix of up to 4×4 numbers: 3×3 rotation matrices and 4×4 homogeneous ones, and the
// literals [[a, b, c], [d, e, f], [g, h, i]] a user types.
using Matrix = Eigen::Matrix<Number, Eigen::Dynamic, Eigen::Dynamic, 0, 4, 4>;

// A string literal: only a function's option, such as the axis sequence of euler(q, "ZYX").
struct Text {
  std::string text;
};

// Named results of one function, such as screw's axis, angle, displacement and moment.
struct Field;
struct Record {
  std::vector<Field> fields;
};

// The result of a comparison (==, !=, ~=); it prints true or false and meets no operator.
struct Boolean {
  bool value;
};

// An angle (or a vector of angles) that euler, angle, rotvec and screw return under :angles deg:
// the value is in radians as ever, and it prints in degrees, (30°, 45°, 60°). It exists only to be
// printed: the evaluator strips it (decay) before any operator or function sees the value.
struct Degrees {
  std::variant<Number, Vector3> angle;
};

using Value = std::variant<Number, Vector3, Quaternion, DualQuaternion, Matrix, Text, Record, Boolean, Degrees>;

struct Field {
  std::string name;
  Value value;
};

enum class Kind {
  scalar = 0, vector = 1, quaternion = 2, dual_quaternion = 3, matrix = 4, text = 5, record = 6, boolean = 7,
  degrees = 8
};

// Kind is the index of the variant's alternative: each checked here, so a reordered variant or
// a new alternative without its Kind does not compile.
template <Kind K, typename T>
constexpr bool kind_is = std::is_same_v<std::variant_alternative_t<static_cast<std::size_t>(K), Value>, T>;
static_assert(kind_is<Kind::scalar, Number> && kind_is<Kind::vector, Vector3> &&
              kind_is<Kind::quaternion, Quaternion> && kind_is<Kind::dual_quaternion, DualQuaternion> &&
              kind_is<Kind::matrix, Matrix> && kind_is<Kind::text, Text> && kind_is<Kind::record, Record> &&
              kind_is<Kind::boolean, Boolean> && kind_is<Kind::degrees, Degrees> &&
              std::variant_size_v<Value> == static_cast<std::size_t>(Kind::degrees) + 1);

inline Kind kind_of(const Value& v) { return static_cast<Kind>(v.index()); }
// "scalar", "vector", "quaternion", "dual quaternion", "matrix", "string", "record", "truth value"
const char* kind_name(Kind k);
// With its article, for messages: "a scalar", "a dual quaternion".
std::string a_kind(Kind k);
inline std::string a_kind(const Value& v) { return a_kind(kind_of(v)); }

// The value without its Degrees marks (also inside a record's fields).
Value decay(Value v);
// `angle` marked to print in degrees when the session's :angles is deg.
Value angle_value(const Value& angle, bool degrees);

Quaternion to_quaternion(const Value& v);          // scalar, vector or quaternion
DualQuaternion to_dual_quaternion(const Value& v);  // any kind
bool is_exact(const Value& v);
Value to_approximate(const Value& v);
// An approximate operand gives an approximate result: a result computed from a ball that came out
// exact all the same (unit(sin(1)) = 1, approx(q)^0 = 1) is made a ball too.
void carry_approximation(Value& result, std::initializer_list<const Value*> operands);
bool equal(const Value& a, const Value& b);  // after promotion
number::Context& context_of(const Value& v);  // not of a Text or Boolean, which hold no number

// The language's operators, with its promotion rules; a type error throws TypeError.
struct TypeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
Value add(const Value& a, const Value& b);
Value subtract(const Value& a, const Value& b);
Value multiply(const Value& a, const Value& b);
// a / b is right division a·b⁻¹ (a scalar divisor divides every component).
Value divide(const Value& a, const Value& b);
Value negate(const Value& a);
// x^y: scalars any real power (number::pow); quaternions and dual quaternions an integer power
// (negative means the inverse's power).
Value power(const Value& a, const Value& b);
// v × u of two vectors, or of two pure quaternions (0, v) × (0, u) = (0, v × u): the lecture
// identifies i, j, k with the basis vectors, so i × j = k.
Value cross_product(const Value& a, const Value& b);
// a == b after promotion, component by component with number::compare (exact where the values are
// exact); kinds that promotion cannot bring together are a type error.
bool compare_equal(const Value& a, const Value& b);
// a ~= b: the same rotation (or rigid motion), a = b or a = −b, for scalars, quaternions and dual
// quaternions.
bool same_rotation(const Value& a, const Value& b);

}  // namespace qc::lang
