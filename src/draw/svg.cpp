// The SVG writer of svg.hpp.
#include "draw/svg.hpp"

#include <cmath>
#include <cstdio>

namespace qc::draw {

Svg::Svg(double width, double height, std::string_view title, std::string_view desc) {
  std::string w = number(width), h = number(height);
  head_ = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
          "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w +
          " " + h + "\" role=\"img\" font-family=\"sans-serif\">\n"
          "<title>" + escape(title) + "</title>\n"
          "<desc>" + escape(desc) + "</desc>\n"
          "<rect width=\"" + w + "\" height=\"" + h + "\" fill=\"#ffffff\"/>\n";
}

std::string Svg::number(double x) {
  if (!std::isfinite(x)) x = 0;
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.2f", x);
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

std::string Svg::points(const std::vector<P2>& points) {
  std::string s;
  for (const P2& p : points) {
    if (!s.empty()) s += ' ';
    s.append(number(p.x)).append(",").append(number(p.y));
  }
  return s;
}

std::string Svg::escape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string Svg::pen(const Pen& p) const {
  std::string s = " stroke=\"" + p.stroke + "\"";
  if (p.stroke != "none") s += " stroke-width=\"" + number(p.width) + "\" stroke-linecap=\"round\"";
  if (!p.dash.empty()) s += " stroke-dasharray=\"" + p.dash + "\"";
  s += " fill=\"" + p.fill + "\"";
  if (p.opacity != 1) s += " opacity=\"" + number(p.opacity) + "\"";
  return s;
}

std::string Svg::animations(const std::vector<Animation>& list) {
  std::string s;
  for (const Animation& a : list) {
    std::string values;
    for (const std::string& v : a.values) {
      if (!values.empty()) values += ';';
      values += v;
    }
    s += "<animate attributeName=\"" + a.attribute + "\" values=\"" + values + "\" dur=\"" + number(a.seconds) +
         "s\" repeatCount=\"indefinite\"/>";
  }
  return s;
}

// Ends an element: empty, or holding its animations.
void Svg::close(const std::vector<Animation>& anim, std::string_view element) {
  if (anim.empty()) {
    body_ += "/>\n";
    return;
  }
  body_.append(">").append(animations(anim)).append("</").append(element).append(">\n");
}

void Svg::line(P2 a, P2 b, const Pen& p, const std::vector<Animation>& anim) {
  body_ += "<line x1=\"" + number(a.x) + "\" y1=\"" + number(a.y) + "\" x2=\"" + number(b.x) + "\" y2=\"" +
           number(b.y) + "\"" + pen(p);
  close(anim, "line");
}

void Svg::polyline(const std::vector<P2>& pts, const Pen& p) {
  body_ += "<polyline points=\"" + points(pts) + "\"" + pen(p) + " stroke-linejoin=\"round\"/>\n";
}

void Svg::polygon(const std::vector<P2>& pts, const Pen& p, const std::vector<Animation>& anim) {
  body_ += "<polygon points=\"" + points(pts) + "\"" + pen(p);
  close(anim, "polygon");
}

void Svg::circle(P2 c, double r, const Pen& p) {
  body_ += "<circle cx=\"" + number(c.x) + "\" cy=\"" + number(c.y) + "\" r=\"" + number(r) + "\"" + pen(p) + "/>\n";
}

void Svg::text(P2 at, std::string_view t, const std::string& colour, double size, std::string_view anchor) {
  body_ += "<text x=\"" + number(at.x) + "\" y=\"" + number(at.y) + "\" font-size=\"" + number(size) + "\" fill=\"" +
           colour + "\"";
  if (anchor != "start") body_ += " text-anchor=\"" + std::string(anchor) + "\"";
  body_.append(">").append(escape(t)).append("</text>\n");
}

void Svg::begin_group(std::string_view name) { body_ += "<g class=\"" + escape(name) + "\">\n"; }
void Svg::end_group() { body_ += "</g>\n"; }

std::string Svg::str() const { return head_ + body_ + "</svg>\n"; }

}  // namespace qc::draw
