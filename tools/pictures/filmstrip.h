// tools/pictures/filmstrip.h — the picture of `morph render` and `morph demo`: a morph
// rasterised as one row per method (linear and the circular methods), N
// frames across, and a last cell per row with all its frames superimposed,
// like the third rows of the paper's Figs 5–7.
//
// Positions come from the CPU reference evaluator (morph/evaluate.h: the
// definition of the result), normals from morph/smooth_normals.h; the
// surfaces are drawn by tools/raster.h on the Vulkan device. One orthographic
// camera (tools/camera.h) frames the union bounding box of every frame of
// every row as tightly as their projections allow, so that sizes compare
// across the whole picture. Frame k is coloured by t_k (blue at t = 0, purple
// at 0.5, orange at 1), or with `diff` each vertex by its distance to the
// diff method's vertex at the same t (tools/pictures/colour_scale.h, one
// scale for the whole picture, its legend under the title); the superimposed
// cell draws every frame translucent (each hidden only by itself), coloured
// as in its own cell, and outlines each frame's silhouette in its colour by t.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "morph/mesh.h"
#include "morph/morph.h"
#include "morph/status.h"
#include "camera.h"

namespace morph::vk {
class Context;
}

namespace morph::tools {

/// The camera's margin (tools/camera.h frameBox) in every cell: the framed
/// box fills 1 − kFilmstripMargin of the cell's half-width from the centre.
constexpr double kFilmstripMargin = 0.04;

/// The default rows: linear (the baseline), paper (the yardstick), keyed (the
/// default method) and arap (the reference it follows).
std::vector<MethodSpec> defaultMethods();

struct FilmstripOptions {
  std::vector<MethodSpec> methods = defaultMethods();  ///< one row each, in order
  int frames = 5;          ///< frame cells per row, t_k = k/(frames − 1); 2 … 16
  View view = View::Iso;
  int width = 1280, height = 860;  ///< the picture, pixels
  std::string title;       ///< top line (UTF-8), made smaller and then cut with "…" to fit
  bool diff = false;       ///< colour the frames by their distance to diff_method's
  MethodSpec diff_method;  ///< with diff: the reference method (e.g. arap)
};

/// Where everything goes in a width × height picture, pixels, y down.
struct FilmstripLayout {
  struct Rect {
    int x = 0, y = 0, width = 0, height = 0;
  };
  /// cells[row][k]: frame k for k < frames, the superimposed cell at k = frames.
  /// Square, all the same size, at least 2 pixels apart.
  std::vector<std::vector<Rect>> cells;
  int title_y = 0;      ///< vertical centre of the title line
  int subtitle_y = 0;   ///< … of the line under it
  int header_y = 0;     ///< … of the column headings
  int label_x = 0;      ///< right end of the row labels
};

/// The layout for `rows` × (`frames` + 1) cells; fails (naming --size) when
/// a cell would be under 24 pixels.
Status filmstripLayout(int width, int height, int rows, int frames, FilmstripLayout* out);

/// The colour of the frame at t (RGB in [0, 1]).
std::array<float, 3> frameColour(double t);

struct Filmstrip {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;   ///< width × height × 3 bytes, rows top to bottom
  std::string png;            ///< the same picture as a PNG file's bytes
  FilmstripLayout layout;
  std::string plane;          ///< the transformation plane the paper's pipeline chose
  glm::dvec3 box_lo{0.0}, box_hi{0.0};  ///< the union bounding box of the frames
  std::string title;          ///< the title as drawn (cut to fit)
  double diff_max = 0.0;      ///< with diff: the largest distance (world units), the scale's top
};

/// Builds the plans for `pair` with `plan_options` (its centres are set per
/// row), evaluates the frames on the CPU and renders the picture on
/// `context`'s device. Fails with one line (bad options, preprocessing,
/// device errors); nothing is written anywhere.
Status renderFilmstrip(vk::Context& context, const MeshPair& pair, const PlanOptions& plan_options,
                       const FilmstripOptions& options, Filmstrip* out);

}  // namespace morph::tools
