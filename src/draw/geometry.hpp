// The geometry of a picture, in doubles (a picture needs no exact numbers): points and unit
// quaternions of ℝ³, the oblique orthographic view that turns a point into page coordinates, and
// the arcs a rotation sweeps.
//
// The view. The eye looks at the origin from the direction with azimuth a (from the x axis towards
// the y axis) and elevation e (above the xy plane):
//   toward = (cos e cos a, cos e sin a, sin e)     (to the eye)
//   right  = (−sin a, cos a, 0)                    (the page's x)
//   up     = toward × right = (−sin e cos a, −sin e sin a, cos e)
// A point p lands on the page at (cx + s ⟨p − c, right⟩, cy − s ⟨p − c, up⟩): SVG's y grows down.
#pragma once

#include <vector>

namespace qc::draw {

struct P3 {
  double x = 0, y = 0, z = 0;
};
P3 operator+(P3 a, P3 b);
P3 operator-(P3 a, P3 b);
P3 operator*(double s, P3 a);
double dot(P3 a, P3 b);
P3 cross(P3 a, P3 b);
double norm(P3 a);
// a / ‖a‖; the zero vector stays zero.
P3 normalized(P3 a);
// Some unit vector orthogonal to the unit vector a (a × the basis vector least parallel to a).
P3 orthogonal(P3 a);

// A unit quaternion (w, (x, y, z)).
struct Q4 {
  double w = 1, x = 0, y = 0, z = 0;
};
Q4 multiply(const Q4& p, const Q4& q);
// R_q(v) = q v q̄.
P3 rotate(const Q4& q, P3 v);
// (cos θ/2, sin θ/2 â) for a unit axis a.
Q4 axis_angle(P3 axis, double angle);

struct P2 {
  double x = 0, y = 0;
};

// The direction the picture is seen from, in degrees.
struct View {
  double azimuth = 30;
  double elevation = 20;
  P3 toward() const;
  P3 right() const;
  P3 up() const;
};

// Where the view puts the world on a page: the world point `centre` at the page point (cx, cy),
// `scale` pixels a unit.
struct Projection {
  View view;
  P3 centre;
  double cx = 240, cy = 240, scale = 160;
  P2 page(P3 p) const;
  // Distance towards the eye (larger is nearer), for painting far things first.
  double depth(P3 p) const;
};

// The points v, R(v), …: v turned about the unit axis by angle · k / segments, k = 0 … segments,
// about the line through `centre` (the origin by default).
std::vector<P3> arc(P3 axis, P3 v, double angle, int segments, P3 centre = {});

}  // namespace qc::draw
