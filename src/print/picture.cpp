// From values to pictures: the exact values are the labels and the description, their nearest
// doubles the geometry (a picture needs no more than a pixel's accuracy).
#include "print/picture.hpp"

#include <algorithm>
#include <cmath>

#include "algebra/rotation.hpp"
#include "diag/source.hpp"
#include "draw/figures.hpp"
#include "draw/svg.hpp"
#include "lang/eval/session.hpp"
#include "print/mathml.hpp"
#include "print/steps.hpp"
#include "print/value.hpp"

namespace qc::print {

namespace {

using lang::DualQuaternion;
using lang::Figure;
using lang::Quaternion;
using lang::Value;
using lang::Vector3;
using number::Number;
using number::NumberError;

double finite(const Number& x) {
  double d = x.to_double();
  if (!std::isfinite(d)) throw NumberError("draw: a value is too large to draw");
  return d;
}
draw::P3 p3(const Vector3& v) { return {finite(v(0)), finite(v(1)), finite(v(2))}; }
draw::Q4 q4(const Quaternion& q) {
  auto c = q.components();
  draw::Q4 r{finite(c[0]), finite(c[1]), finite(c[2]), finite(c[3])};
  double n = std::sqrt(r.w * r.w + r.x * r.x + r.y * r.y + r.z * r.z);
  if (!(n > 0)) throw NumberError("draw: the zero quaternion is no rotation");
  return {r.w / n, r.x / n, r.y / n, r.z / n};
}

// The translation of a pose: the last column of its homogeneous matrix (of q̌ / ‖q̌‖).
Vector3 translation(const DualQuaternion& d) {
  algebra::Matrix4 m = algebra::homogeneous_matrix(d);
  return Vector3(m(0, 3), m(1, 3), m(2, 3));
}

class Labels {
 public:
  explicit Labels(const lang::Session& s) : session_(s), style_(style_for(s.settings)) {
    style_.flavour = Flavour::unicode;  // pictures are unicode, whatever --format says
  }
  // A value as the title and the description write it: in full.
  std::string operator()(const Value& v) const { return format_value(v, style_); }
  std::string angle(const Number& x) const { return (*this)(lang::angle_value(x, session_.settings.degrees)); }
  // A value as a label on the picture writes it: a decimal to 3 digits, and an exact value past
  // k_longest columns as such a decimal (a label is read from the back of a room).
  std::string tag(const Value& v) const {
    Style brief = style_;
    brief.digits = 3;
    std::string text = format_value(v, brief);
    if (diag::display_width(text) <= k_longest) return text;
    return format_value(lang::to_approximate(v), brief);
  }
  std::string tag_angle(const Number& x) const { return tag(lang::angle_value(x, session_.settings.degrees)); }

 private:
  static constexpr std::size_t k_longest = 30;
  const lang::Session& session_;
  Style style_;
};

const char* const k_colours = "x red, y green, z blue";

void check_nonzero(const Quaternion& q) {
  if (q.norm2().is_zero()) throw NumberError("draw: the zero quaternion is no rotation");
}

std::string rotation(const Figure& f, const Labels& label) {
  Quaternion q = lang::to_quaternion(f.values[0]);
  check_nonzero(q);
  Number theta = algebra::angle(q);
  Vector3 axis = algebra::axis(q);
  draw::RotationFigure r;
  r.view = {f.azimuth, f.elevation};
  r.q = q4(q);
  r.axis = p3(axis);
  r.angle = finite(theta);
  r.axis_label = "v̂ = " + label.tag(axis);
  r.angle_label = "θ = " + label.tag_angle(theta);
  r.title = "The rotation q = " + label(q);
  number::Context& ctx = lang::context_of(f.values[0]);
  Number one = Number::integer(ctx, 1), zero = Number::integer(ctx, 0);
  std::string images;
  const char* names[] = {"eₓ", "e_y", "e_z"};
  for (int i = 0; i < 3; ++i) {
    Vector3 e(zero, zero, zero);
    e(i) = one;
    images += std::string(i ? ", " : "") + "R(" + names[i] + ") = " + label(algebra::rotate(q, e));
  }
  r.desc = "The rotation q = " + label(q) + " turns by θ = " + label.angle(theta) + " about the axis v̂ = " +
           label(axis) + " (black arrow, right-hand rule), on the unit sphere. The world frame is thin, the rotated " +
           "frame thick (" + k_colours + "): " + images + ".";
  if (f.values.size() == 2) {
    const Vector3& x = std::get<Vector3>(f.values[1]);
    Vector3 rx = algebra::rotate(q, x);
    r.has_point = true;
    r.point = p3(x);
    r.image = p3(rx);
    r.point_label = "x = " + label.tag(x);
    r.image_label = "R_q(x) = " + label.tag(rx);
    r.desc += " The point x = " + label(x) + " (orange) goes to R_q(x) = q x q⁻¹ = " + label(rx) +
              " (purple) along the dashed arc.";
  }
  return draw::rotation_svg(r);
}

draw::Frame frame_of(const DualQuaternion& d) {
  if (d.real().norm2().is_zero()) throw NumberError("draw: a dual quaternion with zero real part is no pose");
  return {p3(translation(d)), q4(d.real())};
}

std::string pose(const Figure& f, const Labels& label) {
  DualQuaternion d = lang::to_dual_quaternion(f.values[0]);
  draw::Frame moved = frame_of(d);
  Vector3 t = translation(d);
  algebra::Screw s = algebra::screw(d);
  draw::FramesFigure g;
  g.view = {f.azimuth, f.elevation};
  g.frames = {moved};
  g.frame_labels = {"q̌"};
  g.title = "The pose q̌ = " + label(d);
  g.desc = "The pose q̌ = " + label(d) + " moves the world frame (thin) to the frame drawn thick (" +
           std::string(k_colours) + "), whose origin is T = " + label(t) + " (grey arrow)";
  g.has_translation = !t(0).is_zero() || !t(1).is_zero() || !t(2).is_zero();
  g.translation = p3(t);
  g.translation_label = "T = " + label.tag(t);
  if (f.screw && (!s.angle.is_zero() || !s.displacement.is_zero())) {
    Vector3 point = algebra::cross(s.axis, s.moment);  // l̂ × m = p − ⟨p, l̂⟩ l̂, the foot of the axis
    g.has_screw = true;
    g.screw_direction = p3(s.axis);
    g.screw_point = p3(point);
    g.screw_label = "screw: θ = " + label.tag_angle(s.angle) + ", d = " + label.tag(s.displacement);
    g.desc += ". Its screw (dashed): the axis l̂ = " + label(s.axis) + " through " + label(point) + ", the angle θ = " +
              label.angle(s.angle) + " about it and the displacement d = " + label(s.displacement) + " along it";
  }
  g.desc += ".";
  if (f.values.size() == 2) {
    const Vector3& x = std::get<Vector3>(f.values[1]);
    // F(q̌, x̌) = q̌ x̌ conj(q̌) = (1, 0, 0, F(x)), as F prints it (the document's Example 2)
    Vector3 fx = algebra::transform(d, DualQuaternion::point(x)).dual().vector();
    g.has_point = true;
    g.point = p3(x);
    g.image = p3(fx);
    g.point_label = "x = " + label.tag(x);
    g.image_label = "F(x) = " + label.tag(fx);
    g.desc += " The point x = " + label(x) + " (orange), as the dual quaternion x̌ = " +
              label(DualQuaternion::point(x)) + ", goes to F(x̌) = q̌ x̌ q̌̄ = " +
              label(algebra::transform(d, DualQuaternion::point(x))) + ", the point F(x) = " + label(fx) + " (purple).";
  }
  return draw::frames_svg(g);
}

std::string chain(const Figure& f, const Labels& label) {
  draw::FramesFigure g;
  g.view = {f.azimuth, f.elevation};
  g.chain.push_back({0, 0, 0});
  std::string links;
  DualQuaternion product = lang::to_dual_quaternion(f.values[0]);
  for (std::size_t k = 0; k < f.values.size(); ++k) {
    DualQuaternion link = lang::to_dual_quaternion(f.values[k]);
    if (k > 0) product = product * link;
    draw::Frame fr = frame_of(product);
    g.frames.push_back(fr);
    g.frame_labels.push_back(std::to_string(k + 1));
    g.chain.push_back(fr.origin);
    links += (k ? "; " : "") + std::string("link ") + std::to_string(k + 1) + " = " + label(f.values[k]);
  }
  Vector3 end = translation(product);
  g.title = "A chain of " + std::to_string(f.values.size()) + " links, its end at " + label(end);
  g.desc = "A chain of links, base first: " + links + ". The frame after each link is drawn at its origin (" +
           std::string(k_colours) + "), numbered, joined to the last by a grey segment; the product of the links is " +
           label(product) + ", its origin " + label(end) + ".";
  return draw::frames_svg(g);
}

// path and animation: the frames of slerp (quaternions) or sclerp (else) at t = k / steps
std::string path(const Figure& f, const Labels& label) {
  bool duals = lang::kind_of(f.values[0]) == lang::Kind::dual_quaternion ||
               lang::kind_of(f.values[1]) == lang::Kind::dual_quaternion;
  // the geometry needs doubles only: interpolating balls is quick and as good
  Value a = lang::to_approximate(f.values[0]), b = lang::to_approximate(f.values[1]);
  number::Context& ctx = lang::context_of(a);
  const char* how = duals ? "sclerp" : "slerp";
  std::string what =
      std::string(how) + "(q0, q1, t) from q0 = " + label(f.values[0]) + " to q1 = " + label(f.values[1]);
  auto at = [&](int k, int n) {
    Number t = Number::rational(ctx, k, n);
    if (duals) return frame_of(algebra::sclerp(lang::to_dual_quaternion(a), lang::to_dual_quaternion(b), t));
    Quaternion q0 = lang::to_quaternion(a), q1 = lang::to_quaternion(b);
    check_nonzero(q0);
    check_nonzero(q1);
    return draw::Frame{{}, q4(algebra::slerp(q0, q1, t))};
  };
  std::vector<std::string> ts;
  for (int k = 0; k <= f.steps; ++k)
    ts.push_back("t = " + label.tag(Number::rational(lang::context_of(f.values[0]), k, f.steps)));
  std::string times;
  for (std::size_t k = 0; k < ts.size(); ++k) times += (k ? ", " : "") + ts[k].substr(4);

  if (f.kind == Figure::Kind::path && !duals) {
    draw::StripFigure s;
    s.view = {f.azimuth, f.elevation};
    for (int k = 0; k <= f.steps; ++k) s.frames.push_back(at(k, f.steps).rotation);
    s.labels = ts;
    // each frame's angle from the first, t θ, θ the angle of q0̄ q1 (slerp's shorter way), about
    // the world axis of q1 q0̄
    Quaternion q0 = lang::to_quaternion(f.values[0]), q1 = lang::to_quaternion(f.values[1]);
    Number theta = algebra::angle(q0.conj() * q1);
    number::Context& exact = lang::context_of(f.values[0]);
    for (int k = 0; k <= f.steps; ++k)
      s.angle_labels.push_back("θ = " + label.tag_angle(Number::rational(exact, k, f.steps) * theta));
    s.has_axis = !theta.is_zero();
    if (s.has_axis) {
      Vector3 axis = algebra::axis(q1 * q0.conj());
      s.axis = p3(axis);
      s.axis_label = "v̂ = " + label.tag(axis);
      what += ", turning by θ = " + label.angle(theta) + " about v̂ = " + label(axis);
    }
    s.title = "The frames of " + what;
    s.desc = "The frames of " + what + " at t = " + times + ", left to right: the world frame thin, the turned frame " +
             "thick (" + k_colours + ").";
    return draw::strip_svg(s);
  }
  draw::FramesFigure g;
  g.view = {f.azimuth, f.elevation};
  for (int k = 0; k <= f.steps; ++k) g.frames.push_back(at(k, f.steps));
  if (duals)
    for (int k = 0; k <= 32; ++k) g.chain.push_back(at(k, 32).origin);
  if (f.kind == Figure::Kind::animation) {
    g.animate = true;
    g.title = "An animation of " + what;
    g.desc = "One frame (" + std::string(k_colours) + ") moving by " + what + " through t = " + times +
             " in 4 seconds, repeated" + (duals ? "; its origin's path is dashed." : ".");
  } else {
    g.frame_labels = ts;
    g.title = "The frames of " + what;
    g.desc = "The frames of " + what + " at t = " + times + " (" + k_colours + "); their origins' path in grey.";
  }
  return draw::frames_svg(g);
}

// ---- the :export page ----

std::string escaped(std::string_view text) { return draw::Svg::escape(text); }

// A value as the page shows it: one <math> when its text is short, else pieces the line may
// break between (format_mathml_lines), inside a span that holds the unicode text as its label.
std::string math_of(const Value& v, const lang::Settings& settings) {
  Style style = style_for(settings);
  style.flavour = Flavour::unicode;
  style.wrap = false;
  const std::string text = format_value(v, style);
  constexpr std::size_t k_short = 40;  // code points that fit beside the margin at any page width
  if (diag::display_width(text) <= k_short) {
    std::string math = format_mathml(v, style);
    // the unicode text as the formula's alternative text, for a reader that has no MathML
    math.insert(math.find('>'), " alttext=\"" + escaped(text) + "\"");
    return math;
  }
  std::string out = "<span class=\"lines\" role=\"math\" aria-label=\"" + escaped(text) + "\">";
  std::vector<std::string> pieces = format_mathml_lines(v, style);
  for (std::size_t i = 0; i < pieces.size(); ++i) out += (i > 0 ? "<wbr/>" : "") + pieces[i];
  return out + "</span>";
}

// The worked steps, numbered as the terminal numbers them (the counts come after the value).
std::string steps_of(const lang::StatementTrace& trace, const lang::Settings& settings) {
  std::string out;
  if (!trace.steps.empty()) {
    out += "<ol class=\"steps\">\n";
    int n = 0;
    for (const lang::Step& s : trace.steps) {
      out += "<li" + (s.depth > 0 ? " class=\"depth" + std::to_string(std::min(s.depth, 4)) + "\"" : std::string()) +
             "><span class=\"number\">" + std::to_string(++n) + ".</span> <span class=\"formula\">" +
             escaped(format_formula(s.formula, Flavour::unicode)) + "</span>";
      if (s.value) out += " = " + math_of(*s.value, settings);
      out += "</li>\n";
    }
    if (trace.omitted > 0) out += "<li>… " + escaped(omitted_text(trace.omitted)) + "</li>\n";
    out += "</ol>\n";
  }
  return out;
}

// The comments before an entry: `## words` a heading, the rest paragraphs (lines that follow
// each other one paragraph).
// The first heading is left out when it is `title` (the page's own heading); `title` is then cleared.
std::string prose_of(const std::vector<std::string>& lines, std::string_view& title) {
  std::string out, paragraph;
  auto flush = [&] {
    if (!paragraph.empty()) out += "<p class=\"prose\">" + escaped(paragraph) + "</p>\n";
    paragraph.clear();
  };
  for (const std::string& line : lines) {
    std::string_view words = line;
    if (words.starts_with("#")) {
      flush();
      words.remove_prefix(std::min(words.find_first_not_of("# "), words.size()));
      if (words != title) out += "<h2>" + escaped(words) + "</h2>\n";
      title = {};
      continue;
    }
    words.remove_prefix(std::min(words.find_first_not_of(' '), words.size()));
    if (words.empty()) flush();
    else paragraph += (paragraph.empty() ? "" : " ") + std::string(words);
  }
  flush();
  return out;
}

// The first heading of the transcript (a `## words` comment), or "".
std::string first_heading(const lang::Session& session) {
  for (const lang::TranscriptEntry& e : session.transcript)
    for (const std::string& line : e.prose)
      if (line.starts_with("#")) return line.substr(std::min(line.find_first_not_of("# "), line.size()));
  return {};
}

// The comment the session opens with (a lesson's title line), or "".
std::string opening_comment(const lang::Session& session) {
  if (session.transcript.empty() || session.transcript.front().prose.empty()) return {};
  const std::string& line = session.transcript.front().prose.front();
  return line.substr(std::min(line.find_first_not_of(' '), line.size()));
}

// Math fonts by name, most complete first, then the generic family: without one of them a
// browser sets MathML scripts in the text font, and w₁u₁ reads as w1u1.
constexpr const char* k_math_fonts =
    "\"STIX Two Math\", \"Latin Modern Math\", \"Cambria Math\", \"DejaVu Math TeX Gyre\", \"Noto Sans Math\", "
    "\"TeX Gyre Termes Math\", math";

std::string page_of(const lang::Session& session, const std::string& asked_title) {
  // a title taken from the first heading is the page's heading, not shown again below it
  const std::string heading = first_heading(session);
  std::string title = !asked_title.empty() ? asked_title : !heading.empty() ? heading : opening_comment(session);
  if (title.empty()) title = "quatcalc session";
  std::string_view repeated = asked_title.empty() ? heading : std::string_view{};
  std::string body;
  const lang::Transcript& transcript = session.transcript;
  if (transcript.dropped_entries() > 0 || transcript.dropped_items() > 0)
    body += "<p>(The session's first " + std::to_string(transcript.dropped_entries()) + " statements" +
            (transcript.dropped_items() > 0 ? " and " + std::to_string(transcript.dropped_items()) + " results" : "") +
            " are not on this page: it keeps the last " + std::to_string(lang::Transcript::max_entries) +
            " statements and " + std::to_string(lang::Transcript::max_bytes >> 20) + " MiB of them.)</p>\n";
  std::size_t number = transcript.dropped_entries();  // the statements numbered as in the session
  for (const lang::TranscriptEntry& e : transcript) {
    body += prose_of(e.prose, repeated);
    if (e.input.empty()) continue;  // comments alone, after the last statement
    const std::string n = std::to_string(++number);
    body += "<section class=\"entry\" id=\"entry-" + n + "\">\n<pre class=\"input\"><span class=\"number\">[" + n +
            "]</span> " + escaped(e.input) + "</pre>\n";
    if (!e.remark.empty()) body += "<p class=\"remark\">" + escaped(e.remark) + "</p>\n";
    // a statement that drew shows the picture, with its file as the caption, not the file again
    std::string cost;  // after the value, as the terminal shows it
    auto drawn = [&](const Value& v) {
      const lang::Text* t = std::get_if<lang::Text>(&v);
      return t != nullptr && std::any_of(e.items.begin(), e.items.end(), [&](const lang::TranscriptItem& i) {
               return i.kind == lang::TranscriptItem::Kind::picture && i.path == t->text;
             });
    };
    for (const lang::TranscriptItem& item : e.items) {
      switch (item.kind) {
        case lang::TranscriptItem::Kind::value:
          if (!drawn(*item.value)) body += "<div class=\"result\">" + math_of(*item.value, item.settings) + "</div>\n";
          break;
        case lang::TranscriptItem::Kind::trace:
          body += steps_of(item.trace, item.settings);
          if (item.trace.cost) cost = format_cost_text(*item.trace.cost, Flavour::unicode);
          break;
        case lang::TranscriptItem::Kind::picture: {
          std::string svg = item.text;
          if (svg.starts_with("<?xml")) svg.erase(0, svg.find('\n') + 1);  // inline: no XML declaration
          body += "<figure>\n" + svg + "<figcaption>" + escaped(item.path) + "</figcaption>\n</figure>\n";
          break;
        }
        case lang::TranscriptItem::Kind::error:
          body += "<pre class=\"error\">" + escaped(item.text) + "</pre>\n";
          break;
      }
    }
    if (!cost.empty()) body += "<p class=\"cost\">" + escaped(cost) + "</p>\n";
    body += "</section>\n";
  }
  return "<!DOCTYPE html>\n"
         "<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n"
         "<head>\n<meta charset=\"utf-8\"/>\n<meta name=\"viewport\" content=\"width=device-width\"/>\n<title>" +
         escaped(title) +
         "</title>\n"
         "<style>\n"
         "body { font-family: serif; max-width: 50em; margin: 2em auto; padding: 0 1em; color: #000000; "
         "background: #ffffff; }\n"
         "math, .formula { font-family: " +
         std::string(k_math_fonts) +
         "; }\n"
         "section.entry { break-inside: avoid; page-break-inside: avoid; }\n"
         "h1, h2 { break-after: avoid; page-break-after: avoid; }\n"
         "p.prose { margin: 1em 0 0.4em 0; break-after: avoid; }\n"
         "p.remark { margin: 0 0 0.2em 1.5em; font-style: italic; color: #404040; }\n"
         "pre.input { font-family: monospace; font-size: 1.05em; margin: 1.2em 0 0.3em 0; white-space: pre-wrap; "
         "break-after: avoid; }\n"
         "pre.input span.number { color: #808080; }\n"
         "pre.error { font-family: monospace; color: #b00000; white-space: pre-wrap; }\n"
         "ol.steps { list-style: none; margin: 0.2em 0 0.2em 1.5em; padding: 0; }\n"
         "ol.steps li { margin: 0.15em 0; padding-left: 2em; text-indent: -2em; }\n"
         "ol.steps li.depth1 { margin-left: 1.5em; }\n"
         "ol.steps li.depth2 { margin-left: 3em; }\n"
         "ol.steps li.depth3, ol.steps li.depth4 { margin-left: 4.5em; }\n"
         "ol.steps span.number { display: inline-block; min-width: 2em; text-indent: 0; color: #606060; }\n"
         "p.cost { margin: 0.2em 0 0.2em 1.5em; font-family: monospace; color: #404040; }\n"
         "div.result { font-size: 1.3em; }\n"
         "div.result { margin: 0.2em 0 0.2em 1.5em; overflow-wrap: anywhere; }\n"
         "div.result math, ol.steps math { display: inline math; }\n"
         "span.lines { text-indent: 0; }\n"
         "figure { margin: 0.5em 0 0.5em 1.5em; }\n"
         "figure svg { max-width: 100%; height: auto; }\n"
         "figcaption { font-family: monospace; color: #606060; }\n"
         "</style>\n</head>\n<body>\n<h1>" +
         escaped(title) + "</h1>\n" + body + "</body>\n</html>\n";
}

class PrintPainter : public lang::Painter {
 public:
  std::string svg(const Figure& f, const lang::Session& session) const override {
    Labels label(session);
    switch (f.kind) {
      case Figure::Kind::rotation: return rotation(f, label);
      case Figure::Kind::pose: return pose(f, label);
      case Figure::Kind::chain: return chain(f, label);
      case Figure::Kind::path:
      case Figure::Kind::animation: return path(f, label);
    }
    return {};
  }
  std::string page(const lang::Session& session, const std::string& title) const override {
    return page_of(session, title);
  }
};

}  // namespace

const lang::Painter& painter() {
  static const PrintPainter the_painter;
  return the_painter;
}

}  // namespace qc::print
