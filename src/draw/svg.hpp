// A deterministic SVG writer: the same calls give the same bytes. Coordinates are written with at
// most two decimals ("%.2f", trailing zeros dropped, never "-0"), text is escaped for XML, and the
// document is standalone: no scripts, no external files, only the generic font family sans-serif.
// The first children of <svg> are <title> and <desc>, which a screen reader says.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "draw/geometry.hpp"

namespace qc::draw {

// Stroke and fill of a shape: colours as "#rrggbb" (or "none").
struct Pen {
  explicit Pen(std::string stroke_, double width_ = 1, std::string fill_ = "none", std::string dash_ = {})
      : stroke(std::move(stroke_)), width(width_), fill(std::move(fill_)), dash(std::move(dash_)) {}
  std::string stroke;
  double width;
  std::string fill;
  std::string dash;    // a stroke-dasharray, e.g. "4 3"; empty: solid
  double opacity = 1;  // 1: the attribute is left out
};

// An attribute animated by SMIL (<animate>, no script): the values it takes in turn, one a key
// frame, over `seconds`, repeated for ever.
struct Animation {
  std::string attribute;
  std::vector<std::string> values;
  double seconds = 4;
};

class Svg {
 public:
  Svg(double width, double height, std::string_view title, std::string_view desc);

  void line(P2 a, P2 b, const Pen& pen, const std::vector<Animation>& animations = {});
  void polyline(const std::vector<P2>& points, const Pen& pen);
  void polygon(const std::vector<P2>& points, const Pen& pen, const std::vector<Animation>& animations = {});
  void circle(P2 centre, double radius, const Pen& pen);
  // anchor: "start", "middle" or "end"
  void text(P2 at, std::string_view text, const std::string& colour, double size = 14,
            std::string_view anchor = "start");
  // A group of the shapes of one part (class="world", "rotated", …); closed by end_group. A class,
  // not an id: the :export page holds many pictures, and an id must be unique in it.
  void begin_group(std::string_view name);
  void end_group();

  // The finished document, an XML declaration first, ending in a newline.
  std::string str() const;

  // A coordinate as the writer prints it: "240", "12.5", "-3.14", never "-0".
  static std::string number(double x);
  // "x1,y1 x2,y2 …"
  static std::string points(const std::vector<P2>& points);
  // Text escaped for XML content and attributes (& < > " ').
  static std::string escape(std::string_view text);

 private:
  std::string pen(const Pen& p) const;
  static std::string animations(const std::vector<Animation>& list);
  void close(const std::vector<Animation>& anim, std::string_view element);
  std::string head_;
  std::string body_;
};

}  // namespace qc::draw
