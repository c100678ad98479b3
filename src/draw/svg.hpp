// A deterministic SVG writer: the same calls give the same bytes. Coordinates are written with at
// most two decimals ("%.2f", trailing zeros dropped, never "-0"), text is escaped for XML, and the
// document is standalone: no scripts, no external files, only the generic font family sans-serif.
// The first children of <svg> are <title> and <desc>, which a screen reader says.
//
// Labels are placed, not written where they are asked for: the writer keeps the page's extent of
// every shape it drew (strokes, dots, rings) and, when the document is finished, one placement
// step puts each label in turn at the first free place around its anchor — candidates at growing
// distances in 16 directions, the direction asked for first — where its box meets no label placed
// before it, no stroke, no dot, and stays on the page; past a short distance a thin leader line
// joins it to its anchor. A text's box is reckoned from the widths of DejaVu Sans, the widest of
// the usual sans-serif faces (text_width), 0.93 em above its baseline and 0.24 em below.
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
  // A guide a label may lie over when no place is free of everything (the sphere's outline).
  bool guide = false;
};

// An attribute animated by SMIL (<animate>, no script): the values it takes in turn, one a key
// frame, over `seconds`, repeated for ever.
struct Animation {
  std::string attribute;
  std::vector<std::string> values;
  double seconds = 4;
};

// A label for the placement step. `prefer` is the direction tried first, in page radians (0 to the
// right, π/2 down the page); `gap` the distance from the anchor to the nearest candidate box;
// labels of a lower rank claim their places first (what the figure is about before the names of
// the world's axes). In
// the text, "_c" writes the one character c as a subscript (R_q(x)).
struct Label {
  P2 anchor;
  std::string text;
  std::string colour;
  double prefer = -0.785398;  // up and to the right
  double gap = 6;
  double size = 14;
  int rank = 0;  // placed in order of rank (the points' labels first), then of asking
};

// The page's box of something: x0 ≤ x1, y0 ≤ y1.
struct Box {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};
// The width of a label's text at `size` pixels, its subscripts included (at 0.75 of the size).
double text_width(std::string_view text, double size);

class Svg {
 public:
  Svg(double width, double height, std::string_view title, std::string_view desc);

  void line(P2 a, P2 b, const Pen& pen, const std::vector<Animation>& animations = {});
  void polyline(const std::vector<P2>& points, const Pen& pen);
  void polygon(const std::vector<P2>& points, const Pen& pen, const std::vector<Animation>& animations = {});
  void circle(P2 centre, double radius, const Pen& pen);
  // A label, placed with all the others when the document is finished (str()).
  void label(Label label);
  // A box the labels keep out of (a caption written with text()).
  void keep_out(Box box);
  // Text at a fixed place, not placed (a caption); anchor: "start", "middle" or "end".
  void text(P2 at, std::string_view text, const std::string& colour, double size = 14,
            std::string_view anchor = "start");
  // A group of the shapes of one part (class="world", "rotated", …); closed by end_group. A class,
  // not an id: the :export page holds many pictures, and an id must be unique in it.
  void begin_group(std::string_view name);
  void end_group();

  // The finished document, an XML declaration first, ending in a newline: the labels placed last,
  // over the shapes, in a group of class "labels" (their leader lines of class "leader").
  std::string str() const;
  // Where the placement step puts each label (in the order they were asked for): the text's box.
  std::vector<Box> placed() const;

  // A coordinate as the writer prints it: "240", "12.5", "-3.14", never "-0".
  static std::string number(double x);
  // "x1,y1 x2,y2 …"
  static std::string points(const std::vector<P2>& points);
  // Text escaped for XML content and attributes (& < > " ').
  static std::string escape(std::string_view text);

 private:
  struct Stroke {
    P2 a, b;
    double half;  // half the stroke's width
    bool guide;
  };
  struct Ring {
    P2 centre;
    double radius, half;  // a filled dot: half ≥ radius
    bool guide;
  };
  struct Placement {
    Box box;
    bool leader = false;
    P2 from, to;  // the leader line
  };
  std::vector<Placement> place() const;
  std::string labels_markup(const std::vector<Placement>& placements) const;
  std::string pen(const Pen& p) const;
  static std::string animations(const std::vector<Animation>& list);
  void close(const std::vector<Animation>& anim, std::string_view element);
  std::string head_;
  std::string body_;
  double width_, height_;
  std::vector<Stroke> strokes_;
  std::vector<Ring> rings_;
  std::vector<Box> kept_out_;
  std::vector<Label> labels_;
};

}  // namespace qc::draw
