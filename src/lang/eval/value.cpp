// Operators over Value: every binary operator first brings its operands to a common kind by the
// promotion rules, then applies the algebra of that kind.
#include "lang/eval/value.hpp"

#include "algebra/op_counts.hpp"
#include "algebra/rotation.hpp"

#include <algorithm>

namespace qc::lang {

using number::NumberError;

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::scalar: return "scalar";
    case Kind::vector: return "vector";
    case Kind::quaternion: return "quaternion";
    case Kind::dual_quaternion: return "dual quaternion";
    case Kind::matrix: return "matrix";
    case Kind::text: return "string";
    case Kind::record: return "record";
    case Kind::boolean: return "truth value";
    case Kind::degrees: return "angle";
  }
  return "value";
}

std::string a_kind(Kind k) { return std::string("a ") + kind_name(k); }

number::Context& context_of(const Value& v) {
  return std::visit(
      [](const auto& x) -> number::Context& {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, Number>) return x.context();
        else if constexpr (std::is_same_v<T, Vector3> || std::is_same_v<T, Matrix>) return x(0).context();
        else if constexpr (std::is_same_v<T, Text>) throw std::logic_error("a string has no number context");
        else if constexpr (std::is_same_v<T, Boolean>) throw std::logic_error("a truth value has no number context");
        else if constexpr (std::is_same_v<T, Degrees>)
          return std::visit([](const auto& a) -> number::Context& { return context_of(Value(a)); }, x.angle);
        else if constexpr (std::is_same_v<T, Record>) return context_of(x.fields.at(0).value);
        else return x.context();
      },
      v);
}

Quaternion to_quaternion(const Value& v) {
  switch (kind_of(v)) {
    case Kind::scalar: return Quaternion::real(std::get<Number>(v));
    case Kind::vector: return Quaternion::pure(std::get<Vector3>(v));
    case Kind::quaternion: return std::get<Quaternion>(v);
    case Kind::dual_quaternion:
    case Kind::matrix:
    case Kind::text:
    case Kind::record:
    case Kind::boolean:
    case Kind::degrees: break;
  }
  throw TypeError(a_kind(v) + " is not a quaternion");
}

DualQuaternion to_dual_quaternion(const Value& v) {
  if (kind_of(v) == Kind::dual_quaternion) return std::get<DualQuaternion>(v);
  if (kind_of(v) == Kind::matrix || kind_of(v) == Kind::text || kind_of(v) == Kind::record ||
      kind_of(v) == Kind::boolean || kind_of(v) == Kind::degrees)
    throw TypeError(a_kind(v) + " is not a dual quaternion");
  Quaternion q = to_quaternion(v);
  Quaternion zero = Quaternion::real(q.scalar().zero());
  return DualQuaternion(std::move(q), std::move(zero));
}

bool is_exact(const Value& v) {
  return std::visit(
      [](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, Vector3>) return algebra::is_exact(x);
        else if constexpr (std::is_same_v<T, Matrix>) {
          for (Eigen::Index i = 0; i < x.size(); ++i)
            if (!x(i).is_exact()) return false;
          return true;
        } else if constexpr (std::is_same_v<T, Text> || std::is_same_v<T, Boolean>) return true;
        else if constexpr (std::is_same_v<T, Degrees>)
          return std::visit([](const auto& a) { return is_exact(Value(a)); }, x.angle);
        else if constexpr (std::is_same_v<T, Record>) {
          for (const Field& f : x.fields)
            if (!is_exact(f.value)) return false;
          return true;
        } else return x.is_exact();
      },
      v);
}

namespace {

Vector3 approx(const Vector3& v) {
  return algebra::make_vector(v(0).to_approximate(), v(1).to_approximate(), v(2).to_approximate());
}
Quaternion approx(const Quaternion& q) { return Quaternion(q.scalar().to_approximate(), approx(q.vector())); }
DualQuaternion approx(const DualQuaternion& d) { return DualQuaternion(approx(d.real()), approx(d.dual())); }
Matrix approx(const Matrix& m) {
  Matrix out = m;
  for (Eigen::Index i = 0; i < out.size(); ++i) out(i) = m(i).to_approximate();
  return out;
}
Text approx(const Text& t) { return t; }
Boolean approx(const Boolean& b) { return b; }
Value approx(const Degrees& d) { return to_approximate(decay(d)); }
Record approx(const Record& r) {
  Record out;
  for (const Field& f : r.fields) out.fields.push_back(Field{f.name, to_approximate(f.value)});
  return out;
}

// Operands that promotion cannot bring together: a matrix with a quaternion, a string with
// anything.
void check_combinable(const Value& a, const Value& b, const char* what) {
  Kind ka = kind_of(a), kb = kind_of(b);
  bool text = ka == Kind::text || kb == Kind::text || ka == Kind::record || kb == Kind::record ||
              ka == Kind::boolean || kb == Kind::boolean || ka == Kind::degrees || kb == Kind::degrees;
  bool matrix = (ka == Kind::matrix) != (kb == Kind::matrix) && ka != Kind::scalar && kb != Kind::scalar;
  if (text || matrix) throw TypeError(std::string("cannot ") + what + " " + a_kind(a) + " and " + a_kind(b));
}

Matrix matrix_sum(const Matrix& a, const Matrix& b, const char* what) {
  if (a.rows() != b.rows() || a.cols() != b.cols())
    throw TypeError(std::string("cannot ") + what + " a " + std::to_string(a.rows()) + "×" + std::to_string(a.cols()) +
                    " and a " + std::to_string(b.rows()) + "×" + std::to_string(b.cols()) + " matrix");
  algebra::count(0, a.size());
  return a + b;
}

// The kind two operands meet at: the larger of the two, and at least a quaternion when a
// vector meets anything but a vector.
Kind common_kind(const Value& a, const Value& b) {
  Kind ka = kind_of(a), kb = kind_of(b);
  Kind k = std::max(ka, kb);
  if (k == Kind::vector && ka != kb) return Kind::quaternion;  // scalar with vector
  return k;
}

template <typename QuatOp, typename DualOp>
Value promoted(const Value& a, const Value& b, QuatOp quat_op, DualOp dual_op) {
  if (common_kind(a, b) == Kind::dual_quaternion) return dual_op(to_dual_quaternion(a), to_dual_quaternion(b));
  return quat_op(to_quaternion(a), to_quaternion(b));
}

}  // namespace

Value decay(Value v) {
  if (auto* d = std::get_if<Degrees>(&v)) return std::visit([](auto& a) -> Value { return std::move(a); }, d->angle);
  if (auto* r = std::get_if<Record>(&v))
    for (Field& f : r->fields) f.value = decay(std::move(f.value));
  return v;
}

Value angle_value(const Value& angle, bool degrees) {
  if (!degrees) return angle;
  if (kind_of(angle) == Kind::scalar) return Degrees{std::get<Number>(angle)};
  if (kind_of(angle) == Kind::vector) return Degrees{std::get<Vector3>(angle)};
  return angle;
}

Value to_approximate(const Value& v) {
  return std::visit(
      [](const auto& x) -> Value {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, Number>) return x.to_approximate();
        else return approx(x);
      },
      v);
}

void carry_approximation(Value& result, std::initializer_list<const Value*> operands) {
  bool any = false;
  for (const Value* v : operands) any = any || !is_exact(*v);
  if (!any || kind_of(result) == Kind::text || kind_of(result) == Kind::boolean || !is_exact(result)) return;
  result = to_approximate(result);
}

bool equal(const Value& a, const Value& b) {
  Kind ka = kind_of(a), kb = kind_of(b);
  if (ka == Kind::scalar && kb == Kind::scalar) return std::get<Number>(a) == std::get<Number>(b);
  if (ka == Kind::vector && kb == Kind::vector) return algebra::equal(std::get<Vector3>(a), std::get<Vector3>(b));
  if (ka == Kind::text || kb == Kind::text)
    return ka == kb && std::get<Text>(a).text == std::get<Text>(b).text;
  if (ka == Kind::record || kb == Kind::record) {
    if (ka != kb) return false;
    const auto &x = std::get<Record>(a).fields, &y = std::get<Record>(b).fields;
    if (x.size() != y.size()) return false;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (x[i].name != y[i].name || !equal(x[i].value, y[i].value)) return false;
    return true;
  }
  if (ka == Kind::matrix || kb == Kind::matrix) {
    if (ka != kb) return false;
    const Matrix &x = std::get<Matrix>(a), &y = std::get<Matrix>(b);
    if (x.rows() != y.rows() || x.cols() != y.cols()) return false;
    for (Eigen::Index i = 0; i < x.size(); ++i)
      if (!(x(i) == y(i))) return false;
    return true;
  }
  if (common_kind(a, b) == Kind::dual_quaternion) return to_dual_quaternion(a) == to_dual_quaternion(b);
  return to_quaternion(a) == to_quaternion(b);
}

Value add(const Value& a, const Value& b) {
  Kind ka = kind_of(a), kb = kind_of(b);
  if (ka == Kind::scalar && kb == Kind::scalar) return std::get<Number>(a) + std::get<Number>(b);
  if (ka == Kind::vector && kb == Kind::vector) {
    algebra::count(0, 3);
    return Vector3(std::get<Vector3>(a) + std::get<Vector3>(b));
  }
  check_combinable(a, b, "add");
  if (ka == Kind::matrix && kb == Kind::matrix) return matrix_sum(std::get<Matrix>(a), std::get<Matrix>(b), "add");
  if (ka == Kind::matrix || kb == Kind::matrix) throw TypeError("cannot add " + a_kind(a) + " and " + a_kind(b));
  return promoted(a, b, [](const Quaternion& p, const Quaternion& q) -> Value { return p + q; },
                  [](const DualQuaternion& p, const DualQuaternion& q) -> Value { return p + q; });
}

Value negate(const Value& a) {
  return std::visit(
      [](const auto& x) -> Value {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, Text> || std::is_same_v<T, Record> || std::is_same_v<T, Boolean> ||
                      std::is_same_v<T, Degrees>)
          throw TypeError("cannot negate " + a_kind(Value(x)));
        else if constexpr (std::is_same_v<T, Matrix> || std::is_same_v<T, Vector3>) return T(-x);
        else return -x;
      },
      a);
}

Value subtract(const Value& a, const Value& b) {
  check_combinable(a, b, "subtract");
  return add(a, negate(b));
}

namespace {

Value scale(const Number& s, const Value& x) {
  return std::visit(
      [&](const auto& v) -> Value {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, Vector3> || std::is_same_v<T, Matrix>) {
          algebra::count(v.size(), 0);  // operation counts: one product a component
          return T(v * s);
        }
        else if constexpr (std::is_same_v<T, Text> || std::is_same_v<T, Record> || std::is_same_v<T, Boolean> ||
                           std::is_same_v<T, Degrees>)
          throw TypeError("cannot multiply " + a_kind(Value(v)));
        else return s * v;
      },
      x);
}

Value inverse(const Value& b) {
  switch (kind_of(b)) {
    case Kind::scalar: {
      const Number& s = std::get<Number>(b);
      return s.one() / s;
    }
    case Kind::vector:
    case Kind::quaternion: return to_quaternion(b).inverse();
    case Kind::dual_quaternion: return std::get<DualQuaternion>(b).inverse();
    case Kind::matrix:
    case Kind::text:
    case Kind::record:
    case Kind::boolean:
    case Kind::degrees: break;
  }
  throw TypeError("cannot divide by " + a_kind(b));
}

}  // namespace

Value multiply(const Value& a, const Value& b) {
  Kind ka = kind_of(a), kb = kind_of(b);
  if (ka == Kind::scalar) return scale(std::get<Number>(a), b);
  if (kb == Kind::scalar) return scale(std::get<Number>(b), a);
  if (ka == Kind::matrix && kb == Kind::quaternion) {
    // a 4×4 matrix times the quaternion as the column (a, b, c, d): lmatrix(p) q = p q
    const Matrix& m = std::get<Matrix>(a);
    if (m.rows() != 4 || m.cols() != 4)
      throw TypeError("a matrix times a quaternion needs a 4×4 matrix, not " + std::to_string(m.rows()) + "×" +
                      std::to_string(m.cols()));
    auto c = std::get<Quaternion>(b).components();
    auto row = [&](int r) { return m(r, 0) * c[0] + m(r, 1) * c[1] + m(r, 2) * c[2] + m(r, 3) * c[3]; };
    algebra::count(16, 12);
    return Quaternion::from_components(row(0), row(1), row(2), row(3));
  }
  if (ka == Kind::matrix && (kb == Kind::matrix || kb == Kind::vector)) {
    const Matrix& m = std::get<Matrix>(a);
    if (kb == Kind::vector) {
      if (m.rows() != 3 || m.cols() != 3)
        throw TypeError("a matrix times a vector needs a 3×3 matrix, not " + std::to_string(m.rows()) + "×" +
                        std::to_string(m.cols()));
      algebra::count(9, 6);
      return Vector3(m.lazyProduct(std::get<Vector3>(b)));
    }
    const Matrix& n = std::get<Matrix>(b);
    if (m.cols() != n.rows())
      throw TypeError("cannot multiply a " + std::to_string(m.rows()) + "×" + std::to_string(m.cols()) + " and a " +
                      std::to_string(n.rows()) + "×" + std::to_string(n.cols()) + " matrix");
    // coefficient by coefficient (no blocked product for at most 4×4): 27 mul + 18 add for 3×3
    algebra::count(m.rows() * n.cols() * m.cols(), m.rows() * n.cols() * (m.cols() - 1));
    return Matrix(m.lazyProduct(n));
  }
  check_combinable(a, b, "multiply");
  if (ka == Kind::matrix || kb == Kind::matrix) throw TypeError("cannot multiply " + a_kind(a) + " and " + a_kind(b));
  return promoted(a, b, [](const Quaternion& p, const Quaternion& q) -> Value { return p * q; },
                  [](const DualQuaternion& p, const DualQuaternion& q) -> Value { return p * q; });
}

Value divide(const Value& a, const Value& b) {
  if (kind_of(b) == Kind::scalar) {
    const Number& s = std::get<Number>(b);
    if (s.is_zero()) throw NumberError("division by zero");
    if (kind_of(a) != Kind::scalar) algebra::count(0, 0, 1);  // 1/s, then a product a component
    return scale(s.one() / s, a);
  }
  // 1 / q is q⁻¹ itself (inv(q)), not 1 · q⁻¹: the same value, and the operation counts of the formula
  if (kind_of(a) == Kind::scalar && std::get<Number>(a).is_exact() && std::get<Number>(a).is_one()) return inverse(b);
  return multiply(a, inverse(b));
}

Value power(const Value& a, const Value& b) {
  // a quaternion exponent: q^p = exp(log(q) p), of a scalar or quaternion base
  const bool quaternion_base = kind_of(a) == Kind::scalar || kind_of(a) == Kind::quaternion;
  if (kind_of(b) == Kind::quaternion && quaternion_base)
    return algebra::pow(to_quaternion(a), std::get<Quaternion>(b));
  if (kind_of(b) != Kind::scalar)
    throw TypeError(quaternion_base && kind_of(b) != Kind::quaternion
                        ? "the exponent of ^ must be a scalar or a quaternion, not " + a_kind(b)
                        : "the exponent of ^ must be a scalar, not " + a_kind(b));
  const Number& e = std::get<Number>(b);
  if (kind_of(a) == Kind::scalar) return pow(std::get<Number>(a), e);
  long n;
  if (!e.to_long(n)) {
    // q^t for real t through the polar form, d^t through the screw parameters
    if (kind_of(a) == Kind::quaternion) return algebra::pow(std::get<Quaternion>(a), e);
    if (kind_of(a) == Kind::dual_quaternion) return algebra::pow(std::get<DualQuaternion>(a), e);
    throw TypeError("a power of " + a_kind(a) + " needs an integer exponent");
  }
  if (kind_of(a) == Kind::matrix || kind_of(a) == Kind::text || kind_of(a) == Kind::record ||
      kind_of(a) == Kind::boolean || kind_of(a) == Kind::degrees)
    throw TypeError("cannot raise " + a_kind(a) + " to a power");
  number::Context& ctx = context_of(a);
  if (n > ctx.limits.max_exponent || n < -ctx.limits.max_exponent)
    throw NumberError("exponent " + std::to_string(n) + " is past the limit of " +
                      std::to_string(ctx.limits.max_exponent));
  Value base = kind_of(a) == Kind::vector ? Value(to_quaternion(a)) : a;
  if ((n > ctx.limits.max_irrational_exponent || n < -ctx.limits.max_irrational_exponent) && !ctx.limits.strict) {
    // an irrational component: the exact power would be enormous, so it is computed in balls
    bool rational = true;
    for (const Number& c : to_dual_quaternion(base).components()) rational = rational && c.is_rational();
    if (!rational) base = to_approximate(base);
  }
  if (n < 0) base = inverse(base);
  Value one = kind_of(base) == Kind::dual_quaternion ? Value(DualQuaternion::rotation(Quaternion::one(ctx)))
                                                     : Value(Quaternion::one(ctx));
  unsigned long m = n < 0 ? 0UL - static_cast<unsigned long>(n) : static_cast<unsigned long>(n);
  return algebra::power_by_squaring(std::move(base), m, std::move(one),
                                    [](const Value& x, const Value& y) { return multiply(x, y); });
}

namespace {

// The vector of a vector or of a pure quaternion (0, v).
bool vector_of(const Value& x, Vector3& out) {
  if (kind_of(x) == Kind::vector) {
    out = std::get<Vector3>(x);
    return true;
  }
  if (kind_of(x) == Kind::quaternion && std::get<Quaternion>(x).scalar().is_zero()) {
    out = std::get<Quaternion>(x).vector();
    return true;
  }
  return false;
}

}  // namespace

Value cross_product(const Value& a, const Value& b) {
  Vector3 v, u;
  if (!vector_of(a, v) || !vector_of(b, u)) {
    auto describe = [](const Value& x) {
      return kind_of(x) == Kind::quaternion ? std::string("a quaternion whose scalar part is not 0") : a_kind(x);
    };
    const Value& bad = vector_of(a, v) ? b : a;
    throw TypeError("× needs two vectors or pure quaternions (0, v), got " + describe(bad));
  }
  Vector3 w = algebra::cross(v, u);
  // the product keeps the operands' kind: [1, 0, 0] × [0, 1, 0] is a vector, i × j the quaternion k
  if (kind_of(a) == Kind::vector && kind_of(b) == Kind::vector) return w;
  return Quaternion::pure(std::move(w));
}

namespace {

// (symbolic values: equal as rational functions; number::compare would want an order)
bool numbers_equal(const Number& x, const Number& y) { return x == y; }

bool vectors_equal(const Vector3& x, const Vector3& y) {
  return numbers_equal(x(0), y(0)) && numbers_equal(x(1), y(1)) && numbers_equal(x(2), y(2));
}

bool quaternions_equal(const Quaternion& p, const Quaternion& q) {
  return numbers_equal(p.scalar(), q.scalar()) && vectors_equal(p.vector(), q.vector());
}

bool duals_equal(const DualQuaternion& p, const DualQuaternion& q) {
  return quaternions_equal(p.real(), q.real()) && quaternions_equal(p.dual(), q.dual());
}

}  // namespace

bool compare_equal(const Value& a_marked, const Value& b_marked) {
  Value a = decay(a_marked), b = decay(b_marked);
  Kind ka = kind_of(a), kb = kind_of(b);
  if (ka == Kind::boolean || kb == Kind::boolean) {
    if (ka != kb) throw TypeError("cannot compare " + a_kind(a) + " and " + a_kind(b));
    return std::get<Boolean>(a).value == std::get<Boolean>(b).value;
  }
  if (ka == Kind::text || kb == Kind::text) {
    if (ka != kb) throw TypeError("cannot compare " + a_kind(a) + " and " + a_kind(b));
    return std::get<Text>(a).text == std::get<Text>(b).text;
  }
  if (ka == Kind::record || kb == Kind::record) {
    if (ka != kb) throw TypeError("cannot compare " + a_kind(a) + " and " + a_kind(b));
    const auto &x = std::get<Record>(a).fields, &y = std::get<Record>(b).fields;
    if (x.size() != y.size()) return false;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (x[i].name != y[i].name || !compare_equal(x[i].value, y[i].value)) return false;
    return true;
  }
  if (ka == Kind::matrix || kb == Kind::matrix) {
    if (ka != kb) throw TypeError("cannot compare " + a_kind(a) + " and " + a_kind(b));
    const Matrix &x = std::get<Matrix>(a), &y = std::get<Matrix>(b);
    if (x.rows() != y.rows() || x.cols() != y.cols()) return false;
    for (Eigen::Index i = 0; i < x.size(); ++i)
      if (!numbers_equal(x(i), y(i))) return false;
    return true;
  }
  if (ka == Kind::scalar && kb == Kind::scalar) return numbers_equal(std::get<Number>(a), std::get<Number>(b));
  if (ka == Kind::vector && kb == Kind::vector) return vectors_equal(std::get<Vector3>(a), std::get<Vector3>(b));
  if (common_kind(a, b) == Kind::dual_quaternion) return duals_equal(to_dual_quaternion(a), to_dual_quaternion(b));
  return quaternions_equal(to_quaternion(a), to_quaternion(b));
}

bool same_rotation(const Value& a, const Value& b) {
  for (const Value* x : {&a, &b}) {
    Kind k = kind_of(*x);
    if (k != Kind::scalar && k != Kind::quaternion && k != Kind::dual_quaternion)
      throw TypeError("~= compares rotations (quaternions or dual quaternions), got " + a_kind(a) + " and " +
                      a_kind(b));
  }
  return compare_equal(a, b) || compare_equal(a, negate(b));
}

}  // namespace qc::lang
