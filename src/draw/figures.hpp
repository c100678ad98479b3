// The pictures quatcalc draws, built from doubles and label texts (the printers format the labels
// in the document's notation, src/print/picture.cpp), each written as one standalone SVG.
//
// The palette: Okabe and Ito's colours for colour-blind readers ("Color Universal Design", 2008),
// one colour a kind of thing, the same in every picture:
//   axes x, y, z       vermillion #d55e00, bluish green #009e73, blue #0072b2 (the world frame in
//                      the same hues half white, thin; a moved frame full, thick, with arrow heads)
//   the rotation axis  black #000000 (a screw axis dashed black)
//   angles (the θ arc) sky blue #56b4e9
//   points             x orange #e69f00, its image R_q(x) or F(x) reddish purple #cc79a7
//   links, T           grey #606060
// Labels are the colour of their thing, a light one darkened for contrast (svg.hpp), and placed by
// the writer's placement step so that none lies on another or on a stroke.
//
// Where things land, so that a test can compute it without this code (geometry.hpp has the
// view's formula):
// - rotation_svg: 480×480, the origin at (240, 240), 160/max(1, ‖x‖) pixels a unit; the frames
//   have unit axes, the rotated frame's axis i ends at R(e_i).
// - frames_svg: 480×480. The key points are the origin, every frame's origin, the chain's points
//   and a pose's x and F(x); their bounding box's centre c goes to (240, 240); with ρ the largest distance of a key
//   point from c, the scale is 160/ρ pixels a unit and each frame's axes are 0.3ρ long (ρ = 0: 160
//   pixels a unit, axes 0.8 long).
// - strip_svg: panels of 150×230 side by side, frame k's origin at (75 + 150k, 95), 55 pixels a
//   unit, unit axes named x′ y′ z′; the rotation axis (black) 1.3 long; under each frame its t and
//   its angle θ from the first.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "draw/geometry.hpp"

namespace qc::draw {

inline constexpr std::array<const char*, 3> k_axis_colours = {"#d55e00", "#009e73", "#0072b2"};
inline constexpr std::array<const char*, 3> k_world_colours = {"#eaaf80", "#80cfb9", "#80b9d9"};
inline constexpr const char* k_rotation_axis_colour = "#000000";
inline constexpr const char* k_angle_colour = "#56b4e9";
inline constexpr const char* k_point_colour = "#e69f00";
inline constexpr const char* k_image_colour = "#cc79a7";
inline constexpr const char* k_link_colour = "#606060";

// A frame: its origin and the rotation that turns the world's axes into its own.
struct Frame {
  P3 origin;
  Q4 rotation;
};

struct RotationFigure {
  View view;
  std::string title, desc;
  Q4 q;              // of norm 1
  P3 axis{1, 0, 0};  // unit
  double angle = 0;  // θ, radians
  std::string axis_label, angle_label;
  bool has_point = false;
  P3 point, image;  // x and R(x)
  std::string point_label, image_label;
};
std::string rotation_svg(const RotationFigure& f);

struct FramesFigure {
  View view;
  std::string title, desc;
  std::vector<Frame> frames;  // drawn thick; labelled at their origins
  std::vector<std::string> frame_labels;
  std::vector<P3> chain;  // a polyline: the arm's links, or the path of the origin
  bool has_translation = false;
  P3 translation;  // an arrow from the origin to it
  std::string translation_label;
  bool has_point = false;
  P3 point, image;  // x and F(x): orange and purple, joined by a dashed line
  std::string point_label, image_label;
  bool has_screw = false;
  P3 screw_point, screw_direction;  // the screw axis: a dashed line, the direction a unit vector
  std::string screw_label;
  // With animate, frames are the key frames of one moving frame (frame_labels unused): SMIL
  // animates it through them in `seconds`, for ever.
  bool animate = false;
  double seconds = 4;
};
std::string frames_svg(const FramesFigure& f);
// The projection frames_svg uses (for its tests), and the length of the frames' axes.
Projection frames_projection(const FramesFigure& f, double* axis_length = nullptr);

struct StripFigure {
  View view;
  std::string title, desc;
  std::vector<Q4> frames;
  std::vector<std::string> labels;        // under each frame ("t = 1/4")
  std::vector<std::string> angle_labels;  // and its angle from the first ("θ = π/8")
  bool has_axis = false;                  // the axis the frames turn about, in the world
  P3 axis{0, 0, 1};
  std::string axis_label;  // beside the first panel's axis
};
std::string strip_svg(const StripFigure& f);

}  // namespace qc::draw
