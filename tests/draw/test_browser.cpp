// The pictures in a real browser: quatcalc writes each SVG (and the :export page), xmllint
// validates it, headless Chromium renders it to PNG, and the test reads the PNG's pixels where a
// thing must be seen. Every position is computed here from the view's formula as the manual
// states it and from rotations worked out here (Rodrigues' formula, the DH matrices), not by the
// drawing code:
//   page(p) = (cx + s ⟨p − c, r⟩, cy − s ⟨p − c, u⟩), r = (−sin a, cos a, 0),
//   u = (−sin e cos a, −sin e sin a, cos e), azimuth a = 30° (unless a test says otherwise),
//   elevation e = 20°.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>

#include "png.hpp"
#include "subprocess.hpp"

namespace {

using qc::test::Image;
using qc::test::Rgb;

struct V {
  double x = 0, y = 0, z = 0;
};
V operator+(V a, V b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V operator-(V a, V b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V operator*(double s, V a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(V a, V b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V cross(V a, V b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double length(V a) { return std::sqrt(dot(a, a)); }

struct Px {
  double x, y;
};

struct View {
  V centre;
  double cx = 240, cy = 240, s = 160, azimuth = 30;
  Px page(V p) const {
    const double a = azimuth * M_PI / 180, e = 20 * M_PI / 180;
    V r{-std::sin(a), std::cos(a), 0}, u{-std::sin(e) * std::cos(a), -std::sin(e) * std::sin(a), std::cos(e)};
    V d = p - centre;
    return {cx + s * dot(d, r), cy - s * dot(d, u)};
  }
};

// Rodrigues: v turned by θ about the unit axis k.
V rodrigues(V k, double theta, V v) {
  return std::cos(theta) * v + std::sin(theta) * cross(k, v) + (1 - std::cos(theta)) * dot(k, v) * k;
}

// The palette of figures.hpp (Okabe and Ito's): x vermillion (213, 94, 0), y bluish green
// (0, 158, 115), z blue (0, 114, 178), the point orange (230, 159, 0), its image reddish purple
// (204, 121, 167); the world frame's tints (half white) pass none of these.
bool red(Rgb c) { return c.r > 170 && c.g > 60 && c.g < 130 && c.b < 60; }
bool green(Rgb c) { return c.r < 60 && c.g > 120 && c.b > 80 && c.b < 150; }
bool blue(Rgb c) { return c.r < 60 && c.g > 80 && c.g < 140 && c.b > 150; }
bool purple(Rgb c) { return c.r > 170 && c.g > 90 && c.g < 150 && c.b > 130 && c.b < 200; }
bool orange(Rgb c) { return c.r > 200 && c.g > 130 && c.g < 185 && c.b < 60; }
bool grey(Rgb c) { return c.r > 50 && c.r < 150 && std::abs(c.r - c.g) < 20 && std::abs(c.r - c.b) < 20; }
bool white(Rgb c) { return c.r > 245 && c.g > 245 && c.b > 245; }
const std::array<bool (*)(Rgb), 3> k_axis = {red, green, blue};

std::string describe(Rgb c) {
  return "rgb(" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + ")";
}

// The pixel at p, or one of its eight neighbours (a line's edge is anti-aliased), passes `is`.
bool seen(const Image& img, Px p, bool (*is)(Rgb)) {
  int x = static_cast<int>(std::lround(p.x)), y = static_cast<int>(std::lround(p.y));
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if (is(img.at(x + dx, y + dy))) return true;
  return false;
}

// 7 pixels back from the tip b of an arrow from a: inside its head.
Px inside_head(Px a, Px b) {
  double dx = b.x - a.x, dy = b.y - a.y, n = std::hypot(dx, dy);
  return {b.x - 7 * dx / n, b.y - 7 * dy / n};
}

std::string work(const std::string& name) {
  std::filesystem::create_directories(QUATCALC_BROWSER_DIR);
  return std::string(QUATCALC_BROWSER_DIR) + "/" + name;
}

void quatcalc(const std::string& program) {
  qc::test::Completed run = qc::test::run_process(qc::test::quatcalc_path(), {"-e", program}, {}, {"NO_COLOR=1"});
  INFO(run.err);
  REQUIRE(run.status == 0);
}

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The picture committed in examples/pictures is the one this test checks: the same bytes as
// quatcalc drew here (the pictures' golden tests compare them again, but only this test looks at
// where things are).
void same_as_committed(const std::string& drawn, const std::string& name) {
  INFO("examples/pictures/" << name);
  CHECK(file_text(drawn) == file_text(qc::test::source_dir() + "/examples/pictures/" + name));
}

void valid_xml(const std::string& path) {
  qc::test::Completed run = qc::test::run_process(QUATCALC_XMLLINT, {"--noout", path});
  INFO(path << ": " << run.err);
  REQUIRE(run.status == 0);
}

// A fresh profile of its own for each page (CTest runs the tests side by side).
std::vector<std::string> chromium_flags(const std::string& page) {
  std::string profile = page + ".profile";
  std::filesystem::remove_all(profile);
  return {"--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
          "--disable-background-networking", "--disable-component-update", "--disable-sync",
          "--user-data-dir=" + profile, "--force-device-scale-factor=1", "--hide-scrollbars"};
}

Image screenshot(const std::string& file, int width, int height) {
  std::string png = file + ".png";
  std::filesystem::remove(png);
  auto args = chromium_flags(png);
  args.push_back("--screenshot=" + png);
  args.push_back("--window-size=" + std::to_string(width) + "," + std::to_string(height));
  args.push_back("file://" + file);
  qc::test::Completed run = qc::test::run_process(QUATCALC_CHROMIUM, args, {}, {}, 60);
  INFO(run.err);
  REQUIRE(std::filesystem::exists(png));
  Image img = qc::test::read_png(png);
  REQUIRE(img.width == width);
  REQUIRE(img.height == height);
  return img;
}

}  // namespace

TEST_CASE("Example 1's rotation in Chromium: each axis tip in its colour, x and R(x) where the view puts them",
          "[browser]") {
  std::string svg = work("example-1.svg");
  quatcalc("q = rot([1/√2, 0, 1/√2], π/2); draw(q, [1, 0, 0], \"" + svg + "\")");
  same_as_committed(svg, "example-1-rotation.svg");
  valid_xml(svg);
  Image img = screenshot(svg, 480, 480);
  View view;  // the rotation figure: the origin at (240, 240), 160 px a unit (‖x‖ = 1)
  V k{1 / std::sqrt(2.0), 0, 1 / std::sqrt(2.0)};
  const V e[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int i = 0; i < 3; ++i) {
    Px tip = view.page(rodrigues(k, M_PI / 2, e[i]));
    Px at = inside_head(view.page({}), tip);
    INFO("axis " << i << " at " << at.x << ", " << at.y << ": " << describe(img.at(int(at.x), int(at.y))));
    CHECK(seen(img, at, k_axis[static_cast<std::size_t>(i)]));
  }
  // the document: R(x) = (1/2, 1/√2, 1/2), drawn purple; x orange
  Px rx = view.page({0.5, 1 / std::sqrt(2.0), 0.5}), x = view.page({1, 0, 0});
  INFO("R(x) " << describe(img.at(int(rx.x), int(rx.y))) << ", x " << describe(img.at(int(x.x), int(x.y))));
  CHECK(seen(img, rx, purple));
  CHECK(seen(img, x, orange));
  CHECK(white(img.at(5, 5)));
  CHECK(white(img.at(240, 470)));  // below the sphere (its bottom is at y = 400)
}

TEST_CASE("Example 2's translation in Chromium: the moved frame at T = (0, 2, 4), x and F(x) = (3, 3, 4)",
          "[browser]") {
  std::string svg = work("example-2.svg");
  quatcalc("draw(trans([0, 2, 4]), [3, 1, 0], \"azimuth=-30\", \"" + svg + "\")");
  same_as_committed(svg, "example-2-translation.svg");
  valid_xml(svg);
  Image img = screenshot(svg, 480, 480);
  // key points 0, T, x, F(x) = x + T: their box is [0, 3] × [0, 3] × [0, 4], centre (3/2, 3/2, 2),
  // ρ = √(9/4 + 9/4 + 4) = √(17/2); 160/ρ px a unit, the frames' axes 0.3ρ long
  View view;  // as examples/pictures/example-2-translation.qc draws it, from azimuth -30°
  view.azimuth = -30;
  view.centre = {1.5, 1.5, 2};
  const double rho = std::sqrt(8.5);
  view.s = 160 / rho;
  V t{0, 2, 4}, x{3, 1, 0}, fx{3, 3, 4};
  const V e[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int i = 0; i < 3; ++i) {
    Px tip = view.page(t + 0.3 * rho * e[i]);
    Px at = inside_head(view.page(t), tip);
    INFO("axis " << i << ": " << describe(img.at(int(at.x), int(at.y))));
    CHECK(seen(img, at, k_axis[static_cast<std::size_t>(i)]));
  }
  CHECK(seen(img, view.page(x), orange));
  CHECK(seen(img, view.page(fx), purple));
  // a third of the way along the translation's arrow, grey
  Px along = view.page((1.0 / 3) * t);
  INFO("arrow " << describe(img.at(int(along.x), int(along.y))));
  CHECK(seen(img, along, [](Rgb c) { return c.r < 130 && std::abs(c.r - c.g) < 20 && std::abs(c.r - c.b) < 20; }));
  CHECK(white(img.at(470, 470)));
}

TEST_CASE("the UR5 at its pose in Chromium: the links between the joints, the tool frame's axes", "[browser]") {
  std::string svg = work("ur5.svg");
  quatcalc("draw(dh(0, 0.089159, 0, π/2), dh(-π/2, 0, -0.425, 0), dh(0, 0, -0.39225, 0), "
           "dh(-π/2, 0.10915, 0, π/2), dh(0, 0.09465, 0, -π/2), dh(0, 0.0823, 0, 0), \"" + svg + "\")");
  same_as_committed(svg, "ur5.svg");
  valid_xml(svg);
  Image img = screenshot(svg, 480, 480);
  // standard DH: A = Rz(θ) Tz(d) Tx(a) Rx(α); the frames T_k = A_1 … A_k
  const double table[6][4] = {{0, 0.089159, 0, M_PI / 2},  {-M_PI / 2, 0, -0.425, 0},       {0, 0, -0.39225, 0},
                              {-M_PI / 2, 0.10915, 0, M_PI / 2}, {0, 0.09465, 0, -M_PI / 2}, {0, 0.0823, 0, 0}};
  double T[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  std::vector<V> origins{{0, 0, 0}};
  for (const auto& row : table) {
    double th = row[0], d = row[1], a = row[2], al = row[3];
    double A[4][4] = {{std::cos(th), -std::sin(th) * std::cos(al), std::sin(th) * std::sin(al), a * std::cos(th)},
                      {std::sin(th), std::cos(th) * std::cos(al), -std::cos(th) * std::sin(al), a * std::sin(th)},
                      {0, std::sin(al), std::cos(al), d},
                      {0, 0, 0, 1}};
    double P[4][4] = {};
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c)
        for (int m = 0; m < 4; ++m) P[r][c] += T[r][m] * A[m][c];
    std::copy(&P[0][0], &P[0][0] + 16, &T[0][0]);
    origins.push_back({T[0][3], T[1][3], T[2][3]});
  }
  // the tool at (0, -0.19145, 1.001059), as examples/robot-arm-dh.qc has it by hand
  REQUIRE(origins.back().y == Approx(-0.19145));
  REQUIRE(origins.back().z == Approx(1.001059));
  V lo = origins[0], hi = origins[0];
  for (V o : origins) {
    lo = {std::min(lo.x, o.x), std::min(lo.y, o.y), std::min(lo.z, o.z)};
    hi = {std::max(hi.x, o.x), std::max(hi.y, o.y), std::max(hi.z, o.z)};
  }
  View view;
  view.centre = 0.5 * (lo + hi);
  double rho = 0;
  for (V o : origins) rho = std::max(rho, length(o - view.centre));
  view.s = 160 / rho;
  // the tool frame, drawn last: its axes are T's columns, 0.3ρ long
  V tool = origins.back();
  for (int i = 0; i < 3; ++i) {
    V axis{T[0][i], T[1][i], T[2][i]};
    Px at = inside_head(view.page(tool), view.page(tool + 0.3 * rho * axis));
    INFO("tool axis " << i << ": " << describe(img.at(int(at.x), int(at.y))));
    CHECK(seen(img, at, k_axis[static_cast<std::size_t>(i)]));
  }
  // the two long links (a2 = 0.425, a3 = 0.39225), grey half way along (the frames' axes, 0.3ρ long,
  // run along the upright arm's links from both ends)
  for (int k : {1, 2}) {
    Px at = view.page(origins[static_cast<std::size_t>(k)] +
                      0.5 * (origins[static_cast<std::size_t>(k + 1)] - origins[static_cast<std::size_t>(k)]));
    INFO("link " << k + 1 << ": " << describe(img.at(int(at.x), int(at.y))));
    CHECK(seen(img, at, grey));
  }
}

// Frame k of a strip: panel k's origin at (75 + 150k, 95), 55 px a unit; each axis tip R e_i in
// its colour.
void check_strip(const Image& img, int frames, const std::function<V(int, V)>& turn) {
  const V e[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int k = 0; k < frames; ++k) {
    View view;
    view.cx = 75 + 150 * k;
    view.cy = 95;
    view.s = 55;
    for (int i = 0; i < 3; ++i) {
      Px at = inside_head(view.page({}), view.page(turn(k, e[i])));
      INFO("frame " << k << " axis " << i << ": " << describe(img.at(int(at.x), int(at.y))));
      CHECK(seen(img, at, k_axis[static_cast<std::size_t>(i)]));
    }
  }
}

TEST_CASE("a slerp strip in Chromium: frame k of five turned by k·π/8 about z", "[browser]") {
  std::string svg = work("strip.svg");
  quatcalc("drawpath(1, rot([0, 0, 1], π/2), 4, \"" + svg + "\")");
  same_as_committed(svg, "slerp-strip.svg");
  valid_xml(svg);
  Image img = screenshot(svg, 750, 230);
  check_strip(img, 5, [](int k, V v) { return rodrigues({0, 0, 1}, k * M_PI / 8, v); });
}

TEST_CASE("gimbal lock's two strips in Chromium: both the frames Rz(20°k) Ry(90°), k = 0 … 3", "[browser]") {
  // fromeuler("ZYX", 60°, 90°, 0) = Rz(60°) Ry(90°) and fromeuler("ZYX", 0, 90°, -60°) = Ry(90°) Rx(-60°)
  // are the same rotation; from Ry(90°) either is Rz(60°) in the world, so slerp's frame k is
  // Rz(20°k) Ry(90°)
  auto turn = [](int k, V v) { return rodrigues({0, 0, 1}, k * M_PI / 9, rodrigues({0, 1, 0}, M_PI / 2, v)); };
  for (const char* name : {"gimbal-lock-yaw.svg", "gimbal-lock-roll.svg"}) {
    // a copy in the test's folder: Chromium's screenshot and profile go beside it
    std::string svg = work(name);
    std::filesystem::copy_file(qc::test::source_dir() + "/examples/pictures/" + name, svg,
                               std::filesystem::copy_options::overwrite_existing);
    valid_xml(svg);
    Image img = screenshot(svg, 600, 230);
    INFO(name);
    check_strip(img, 4, turn);
  }
}

TEST_CASE("the slerp animation in Chromium: z stays put, x is somewhere on its quarter circle", "[browser]") {
  std::string svg = work("animation.svg");
  quatcalc("drawpath(1, rot([0, 0, 1], π/2), \"animate\", \"" + svg + "\")");
  same_as_committed(svg, "slerp-animation.svg");
  valid_xml(svg);
  Image img = screenshot(svg, 480, 480);
  View view;  // every origin at 0: 160 px a unit, the axes 0.8 long
  // a turn about z leaves the z axis where it is, whenever the screenshot is taken
  CHECK(seen(img, inside_head(view.page({}), view.page({0, 0, 0.8})), blue));
  // the x axis is at 0.8 (cos φ, sin φ, 0) for some φ in [0, π/2]: its shaft crosses the circle of
  // radius 0.4 somewhere on that quarter
  bool found = false;
  for (int k = 0; k <= 90 && !found; ++k) {
    double phi = k * M_PI / 180;
    found = seen(img, view.page({0.4 * std::cos(phi), 0.4 * std::sin(phi), 0}), red);
  }
  CHECK(found);
  // and nowhere on the other three quarters
  bool elsewhere = false;
  for (int k = 100; k <= 350; ++k) {
    double phi = k * M_PI / 180;
    elsewhere = elsewhere || seen(img, view.page({0.4 * std::cos(phi), 0.4 * std::sin(phi), 0}), red);
  }
  CHECK_FALSE(elsewhere);
}

TEST_CASE("the :export page in Chromium: each result as MathML, the picture inline, no script", "[browser]") {
  std::string page = work("lesson.html"), picture = work("lesson-rotation.svg"), script = work("lesson.qc");
  {
    std::ofstream qc(script);
    qc << "q = rot([1/√2, 0, 1/√2], π/2)\nq\nR(q, [1, 0, 0])\ndraw(q, [1, 0, 0], \"" << picture
       << "\")\ntrans([0, 2, 4])\n:export " << page << "\n";
  }
  qc::test::Completed run = qc::test::run_process(qc::test::quatcalc_path(), {script}, {}, {"NO_COLOR=1"});
  INFO(run.err);
  REQUIRE(run.status == 0);
  valid_xml(page);
  std::ifstream in(page);
  std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(html.find("<script") == std::string::npos);
  CHECK(html.find("http://") == html.find("http://www.w3.org/"));  // namespaces only, nothing fetched
  // Chromium's DOM of the page: the three results as math, with their text, and the picture
  auto args = chromium_flags(page + ".dom");
  args.push_back("--dump-dom");
  args.push_back("file://" + page);
  qc::test::Completed dom = qc::test::run_process(QUATCALC_CHROMIUM, args, {}, {}, 60);
  REQUIRE(dom.status == 0);
  auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t p = dom.out.find(what); p != std::string::npos; p = dom.out.find(what, p + 1)) ++n;
    return n;
  };
  CHECK(count("<math") == 3);  // q, R(q, x), trans(…); the draw statement shows its picture
  CHECK(count("alttext=\"(1/√2, (1/2, 0, 1/2))\"") == 1);
  CHECK(count("alttext=\"(1/2, 1/√2, 1/2)\"") == 1);
  CHECK(count("alttext=\"(1, 0, 0, (0, 1, 2))\"") == 1);
  CHECK(count("<mfrac><mn>1</mn><msqrt><mn>2</mn></msqrt></mfrac>") >= 2);
  CHECK(count("<svg") == 1);
  // rendered: the inline picture's axes are there in their colours, the rest of the page is text
  Image img = screenshot(page, 900, 1400);
  std::size_t reds = 0, greens = 0, blues = 0, dark = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      Rgb c = img.at(x, y);
      reds += c.r == 0xd5 && c.g == 0x5e && c.b == 0;
      greens += c.r == 0 && c.g == 0x9e && c.b == 0x73;
      blues += c.r == 0 && c.g == 0x72 && c.b == 0xb2;
      dark += c.r < 60 && c.g < 60 && c.b < 60;
    }
  CHECK(reds > 100);
  CHECK(greens > 100);
  CHECK(blues > 100);
  CHECK(dark > 500);
}

TEST_CASE("the :export page in Chromium: a long symbolic product wraps within the page's width", "[browser]") {
  std::string page = work("long.html");
  // p q p of two symbolic quaternions: four components of about a hundred characters each
  quatcalc("sym p q : quaternion\np*q*p\n:export " + page);
  valid_xml(page);
  const int width = 480;
  Image img = screenshot(page, width, 900);
  // the body's padding is 1em = 16 px each side: nothing dark right of x = 464 (one line of the
  // product, set in one piece, runs on far past the window's right edge)
  std::size_t right = 0;
  std::vector<int> rows;  // the rows with dark pixels, under the input line
  for (int y = 0; y < img.height; ++y) {
    bool any = false;
    for (int x = 0; x < img.width; ++x) {
      Rgb c = img.at(x, y);
      bool dark = c.r < 100 && c.g < 100 && c.b < 100;
      if (dark && x >= width - 14) ++right;
      any = any || dark;
    }
    if (any) rows.push_back(y);
  }
  CHECK(right == 0);
  // and all of it is there, on many lines: dark rows spread over more than 6 lines of 20 px
  REQUIRE(!rows.empty());
  CHECK(rows.back() - rows.front() > 6 * 20);
  CHECK(rows.back() < img.height - 20);  // it ends on the screen
}

TEST_CASE("the :export page in print: Example 1 under --steps, every worked step in the PDF", "[browser]") {
  std::string page = work("example-1.html"), pdf = work("example-1.pdf");
  const std::string example = qc::test::source_dir() + "/examples/document-example-1.qc";
  qc::test::Completed run =
      qc::test::run_process(qc::test::quatcalc_path(), {"--steps", "--export", page, example}, {}, {"NO_COLOR=1"});
  INFO(run.err);
  REQUIRE(run.status == 0);
  valid_xml(page);
  std::filesystem::remove(pdf);
  auto args = chromium_flags(pdf);
  args.push_back("--no-pdf-header-footer");
  args.push_back("--print-to-pdf=" + pdf);
  args.push_back("file://" + page);
  qc::test::Completed print = qc::test::run_process(QUATCALC_CHROMIUM, args, {}, {}, 60);
  INFO(print.err);
  REQUIRE(std::filesystem::exists(pdf));
  qc::test::Completed text = qc::test::run_process(QUATCALC_PDFTOTEXT, {"-enc", "UTF-8", pdf, "-"});
  INFO(text.err);
  REQUIRE(text.status == 0);
  // pdftotext's lines as one run of words
  auto words = [](std::string_view s) {
    std::string out;
    std::istringstream in{std::string(s)};
    for (std::string w; in >> w;) out += (out.empty() ? "" : " ") + w;
    return out;
  };
  const std::string printed = words(text.out);
  // the steps the example's "# step:" notes write, by hand, as the lecture has them: each one's
  // formula (the text before its value) is printed, and so is its number
  std::ifstream in(example);
  std::size_t steps = 0;
  for (std::string line; std::getline(in, line);) {
    const std::size_t at = line.find("# step:");
    if (at == std::string::npos) continue;
    std::string step = words(line.substr(at + 7));  // "2. s v = (s v₁, s v₂, s v₃) = (1/2, 0, 1/2)"
    const std::string number = step.substr(0, step.find(' '));
    const std::string formula = step.substr(number.size() + 1, step.rfind(" = ") - number.size() - 1);
    INFO(step);
    CHECK(printed.find(formula) != std::string::npos);
    CHECK(printed.find(number) != std::string::npos);
    ++steps;
  }
  CHECK(steps > 30);
  // the comments are prose, and a long line of the lecture's is all there
  CHECK(printed.find("Every step prints as the document has it.") != std::string::npos);
}

namespace {

// 200 pictures from a seeded generator (std::mt19937's numbers are the same everywhere; the
// mapping to ranges is this file's): rotations with and without a point, poses (a translation
// after a rotation, some with their screw), chains of 2 to 6 DH links, a quarter of them seen
// from another direction, the first quarter with exact labels and the rest with decimals (:mode
// approx: an exact degree's sines cost time). Returns the script that draws them into corpus-N.svg.
std::string random_pictures(int count, const std::string& dir) {
  std::mt19937 rng(22);
  auto pick = [&](int lo, int hi) { return lo + static_cast<int>(rng() % static_cast<unsigned>(hi - lo + 1)); };
  auto vec = [&](int r) {
    int a = pick(-r, r), b = pick(-r, r), c = pick(-r, r);
    if (a == 0 && b == 0 && c == 0) c = 1;
    std::ostringstream v;
    v << '[' << a << ", " << b << ", " << c << ']';
    return v.str();
  };
  auto degrees = [&] {
    int d = pick(-179, 180);
    return std::to_string(d == 0 ? 45 : d) + "°";
  };
  std::string script;
  for (int n = 0; n < count; ++n) {
    std::string args;
    switch (n % 3) {
      case 0: args = "rot(" + vec(3) + ", " + degrees() + ")" + (pick(0, 1) ? ", " + vec(2) : ""); break;
      case 1:
        args = "trans(" + vec(3) + ") * rot(" + vec(2) + ", " + degrees() + ")" + (pick(0, 1) ? ", " + vec(3) : "") +
               (pick(0, 3) == 0 ? ", \"screw\"" : "");
        break;
      default: {
        int links = pick(2, 6);
        for (int k = 0; k < links; ++k) {
          const char* alpha[] = {"0", "90°", "-90°"};
          args += (k ? ", " : "") + std::string("dh(") + degrees() + ", " + std::to_string(pick(0, 5)) + "/10, " +
                  std::to_string(pick(-5, 5)) + "/10, " + alpha[pick(0, 2)] + ")";
        }
      }
    }
    if (pick(0, 3) == 0)
      args += ", \"azimuth=" + std::to_string(pick(-180, 180)) + "\", \"elevation=" + std::to_string(pick(-60, 60)) +
              "\"";
    // exact labels (1/√2, cos(37π/180) …) for the first quarter; then decimals, which are quicker
    if (n == count / 4) script += ":mode approx\n";
    script += "draw(" + args + ", \"" + dir + "/corpus-" + std::to_string(n) + ".svg\")\n";
  }
  return script;
}

// The check run in the page, on each picture: every <text>'s getBBox() — as Chromium lays the
// text out, not as quatcalc reckons it — against every other, against the page's edges, against
// each stroke's centre line (lines, arcs, arrow heads; leader lines and the sphere's outline and
// equator, guides a label may lie over, apart) and each dot. It writes what it found into
// <pre id="result">.
const char* const k_overlap_check = R"(
function meets(a, b, box) {  // Liang–Barsky: does the segment ab meet the box?
  let t0 = 0, t1 = 1; const dx = b[0] - a[0], dy = b[1] - a[1];
  const p = [-dx, dx, -dy, dy], q = [a[0] - box.x, box.x + box.width - a[0], a[1] - box.y, box.y + box.height - a[1]];
  for (let k = 0; k < 4; ++k) {
    if (p[k] === 0) { if (q[k] < 0) return false; continue; }
    const t = q[k] / p[k];
    if (p[k] < 0) t0 = Math.max(t0, t); else t1 = Math.min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}
function apart(a, b) {
  return a.x + a.width <= b.x || b.x + b.width <= a.x || a.y + a.height <= b.y || b.y + b.height <= a.y;
}
const problems = []; let pictures = 0, labels = 0;
for (const div of document.querySelectorAll('div[data-name]')) {
  const name = div.dataset.name, svg = div.querySelector('svg');
  ++pictures;
  const W = svg.viewBox.baseVal.width, H = svg.viewBox.baseVal.height;
  const texts = [...svg.querySelectorAll('text')].map(t => ({text: t.textContent, box: t.getBBox()}));
  labels += texts.length;
  const segments = [];
  for (const e of svg.querySelectorAll('line, polyline, polygon')) {
    if (e.classList.contains('leader') || e.closest('g.sphere')) continue;
    let pts = e.tagName === 'line'
        ? [[+e.getAttribute('x1'), +e.getAttribute('y1')], [+e.getAttribute('x2'), +e.getAttribute('y2')]]
        : e.getAttribute('points').trim().split(/\s+/).map(p => p.split(',').map(Number));
    if (e.tagName === 'polygon') pts.push(pts[0]);
    for (let k = 1; k < pts.length; ++k) segments.push([pts[k - 1], pts[k]]);
  }
  const dots = [...svg.querySelectorAll('circle')].filter(c => !c.closest('g.sphere')).map(
      c => ({x: +c.getAttribute('cx'), y: +c.getAttribute('cy'), r: +c.getAttribute('r'),
             filled: c.getAttribute('fill') !== 'none'}));
  texts.forEach((t, i) => {
    const b = t.box;
    if (b.x < 0 || b.y < 0 || b.x + b.width > W || b.y + b.height > H)
      problems.push(name + ': "' + t.text + '" leaves the page');
    for (let j = i + 1; j < texts.length; ++j)
      if (!apart(b, texts[j].box)) problems.push(name + ': "' + t.text + '" lies on "' + texts[j].text + '"');
    for (const s of segments)
      if (meets(s[0], s[1], b)) {
        problems.push(name + ': a stroke ' + JSON.stringify(s) + ' crosses "' + t.text + '"');
        break;
      }
    for (const d of dots) {
      const dx = Math.max(b.x - d.x, 0, d.x - b.x - b.width), dy = Math.max(b.y - d.y, 0, d.y - b.y - b.height);
      const near = Math.hypot(dx, dy);
      const x0 = b.x - d.x, x1 = b.x + b.width - d.x, y0 = b.y - d.y, y1 = b.y + b.height - d.y;
      const far = Math.max(Math.hypot(x0, y0), Math.hypot(x1, y0), Math.hypot(x0, y1), Math.hypot(x1, y1));
      if (near < d.r && (d.filled || far > d.r)) problems.push(name + ': a dot or circle meets "' + t.text + '"');
    }
  });
}
document.getElementById('result').textContent =
    'pictures ' + pictures + ' labels ' + labels + '\n' + problems.join('\n') + '\nend';
)";

}  // namespace

TEST_CASE("labels in Chromium: none on another, none crossed by a stroke or a dot, none off the page — every "
          "committed picture and 200 random rotations, poses and chains",
          "[browser]") {
  std::string dir = work("corpus");
  std::filesystem::create_directories(dir);
  const int count = 200;
  {
    std::ofstream script(dir + "/corpus.qc");
    script << random_pictures(count, dir);
  }
  qc::test::Completed run =
      qc::test::run_process(qc::test::quatcalc_path(), {dir + "/corpus.qc"}, {}, {"NO_COLOR=1"}, 120);
  INFO(run.err);
  REQUIRE(run.status == 0);
  std::vector<std::pair<std::string, std::string>> pictures;  // name, file
  for (const auto& entry : std::filesystem::directory_iterator(qc::test::source_dir() + "/examples/pictures"))
    if (entry.path().extension() == ".svg")
      pictures.emplace_back(entry.path().filename().string(), entry.path().string());
  std::sort(pictures.begin(), pictures.end());
  const std::size_t committed = pictures.size();
  REQUIRE(committed >= 6);
  for (int n = 0; n < count; ++n) {
    std::string name = "corpus-" + std::to_string(n) + ".svg";
    pictures.emplace_back(name, dir + "/" + name);
  }
  std::string page = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"/></head><body>\n";
  for (const auto& [name, file] : pictures) {
    std::string svg = file_text(file);
    REQUIRE(svg.starts_with("<?xml"));
    svg.erase(0, svg.find('\n') + 1);
    page += "<div data-name=\"" + name + "\">\n" + svg + "</div>\n";
  }
  page += "<pre id=\"result\">not run</pre>\n<script>" + std::string(k_overlap_check) + "</script>\n</body></html>\n";
  std::string html = dir + "/labels.html";
  {
    std::ofstream out(html, std::ios::binary);
    out << page;
  }
  auto args = chromium_flags(html);
  args.push_back("--dump-dom");
  args.push_back("file://" + html);
  qc::test::Completed dom = qc::test::run_process(QUATCALC_CHROMIUM, args, {}, {}, 60);
  REQUIRE(dom.status == 0);
  std::size_t at = dom.out.find("<pre id=\"result\">");
  REQUIRE(at != std::string::npos);
  std::string result = dom.out.substr(at + 17, dom.out.find("</pre>", at) - at - 17);
  INFO(result);
  REQUIRE(result.starts_with("pictures " + std::to_string(committed + count) + " labels "));
  CHECK(std::stoi(result.substr(result.find(" labels ") + 8)) > 5 * count);  // the texts were there to check
  CHECK(result.substr(result.find('\n')) == "\n\nend");                      // and no problem found
}
