// The SVG writer of svg.hpp.
#include "draw/svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace qc::draw {

namespace {

constexpr double k_ascent = 0.93, k_descent = 0.24;  // of DejaVu Sans's boxes, in em
constexpr double k_subscript = 0.75, k_subscript_drop = 0.25;

// The next code point of UTF-8 text at i (advancing i); a bad byte is read as itself.
char32_t next_code_point(std::string_view s, std::size_t& i) {
  unsigned char c = static_cast<unsigned char>(s[i++]);
  int more = c >= 0xF0 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : 0;
  char32_t cp = more == 0 ? c : c & (0x3F >> more);
  for (; more > 0 && i < s.size() && (static_cast<unsigned char>(s[i]) & 0xC0) == 0x80; --more)
    cp = (cp << 6) | (static_cast<unsigned char>(s[i++]) & 0x3F);
  return cp;
}

// The advance of a code point in DejaVu Sans, in em (measured in Chromium with getBBox), rounded
// up; a combining mark (the hat of v̂, the caron of q̌) takes none, anything not listed 0.8 em.
double advance(char32_t c) {
  if (c >= 0x300 && c <= 0x36F) return 0;
  if (c >= U'0' && c <= U'9') return 0.64;
  switch (c) {
    case U'i': case U'j': case U'l': case U'′': case U'I': case U'J': return 0.31;
    case U' ': case U',': case U'.': case U'·': case U'/': case U':': case U';': return 0.34;
    case U'-': case U'(': case U')': case U'[': case U']': case U't': case U'r': case U'f': case U'¹':
    case U'²': case U'³': return 0.41;
    case U'⁻': case U'z': case U's': case U'_': case U'ε': case U'°': case U'c': return 0.56;
    case U'=': case U'+': case U'−': case U'×': case U'≈': case U'w': return 0.84;
    case U'm': case U'W': case U'…': return 1.0;
    default: break;
  }
  if ((c >= U'a' && c <= U'z') || c == U'√' || c == U'π' || c == U'θ' || c == U'ₓ') return 0.64;
  return 0.8;
}

// The text's runs: (text, subscript?) — "_c" makes c a subscript.
std::vector<std::pair<std::string, bool>> runs(std::string_view text) {
  std::vector<std::pair<std::string, bool>> out;
  for (std::size_t i = 0; i < text.size();) {
    if (text[i] == '_' && i + 1 < text.size()) {
      std::size_t start = ++i;
      next_code_point(text, i);
      while (i < text.size()) {  // the character's combining marks with it
        std::size_t j = i;
        char32_t c = next_code_point(text, j);
        if (c < 0x300 || c > 0x36F) break;
        i = j;
      }
      out.emplace_back(std::string(text.substr(start, i - start)), true);
      continue;
    }
    if (out.empty() || out.back().second) out.emplace_back(std::string(), false);
    std::size_t start = i;
    next_code_point(text, i);
    out.back().first.append(text.substr(start, i - start));
  }
  return out;
}

bool overlap(const Box& a, const Box& b) { return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1; }
Box grown(Box b, double by) { return {b.x0 - by, b.y0 - by, b.x1 + by, b.y1 + by}; }

double distance_to_box(P2 p, const Box& b) {
  double dx = std::max({b.x0 - p.x, 0.0, p.x - b.x1}), dy = std::max({b.y0 - p.y, 0.0, p.y - b.y1});
  return std::hypot(dx, dy);
}

// Whether the segment ab meets the box (Liang–Barsky clipping of the segment to the box).
bool segment_meets(P2 a, P2 b, const Box& box) {
  double t0 = 0, t1 = 1, dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy}, q[4] = {a.x - box.x0, box.x1 - a.x, a.y - box.y0, box.y1 - a.y};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return false;
      continue;
    }
    double t = q[k] / p[k];
    if (p[k] < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

// The point of the box nearest to p.
P2 nearest_on(const Box& b, P2 p) { return {std::clamp(p.x, b.x0, b.x1), std::clamp(p.y, b.y0, b.y1)}; }

}  // namespace

double text_width(std::string_view text, double size) {
  double w = 0;
  for (const auto& [run, sub] : runs(text)) {
    double em = 0;
    for (std::size_t i = 0; i < run.size();) em += advance(next_code_point(run, i));
    w += em * size * (sub ? k_subscript : 1);
  }
  return w;
}

Svg::Svg(double width, double height, std::string_view title, std::string_view desc)
    : width_(width), height_(height) {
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
  if (p.stroke != "none") strokes_.push_back({a, b, p.width / 2, p.guide});
  body_ += "<line x1=\"" + number(a.x) + "\" y1=\"" + number(a.y) + "\" x2=\"" + number(b.x) + "\" y2=\"" +
           number(b.y) + "\"" + pen(p);
  close(anim, "line");
}

void Svg::polyline(const std::vector<P2>& pts, const Pen& p) {
  if (p.stroke != "none")
    for (std::size_t k = 1; k < pts.size(); ++k) strokes_.push_back({pts[k - 1], pts[k], p.width / 2, p.guide});
  body_ += "<polyline points=\"" + points(pts) + "\"" + pen(p) + " stroke-linejoin=\"round\"/>\n";
}

void Svg::polygon(const std::vector<P2>& pts, const Pen& p, const std::vector<Animation>& anim) {
  for (std::size_t k = 0; k < pts.size(); ++k)  // its outline: a small polygon (an arrow's head) is no wider
    strokes_.push_back({pts[k], pts[(k + 1) % pts.size()], p.stroke != "none" ? p.width / 2 : 0.5, p.guide});
  body_ += "<polygon points=\"" + points(pts) + "\"" + pen(p);
  close(anim, "polygon");
}

void Svg::circle(P2 c, double r, const Pen& p) {
  const double half = p.stroke != "none" ? p.width / 2 : 0;
  rings_.push_back({c, r, p.fill != "none" ? r + half : half, p.guide});
  body_ += "<circle cx=\"" + number(c.x) + "\" cy=\"" + number(c.y) + "\" r=\"" + number(r) + "\"" + pen(p) + "/>\n";
}

void Svg::text(P2 at, std::string_view t, const std::string& colour, double size, std::string_view anchor) {
  body_ += "<text x=\"" + number(at.x) + "\" y=\"" + number(at.y) + "\" font-size=\"" + number(size) + "\" fill=\"" +
           colour + "\"";
  if (anchor != "start") body_ += " text-anchor=\"" + std::string(anchor) + "\"";
  body_.append(">").append(escape(t)).append("</text>\n");
}

void Svg::label(Label l) { labels_.push_back(std::move(l)); }
void Svg::keep_out(Box b) { kept_out_.push_back(b); }

std::vector<Svg::Placement> Svg::place() const {
  constexpr double k_pi = 3.14159265358979323846;
  const double steps[] = {0, 4, 9, 15, 22, 30, 40, 52, 66, 82, 100, 125, 155, 190, 230, 280, 340, 420};
  std::vector<Placement> out(labels_.size());
  std::vector<Box> taken = kept_out_;
  std::vector<Stroke> leaders;
  std::vector<std::size_t> order(labels_.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return labels_[a].rank < labels_[b].rank; });
  for (std::size_t index : order) {
    const Label& l = labels_[index];
    const auto parts = runs(l.text);
    const bool sub = std::any_of(parts.begin(), parts.end(), [](const auto& r) { return r.second; });
    const double w = text_width(l.text, l.size), up = k_ascent * l.size;
    const double down = sub ? (k_subscript_drop + k_descent * k_subscript) * l.size : k_descent * l.size;
    const double h = up + down;
    // level 0: free of everything; 1: of all but the guides; 2: of the labels and the page only; 3: on
    // the page
    auto fits = [&](const Box& b, int level) {
      if (b.x0 < 1 || b.y0 < 1 || b.x1 > width_ - 1 || b.y1 > height_ - 1) return false;
      if (level == 3) return true;
      for (const Box& t : taken)
        if (overlap(grown(b, 2), t)) return false;
      if (level == 2) return true;
      Box g = grown(b, 1.5);
      for (const Stroke& s : strokes_)
        if ((level == 0 || !s.guide) && segment_meets(s.a, s.b, grown(g, s.half))) return false;
      for (const Stroke& s : leaders)
        if (segment_meets(s.a, s.b, g)) return false;
      for (const Ring& r : rings_) {
        if (level == 1 && r.guide) continue;
        double near = distance_to_box(r.centre, g);
        double far = 0;
        for (P2 c : {P2{g.x0, g.y0}, P2{g.x1, g.y0}, P2{g.x0, g.y1}, P2{g.x1, g.y1}})
          far = std::max(far, std::hypot(c.x - r.centre.x, c.y - r.centre.y));
        if (near <= r.radius + r.half && far >= r.radius - r.half) return false;
      }
      return true;
    };
    // a leader line to the box, from just off the anchor to the nearest point of the box or, where
    // that line would cross a label, to a corner or the middle of a side
    auto leader_to = [&](const Box& b, Placement& p) {
      const Box e = grown(b, 2);
      const P2 ends[] = {nearest_on(e, l.anchor),        {e.x0, e.y0}, {e.x1, e.y0}, {e.x0, e.y1}, {e.x1, e.y1},
                         {(e.x0 + e.x1) / 2, e.y0}, {(e.x0 + e.x1) / 2, e.y1}, {e.x0, (e.y0 + e.y1) / 2},
                         {e.x1, (e.y0 + e.y1) / 2}};
      for (P2 to : ends) {
        const double n = std::hypot(to.x - l.anchor.x, to.y - l.anchor.y);
        if (n < 4) continue;
        const P2 from{l.anchor.x + 3 * (to.x - l.anchor.x) / n, l.anchor.y + 3 * (to.y - l.anchor.y) / n};
        // it may touch its own box only at its end
        const P2 inner{to.x - 2.5 * (to.x - l.anchor.x) / n, to.y - 2.5 * (to.y - l.anchor.y) / n};
        bool clear = !segment_meets(from, inner, b);
        for (const Box& t : taken) clear = clear && !segment_meets(from, to, t);
        if (clear) {
          p.from = from;
          p.to = to;
          return true;
        }
      }
      p.to = ends[0];
      const double n = std::max(1e-9, std::hypot(p.to.x - l.anchor.x, p.to.y - l.anchor.y));
      p.from = {l.anchor.x + 3 * (p.to.x - l.anchor.x) / n, l.anchor.y + 3 * (p.to.y - l.anchor.y) / n};
      return false;
    };
    std::optional<Placement> chosen;
    for (int level = 0; level < 4 && !chosen; ++level) {
      for (double step : steps) {
        const double d = l.gap + step;
        for (int k = 0; k < 16 && !chosen; ++k) {
          const int turn = (k + 1) / 2 * (k % 2 == 1 ? 1 : -1);  // 0, 1, -1, 2, -2, …, 8
          const double phi = l.prefer + turn * k_pi / 8;
          const P2 u{std::cos(phi), std::sin(phi)};
          const P2 c{l.anchor.x + d * u.x + w / 2 * std::clamp(1.5 * u.x, -1.0, 1.0),
                     l.anchor.y + d * u.y + h / 2 * std::clamp(1.5 * u.y, -1.0, 1.0)};
          const Box box{c.x - w / 2, c.y - h / 2, c.x + w / 2, c.y + h / 2};
          if (!fits(box, level)) continue;
          Placement p{box, step > 12, {}, {}};
          if (p.leader && !leader_to(box, p) && level < 2) continue;
          chosen = p;
        }
        if (chosen) break;
      }
    }
    if (!chosen) {  // larger than the page: at its top left
      chosen = Placement{{1, 1, 1 + w, 1 + h}, false, {}, {}};
    }
    taken.push_back(chosen->box);
    if (chosen->leader) leaders.push_back({chosen->from, chosen->to, 0.5, false});
    out[index] = *chosen;
  }
  return out;
}

std::vector<Box> Svg::placed() const {
  std::vector<Box> boxes;
  for (const Placement& p : place()) boxes.push_back(p.box);
  return boxes;
}

namespace {
// A label's text in a darker shade of its thing's colour where that is light (for contrast on a
// projector): each channel of a colour brighter than mid-grey taken to 0.7 of itself.
std::string text_shade(const std::string& colour) {
  if (colour.size() != 7 || colour[0] != '#') return colour;
  int rgb[3];
  for (int k = 0; k < 3; ++k) rgb[k] = std::stoi(colour.substr(1 + 2 * k, 2), nullptr, 16);
  if (0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2] < 110) return colour;
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", rgb[0] * 7 / 10, rgb[1] * 7 / 10, rgb[2] * 7 / 10);
  return buf;
}
}  // namespace

std::string Svg::labels_markup(const std::vector<Placement>& placements) const {
  if (labels_.empty()) return {};
  std::string s = "<g class=\"labels\">\n";
  for (std::size_t k = 0; k < labels_.size(); ++k) {
    const Label& l = labels_[k];
    const Placement& p = placements[k];
    const std::string shade = text_shade(l.colour);
    if (p.leader)
      s += "<line class=\"leader\" x1=\"" + number(p.from.x) + "\" y1=\"" + number(p.from.y) + "\" x2=\"" +
           number(p.to.x) + "\" y2=\"" + number(p.to.y) + "\" stroke=\"" + shade + "\" stroke-width=\"1\"/>\n";
    s += "<text x=\"" + number(p.box.x0) + "\" y=\"" + number(p.box.y0 + k_ascent * l.size) + "\" font-size=\"" +
         number(l.size) + "\" fill=\"" + shade +
         "\" stroke=\"#ffffff\" stroke-width=\"3\" stroke-linejoin=\"round\" paint-order=\"stroke\">";
    const double drop = k_subscript_drop * l.size;
    bool down = false;
    for (const auto& [run, sub] : runs(l.text)) {
      if (sub) {
        s += "<tspan font-size=\"" + number(k_subscript * l.size) + "\" dy=\"" + number(drop) + "\">" + escape(run) +
             "</tspan>";
        down = true;
      } else if (down) {
        s += "<tspan dy=\"" + number(-drop) + "\">" + escape(run) + "</tspan>";
        down = false;
      } else {
        s += escape(run);
      }
    }
    s += "</text>\n";
  }
  return s + "</g>\n";
}

void Svg::begin_group(std::string_view name) { body_ += "<g class=\"" + escape(name) + "\">\n"; }
void Svg::end_group() { body_ += "</g>\n"; }

std::string Svg::str() const { return head_ + body_ + labels_markup(place()) + "</svg>\n"; }

}  // namespace qc::draw
