// What draw asks for and what the painter writes, through the interpreter: the kinds of figure
// and the errors, the labels and <desc> in the session's notation, the same bytes each time; the
// MathML printer; the transcript and the :export page; --format json's "svg" field and :draw in
// the REPL (the real binary).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>

#include <unistd.h>

#include "../eval/capture.hpp"
#include "lang/eval/picture.hpp"
#include "print/mathml.hpp"
#include "subprocess.hpp"

using qc::test::eval_in;

namespace {

std::string work(const std::string& name) {
  std::filesystem::create_directories(QUATCALC_PICTURES_DIR);
  return std::string(QUATCALC_PICTURES_DIR) + "/" + name;
}

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct Drawing {
  qc::lang::Session session;
  std::vector<std::string> values, errors;
  Drawing() { session.painter = &qc::print::painter(); }
  std::string run(const std::string& program) {
    values = eval_in(session, program, &errors);
    return session.pictures.empty() ? std::string() : session.pictures.back().svg;
  }
};

std::string between(const std::string& s, const std::string& open, const std::string& close) {
  auto a = s.find(open);
  if (a == std::string::npos) return {};
  a += open.size();
  return s.substr(a, s.find(close, a) - a);
}

}  // namespace

TEST_CASE("draw: the value decides the figure, strings are the file and the view", "[draw][pictures]") {
  // the values live in this session (a number keeps its session's context)
  qc::lang::Session s;
  using qc::lang::Figure;
  using qc::lang::Text;
  using qc::lang::Value;
  auto of = [&](std::vector<std::string> exprs) {
    std::vector<Value> args;
    for (const auto& e : exprs) {
      if (e.front() == '"') {
        args.push_back(Text{e.substr(1, e.size() - 2)});
        continue;
      }
      qc::test::Capture c(s);
      qc::lang::run(s, std::make_shared<const qc::diag::Source>("t", "__v = " + e), c);
      args.push_back(s.variables.at("__v"));
    }
    return qc::lang::figure_of(args);
  };
  CHECK(of({"rot([0, 0, 1], π/2)"}).kind == Figure::Kind::rotation);
  CHECK(of({"rot([0, 0, 1], π/2)", "[1, 0, 0]"}).kind == Figure::Kind::rotation);
  CHECK(of({"trans([1, 2, 3])"}).kind == Figure::Kind::pose);
  CHECK(of({"trans([1, 2, 3])", "[1, 0, 0]"}).kind == Figure::Kind::pose);
  Figure chain = of({"dh(0, 1, 0, 0)", "dh(π/2, 0, 1, 0)", "i", "\"arm.svg\"", "\"azimuth=45°\"", "\"elevation=-10\""});
  CHECK(chain.kind == Figure::Kind::chain);
  CHECK(chain.values.size() == 3);
  CHECK(chain.path == "arm.svg");
  CHECK(chain.azimuth == 45);
  CHECK(chain.elevation == -10);
  CHECK(of({"i"}).path.empty());  // paint names it draw-N.svg
  CHECK_THROWS_WITH(of({"[1, 2, 3]"}), Catch::Contains("draw takes a quaternion or a dual quaternion"));
  CHECK_THROWS_WITH(of({"i", "\"picture.png\""}), Catch::Contains("neither a file name ending in .svg"));
  CHECK_THROWS_WITH(of({"i", "\"azimuth=east\""}), Catch::Contains("azimuth takes an angle in degrees"));
}

TEST_CASE("draw through the language: errors at the call, the path printed, the file written", "[draw][pictures]") {
  Drawing d;
  std::string file = work("quarter.svg");
  std::string svg = d.run("draw(rot([0, 0, 1], π/2), \"" + file + "\")");
  REQUIRE(d.errors.empty());
  CHECK(d.values == std::vector<std::string>{"\"" + file + "\""});
  CHECK(read(file) == svg);
  d.run("draw(0*i)\ndraw(i, \"/nonexistent-dir/x.svg\")\ndrawpath(1, i, 100)\ndraw((0, 0, 0, [1, 2, 3]))");
  REQUIRE(d.errors.size() == 4);
  CHECK(d.errors[0] == "1:1: error: draw: the zero quaternion is no rotation");
  CHECK(d.errors[1] == "2:1: error: cannot write '/nonexistent-dir/x.svg': No such file or directory");
  CHECK(d.errors[2] == "3:1: error: drawpath: the number of steps must be a whole number from 1 to 64");
  CHECK(d.errors[3] == "4:1: error: draw: a dual quaternion with zero real part is no pose");
  // without a painter (a session no CLI set up) drawing is an error, not a crash
  qc::lang::Session bare;
  std::vector<std::string> errors;
  eval_in(bare, "draw(i)", &errors);
  CHECK(errors == std::vector<std::string>{"1:1: error: pictures cannot be drawn here"});
}

TEST_CASE("the rotation's title and desc hold its values in the document's notation", "[draw][pictures]") {
  Drawing d;
  std::string svg = d.run("q = rot([1/√2, 0, 1/√2], π/2); draw(q, [1, 0, 0], \"" + work("e1.svg") + "\")");
  REQUIRE(d.errors.empty());
  CHECK(between(svg, "<title>", "</title>") == "The rotation q = (1/√2, (1/2, 0, 1/2))");
  std::string desc = between(svg, "<desc>", "</desc>");
  CHECK(desc.find("turns by θ = π/2 about the axis v̂ = (1/√2, 0, 1/√2)") != std::string::npos);
  CHECK(desc.find("R_q(x) = q x q⁻¹ = (1/2, 1/√2, 1/2)") != std::string::npos);
  CHECK(desc.find("x red, y green, z blue") != std::string::npos);
  CHECK(svg.find(">θ = π/2</text>") != std::string::npos);
  // R_q(x), the q a subscript, as the lecture writes it; the labels are placed in one group, last
  CHECK(svg.find(">R<tspan font-size=\"10.5\" dy=\"3.5\">q</tspan>"
                 "<tspan dy=\"-3.5\">(x) = (1/2, 1/√2, 1/2)</tspan></text>") != std::string::npos);
  CHECK(svg.find("<g class=\"labels\">") > svg.find("<g class=\"point\">"));
  // the same input gives the same bytes
  Drawing again;
  CHECK(again.run("q = rot([1/√2, 0, 1/√2], π/2); draw(q, [1, 0, 0], \"" + work("e1.svg") + "\")") == svg);
  // the session's notation and angles, in unicode whatever the output format
  Drawing sum;
  sum.session.settings.notation = qc::lang::Notation::sum;
  sum.session.settings.degrees = true;
  sum.session.settings.format = qc::lang::OutputFormat::ascii;
  std::string s2 = sum.run("draw(rot([1/√2, 0, 1/√2], π/2), \"" + work("e1-sum.svg") + "\")");
  CHECK(between(s2, "<title>", "</title>") == "The rotation q = 1/√2 + 1/2 i + 1/2 k");
  CHECK(s2.find(">θ = 90°</text>") != std::string::npos);
}

TEST_CASE("poses, chains and paths say what they draw", "[draw][pictures]") {
  Drawing d;
  std::string pose = d.run("draw(trans([0, 2, 4]), [3, 1, 0], \"" + work("e2.svg") + "\")");
  REQUIRE(d.errors.empty());
  CHECK(between(pose, "<title>", "</title>") == "The pose q̌ = (1, 0, 0, (0, 1, 2))");
  CHECK(pose.find(">T = (0, 2, 4)</text>") != std::string::npos);
  CHECK(pose.find(">q̌</text>") != std::string::npos);
  CHECK(pose.find(">F(x) = (3, 3, 4)</text>") != std::string::npos);
  CHECK(pose.find("x̌ = (1, 0, 0, (3, 1, 0)), goes to F(x̌) = q̌ x̌ q̌̄ = (1, 0, 0, (3, 3, 4))") != std::string::npos);
  CHECK(pose.find("screw") == std::string::npos);  // only when asked
  std::string screwed = d.run("draw(trans([0, 2, 4]), \"screw\", \"" + work("e2-screw.svg") + "\")");
  CHECK(screwed.find(">screw: θ = 0, d = 2√5</text>") != std::string::npos);
  std::string chain = d.run("draw(dh(0, 1, 0, 0), dh(π/2, 0, 1, 0), \"" + work("two.svg") + "\")");
  CHECK(between(chain, "<title>", "</title>") == "A chain of 2 links, its end at (0, 1, 1)");
  std::string strip = d.run("drawpath(1, rot([0, 0, 1], π/2), 2, \"" + work("strip.svg") + "\")");
  CHECK(strip.find("width=\"450\" height=\"230\"") != std::string::npos);
  CHECK(strip.find(">t = 1/2</text>") != std::string::npos);
  CHECK(strip.find(">θ = π/4</text>") != std::string::npos);  // half of π/2
  CHECK(strip.find(">v̂ = (0, 0, 1)</text>") != std::string::npos);
  CHECK(strip.find(">y′</text>") != std::string::npos);
  CHECK(between(strip, "<title>", "</title>").ends_with("turning by θ = π/2 about v̂ = (0, 0, 1)"));
  std::string anim = d.run("drawpath(1, rot([0, 0, 1], π/2), 3, \"animate\", \"" + work("anim.svg") + "\")");
  CHECK(anim.find("<animate attributeName=\"x2\"") != std::string::npos);
  CHECK(anim.find("<script") == std::string::npos);
  // 4 key frames: each animated attribute has 4 values
  std::string values = between(anim, "attributeName=\"x2\" values=\"", "\"");
  CHECK(std::count(values.begin(), values.end(), ';') == 3);
  std::string screw = d.run("drawpath(1, rot([0, 0, 1], π/2) * trans([1, 0, 0]), \"" + work("sclerp.svg") + "\")");
  CHECK(between(screw, "<title>", "</title>").starts_with("The frames of sclerp(q0, q1, t)"));
}

TEST_CASE("MathML: fractions, roots, π, the pair and sum notations, the 0 of a dual quaternion", "[draw][mathml]") {
  qc::lang::Session s;
  auto math = [&](const std::string& e, qc::print::Notation n = qc::print::Notation::pair) {
    qc::test::Capture c(s);
    qc::lang::run(s, std::make_shared<const qc::diag::Source>("t", "__v = " + e), c);
    qc::print::Style style;
    style.notation = n;
    std::string m = qc::print::format_mathml(s.variables.at("__v"), style);
    return between(m, ">", "</math>");
  };
  CHECK(math("1/√2") == "<mfrac><mn>1</mn><msqrt><mn>2</mn></msqrt></mfrac>");
  CHECK(math("3π/4") == "<mfrac><mrow><mn>3</mn><mo>\u2062</mo><mi>π</mi></mrow><mn>4</mn></mfrac>");
  CHECK(math("-2") == "<mrow><mo>−</mo><mn>2</mn></mrow>");
  CHECK(math("[1, 0, 2]") == "<mrow><mo>(</mo><mn>1</mn><mo>,</mo><mn>0</mn><mo>,</mo><mn>2</mn><mo>)</mo></mrow>");
  CHECK(math("trans([0, 2, 4])") ==
        "<mrow><mo>(</mo><mn>1</mn><mo>,</mo><mn>0</mn><mo>,</mo><mn>0</mn><mo>,</mo><mrow><mo>(</mo><mn>0</mn>"
        "<mo>,</mo><mn>1</mn><mo>,</mo><mn>2</mn><mo>)</mo></mrow><mo>)</mo></mrow>");
  CHECK(math("1 + 2j - k", qc::print::Notation::sum) ==
        "<mrow><mn>1</mn><mo>+</mo><mrow><mn>2</mn><mo>\u2062</mo><mi>j</mi></mrow><mo>−</mo><mi>k</mi></mrow>");
  CHECK(math("cos(1)").find("<mo>≈</mo><mn>0.54030230586814</mn>") != std::string::npos);
}

TEST_CASE("the transcript: each statement's input, values in the notation of their time, errors, pictures",
          "[draw][export]") {
  Drawing d;
  std::string page = work("session.html");
  d.run("q = rot([0, 0, 1], π/2)\nq\n:notation sum\nq\ninv(0*i)\ndraw(q, \"" + work("t.svg") + "\")\n:export " + page);
  REQUIRE(d.errors.size() == 1);
  const auto& t = d.session.transcript;
  REQUIRE(t.size() == 6);  // the :export statement is no part of it
  CHECK(t[0].input == "q = rot([0, 0, 1], π/2)");
  CHECK(t[0].items.empty());
  REQUIRE(t[1].items.size() == 1);
  CHECK(t[1].items[0].settings.notation == qc::lang::Notation::pair);
  CHECK(t[3].items[0].settings.notation == qc::lang::Notation::sum);
  CHECK(t[4].items[0].kind == qc::lang::TranscriptItem::Kind::error);
  CHECK(t[4].items[0].text == "test:5:1: error: the zero quaternion has no inverse");
  CHECK(t[5].items[0].kind == qc::lang::TranscriptItem::Kind::picture);
  std::string html = read(page);
  CHECK(html.find("alttext=\"(1/√2, (0, 0, 1/√2))\"") != std::string::npos);
  CHECK(html.find("alttext=\"1/√2 + 1/√2 k\"") != std::string::npos);
  // each entry numbered; the error with its source, line and column, as the terminal shows it
  CHECK(html.find("<section class=\"entry\" id=\"entry-5\">\n<pre class=\"input\"><span class=\"number\">[5]</span> "
                  "inv(0*i)</pre>\n<pre class=\"error\">test:5:1: error: the zero quaternion has no inverse</pre>") !=
        std::string::npos);
  CHECK(html.find("<svg xmlns=\"http://www.w3.org/2000/svg\"") != std::string::npos);
  CHECK(html.find("<?xml") == std::string::npos);  // the picture inline, without its declaration
  CHECK(html.find("<script") == std::string::npos);
  d.run(":export page.txt");
  CHECK(d.errors == std::vector<std::string>{"1:9: error: the page's file name must end in .html"});
}

TEST_CASE("the page keeps the lesson: headings, comments as prose, worked steps, counts, numbered entries",
          "[draw][export]") {
  Drawing d;
  std::string page = work("lesson-page.html");
  qc::test::Capture c(d.session);
  qc::lang::run(d.session,
                std::make_shared<const qc::diag::Source>(
                    "lesson.qc", "## Rotating a point\n# The axis and the angle\n# of the rotation.\n"
                                 "v = [1, 0, 0]   # the x axis\n:steps on\nnorm(3i + 4j)     # expect: 5\n"
                                 "# step:   9. ‖q‖ = √(a² + ⟨v, v⟩) = 5\n:cost on\ni * j\ninv(0*i)\n# the end\n"
                                 ":export " +
                                     page),
                c);
  CHECK(c.texts == "wrote " + page + " (6 statements)\n");
  std::string html = read(page);
  // the first heading is the title, and not repeated under it
  CHECK(between(html, "<title>", "</title>") == "Rotating a point");
  CHECK(between(html, "<h1>", "</h1>") == "Rotating a point");
  CHECK(html.find("<h2>") == std::string::npos);
  // the comment lines of a paragraph joined; the runner's notes (expect, step) left out
  CHECK(html.find("<p class=\"prose\">The axis and the angle of the rotation.</p>\n<section class=\"entry\" "
                  "id=\"entry-1\">\n<pre class=\"input\"><span class=\"number\">[1]</span> v = [1, 0, 0]</pre>\n"
                  "<p class=\"remark\">the x axis</p>") != std::string::npos);
  CHECK(html.find("expect") == std::string::npos);
  CHECK(html.find("<p class=\"prose\">the end</p>\n</body>") != std::string::npos);
  // ‖3i + 4j‖² = 9 + 16 = 25, ‖3i + 4j‖ = 5: the last two of its seven steps, named by the
  // user's expression, numbered, then the value
  CHECK(html.find("<li><span class=\"number\">6.</span> <span class=\"formula\">‖(3i + 4j)‖²</span> = "
                  "<math xmlns=\"http://www.w3.org/1998/Math/MathML\" display=\"block\" alttext=\"25\"><mn>25</mn>"
                  "</math></li>\n<li><span class=\"number\">7.</span> "
                  "<span class=\"formula\">‖(3i + 4j)‖ = √(a² + ⟨v, v⟩)"
                  "</span> = <math xmlns=\"http://www.w3.org/1998/Math/MathML\" display=\"block\" alttext=\"5\">"
                  "<mn>5</mn></math></li>\n</ol>\n<div class=\"result\"><math xmlns=\"http://www.w3.org/1998/Math/"
                  "MathML\" display=\"block\" alttext=\"5\"><mn>5</mn></math></div>") != std::string::npos);
  // i j = k, then its count after the value: a product of quaternions is 16 mul, 12 add
  CHECK(html.find("<span class=\"formula\">i j (multiplication table)</span>") != std::string::npos);
  CHECK(html.find("alttext=\"(0, (0, 0, 1))\"><mrow><mo>(</mo><mn>0</mn><mo>,</mo><mrow><mo>(</mo><mn>0</mn><mo>,"
                  "</mo><mn>0</mn><mo>,</mo><mn>1</mn><mo>)</mo></mrow><mo>)</mo></mrow></math></div>\n"
                  "<p class=\"cost\">"
                  "cost: 16 mul, 12 add</p>\n</section>") != std::string::npos);
  CHECK(html.find("<pre class=\"error\">lesson.qc:10:1: error: the zero quaternion has no inverse</pre>") !=
        std::string::npos);
  // math fonts by name, then the generic family; an entry kept with its result in print
  CHECK(html.find("math, .formula { font-family: \"STIX Two Math\", \"Latin Modern Math\"") != std::string::npos);
  CHECK(html.find(", math; }") != std::string::npos);
  CHECK(html.find("section.entry { break-inside: avoid;") != std::string::npos);
}

TEST_CASE(":export FILE \"TITLE\": the title asked for, one statement is \"1 statement\"", "[draw][export]") {
  Drawing d;
  std::string page = work("titled.html");
  qc::test::Capture c(d.session);
  qc::lang::run(d.session,
                std::make_shared<const qc::diag::Source>("t", "# Opening words\n1 + 1\n:export " + page +
                                                                  " \"Quaternions,  week 3\""),
                c);
  CHECK(c.texts == "wrote " + page + " (1 statement)\n");
  std::string html = read(page);
  CHECK(between(html, "<title>", "</title>") == "Quaternions, week 3");  // the words joined by one space
  CHECK(html.find("<p class=\"prose\">Opening words</p>") != std::string::npos);
  // without a title or a heading, the comment the session opens with
  d.run(":export " + page);
  CHECK(between(read(page), "<title>", "</title>") == "Opening words");
  qc::lang::Session plain;
  plain.painter = &qc::print::painter();
  eval_in(plain, "1\n:export " + page);
  CHECK(between(read(page), "<title>", "</title>") == "quatcalc session");
}

TEST_CASE("a long formula on the page: inline pieces the line breaks between, never inside a fraction",
          "[draw][export][mathml]") {
  qc::lang::Session s;
  qc::test::Capture c(s);
  qc::lang::run(s, std::make_shared<const qc::diag::Source>("t", "sym a b\n__v = (a + b, [a - b, 1/(a + b), a * b])"),
                c);
  qc::print::Style style;
  std::vector<std::string> pieces = qc::print::format_mathml_lines(s.variables.at("__v"), style);
  const std::string open = "<math xmlns=\"http://www.w3.org/1998/Math/MathML\" display=\"inline\">";
  // cut before the + of a + b, after each comma; the rows open at a cut are closed and opened again
  REQUIRE(pieces.size() == 6);
  CHECK(pieces[0] == open + "<mrow><mo>(</mo><mrow><mi>a</mi></mrow></mrow></math>");
  CHECK(pieces[1] ==
        open + "<mrow><mrow><mo form=\"infix\">+</mo><mi>b</mi></mrow><mo form=\"infix\">,</mo></mrow></math>");
  CHECK(pieces[2] == open + "<mrow><mrow><mo>(</mo><mrow><mi>a</mi></mrow></mrow></mrow></math>");
  CHECK(pieces[3] == open + "<mrow><mrow><mrow><mo form=\"infix\">−</mo><mi>b</mi></mrow><mo form=\"infix\">,</mo>"
                            "</mrow></mrow></math>");
  // 1/(a + b) whole: no cut inside the fraction
  CHECK(pieces[4] == open + "<mrow><mrow><mfrac><mn>1</mn><mrow><mi>a</mi><mo>+</mo><mi>b</mi></mrow></mfrac>"
                            "<mo form=\"infix\">,</mo></mrow></mrow></math>");
  CHECK(pieces[5] == open + "<mrow><mrow><mrow><mi>a</mi><mo>\u2062</mo><mi>b</mi></mrow><mo>)</mo></mrow><mo>)</mo>"
                            "</mrow></math>");
}

TEST_CASE("JSON output (--format json): a statement that draws carries its file and its SVG", "[draw][cli]") {
  std::string file = work("json.svg");
  auto run = qc::test::run_process(qc::test::quatcalc_path(), {"--format", "json", "-e", "draw(i, \"" + file + "\")"});
  REQUIRE(run.status == 0);
  CHECK(run.out.starts_with("{\"type\": \"string\", \"text\": \"\\\"" + file + "\\\"\""));
  CHECK(run.out.find(", \"path\": \"" + file + "\", \"svg\": \"<?xml version=\\\"1.0\\\"") != std::string::npos);
  CHECK(run.out.find("</svg>\\n\"}\n") != std::string::npos);
  // a statement that draws nothing has no such field
  auto plain = qc::test::run_process(qc::test::quatcalc_path(), {"--format", "json", "-e", "i"});
  CHECK(plain.out.find("\"svg\"") == std::string::npos);
}

TEST_CASE(":draw FILE EXPR in the REPL: the expression's picture, its path printed", "[draw][repl]") {
  std::string file = work("repl.svg");
  std::filesystem::remove(file);
  auto run = qc::test::run_process(qc::test::quatcalc_path(), {"--interactive", "--no-history"},
                                   "q = rot([0, 0, 1], π/2)\n:draw " + file + " q * trans([1, 0, 0])\n:draw " + file +
                                       "\n:draw x.svg 1 +\n");
  CHECK(run.out.find("\"" + file + "\"") != std::string::npos);
  // (q, 0)(1, ε(0, u)) = (q, ε q(0, u)), q(0, u) = (−⟨v, u⟩, a u + v × u) = (0, (1/(2√2), 1/(2√2), 0))
  CHECK(read(file).find("<title>The pose q̌ = (1/√2, (0, 0, 1/√2), 0, (1/(2√2), 1/(2√2), 0))</title>") !=
        std::string::npos);
  CHECK(run.err.find("error: usage: :draw [force] [FILE.svg] EXPR, ...") != std::string::npos);
  CHECK(run.err.find("error: :draw wants expressions separated by commas: '1 +': expected an expression after '+'") !=
        std::string::npos);
}

namespace {

// quatcalc run in its own folder (where a picture without a file name goes), with PATH as given.
qc::test::Completed in_folder(const std::string& dir, const std::vector<std::string>& args, const std::string& input,
                              const std::string& path) {
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::string command = "cd '" + dir + "' && exec '" + qc::test::quatcalc_path() + "'";
  for (const std::string& a : args) command += " '" + a + "'";
  return qc::test::run_process("/bin/sh", {"-c", command}, input, {"NO_COLOR=1", "PATH=" + path});
}

// Waits (10 s at most) for the fake viewer to have written its argument.
std::string opened(const std::string& log) {
  for (int k = 0; k < 200 && !std::filesystem::exists(log); ++k) usleep(50000);
  return read(log);
}

// A folder holding a fake xdg-open that appends its argument to `log`.
std::string fake_viewer(const std::string& dir, const std::string& log) {
  std::filesystem::create_directories(dir);
  std::string program = dir + "/xdg-open";
  {
    std::ofstream out(program);
    out << "#!/bin/sh\necho \"$1\" >> '" << log << "'\n";
  }
  std::filesystem::permissions(program, std::filesystem::perms::owner_all);
  return dir;
}

}  // namespace

TEST_CASE(":draw takes what draw takes, without a file, draw-N.svg of the statement's number, replaced with a "
          "warning",
          "[draw][repl]") {
  std::string dir = work("default-names");
  auto run = in_folder(dir, {"--interactive", "--no-history"},
                       "q = rot([1/√2, 0, 1/√2], π/2)\n:draw e1.svg q, [1, 0, 0], \"azimuth=60\"\n:draw q, [1, 0, 0]\n"
                       "draw(trans([0, 2, 4]))\n",
                       "/nonexistent");
  INFO(run.err);
  CHECK(run.status == 0);
  // Example 1 drawn by :draw with its point: R_q(x) is labelled
  CHECK(read(dir + "/e1.svg").find(">(x) = (1/2, 1/√2, 1/2)</tspan></text>") != std::string::npos);
  CHECK(run.out.find("\"draw-3.svg\"") != std::string::npos);  // the third statement
  CHECK(read(dir + "/draw-3.svg").find("<title>The rotation q = (1/√2, (1/2, 0, 1/2))</title>") != std::string::npos);
  CHECK(read(dir + "/draw-4.svg").find("<title>The pose q̌") != std::string::npos);
  CHECK(run.err.find("replacing") == std::string::npos);
  // a second session in the same folder: its statement 1 would replace draw-1.svg, and says so; a
  // second picture of one statement is draw-N-2.svg
  {
    std::ofstream(dir + "/draw-1.svg") << "an older picture";
  }
  std::string command = "cd '" + dir + "' && exec '" + qc::test::quatcalc_path() + "' -e 'draw(i); draw(j) == draw(k)'";
  auto again = qc::test::run_process("/bin/sh", {"-c", command}, {}, {"NO_COLOR=1"});
  CHECK(again.out == "\"draw-1.svg\"\nfalse\n");  // the statement draws draw-2.svg and draw-2-2.svg
  CHECK(again.err.find("-e:1:1: warning: draw: replacing the file draw-1.svg that was there before") !=
        std::string::npos);
  CHECK(read(dir + "/draw-1.svg").find("<svg") != std::string::npos);
  CHECK(read(dir + "/draw-2-2.svg").find("<title>The rotation q = (0, (0, 0, 1))</title>") != std::string::npos);
}

TEST_CASE(":show and --open hand the picture to xdg-open where it is on PATH, else :show prints its file",
          "[draw][repl]") {
  std::string dir = work("viewer"), log = work("viewer.log");
  std::filesystem::remove(log);
  std::string bin = fake_viewer(work("viewer-bin"), log);
  auto none = in_folder(dir, {"--interactive", "--no-history"}, ":show\ndraw(i, \"a.svg\")\n:show\n", "/nonexistent");
  CHECK(none.err.find("error: no picture drawn yet") != std::string::npos);
  CHECK(none.out.find("a.svg (no viewer here: xdg-open is not installed)") != std::string::npos);
  auto shown = in_folder(dir, {"--interactive", "--no-history"}, "draw(i, \"b.svg\")\n:show\n", bin);
  CHECK(shown.out.find("opened b.svg") != std::string::npos);
  CHECK(opened(log) == "b.svg\n");
  std::filesystem::remove(log);
  auto open = in_folder(dir, {"--open", "-e", "draw(j, \"c.svg\")"}, {}, bin);
  CHECK(open.status == 0);
  CHECK(open.out == "\"c.svg\"\n");
  CHECK(opened(log) == "c.svg\n");
}

TEST_CASE("the transcript keeps the newest statements within its byte and count limits", "[export][limits]") {
  using qc::lang::Transcript;
  using qc::lang::TranscriptItem;
  const std::string svg(std::size_t{4} << 20, 'x');  // 4 MiB a picture
  auto picture = [&] { return TranscriptItem{TranscriptItem::Kind::picture, std::nullopt, svg, "p.svg", {}, {}}; };
  SECTION("bytes: 32 MiB hold 7 statements of a 4 MiB picture (and its input, path); 8 do not") {
    Drawing d;
    Transcript& t = d.session.transcript;
    for (int i = 0; i < 20; ++i) {
      t.start("draw " + std::to_string(i));
      t.add(picture());
    }
    CHECK(t.bytes() <= Transcript::max_bytes);
    CHECK(t.size() == 7);
    CHECK(t.dropped_entries() == 13);
    CHECK(t[0].input == "draw 13");
    std::string page = qc::print::painter().page(d.session, "");
    CHECK(page.find("<p>(The session's first 13 statements are not on this page: it keeps the last 10000 "
                    "statements and 32 MiB of them.)</p>") != std::string::npos);
  }
  SECTION("one statement that alone holds more keeps its newest items") {
    Transcript t;
    t.start("many");
    for (int i = 0; i < 10; ++i) t.add(picture());
    CHECK(t.size() == 1);
    CHECK(t[0].items.size() == 7);
    CHECK(t.dropped_items() == 3);
  }
  SECTION("count: the last 10000 statements") {
    Transcript t;
    for (int i = 0; i <= 10000; ++i) t.start(std::to_string(i));
    CHECK(t.size() == 10000);
    CHECK(t.dropped_entries() == 1);
    CHECK(t[0].input == "1");
  }
}
