// tools/pictures/filmstrip.cpp — rows of methods, frames across, and the superimposed
// cell: evaluation on the CPU, surfaces on the GPU, outlines and text here.
#include "filmstrip.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "canvas.h"
#include "colour_scale.h"
#include "morph/morph.h"
#include "morph/smooth_normals.h"
#include "raster.h"

namespace morph::tools {
namespace {

constexpr int kMinCell = 24;
constexpr float kAmbient = 0.35f;
constexpr float kOverlayOpacity = 0.35f;  // of each frame in the superimposed cell

std::string tLabel(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "t = %.3g", t);
  return buf;
}

}  // namespace

std::vector<MethodSpec> defaultMethods() {
  std::vector<MethodSpec> out;
  for (const char* name : {"linear", "paper", "keyed", "arap"}) {
    MethodSpec m;
    parseMethod(name, &m);
    out.push_back(m);
  }
  return out;
}

Status filmstripLayout(int width, int height, int rows, int frames, FilmstripLayout* out) {
  FilmstripLayout l;
  const int columns = frames + 1;
  const int top = 84, left = 104, pad = 12, gap = 6;
  // The superimposed column sits one gap further right than the others.
  const int gaps = columns * gap;
  const int cell = std::min((width - left - pad - gaps) / std::max(columns, 1),
                            (height - top - pad - (rows - 1) * gap) / std::max(rows, 1));
  if (rows < 1 || frames < 1 || cell < kMinCell)
    return Status::failure("--size " + std::to_string(width) + "x" + std::to_string(height) + " is too small for " +
                           std::to_string(rows) + " rows of " + std::to_string(columns) + " cells of at least " +
                           std::to_string(kMinCell) + " pixels");
  const int grid_w = columns * cell + gaps;
  // Centred in the width left beside the labels, right under the headings.
  const int x0 = left + (width - left - pad - grid_w) / 2, y0 = top;
  l.cells.assign(size_t(rows), std::vector<FilmstripLayout::Rect>(size_t(columns)));
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < columns; ++k)
      l.cells[r][k] = {x0 + k * (cell + gap) + (k == frames ? gap : 0), y0 + r * (cell + gap), cell, cell};
  l.title_y = 20;
  l.subtitle_y = 42;
  l.header_y = y0 - 14;
  l.label_x = x0 - 12;
  *out = std::move(l);
  return Status::success();
}

std::array<float, 3> frameColour(double t) {
  // blue → purple → orange: distinct at both ends and in the middle, and
  // light enough to shade.
  const std::array<float, 3> stops[3] = {{0.15f, 0.42f, 0.86f}, {0.62f, 0.34f, 0.76f}, {0.95f, 0.48f, 0.12f}};
  t = std::clamp(t, 0.0, 1.0);
  const int i = t < 0.5 ? 0 : 1;
  const float u = float(t < 0.5 ? 2.0 * t : 2.0 * t - 1.0);
  std::array<float, 3> c;
  for (int k = 0; k < 3; ++k) c[k] = stops[i][k] + (stops[i + 1][k] - stops[i][k]) * u;
  return c;
}

namespace {

/// The CPU frames of a film strip and what frames them.
struct StripFrames {
  std::vector<RasterMesh> meshes;  // meshes[r * frames + k]
  glm::dvec3 lo{INFINITY}, hi{-INFINITY};  // their union bounding box
  std::string plane;  // the paper's pipeline's plane, else axis's
  double diff_max = 0.0;  // with diff: the largest distance to the reference
};

/// With o.diff: each frame's values, its vertices' distances to `reference`'s
/// frame at the same t over the largest of them (all 0 when that is 0).
void diffValues(const Morph& reference, const FilmstripOptions& o, StripFrames* out) {
  std::vector<std::vector<float>> distances(out->meshes.size());
  double top = 0.0;
  for (int k = 0; k < o.frames; ++k) {
    const std::vector<glm::vec3> ref = reference.frame(float(k) / float(o.frames - 1));
    for (size_t r = 0; r < o.methods.size(); ++r) {
      const RasterMesh& mesh = out->meshes[r * o.frames + k];
      std::vector<float>& d = distances[r * o.frames + k];
      d.resize(mesh.positions.size());
      for (size_t i = 0; i < d.size(); ++i) {
        d[i] = float(glm::length(glm::dvec3(mesh.positions[i]) - glm::dvec3(ref[i])));
        top = std::max(top, double(d[i]));
      }
    }
  }
  for (size_t m = 0; m < out->meshes.size(); ++m) {
    for (float& v : distances[m]) v = top > 0.0 ? float(v / top) : 0.0f;
    out->meshes[m].values = std::move(distances[m]);
  }
  out->diff_max = top;
}

/// Frames of every row, on the CPU, each from its method's Morph, with
/// smooth normals.
Status evaluateFrames(const MeshPair& pair, const PlanOptions& plan_options, const FilmstripOptions& o,
                      StripFrames* out) {
  const VertexFaces vertex_faces = buildVertexFaces(pair.vertexCount(), pair.triangles);
  glm::dvec3 lo(INFINITY), hi(-INFINITY);
  std::string plane, axis_plane;
  std::vector<Morph> morphs;  // one per row (and the diff method's last), plans shared by kind of centres
  std::vector<MethodSpec> methods = o.methods;
  if (o.diff) methods.push_back(o.diff_method);
  if (Status s = Morph::createAll(pair, methods, plan_options, &morphs); !s) return s;
  for (size_t r = 0; r < o.methods.size(); ++r) {
    const Morph& morph = morphs[r];
    const MethodSpec& m = morph.method();
    if (m.usesPlanes()) plane = morph.plan().report.chosenTrial().plane.name;
    if (m.centres() == Centres::VertexAxis) axis_plane = morph.plan().report.chosenTrial().plane.name;
    for (int k = 0; k < o.frames; ++k) {
      const float t = float(k) / float(o.frames - 1);
      RasterMesh mesh;
      mesh.positions = morph.frame(t);
      mesh.normals.resize(mesh.positions.size());
      smoothNormals(mesh.positions.data(), pair.triangles, vertex_faces, mesh.normals.data());
      for (const glm::vec3& p : mesh.positions) {
        lo = glm::min(lo, glm::dvec3(p));
        hi = glm::max(hi, glm::dvec3(p));
      }
      out->meshes.push_back(std::move(mesh));
    }
  }
  if (plane.empty()) plane = axis_plane;
  if (!(lo.x <= hi.x)) lo = hi = glm::dvec3(0.0);  // no vertices
  if (o.diff) diffValues(morphs.back(), o, out);
  out->lo = lo;
  out->hi = hi;
  out->plane = plane;
  return Status::success();
}

/// The draws of every cell: the frame cells, then every frame over the
/// others in the last cell of each row.
std::vector<RasterDraw> cellDraws(const FilmstripLayout& layout, const Camera& camera, const FilmstripOptions& o) {
  const int rows = int(o.methods.size());
  std::vector<RasterDraw> draws;
  for (int r = 0; r < rows; ++r) {
    for (int k = 0; k <= o.frames; ++k) {
      const FilmstripLayout::Rect& c = layout.cells[r][k];
      const int first = k < o.frames ? k : 0, last = k < o.frames ? k : o.frames - 1;
      for (int f = first; f <= last; ++f) {
        RasterDraw d;
        d.mesh = size_t(r * o.frames + f);
        d.x = c.x, d.y = c.y, d.width = c.width, d.height = c.height;
        d.view_proj = camera.view_proj;
        d.light = -camera.forward;  // a headlight
        d.ambient = kAmbient;
        const auto colour = frameColour(double(f) / (o.frames - 1));
        d.colour = {colour[0], colour[1], colour[2], k < o.frames ? 1.0f : kOverlayOpacity};
        d.clear_depth = k == o.frames;
        draws.push_back(d);
      }
    }
  }
  return draws;
}

/// Silhouette outlines in the superimposed cell: the pixels of frame k's
/// own cell that are covered and have an uncovered pixel within `radius`.
void outlineSilhouettes(const FilmstripLayout& layout, const FilmstripOptions& o, std::vector<uint8_t>* pixels) {
  std::vector<uint8_t>& rgba = *pixels;
  const int rows = int(o.methods.size());
  const int cell = layout.cells[0][0].width;
  const int radius = cell >= 160 ? 2 : 1;
  auto covered = [&](int x, int y) { return rgba[(size_t(y) * o.width + x) * 4 + 3] >= 128; };
  for (int r = 0; r < rows; ++r) {
    const FilmstripLayout::Rect& s = layout.cells[r][o.frames];
    for (int k = 0; k < o.frames; ++k) {
      const FilmstripLayout::Rect& c = layout.cells[r][k];
      auto colour = frameColour(double(k) / (o.frames - 1));
      for (float& v : colour) v *= 0.8f;  // a little darker than the fill
      for (int y = 0; y < cell; ++y)
        for (int x = 0; x < cell; ++x) {
          if (!covered(c.x + x, c.y + y)) continue;
          bool edge = false;
          for (int dy = -radius; dy <= radius && !edge; ++dy)
            for (int dx = -radius; dx <= radius && !edge; ++dx) {
              const int nx = x + dx, ny = y + dy;
              edge = nx < 0 || ny < 0 || nx >= cell || ny >= cell || !covered(c.x + nx, c.y + ny);
            }
          if (!edge) continue;
          uint8_t* p = &rgba[(size_t(s.y + y) * o.width + s.x + x) * 4];
          for (int ch = 0; ch < 3; ++ch) p[ch] = uint8_t(std::lround(colour[ch] * 255.0f));
          p[3] = 255;
        }
    }
  }
}

/// The title as drawn and its scale: smaller to fit the width, down to 1.5
/// pixels per font unit, then cut with "…".
std::string fitTitle(const std::string& title, int width, double* scale) {
  const double avail = width - 16.0;
  *scale = std::clamp(avail / std::max(1.0, fontWidth(title, true)), 1.5, 2.2);
  return fitLine(title, *scale, avail, true);
}

/// The line under the title: what the colours mean (with diff, the legend).
void drawSubtitle(const FilmstripLayout& layout, const FilmstripOptions& o, double diff_max, double diagonal,
                  Canvas* canvas) {
  const Rgb muted{95, 95, 95};
  if (o.diff) {
    char top[96];
    std::snprintf(top, sizeof top, "%.3g (%.3g %% of the diagonal)", diff_max,
                  diagonal > 0 ? 100.0 * diff_max / diagonal : 0.0);
    const std::string caption = std::string("view ") + toString(o.view) + "; colour: each vertex's distance to " +
                                o.diff_method.name() + " at the same t";
    const double scale = std::min(1.5, (o.width - 16) / std::max(1.0, fontWidth(caption + top) + 110.0));
    drawScaleLegend(canvas, o.width / 2.0, layout.subtitle_y, caption, top, 80 * scale, 6 * scale, scale);
    return;
  }
  const std::string subtitle = std::string("view ") + toString(o.view) +
                               ", one camera for all cells; colour by t: blue 0, purple 0.5, orange 1; "
                               "last column: all frames superimposed";
  const double subtitle_scale = std::min(1.5, (o.width - 16) / std::max(1.0, fontWidth(subtitle)));
  canvas->text(subtitle, o.width / 2.0, layout.subtitle_y, subtitle_scale, Align::Centre, false, muted);
}

/// Title, subtitle, column headings and row labels.
void drawStripText(const FilmstripLayout& layout, const FilmstripOptions& o, const std::string& title,
                   double title_scale, Canvas* canvas) {
  const int rows = int(o.methods.size());
  const int cell = layout.cells[0][0].width;
  const Rgb text{30, 30, 30};
  canvas->text(title, o.width / 2.0, layout.title_y, title_scale, Align::Centre, false, {0, 0, 0}, true);
  const double label_scale = std::clamp(cell / 90.0, 1.2, 2.2);
  for (int k = 0; k <= o.frames; ++k) {
    const FilmstripLayout::Rect& c = layout.cells[0][k];
    const std::string heading = k < o.frames ? tLabel(double(k) / (o.frames - 1)) : "all frames";
    const double fit = (c.width - 2.0) / std::max(1.0, fontWidth(heading));  // no wider than its cell
    canvas->text(heading, c.x + c.width / 2.0, layout.header_y, std::min({label_scale, 1.8, fit}), Align::Centre,
                 false, text);
  }
  for (int r = 0; r < rows; ++r) {
    const FilmstripLayout::Rect& c = layout.cells[r][0];
    canvas->text(o.methods[r].name(), layout.label_x, c.y + c.height / 2.0, label_scale, Align::Right, false, text,
                 true);
  }
}

}  // namespace

Status renderFilmstrip(vk::Context& context, const MeshPair& pair, const PlanOptions& plan_options,
                       const FilmstripOptions& o, Filmstrip* out) {
  if (o.frames < 2 || o.frames > 16)
    return Status::failure("-n must be between 2 and 16 (got " + std::to_string(o.frames) + ")");
  if (o.methods.empty()) return Status::failure("--method: no method given");
  const int rows = int(o.methods.size());
  FilmstripLayout layout;
  if (Status s = filmstripLayout(o.width, o.height, rows, o.frames, &layout); !s) return s;

  StripFrames frames;
  if (Status s = evaluateFrames(pair, plan_options, o, &frames); !s) return s;
  std::vector<uint32_t> indices;
  indices.reserve(pair.triangles.size() * 3);
  for (const Triangle& tri : pair.triangles)
    for (int c = 0; c < 3; ++c) indices.push_back(tri[c]);

  std::vector<const std::vector<glm::vec3>*> points;
  for (const RasterMesh& m : frames.meshes) points.push_back(&m.positions);
  const Camera camera = framePoints(points, o.view, 1.0, kFilmstripMargin);
  const std::vector<RasterDraw> draws = cellDraws(layout, camera, o);
  std::unique_ptr<Rasteriser> raster;
  if (Status s = Rasteriser::create(context, o.width, o.height, &raster); !s) return s;
  std::vector<uint8_t> rgba;
  if (Status s = raster->render(indices, frames.meshes, draws, {1.0f, 1.0f, 1.0f}, &rgba); !s) return s;
  outlineSilhouettes(layout, o, &rgba);

  Canvas canvas(o.width, o.height);
  for (int y = 0; y < o.height; ++y)
    for (int x = 0; x < o.width; ++x) {
      const uint8_t* p = &rgba[(size_t(y) * o.width + x) * 4];
      if (p[0] != 255 || p[1] != 255 || p[2] != 255) canvas.blend(x, y, {p[0], p[1], p[2]}, 1.0);
    }
  double title_scale = 1.0;
  const std::string title = fitTitle(o.title, o.width, &title_scale);
  drawStripText(layout, o, title, title_scale, &canvas);
  drawSubtitle(layout, o, frames.diff_max, glm::length(frames.hi - frames.lo), &canvas);

  Filmstrip result;
  result.width = o.width;
  result.height = o.height;
  result.rgb = canvas.bytes();
  if (Status s = canvas.png(&result.png); !s) return s;
  result.layout = std::move(layout);
  result.plane = frames.plane;
  result.box_lo = frames.lo;
  result.box_hi = frames.hi;
  result.title = title;
  result.diff_max = frames.diff_max;
  *out = std::move(result);
  return Status::success();
}

}  // namespace morph::tools
