// The Pictures library (draw, drawpath) and the :draw and :export commands, with what
// they share (figure_of, paint). The drawing itself is the session's Painter's (picture.hpp).
#include <algorithm>
#include <charconv>
#include <filesystem>

#include "lang/eval/builtins.hpp"
#include "lang/eval/commands.hpp"
#include "lang/eval/evaluator.hpp"
#include "lang/eval/files.hpp"
#include "lang/eval/interpreter.hpp"
#include "lang/eval/picture.hpp"
#include "lang/eval/session.hpp"
#include "lang/parser.hpp"

namespace qc::lang {

namespace {

using number::NumberError;

bool is_transform(const Value& v) {
  Kind k = kind_of(v);
  return k == Kind::scalar || k == Kind::quaternion || k == Kind::dual_quaternion;
}

// "azimuth=30", "elevation=-15.5°", "elevation=20deg": the angle in degrees.
bool option(std::string_view text, std::string_view name, double& out) {
  if (!text.starts_with(name) || text.size() <= name.size() || text[name.size()] != '=') return false;
  std::string_view number = text.substr(name.size() + 1);
  if (number.ends_with("°")) number.remove_suffix(std::string_view("°").size());
  else if (number.ends_with("deg")) number.remove_suffix(3);
  double x = 0;
  auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), x);
  if (ec != std::errc() || end != number.data() + number.size() || !(x >= -360 && x <= 360))
    throw NumberError(std::string("draw: ") + std::string(name) +
                      " takes an angle in degrees from -360 to 360, as in " +
                      std::string(name) + "=30");
  out = x;
  return true;
}

// Reads the strings of a drawing's arguments into the figure; returns the other values.
std::vector<Value> read_strings(std::span<const Value> args, Figure& f) {
  std::vector<Value> rest;
  for (const Value& v : args) {
    if (kind_of(v) != Kind::text) {
      rest.push_back(v);
      continue;
    }
    const std::string& s = std::get<Text>(v).text;
    if (s.size() > 4 && (s.ends_with(".svg") || s.ends_with(".SVG"))) {
      f.path = s;
    } else if (s == "screw") {
      f.screw = true;
    } else if (s == k_force_word) {
      f.force = true;
    } else if (!option(s, "azimuth", f.azimuth) && !option(s, "elevation", f.elevation)) {
      throw NumberError("draw: \"" + s +
                        "\" is neither a file name ending in .svg nor an option (azimuth=30, elevation=20, screw, "
                        "force)");
    }
  }
  return rest;
}

// drawpath: q0, q1, then the number of steps (a whole number from 1 to 64), the file, the view and
// "animate".
Figure path_figure(std::span<const Value> args) {
  Figure f;
  f.kind = Figure::Kind::path;
  std::vector<Value> rest;
  for (const Value& v : args.subspan(2))
    if (kind_of(v) == Kind::text && std::get<Text>(v).text == "animate") f.kind = Figure::Kind::animation;
    else rest.push_back(v);
  f.steps = f.kind == Figure::Kind::animation ? 32 : 4;
  rest = read_strings(rest, f);
  for (const Value& v : rest) {
    long n = 0;
    if (kind_of(v) != Kind::scalar || !std::get<Number>(v).to_long(n) || n < 1 || n > 64)
      throw NumberError("drawpath: the number of steps must be a whole number from 1 to 64");
    f.steps = static_cast<int>(n);
  }
  f.values = {args[0], args[1]};
  return f;
}

Value draw_fn(std::span<const Value> args, Session& s) { return paint(s, figure_of(args)); }
Value drawpath_fn(std::span<const Value> args, Session& s) { return paint(s, path_figure(args)); }

const BuiltinRow k_pictures[] = {
    {"draw(x: any, more...: any)",
     "write a picture of x as SVG: a rotation (with a point), a pose, or a chain of links",
     "draw(q), draw(q, x), draw(q̌), draw(q̌, x), draw(link1, link2, …); a string ending in .svg is the file "
     "(draw-N.svg if none, N the statement's number), \"azimuth=N\" and \"elevation=N\" (degrees) the view, "
     "\"screw\" a pose's screw axis, \"force\" lets it replace a read-only file",
     "draw(rot([0, 0, 1], π/2), [1, 0, 0], \"rotation.svg\")", "\"rotation.svg\"", draw_fn},
    {"drawpath(q0: transform, q1: transform, more...: scalar|string)",
     "write the frames of slerp(q0, q1, t) (sclerp for dual quaternions) at several t as SVG",
     "frames at t = k/n, k = 0 … n (n = 4 if not given); \"animate\": one frame moving through n + 1 key "
     "frames (n = 32 if not given) in 4 s, repeated; the file and the view as for draw",
     "drawpath(1, rot([0, 0, 1], π/2), 2, \"slerp.svg\")", "\"slerp.svg\"", drawpath_fn},
};

}  // namespace

std::span<const BuiltinRow> picture_builtins() { return k_pictures; }

Figure figure_of(std::span<const Value> args) {
  Figure f;
  std::vector<Value> values = read_strings(args, f);
  auto kind_error = [] {
    return NumberError(
        "draw takes a quaternion or a dual quaternion (and a point, a vector), or several links (quaternions or "
        "dual quaternions)");
  };
  if (values.empty()) throw kind_error();
  Kind first = kind_of(values[0]);
  if (values.size() == 2 && kind_of(values[1]) == Kind::vector &&
      (first == Kind::quaternion || first == Kind::scalar)) {
    f.kind = Figure::Kind::rotation;
  } else if (values.size() == 1 && (first == Kind::quaternion || first == Kind::scalar)) {
    f.kind = Figure::Kind::rotation;
  } else if (values.size() == 1 && first == Kind::dual_quaternion) {
    f.kind = Figure::Kind::pose;
  } else if (values.size() == 2 && first == Kind::dual_quaternion && kind_of(values[1]) == Kind::vector) {
    f.kind = Figure::Kind::pose;
  } else if (values.size() >= 2 && std::all_of(values.begin(), values.end(), is_transform)) {
    if (values.size() > 64) throw NumberError("draw: a chain has at most 64 links");
    f.kind = Figure::Kind::chain;
  } else {
    throw kind_error();
  }
  f.values = std::move(values);
  return f;
}

Value paint(Session& session, const Figure& figure) {
  if (session.painter == nullptr) throw NumberError("pictures cannot be drawn here");
  std::string svg = session.painter->svg(figure, session);
  std::string path = figure.path;
  if (path.empty()) {
    path = "draw-";
    path.append(std::to_string(session.statement_number));
    if (!session.pictures.empty()) path.append("-").append(std::to_string(session.pictures.size() + 1));
    path.append(".svg");
    std::error_code ec;
    if (std::filesystem::exists(path, ec))
      session.context.events.warn("draw: replacing the file " + path +
                                  " that was there before (a file name ending in .svg chooses another)");
  }
  try {
    write_file(path, svg, figure.force);
  } catch (const FileError& e) {
    throw NumberError(e.what());
  }
  session.transcript.add(TranscriptItem{TranscriptItem::Kind::picture, std::nullopt, svg, path, session.settings, {}});
  session.pictures.push_back(Picture{path, std::move(svg)});
  // the statement's pictures for --format json: the newest within max_statement_picture_bytes
  std::size_t bytes = 0;
  for (const Picture& p : session.pictures) bytes += p.svg.size();
  std::size_t dropped = 0;
  while (bytes > max_statement_picture_bytes && session.pictures.size() > 1) {
    bytes -= session.pictures.front().svg.size();
    session.pictures.erase(session.pictures.begin());
    ++dropped;
  }
  if (dropped > 0)
    session.context.events.note("the statement's pictures pass " +
                                std::to_string(max_statement_picture_bytes >> 20) +
                                " MiB: the oldest is left out of its output (its file is written)");
  session.last_picture = path;
  if (session.open_pictures && session.open_file) session.open_file(path);
  return Text{path};
}

namespace {

// The expressions of a :draw line, split at its top-level commas (outside brackets and strings).
std::vector<std::string> split_arguments(const std::string& text) {
  std::vector<std::string> out;
  int depth = 0;
  bool quoted = false;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    const char c = i < text.size() ? text[i] : ',';
    if (quoted) {
      if (c == '\\' && i + 1 < text.size()) ++i;
      else if (c == '"') quoted = false;
      continue;
    }
    if (c == '"') quoted = true;
    else if (c == '(' || c == '[') ++depth;
    else if ((c == ')' || c == ']') && depth > 0) --depth;
    else if (c == ',' && (depth == 0 || i == text.size())) {
      out.push_back(text.substr(start, i - start));
      start = i + 1;
    }
  }
  return out;
}

}  // namespace

// The interpreter has checked the arity its row declares (commands.cpp). The first word is the
// file when it ends in .svg; the rest of the line, its words joined again, is what draw(…) takes.
// A first word "force" lets the file replace a read-only one (files.hpp).
void draw_command(Session& session, const std::vector<std::string>& args, Output& out) {
  const bool force = args.size() > 1 && args[0] == k_force_word;
  const std::size_t shift = force ? 1 : 0;
  const std::string& file = args[shift];
  const bool named = file.size() > 4 && (file.ends_with(".svg") || file.ends_with(".SVG"));
  const int first = static_cast<int>(shift + (named ? 1 : 0));  // the first expression's word, for the caret
  std::string text;
  for (std::size_t i = static_cast<std::size_t>(first); i < args.size(); ++i)
    text += (text.empty() ? "" : " ") + args[i];
  if (text.empty()) throw CommandError("usage: " + find_command("draw")->usage() + " (what draw(...) takes)", 0);
  try {
    std::vector<Value> values;
    for (const std::string& piece : split_arguments(text)) {
      auto source = std::make_shared<const diag::Source>(":draw", piece);
      ParseResult parsed = parse(*source);
      if (parsed.statements.size() != 1 || !std::holds_alternative<ExprStmt>(parsed.statements[0].node)) {
        std::string why = "an expression to draw";
        if (parsed.statements.size() == 1)
          if (const auto* bad = std::get_if<Invalid>(&parsed.statements[0].node)) why = bad->diagnostic.message;
        throw CommandError(":draw wants expressions separated by commas: '" + piece + "': " + why, first);
      }
      values.push_back(Evaluator(session, source).evaluate(*std::get<ExprStmt>(parsed.statements[0].node).expr));
    }
    if (named) values.push_back(Text{args[shift]});
    if (force) values.push_back(Text{std::string(k_force_word)});
    out.value(paint(session, figure_of(values)));
  } catch (const EvalError& e) {
    if (e.interrupted) throw;  // the statement's, not the expression's
    throw CommandError(e.message, first);
  } catch (const number::NumberError& e) {
    throw CommandError(e.what(), first);
  }
}

void show_command(Session& session, const std::vector<std::string>&, Output& out) {
  if (session.last_picture.empty()) throw CommandError("no picture drawn yet: draw(…) or :draw first", 0);
  if (session.open_file && session.open_file(session.last_picture)) {
    out.text("opened " + session.last_picture + "\n");
    return;
  }
  out.text(session.last_picture + " (no viewer here: xdg-open is not installed)\n");
}

void export_command(Session& session, const std::vector<std::string>& args, Output& out) {
  // :export force FILE.html may replace a read-only file (files.hpp)
  const bool force = args.size() > 1 && args[0] == k_force_word;
  const std::size_t at = force ? 1 : 0;
  const std::string& path = args[at];
  if (!(path.size() > 5 && path.ends_with(".html")) && !(path.size() > 4 && path.ends_with(".htm")))
    throw CommandError("the page's file name must end in .html", static_cast<int>(at));
  if (session.painter == nullptr) throw CommandError("pages cannot be written here", -1);
  // the :export statement itself is no part of the page (the comments before it are)
  if (!session.transcript.empty() && session.transcript.back().input.starts_with(":export"))
    session.transcript.drop_last();
  // the title is the rest of the line, its words joined again, without its quotes
  std::string title;
  for (std::size_t i = at + 1; i < args.size(); ++i) title += (i > at + 1 ? " " : "") + args[i];
  if (title.size() >= 2 && title.front() == '"' && title.back() == '"') title = title.substr(1, title.size() - 2);
  std::string page = session.painter->page(session, title);
  try {
    write_file(path, page, force);
  } catch (const FileError& e) {
    throw CommandError(e.what(), static_cast<int>(at));
  }
  const auto statements = static_cast<std::size_t>(std::count_if(
      session.transcript.begin(), session.transcript.end(), [](const TranscriptEntry& e) { return !e.input.empty(); }));
  out.text("wrote " + path + " (" + std::to_string(statements) + (statements == 1 ? " statement" : " statements") +
           ")\n");
}

}  // namespace qc::lang
