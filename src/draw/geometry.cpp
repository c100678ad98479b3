// The formulas of geometry.hpp.
#include "draw/geometry.hpp"

#include <cmath>

namespace qc::draw {

namespace {
constexpr double k_degree = 3.14159265358979323846 / 180;
}

P3 operator+(P3 a, P3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
P3 operator-(P3 a, P3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
P3 operator*(double s, P3 a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(P3 a, P3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
P3 cross(P3 a, P3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double norm(P3 a) { return std::sqrt(dot(a, a)); }
P3 normalized(P3 a) {
  double n = norm(a);
  return n == 0 ? a : (1 / n) * a;
}

P3 orthogonal(P3 a) {
  double ax = std::fabs(a.x), ay = std::fabs(a.y), az = std::fabs(a.z);
  P3 e = ax <= ay && ax <= az ? P3{1, 0, 0} : ay <= az ? P3{0, 1, 0} : P3{0, 0, 1};
  return normalized(cross(a, e));
}

Q4 multiply(const Q4& p, const Q4& q) {
  // (a, v)(b, u) = (ab − ⟨v, u⟩, a u + b v + v × u)
  P3 v{p.x, p.y, p.z}, u{q.x, q.y, q.z};
  P3 r = p.w * u + q.w * v + cross(v, u);
  return {p.w * q.w - dot(v, u), r.x, r.y, r.z};
}

P3 rotate(const Q4& q, P3 v) {
  // q v q̄ = v + 2w (u × v) + 2 u × (u × v) for q = (w, u) of norm 1
  P3 u{q.x, q.y, q.z};
  P3 t = 2 * cross(u, v);
  return v + q.w * t + cross(u, t);
}

Q4 axis_angle(P3 axis, double angle) {
  P3 a = normalized(axis);
  double s = std::sin(angle / 2);
  return {std::cos(angle / 2), s * a.x, s * a.y, s * a.z};
}

P3 View::toward() const {
  double a = azimuth * k_degree, e = elevation * k_degree;
  return {std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)};
}
P3 View::right() const {
  double a = azimuth * k_degree;
  return {-std::sin(a), std::cos(a), 0};
}
P3 View::up() const { return cross(toward(), right()); }

P2 Projection::page(P3 p) const {
  P3 d = p - centre;
  return {cx + scale * dot(d, view.right()), cy - scale * dot(d, view.up())};
}

double Projection::depth(P3 p) const { return dot(p - centre, view.toward()); }

std::vector<P3> arc(P3 axis, P3 v, double angle, int segments, P3 centre) {
  std::vector<P3> points;
  P3 r = v - centre;
  for (int k = 0; k <= segments; ++k) points.push_back(centre + rotate(axis_angle(axis, angle * k / segments), r));
  return points;
}

}  // namespace qc::draw
