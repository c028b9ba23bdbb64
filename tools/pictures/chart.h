// tools/pictures/chart.h — line charts as SVG and PNG: the pictures of
// `morph plot`, `morph quality --plot` and `morph demo`'s volume charts.
//
// One layout serves both formats: the SVG is text (axes, ticks, numbers, a
// legend, one <polyline> per series), the PNG is the same chart rasterised
// by tools/pictures/canvas.h (anti-aliased lines, text from stb_easy_font)
// and encoded by stb_image_write. Text in the PNG is ASCII: the bitmap font
// has nothing else, so "°" becomes " deg" and other non-ASCII characters
// become "?".
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "morph/status.h"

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

/// A chart: titles, axis labels, a legend with an optional note column, and
/// its series. The axes span the finite points of every series.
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

/// The chart as a PNG file's bytes (RGB, width × height). Fails when the
/// size is outside 16 … 16384 pixels either way.
Status renderPng(const PlotChart& chart, std::string* png);

/// Renders both and writes them atomically (morph::writeFileAtomic): nothing
/// is written unless both rendered; if the SVG cannot be written after the
/// PNG was, the PNG is removed again. `svg_path` may be empty (PNG only).
/// Errors name the file.
Status writeChart(const PlotChart& chart, const std::string& png_path, const std::string& svg_path);

}  // namespace morph::tools
