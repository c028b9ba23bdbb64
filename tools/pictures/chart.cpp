// tools/pictures/chart.cpp — line charts: one layout (a Scene of lines,
// polylines and text in pixels), written as SVG text or drawn on a Canvas
// and encoded as PNG.
#include "chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "canvas.h"
#include "morph/io.h"

namespace morph::tools {
namespace {

constexpr Rgb kBlack{0, 0, 0}, kText{30, 30, 30}, kAxis{70, 70, 70}, kGrid{228, 228, 228}, kMuted{95, 95, 95};

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string hex(const Rgb& c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c[0], c[1], c[2]);
  return buf;
}

// --- layout: one for both formats -----------------------------------------

struct Text {
  std::string text;     // UTF-8 (SVG); ascii for the PNG is derived
  double x, y;          // anchor; y is the vertical centre of the capitals
  double scale;         // font units → pixels (PNG); the SVG font size follows
  Align align = Align::Left;
  bool vertical = false;  // turned 90° counter-clockwise (reads bottom to top)
  Rgb colour = kText;
  bool bold = false;
};

struct Line {
  double x0, y0, x1, y1, width;
  Rgb colour;
  bool dashed = false;
};

struct Polyline {
  std::vector<std::array<double, 2>> points;  // pixels
  double width;
  Rgb colour;
  bool dashed;
};

struct Scene {
  int width = 0, height = 0;
  double unit = 1.0;
  double left = 0, right = 0, top = 0, bottom = 0;  // the plot rectangle
  std::vector<Line> grid, axes;
  std::vector<Polyline> curves;
  std::vector<Line> swatches;
  std::vector<Text> texts;
};

double niceStep(double span, int target) {
  const double raw = span / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw * (1 - 1e-9)) return m * mag;
  return 10 * mag;
}

int decimalsFor(double step) {
  int d = 0;
  for (double s = step; d < 8 && std::abs(s - std::round(s)) > 1e-6 * std::max(1.0, s); s *= 10) ++d;
  return d;
}

std::string tickLabel(double v, double step, int decimals) {
  if (std::abs(v) < step * 1e-6) v = 0.0;
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

struct Axis {
  double lo, hi, step;
  int decimals;
  std::vector<double> ticks;
};

Axis makeAxis(double lo, double hi, int target, bool pad) {
  if (!(hi >= lo)) lo = hi = 0.0;
  double span = hi - lo;
  const double mid = 0.5 * (lo + hi);
  const double min_span = std::max(std::abs(mid) * 2e-3, 1e-12);
  if (span < min_span) {
    lo = mid - 0.5 * min_span;
    hi = mid + 0.5 * min_span;
    span = min_span;
  }
  if (pad) {
    lo -= 0.05 * span;
    hi += 0.05 * span;
  }
  Axis a;
  a.step = niceStep(hi - lo, target);
  if (pad) {
    lo = std::floor(lo / a.step + 1e-9) * a.step;
    hi = std::ceil(hi / a.step - 1e-9) * a.step;
  }
  a.lo = lo;
  a.hi = hi;
  a.decimals = decimalsFor(a.step);
  for (double k = std::ceil(lo / a.step - 1e-9); k * a.step <= hi + 1e-9 * a.step; k += 1) a.ticks.push_back(k * a.step);
  return a;
}

/// Fits one line of text into `avail` pixels: smaller (down to `min_scale`),
/// then cut at its end with "…" (fitLine); `bold`: as drawn in bold.
void fitText(std::string* text, double* scale, double avail, double min_scale, bool bold = false) {
  const double w = fontWidth(*text, bold);
  if (w * *scale <= avail) return;
  *scale = std::max(min_scale, avail / std::max(w, 1.0));
  *text = fitLine(*text, *scale, avail, bold);
}

/// The axes over the finite points of every series: x exactly, y padded.
void dataAxes(const PlotChart& chart, Axis* ax, Axis* ay) {
  double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
  for (const PlotSeries& series : chart.series)
    for (const auto& p : series.points) {
      if (!std::isfinite(p[0]) || !std::isfinite(p[1])) continue;
      xmin = std::min(xmin, p[0]);
      xmax = std::max(xmax, p[0]);
      ymin = std::min(ymin, p[1]);
      ymax = std::max(ymax, p[1]);
    }
  if (!(xmax >= xmin)) xmin = 0, xmax = 1;
  if (!(ymax >= ymin)) ymin = 0, ymax = 1;
  *ax = makeAxis(xmin, xmax, 10, false);
  *ay = makeAxis(ymin, ymax, 7, true);
}

/// The layout's sizes in pixels, shared by its steps.
struct Metrics {
  double u = 1.0;      // pixels per pixel of the 960 × 600 chart
  double label = 2.0;  // font scale of tick labels, axis labels, legend
  double swatch = 32, gap = 10, legend_w = 0;
};

/// The plot rectangle: margins from what has to fit beside the plot (the y
/// tick numbers on the left, the legend on the right).
void placePlot(const PlotChart& chart, const Axis& ay, Metrics* m, Scene* s) {
  const double u = m->u, label = m->label;
  double tick_w = 0;
  for (double v : ay.ticks) tick_w = std::max(tick_w, fontWidth(tickLabel(v, ay.step, ay.decimals)) * label);
  double name_w = fontWidth(chart.legend_title) * label, note_w = fontWidth(chart.note_title) * label;
  for (const PlotSeries& series : chart.series) {
    name_w = std::max(name_w, fontWidth(series.name) * label);
    note_w = std::max(note_w, fontWidth(series.note) * label);
  }
  m->swatch = 32 * u;
  m->gap = 10 * u;
  m->legend_w = m->swatch + m->gap + name_w + (note_w > 0 ? 18 * u + note_w : 0);
  s->left = 20 * u + 7 * label + 18 * u + tick_w + 10 * u;
  s->right = chart.width - (m->legend_w + 45 * u);
  s->top = (chart.subtitle.empty() ? 56 : 78) * u;
  s->bottom = chart.height - 62 * u;
  if (s->right - s->left < 0.4 * chart.width) s->right = s->left + 0.4 * chart.width;  // very long names: overflow the legend
}

/// Title and subtitle, centred on the whole picture.
void addTitles(const PlotChart& chart, const Metrics& m, Scene* s) {
  const double u = m.u;
  std::string title = chart.title, subtitle = chart.subtitle;
  double title_scale = 2.5 * u, sub_scale = 1.75 * u;
  fitText(&title, &title_scale, chart.width - 30 * u, 1.0, true);
  fitText(&subtitle, &sub_scale, chart.width - 30 * u, 1.0);
  s->texts.push_back({title, chart.width / 2.0, 24 * u, title_scale, Align::Centre, false, kBlack, true});
  if (!subtitle.empty()) s->texts.push_back({subtitle, chart.width / 2.0, 50 * u, sub_scale, Align::Centre, false, kMuted});
}

/// Data coordinates to pixels in the plot rectangle.
struct Mapping {
  const Scene& s;
  const Axis &ax, &ay;
  double x(double v) const { return s.left + (v - ax.lo) / (ax.hi - ax.lo) * (s.right - s.left); }
  double y(double v) const { return s.bottom - (v - ay.lo) / (ay.hi - ay.lo) * (s.bottom - s.top); }
};

/// Grid, ticks and their numbers, the frame and the axis labels.
void addAxes(const PlotChart& chart, const Axis& ax, const Axis& ay, const Metrics& m, Scene* s) {
  const double u = m.u, label = m.label;
  const Mapping map{*s, ax, ay};
  const double tick = 6 * u, thin = std::max(1.0, u);
  for (double v : ax.ticks) {
    const double x = map.x(v);
    s->grid.push_back({x, s->top, x, s->bottom, thin, kGrid});
    s->axes.push_back({x, s->bottom, x, s->bottom + tick, thin, kAxis});
    s->texts.push_back({tickLabel(v, ax.step, ax.decimals), x, s->bottom + tick + 6 * u + 3.5 * label, label, Align::Centre});
  }
  for (double v : ay.ticks) {
    const double y = map.y(v);
    s->grid.push_back({s->left, y, s->right, y, thin, kGrid});
    s->axes.push_back({s->left - tick, y, s->left, y, thin, kAxis});
    s->texts.push_back({tickLabel(v, ay.step, ay.decimals), s->left - tick - 5 * u, y, label, Align::Right});
  }
  // The frame.
  s->axes.push_back({s->left, s->bottom, s->right, s->bottom, thin, kAxis});
  s->axes.push_back({s->left, s->top, s->right, s->top, thin, kAxis});
  s->axes.push_back({s->left, s->top, s->left, s->bottom, thin, kAxis});
  s->axes.push_back({s->right, s->top, s->right, s->bottom, thin, kAxis});

  // Axis labels.
  s->texts.push_back({chart.x_label, 0.5 * (s->left + s->right), chart.height - 16 * u, label, Align::Centre});
  std::string y_label = chart.y_label;
  double y_scale = label;
  fitText(&y_label, &y_scale, s->bottom - s->top, 1.0);
  s->texts.push_back({y_label, 20 * u + 3.5 * y_scale, 0.5 * (s->top + s->bottom), y_scale, Align::Centre, true});
}

/// One polyline per series, in pixels.
void addCurves(const PlotChart& chart, const Axis& ax, const Axis& ay, const Metrics& m, Scene* s) {
  const Mapping map{*s, ax, ay};
  for (const PlotSeries& series : chart.series) {
    Polyline line{{}, series.width * m.u, series.colour, series.dashed};
    for (const auto& p : series.points)
      if (std::isfinite(p[0]) && std::isfinite(p[1])) line.points.push_back({map.x(p[0]), map.y(p[1])});
    s->curves.push_back(std::move(line));
  }
}

/// The legend right of the plot: headings, a swatch, name and note per
/// series, then the footnotes.
void addLegend(const PlotChart& chart, const Metrics& m, Scene* s) {
  const double u = m.u, label = m.label, swatch = m.swatch, gap = m.gap;
  const double lx = s->right + 25 * u, lr = lx + m.legend_w, row = 28 * u;
  double y = s->top + 10 * u;
  if (!chart.legend_title.empty() || !chart.note_title.empty()) {
    s->texts.push_back({chart.legend_title, lx + swatch + gap, y, label, Align::Left, false, kMuted});
    s->texts.push_back({chart.note_title, lr, y, label, Align::Right, false, kMuted});
    y += row;
  }
  for (const PlotSeries& series : chart.series) {
    s->swatches.push_back({lx, y, lx + swatch, y, series.width * u, series.colour, series.dashed});
    s->texts.push_back({series.name, lx + swatch + gap, y, label, Align::Left});
    if (!series.note.empty()) s->texts.push_back({series.note, lr, y, label, Align::Right});
    y += row;
  }
  const double small = 1.5 * u;
  y += 0.25 * row;
  for (const std::string& line : chart.footnotes) {
    std::string text = line;
    double scale = small;
    fitText(&text, &scale, chart.width - 10 * u - lx, 1.0);
    s->texts.push_back({text, lx, y, scale, Align::Left, false, kMuted});
    y += 17 * u;
  }
}

Scene layout(const PlotChart& chart) {
  Scene s;
  s.width = chart.width;
  s.height = chart.height;
  Metrics m;
  m.u = std::min(chart.width / 960.0, chart.height / 600.0);
  m.label = 2.0 * m.u;
  s.unit = m.u;
  Axis ax, ay;
  dataAxes(chart, &ax, &ay);
  placePlot(chart, ay, &m, &s);
  addTitles(chart, m, &s);
  addAxes(chart, ax, ay, m, &s);
  addCurves(chart, ax, ay, m, &s);
  addLegend(chart, m, &s);
  return s;
}

/// Dash pattern (on, off) in pixels for a line of this width.
std::array<double, 2> dashPattern(double width, double unit) {
  return {std::max(7.0 * unit, 3.5 * width), std::max(5.0 * unit, 2.5 * width)};
}

// --- SVG ------------------------------------------------------------------

std::string f1(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

std::string svgOf(const Scene& s) {
  std::string o;
  o += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(s.width) + "\" height=\"" +
       std::to_string(s.height) + "\" viewBox=\"0 0 " + std::to_string(s.width) + " " + std::to_string(s.height) +
       "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n";
  o += "<rect x=\"0\" y=\"0\" width=\"" + std::to_string(s.width) + "\" height=\"" + std::to_string(s.height) +
       "\" fill=\"#ffffff\"/>\n";
  auto line = [&](const Line& l) {
    o += "<line x1=\"" + f1(l.x0) + "\" y1=\"" + f1(l.y0) + "\" x2=\"" + f1(l.x1) + "\" y2=\"" + f1(l.y1) +
         "\" stroke=\"" + hex(l.colour) + "\" stroke-width=\"" + f1(l.width) + "\"";
    if (l.dashed) {
      const auto d = dashPattern(l.width, s.unit);
      o += " stroke-dasharray=\"" + f1(d[0]) + " " + f1(d[1]) + "\"";
    } else {
      o += " stroke-linecap=\"round\"";
    }
    o += "/>\n";
  };
  o += "<g id=\"grid\">\n";
  for (const Line& l : s.grid) line(l);
  o += "</g>\n<g id=\"axes\">\n";
  for (const Line& l : s.axes) line(l);
  o += "</g>\n<clipPath id=\"plot-area\"><rect x=\"" + f1(s.left) + "\" y=\"" + f1(s.top - 1) + "\" width=\"" +
       f1(s.right - s.left) + "\" height=\"" + f1(s.bottom - s.top + 2) + "\"/></clipPath>\n";
  o += "<g id=\"curves\" clip-path=\"url(#plot-area)\" fill=\"none\" stroke-linejoin=\"round\" "
       "stroke-linecap=\"round\">\n";
  for (const Polyline& p : s.curves) {
    o += "<polyline stroke=\"" + hex(p.colour) + "\" stroke-width=\"" + f1(p.width) + "\"";
    if (p.dashed) {
      const auto d = dashPattern(p.width, s.unit);
      o += " stroke-dasharray=\"" + f1(d[0]) + " " + f1(d[1]) + "\"";
    }
    o += " points=\"";
    for (size_t i = 0; i < p.points.size(); ++i) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%s%.2f,%.2f", i ? " " : "", p.points[i][0], p.points[i][1]);
      o += buf;
    }
    o += "\"/>\n";
  }
  o += "</g>\n<g id=\"legend\">\n";
  for (const Line& l : s.swatches) line(l);
  o += "</g>\n<g id=\"text\">\n";
  for (const Text& t : s.texts) {
    if (t.text.empty()) continue;
    // The bitmap font's capitals are 7 units high; a sans-serif's are ~0.72 em.
    const double size = std::round(7.0 * t.scale / 0.72 * 0.8 * 10) / 10;
    const char* anchor = t.align == Align::Left ? "start" : t.align == Align::Centre ? "middle" : "end";
    const double shift = 0.36 * size;  // from the capitals' centre to the baseline
    o += "<text";
    if (t.vertical) {
      o += " x=\"" + f1(t.x + shift) + "\" y=\"" + f1(t.y) + "\" transform=\"rotate(-90 " + f1(t.x + shift) + " " +
           f1(t.y) + ")\"";
    } else {
      o += " x=\"" + f1(t.x) + "\" y=\"" + f1(t.y + shift) + "\"";
    }
    o += " font-size=\"" + f1(size) + "\" text-anchor=\"" + anchor + "\" fill=\"" + hex(t.colour) + "\"";
    if (t.bold) o += " font-weight=\"bold\"";
    o += ">" + xmlEscape(t.text) + "</text>\n";
  }
  o += "</g>\n</svg>\n";
  return o;
}

// --- PNG ------------------------------------------------------------------

/// Segments of a polyline, split into dashes when asked.
std::vector<std::array<double, 4>> segmentsOf(const std::vector<std::array<double, 2>>& pts, bool dashed,
                                              std::array<double, 2> pattern) {
  std::vector<std::array<double, 4>> out;
  if (pts.size() == 1) out.push_back({pts[0][0], pts[0][1], pts[0][0], pts[0][1]});
  double phase = 0.0;  // position within the current on+off period
  const double period = pattern[0] + pattern[1];
  for (size_t i = 1; i < pts.size(); ++i) {
    const double x0 = pts[i - 1][0], y0 = pts[i - 1][1], dx = pts[i][0] - x0, dy = pts[i][1] - y0;
    const double len = std::sqrt(dx * dx + dy * dy);
    if (!dashed) {
      out.push_back({x0, y0, pts[i][0], pts[i][1]});
      continue;
    }
    double a = 0.0;
    while (a < len) {
      const bool on = phase < pattern[0];
      const double step = std::min(len - a, (on ? pattern[0] : period) - phase);
      if (on && len > 0) {
        const double t0 = a / len, t1 = (a + step) / len;
        out.push_back({x0 + t0 * dx, y0 + t0 * dy, x0 + t1 * dx, y0 + t1 * dy});
      }
      a += step;
      phase += step;
      if (phase >= period - 1e-9) phase = 0.0;
    }
  }
  return out;
}

void drawLine(Canvas& canvas, const Line& l, double unit) {
  const bool axis_aligned = !l.dashed && (l.x0 == l.x1 || l.y0 == l.y1);
  if (axis_aligned) {
    // Crisp: centred on the pixel grid.
    const double hw = 0.5 * l.width;
    if (l.y0 == l.y1) {
      const double y = std::floor(l.y0) + 0.5;
      canvas.fillRect(std::min(l.x0, l.x1) - hw, y - hw, std::max(l.x0, l.x1) + hw, y + hw, l.colour);
    } else {
      const double x = std::floor(l.x0) + 0.5;
      canvas.fillRect(x - hw, std::min(l.y0, l.y1) - hw, x + hw, std::max(l.y0, l.y1) + hw, l.colour);
    }
    return;
  }
  canvas.stroke(segmentsOf({{l.x0, l.y0}, {l.x1, l.y1}}, l.dashed, dashPattern(l.width, unit)), l.width, l.colour);
}

Status pngOf(const Scene& s, std::string* png) {
  Canvas canvas(s.width, s.height);
  for (const Line& l : s.grid) drawLine(canvas, l, s.unit);
  for (const Polyline& p : s.curves)
    canvas.stroke(segmentsOf(p.points, p.dashed, dashPattern(p.width, s.unit)), p.width, p.colour, s.left, s.top - 1,
                  s.right, s.bottom + 1);
  for (const Line& l : s.axes) drawLine(canvas, l, s.unit);
  for (const Line& l : s.swatches) drawLine(canvas, l, s.unit);
  for (const Text& t : s.texts) canvas.text(t.text, t.x, t.y, t.scale, t.align, t.vertical, t.colour, t.bold);
  return canvas.png(png);
}

}  // namespace

// --- public ---------------------------------------------------------------

std::string renderSvg(const PlotChart& chart) { return svgOf(layout(chart)); }

Status renderPng(const PlotChart& chart, std::string* png) {
  if (chart.width < 16 || chart.height < 16 || chart.width > 16384 || chart.height > 16384)
    return Status::failure("picture size " + std::to_string(chart.width) + "x" + std::to_string(chart.height) +
                           " is out of range");
  return pngOf(layout(chart), png);
}

Status writeChart(const PlotChart& chart, const std::string& png_path, const std::string& svg_path) {
  std::string png;
  if (Status s = renderPng(chart, &png); !s) return Status::failure(png_path + ": " + s.message);
  const std::string svg = svg_path.empty() ? std::string() : renderSvg(chart);
  if (Status s = writeFileAtomic(png_path, png); !s) return s;
  if (!svg_path.empty()) {
    if (Status s = writeFileAtomic(svg_path, svg); !s) {
      std::remove(png_path.c_str());
      return s;
    }
  }
  return Status::success();
}

}  // namespace morph::tools
