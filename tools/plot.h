// tools/plot.h — line charts as SVG and PNG, and the volume-over-time chart of
// `morph plot` and `morph demo` (the paper's Fig. 4 for any mesh pair).
//
// One layout serves both formats: the SVG is text (axes, ticks, numbers, a
// legend, one <polyline> per series), the PNG is the same chart rasterised
// here (anti-aliased lines, text from stb_easy_font) and encoded by
// stb_image_write. Text in the PNG is ASCII: the bitmap font has nothing else,
// so "°" becomes " deg" and other non-ASCII characters become "?".
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "morph/mesh.h"
#include "morph/morph.h"
#include "morph/status.h"
#include "filmstrip.h"

namespace morph::tools {

/// One curve of a chart.
struct PlotSeries {
  std::string name;
  std::array<uint8_t, 3> colour{0, 0, 0};
  std::vector<std::array<double, 2>> points;  ///< (x, y); non-finite points are skipped
  double width = 2.0;   ///< line width in pixels at 960 × 600 (scaled with the chart)
  bool dashed = false;
  std::string note;     ///< shown right-aligned after the name in the legend (e.g. "18.15%")
};

struct PlotChart {
  std::string title, subtitle, x_label, y_label;
  std::string legend_title;  ///< heading of the legend (may be empty)
  std::string note_title;    ///< heading of the legend's note column (may be empty)
  std::vector<std::string> footnotes;  ///< small lines under the legend
  std::vector<PlotSeries> series;  ///< drawn in order: later series on top
  int width = 960, height = 600;
};

/// The chart as an SVG document.
std::string renderSvg(const PlotChart& chart);

/// The chart as a PNG file's bytes (RGB, width × height).
Status renderPng(const PlotChart& chart, std::string* png);

/// Renders both and writes them atomically (morph::writeFileAtomic): nothing
/// is written unless both rendered; if the SVG cannot be written after the
/// PNG was, the PNG is removed again. `svg_path` may be empty (PNG only).
/// Errors name the file.
Status writeChart(const PlotChart& chart, const std::string& png_path, const std::string& svg_path);

/// Capped volumes over t for linear and the circular methods.
struct VolumeCurves {
  std::vector<double> t;
  double volume_initial = 0.0, volume_target = 0.0;
  struct Curve {
    std::string name;             ///< "linear", "paper", "uniform", "axis", "midpoint", "arap"
    std::vector<double> volume;   ///< one per t
    double max_deviation = 0.0;   ///< max |V(t) − lerp(V0, V1, t)| / mean |V|
  };
  std::vector<Curve> curves;      ///< in the order of the methods asked for
  /// The plane the paper's pipeline chose when linear, paper or uniform is
  /// among the methods; else the single trial of the first plan built ("per-vertex
  /// axes", "ARAP midpoint arcs"), or "none" for arap alone.
  std::string plane;
  size_t triangles = 0;
};

/// Evaluates `frames` frames, t = k/(frames − 1), of each of `methods`
/// (morph/morph.h parseMethodList: at least one, no repeats), each from its
/// own Morph (options as given; the method sets the centres), measuring
/// capped volumes. V0 and V1 are the capped volumes of the pair. Fails with
/// one line (preprocessing, frames < 2, no method); an ARAP failure is
/// returned as morph/arap.h words it (see explainArapFailure in tools/run.h).
Status volumeCurves(const MeshPair& pair, const PlanOptions& options, const std::vector<MethodSpec>& methods,
                    int frames, VolumeCurves* out);

/// The volume-over-time chart: y = 100·V(t)/mean(|V0|, |V1|) in %, one
/// series per curve and the reference lerp(V0, V1, t) dashed on top.
PlotChart volumeChart(const VolumeCurves& curves, const std::string& title, int width = 960,
                      int height = 600);

}  // namespace morph::tools
