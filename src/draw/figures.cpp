// The pictures of figures.hpp: each builds its shapes in a fixed order (far to near is not needed
// for an orthographic line drawing; the order is what makes the output the same bytes each time).
#include "draw/figures.hpp"

#include <algorithm>
#include <cmath>

#include "draw/svg.hpp"

namespace qc::draw {

namespace {

constexpr double k_pi = 3.14159265358979323846;
const P3 k_basis[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const char* const k_axis_names[3] = {"x", "y", "z"};

P2 operator-(P2 a, P2 b) { return {a.x - b.x, a.y - b.y}; }
P2 operator+(P2 a, P2 b) { return {a.x + b.x, a.y + b.y}; }
P2 scaled(double s, P2 a) { return {s * a.x, s * a.y}; }
double length(P2 a) { return std::hypot(a.x, a.y); }

// The arrow head at b of an arrow from a, `head` pixels long: the triangle and the point where
// the shaft ends.
struct Head {
  std::vector<P2> triangle;
  P2 shaft_end;
};
Head head_of(P2 a, P2 b, double head) {
  P2 d = b - a;
  double n = length(d);
  if (n < 1e-9) return {{b, b, b}, b};
  head = std::min(head, n);
  P2 u = scaled(1 / n, d), perp{-u.y, u.x};
  P2 base = b - scaled(head, u);
  return {{b, base + scaled(0.45 * head, perp), base - scaled(0.45 * head, perp)}, base};
}

void arrow(Svg& svg, P2 a, P2 b, const std::string& colour, double width, double head) {
  Head h = head_of(a, b, head);
  svg.line(a, h.shaft_end, Pen{colour, width});
  svg.polygon(h.triangle, Pen{"none", 1, colour});
}

// The direction from a to b on the page, in page radians (for a label's preferred side).
double direction(P2 a, P2 b) {
  P2 d = b - a;
  return length(d) < 1e-9 ? -0.785398 : std::atan2(d.y, d.x);
}

// A label past the tip b of an arrow from a.
void tip_label(Svg& svg, P2 a, P2 b, std::string text, const std::string& colour, double size, int rank) {
  svg.label({b, std::move(text), colour, direction(a, b), 3, size, rank});
}

// An arrow along a polyline (an arc): the head at its last point, the line stopping short of it
// by `short_of` pixels (the radius of a dot it points at).
void arc_arrow(Svg& svg, std::vector<P2> pts, const Pen& pen, double head, double short_of = 0) {
  while (pts.size() > 2 && short_of > 0 &&
         length(pts[pts.size() - 2] - pts.back()) < short_of)
    pts.erase(pts.end() - 2);
  if (pts.size() < 2) return;
  P2 end = pts.back(), before = pts[pts.size() - 2];
  if (short_of > 0) {
    double n = length(end - before);
    if (n > short_of) end = end - scaled(short_of / n, end - before);
  }
  Head h = head_of(before, end, head);
  pts.back() = h.shaft_end;
  svg.polyline(pts, pen);
  svg.polygon(h.triangle, Pen{"none", 1, pen.stroke});
}

std::vector<P2> on_page(const Projection& p, const std::vector<P3>& points) {
  std::vector<P2> out;
  for (const P3& x : points) out.push_back(p.page(x));
  return out;
}

void world_frame(Svg& svg, const Projection& p, P3 origin, double length, bool names) {
  for (int i = 0; i < 3; ++i) {
    P2 a = p.page(origin), b = p.page(origin + length * k_basis[i]);
    arrow(svg, a, b, k_world_colours[i], 1.5, 7);
    if (names) tip_label(svg, a, b, k_axis_names[i], k_world_colours[i], 13, 3);
  }
}

void moved_frame(Svg& svg, const Projection& p, const Frame& f, double length, const std::string& suffix,
                 double size = 13) {
  for (int i = 0; i < 3; ++i) {
    P2 a = p.page(f.origin), b = p.page(f.origin + length * rotate(f.rotation, k_basis[i]));
    arrow(svg, a, b, k_axis_colours[i], 3, 12);
    if (!suffix.empty()) tip_label(svg, a, b, k_axis_names[i] + suffix, k_axis_colours[i], size, 2);
  }
}

}  // namespace

std::string rotation_svg(const RotationFigure& f) {
  Projection p;
  p.view = f.view;
  p.scale = 160 / std::max(1.0, f.has_point ? norm(f.point) : 1.0);
  Svg svg(480, 480, f.title, f.desc);

  // the unit sphere: its outline and its equator
  Pen outline{"#b0b0b0", 1}, equator{"#c8c8c8", 1, "none", "3 3"};
  outline.guide = equator.guide = true;
  svg.begin_group("sphere");
  svg.circle(p.page({}), p.scale, outline);
  svg.polyline(on_page(p, arc({0, 0, 1}, {1, 0, 0}, 2 * k_pi, 72)), equator);
  svg.end_group();
  svg.begin_group("world");
  world_frame(svg, p, {}, 1, true);
  svg.end_group();

  // the axis: dashed through the sphere's back half, an arrow out of the front
  svg.begin_group("axis");
  P3 a = normalized(f.axis);
  svg.line(p.page(-1.25 * a), p.page({}), Pen{k_rotation_axis_colour, 1.5, "none", "5 4"});
  arrow(svg, p.page({}), p.page(1.3 * a), k_rotation_axis_colour, 2, 12);
  tip_label(svg, p.page({}), p.page(1.3 * a), f.axis_label, k_rotation_axis_colour, 14, 1);
  svg.end_group();

  // the arc θ about the axis, at 0.75 along it, radius 0.3, from the side where x lies
  if (std::fabs(f.angle) > 1e-12) {
    svg.begin_group("angle");
    P3 side = f.has_point ? normalized(f.point - dot(f.point, a) * a) : P3{};
    if (norm(side) < 1e-9) side = orthogonal(a);
    P3 centre = 0.75 * a;
    std::vector<P2> pts = on_page(p, arc(a, centre + 0.3 * side, f.angle, 48, centre));
    arc_arrow(svg, pts, Pen{k_angle_colour, 2}, 9);
    // at the arc's middle, away from the axis
    P2 mid = pts[pts.size() / 2];
    svg.label({mid, f.angle_label, k_angle_colour, direction(p.page(centre), mid), 4, 14, 1});
    svg.end_group();
  }

  svg.begin_group("rotated");
  moved_frame(svg, p, Frame{{}, f.q}, 1, "′");
  svg.end_group();

  if (f.has_point) {
    // x, R(x) and the arc between them: x turned about the axis by θ
    svg.begin_group("point");
    P2 x = p.page(f.point), rx = p.page(f.image);
    arc_arrow(svg, on_page(p, arc(a, f.point, f.angle, 48)), Pen{k_image_colour, 2, "none", "6 4"}, 10, 6);
    svg.circle(x, 5, Pen{"#ffffff", 1, k_point_colour});
    svg.circle(rx, 5, Pen{"#ffffff", 1, k_image_colour});
    svg.label({x, f.point_label, k_point_colour, 0.785398, 6, 14});
    svg.label({rx, f.image_label, k_image_colour, -0.785398, 6, 14});
    svg.end_group();
  }
  return svg.str();
}

Projection frames_projection(const FramesFigure& f, double* axis_length) {
  std::vector<P3> keys{{0, 0, 0}};
  for (const Frame& fr : f.frames) keys.push_back(fr.origin);
  keys.insert(keys.end(), f.chain.begin(), f.chain.end());
  if (f.has_point) keys.insert(keys.end(), {f.point, f.image});
  P3 lo = keys[0], hi = keys[0];
  for (const P3& k : keys) {
    lo = {std::min(lo.x, k.x), std::min(lo.y, k.y), std::min(lo.z, k.z)};
    hi = {std::max(hi.x, k.x), std::max(hi.y, k.y), std::max(hi.z, k.z)};
  }
  Projection p;
  p.view = f.view;
  p.centre = 0.5 * (lo + hi);
  double rho = 0;
  for (const P3& k : keys) rho = std::max(rho, norm(k - p.centre));
  p.scale = rho > 1e-12 ? 160 / rho : 160;
  if (axis_length) *axis_length = rho > 1e-12 ? 0.3 * rho : 0.8;
  return p;
}

std::string frames_svg(const FramesFigure& f) {
  double length = 0;
  Projection p = frames_projection(f, &length);
  Svg svg(480, 480, f.title, f.desc);
  svg.begin_group("world");
  world_frame(svg, p, {}, length, true);
  svg.end_group();

  if (f.has_screw) {
    svg.begin_group("screw");
    // the line through the foot point nearest the picture's centre, as long as the picture is wide
    P3 d = normalized(f.screw_direction);
    P3 foot = f.screw_point + dot(p.centre - f.screw_point, d) * d;
    double half = 240 / p.scale;
    svg.line(p.page(foot - half * d), p.page(foot + half * d), Pen{k_rotation_axis_colour, 1.5, "none", "8 5"});
    svg.label({p.page(foot + 0.7 * half * d), f.screw_label, k_rotation_axis_colour, -1.5708, 6, 14, 2});
    svg.end_group();
  }
  if (!f.chain.empty()) {
    svg.begin_group("links");
    svg.polyline(on_page(p, f.chain), Pen{k_link_colour, f.animate ? 1.5 : 5, "none", f.animate ? "4 4" : ""});
    if (!f.animate)
      for (const P3& x : f.chain) svg.circle(p.page(x), 5, Pen{"#ffffff", 1.5, k_link_colour});
    svg.end_group();
  }
  if (f.has_translation) {
    svg.begin_group("translation");
    P2 a = p.page({}), b = p.page(f.translation);
    arrow(svg, a, b, k_link_colour, 2, 12);
    svg.label({scaled(0.5, a + b), f.translation_label, k_link_colour, direction(a, b) + 1.5708, 6, 14, 1});
    svg.end_group();
  }

  svg.begin_group("frames");
  if (f.animate && !f.frames.empty()) {
    // one frame moving through the key frames: every end point of its arrows animated
    for (int i = 0; i < 3; ++i) {
      std::vector<std::string> x1, y1, x2, y2, heads;
      for (const Frame& fr : f.frames) {
        P2 a = p.page(fr.origin), b = p.page(fr.origin + length * rotate(fr.rotation, k_basis[i]));
        Head h = head_of(a, b, 12);
        x1.push_back(Svg::number(a.x));
        y1.push_back(Svg::number(a.y));
        x2.push_back(Svg::number(h.shaft_end.x));
        y2.push_back(Svg::number(h.shaft_end.y));
        heads.push_back(Svg::points(h.triangle));
      }
      const Frame& first = f.frames.front();
      P2 a = p.page(first.origin), b = p.page(first.origin + length * rotate(first.rotation, k_basis[i]));
      Head h = head_of(a, b, 12);
      svg.line(a, h.shaft_end, Pen{k_axis_colours[i], 3},
               {{"x1", x1, f.seconds}, {"y1", y1, f.seconds}, {"x2", x2, f.seconds}, {"y2", y2, f.seconds}});
      svg.polygon(h.triangle, Pen{"none", 1, k_axis_colours[i]}, {{"points", heads, f.seconds}});
    }
  } else {
    for (std::size_t k = 0; k < f.frames.size(); ++k) {
      moved_frame(svg, p, f.frames[k], length, "");
      if (k < f.frame_labels.size() && !f.frame_labels[k].empty())
        svg.label({p.page(f.frames[k].origin), f.frame_labels[k], "#000000", 2.356194, 6, 14, 1});
    }
  }
  svg.end_group();
  if (f.has_point) {
    svg.begin_group("point");
    P2 x = p.page(f.point), fx = p.page(f.image);
    arc_arrow(svg, {x, fx}, Pen(k_image_colour, 2, "none", "6 4"), 10, 6);
    svg.circle(x, 5, Pen("#ffffff", 1, k_point_colour));
    svg.circle(fx, 5, Pen("#ffffff", 1, k_image_colour));
    svg.label({x, f.point_label, k_point_colour, 0.785398, 6, 14});
    svg.label({fx, f.image_label, k_image_colour, -0.785398, 6, 14});
    svg.end_group();
  }
  return svg.str();
}

std::string strip_svg(const StripFigure& f) {
  const double panel = 150;
  Svg svg(panel * static_cast<double>(std::max<std::size_t>(1, f.frames.size())), 230, f.title, f.desc);
  for (std::size_t k = 0; k < f.frames.size(); ++k) {
    Projection p;
    p.view = f.view;
    p.cx = panel / 2 + panel * static_cast<double>(k);
    p.cy = 95;
    p.scale = 55;
    svg.begin_group(std::string("t").append(std::to_string(k)));
    world_frame(svg, p, {}, 1, false);
    if (f.has_axis) {
      P3 a = normalized(f.axis);
      svg.line(p.page(-1.1 * a), p.page({}), Pen{k_rotation_axis_colour, 1.2, "none", "4 3"});
      arrow(svg, p.page({}), p.page(1.3 * a), k_rotation_axis_colour, 1.5, 8);
      if (k == 0 && !f.axis_label.empty())
        tip_label(svg, p.page({}), p.page(1.3 * a), f.axis_label, k_rotation_axis_colour, 12, 1);
    }
    moved_frame(svg, p, Frame{{}, f.frames[k]}, 1, "′", 11);
    if (k < f.labels.size()) svg.label({{p.cx, 172}, f.labels[k], "#000000", 1.5708, 2, 14});
    if (k < f.angle_labels.size()) svg.label({{p.cx, 190}, f.angle_labels[k], k_angle_colour, 1.5708, 2, 14});
    svg.end_group();
  }
  return svg.str();
}

}  // namespace qc::draw
