// Pictures and the session's transcript, as the language sees them. A drawing is asked for by
// draw(…), drawpath(…) and :draw as a Figure — what to draw, from which values — and
// made into SVG by a Painter. The painter lives above lang (src/print/picture.cpp: its labels are
// the printers' text), so the CLI hands one to the Session; lang never names the printers.
//
// The session's transcript (session.hpp) keeps what the session did, for :export.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "lang/eval/value.hpp"

namespace qc::lang {

class Session;

struct Figure {
  enum class Kind {
    rotation,   // values: q, or q and the point x
    pose,       // values: a dual quaternion, or it and the point x
    chain,      // values: the links, base first
    path,       // values: q0, q1; frames at t = 0, 1/steps, …, 1 (slerp, or sclerp for duals)
    animation,  // the same, as one frame moving through `steps` + 1 key frames
  };
  Kind kind = Kind::rotation;
  std::vector<Value> values;
  int steps = 4;
  double azimuth = 30, elevation = 20;  // degrees
  bool screw = false;                   // "screw": a pose's screw axis and parameters drawn too
  bool force = false;                   // "force": the file may replace a read-only one (files.hpp)
  std::string path;  // empty: draw-N.svg, N the statement's number (paint)
};

// A picture drawn in the current statement: the file it went to and its SVG.
struct Picture {
  std::string path;
  std::string svg;
};

class Painter {
 public:
  virtual ~Painter() = default;
  // The SVG of a figure, its labels in the session's notation. Throws number::NumberError for a
  // value that cannot be drawn (the zero quaternion).
  virtual std::string svg(const Figure& figure, const Session& session) const = 0;
  // The :export page of the session's transcript: one HTML document, titled `title` (empty: the
  // transcript's first heading, or "quatcalc session").
  virtual std::string page(const Session& session, const std::string& title) const = 0;
};

// The figure draw(args…) asks for: strings are the file (ending in .svg) or options
// (azimuth=N, elevation=N in degrees); the rest decides the kind (draw's :help). A bad argument
// throws number::NumberError.
Figure figure_of(std::span<const Value> args);
class Output;
// :draw [FILE.svg] EXPR, …, :show and :export FILE.html ["TITLE"] (the rows are in commands.cpp's table).
void draw_command(Session& session, const std::vector<std::string>& args, Output& out);
void show_command(Session& session, const std::vector<std::string>& args, Output& out);
void export_command(Session& session, const std::vector<std::string>& args, Output& out);

// Draws the figure with the session's painter, writes it to its file, records it (for the JSON
// "svg" field and the transcript) and returns the path as a string value. A figure without a file
// goes to draw-N.svg (draw-N-2.svg for the second of the statement, …), with a warning when that
// replaces a file already there; with --open the picture is handed to the viewer too.
Value paint(Session& session, const Figure& figure);

}  // namespace qc::lang
