// The drawing's geometry and its SVG writer, apart from any value: the view's formula on points
// whose place is known by hand, arcs, rotations in doubles, and the writer's fixed number format.
#include <catch2/catch.hpp>

#include <cmath>

#include "draw/figures.hpp"
#include "draw/geometry.hpp"
#include "draw/svg.hpp"

using namespace qc::draw;

namespace {
bool near(P3 a, P3 b) { return norm(a - b) < 1e-12; }
}  // namespace

TEST_CASE("the view: azimuth 0, elevation 0 looks down the x axis, y is right, z is up", "[draw][geometry]") {
  Projection p;
  p.view = {0, 0};
  P2 y = p.page({0, 1, 0}), z = p.page({0, 0, 1}), x = p.page({1, 0, 0});
  CHECK(y.x == Approx(240 + 160));
  CHECK(y.y == Approx(240));
  CHECK(z.x == Approx(240));
  CHECK(z.y == Approx(240 - 160));
  CHECK(x.x == Approx(240));  // straight at the eye
  CHECK(x.y == Approx(240));
  CHECK(p.depth({1, 0, 0}) == Approx(1));
}

TEST_CASE("the view: azimuth 90° looks down y (x goes left), elevation 90° looks down z", "[draw][geometry]") {
  Projection p;
  p.view = {90, 0};
  CHECK(p.page({1, 0, 0}).x == Approx(240 - 160));
  p.view = {0, 90};
  // from above: y is still right, and x points down the page (towards the bottom, away from up)
  CHECK(p.page({0, 1, 0}).x == Approx(400));
  CHECK(p.page({1, 0, 0}).y == Approx(400));
  CHECK(p.page({0, 0, 1}).y == Approx(240).margin(1e-9));
}

TEST_CASE("the default view, azimuth 30°, elevation 20°, by hand", "[draw][geometry]") {
  Projection p;  // the defaults
  const double s30 = 0.5, c30 = std::sqrt(3.0) / 2, s20 = std::sin(20 * M_PI / 180), c20 = std::cos(20 * M_PI / 180);
  P2 x = p.page({1, 0, 0});
  CHECK(x.x == Approx(240 - 160 * s30));
  CHECK(x.y == Approx(240 + 160 * s20 * c30));
  P2 z = p.page({0, 0, 1});
  CHECK(z.y == Approx(240 - 160 * c20));
  // right, up and toward are orthonormal and right-handed
  View v;
  CHECK(dot(v.right(), v.up()) == Approx(0).margin(1e-15));
  CHECK(near(cross(v.right(), v.up()), v.toward()));
  CHECK(norm(v.up()) == Approx(1));
}

TEST_CASE("a quarter turn about z takes x to y, arcs start at v and end at R(v)", "[draw][geometry]") {
  Q4 q = axis_angle({0, 0, 1}, M_PI / 2);
  CHECK(near(rotate(q, {1, 0, 0}), {0, 1, 0}));
  CHECK(near(rotate(q, {0, 0, 1}), {0, 0, 1}));
  // the document's Example 1: rot([1/√2, 0, 1/√2], π/2) takes (1, 0, 0) to (1/2, 1/√2, 1/2)
  Q4 e1 = axis_angle({1, 0, 1}, M_PI / 2);
  CHECK(near(rotate(e1, {1, 0, 0}), {0.5, 1 / std::sqrt(2.0), 0.5}));
  auto a = arc({1 / std::sqrt(2.0), 0, 1 / std::sqrt(2.0)}, {1, 0, 0}, M_PI / 2, 8);
  REQUIRE(a.size() == 9);
  CHECK(near(a.front(), {1, 0, 0}));
  CHECK(near(a.back(), {0.5, 1 / std::sqrt(2.0), 0.5}));
  for (const P3& p : a) CHECK(norm(p) == Approx(1));  // on the sphere all the way
  // about a line through a centre other than the origin
  auto b = arc({0, 0, 1}, {2, 1, 0}, M_PI, 2, {1, 1, 0});
  CHECK(near(b.back(), {0, 1, 0}));
  // products: i j = k
  Q4 k = multiply({0, 1, 0, 0}, {0, 0, 1, 0});
  CHECK(k.z == Approx(1));
  CHECK(std::fabs(dot(orthogonal({0, 0, 1}), {0, 0, 1})) < 1e-15);
}

TEST_CASE("the SVG writer: fixed number format, escaped text, title and desc first", "[draw][svg]") {
  CHECK(Svg::number(240) == "240");
  CHECK(Svg::number(12.5) == "12.5");
  CHECK(Svg::number(-3.14159) == "-3.14");
  CHECK(Svg::number(-0.001) == "0");
  CHECK(Svg::number(1.005e2) == "100.5");
  CHECK(Svg::escape("a<b & \"c\"") == "a&lt;b &amp; &quot;c&quot;");
  Svg svg(100, 50, "q = (1/√2, (0, 0, 1/√2))", "x < y");
  svg.line({0, 0}, {10, 5}, Pen("#d00000", 2));
  std::string s = svg.str();
  CHECK(s.find("<title>q = (1/√2, (0, 0, 1/√2))</title>\n<desc>x &lt; y</desc>") != std::string::npos);
  CHECK(s.find("<line x1=\"0\" y1=\"0\" x2=\"10\" y2=\"5\" stroke=\"#d00000\" stroke-width=\"2\"") !=
        std::string::npos);
  CHECK(s.find("<script") == std::string::npos);
  CHECK(s.find("font-family=\"sans-serif\"") != std::string::npos);
}

TEST_CASE("the same figure gives the same bytes, frames_svg fits its key points", "[draw][svg]") {
  RotationFigure f;
  f.q = axis_angle({1, 0, 1}, M_PI / 2);
  f.axis = normalized({1, 0, 1});
  f.angle = M_PI / 2;
  f.title = std::string("a rotation");
  f.desc = std::string("about (1, 0, 1)");
  f.has_point = true;
  f.point = {1, 0, 0};
  f.image = rotate(f.q, f.point);
  CHECK(rotation_svg(f) == rotation_svg(f));
  // a different view changes the picture
  RotationFigure g = f;
  g.view.azimuth = 60;
  CHECK(rotation_svg(g) != rotation_svg(f));

  FramesFigure t;
  t.frames = {Frame{{0, 2, 4}, {}}};
  double length = 0;
  Projection p = frames_projection(t, &length);
  // key points (0, 0, 0) and (0, 2, 4): centre (0, 1, 2), ρ = √5
  CHECK(near(p.centre, {0, 1, 2}));
  CHECK(p.scale == Approx(160 / std::sqrt(5.0)));
  CHECK(length == Approx(0.3 * std::sqrt(5.0)));
  FramesFigure still;
  still.frames = {Frame{}};
  frames_projection(still, &length);
  CHECK(length == Approx(0.8));
}

TEST_CASE("the placement step: widths from DejaVu Sans, the preferred side first, around a stroke, a leader line "
          "out of a box",
          "[draw][svg]") {
  // x 0.64, space 0.34, = 0.84, space 0.34, 1 0.64 em; the hat of v̂ takes none; a subscript 3/4
  CHECK(text_width("x = 1", 14) == Approx(2.8 * 14));
  CHECK(text_width("v̂", 10) == Approx(6.4));
  CHECK(text_width("R_q", 20) == Approx(0.8 * 20 + 0.64 * 15));
  // nothing in the way: to the right of (100, 100), 6 pixels off, centred on it; the box 0.93 em
  // above the baseline and 0.24 em below
  Svg free(300, 200, "t", "d");
  free.label({{100, 100}, "ab", "#000000", 0, 6, 14});
  Box b = free.placed().at(0);
  CHECK(b.x0 == Approx(106));
  CHECK(b.x1 == Approx(106 + 2 * 0.64 * 14));
  CHECK(b.y0 == Approx(100 - 1.17 * 14 / 2));
  CHECK(b.y1 == Approx(100 + 1.17 * 14 / 2));
  // a line just right of the anchor: the label goes to the left of it, still near (no leader)
  Svg beside(300, 200, "t", "d");
  beside.line({110, 0}, {110, 200}, Pen("#000000", 2));
  beside.label({{100, 100}, "ab", "#000000", 0, 6, 14});
  b = beside.placed().at(0);
  CHECK(b.x1 < 110 - 1);
  CHECK(beside.str().find("class=\"leader\"") == std::string::npos);
  // the anchor boxed in by four lines 15 pixels off: the label outside, joined by a leader line;
  // a second label not on the first
  Svg boxed(300, 200, "t", "d");
  const P2 corners[] = {{85, 85}, {115, 85}, {115, 115}, {85, 115}};
  for (int k = 0; k < 4; ++k) boxed.line(corners[k], corners[(k + 1) % 4], Pen("#000000", 1));
  boxed.label({{100, 100}, "inside", "#000000", 0, 6, 14});
  boxed.label({{100, 100}, "again", "#000000", 0, 6, 14});
  auto both = boxed.placed();
  REQUIRE(both.size() == 2);
  CHECK((both[0].x0 > 115 || both[0].x1 < 85 || both[0].y0 > 115 || both[0].y1 < 85));
  CHECK((both[0].x1 <= both[1].x0 || both[1].x1 <= both[0].x0 || both[0].y1 <= both[1].y0 ||
         both[1].y1 <= both[0].y0));
  CHECK(boxed.str().find("class=\"leader\"") != std::string::npos);
  // never off the page, even asked for past its edge
  Svg edge(100, 100, "t", "d");
  edge.label({{98, 50}, "a long label", "#000000", 0, 6, 14});
  b = edge.placed().at(0);
  CHECK(b.x0 >= 1);
  CHECK(b.x1 <= 99);
}
