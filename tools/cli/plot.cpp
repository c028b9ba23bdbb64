// tools/cli/plot.cpp — `morph plot`: the volume over t of linear and each
// circular method, the paper's Fig. 4 for any mesh pair, drawn by
// tools/pictures/chart.h.
#include "plot.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <memory>

#include "canvas.h"
#include "commands.h"
#include "font.h"
#include "options.h"
#include "output_commit.h"
#include "morph/morph.h"
#include "morph/io.h"
#include "morph/quality.h"
#include "run.h"
#include "interrupt.h"

namespace morph::tools {

Status volumeCurves(const MeshPair& pair, const PlanOptions& options, const std::vector<MethodSpec>& methods,
                    int frames, VolumeCurves* out) {
  if (frames < 2) return Status::failure("-n must be at least 2 (got " + std::to_string(frames) + ")");
  if (methods.empty()) return Status::failure("--method: no method given");
  std::vector<Morph> morphs;  // one plan per kind of centres, shared by the methods that evaluate it
  if (Status s = Morph::createAll(pair, methods, options, &morphs); !s) return s;

  VolumeCurves& r = *out;
  r = VolumeCurves{};
  const VolumeMeter volume(pair);
  r.volume_initial = volume.initial();
  r.volume_target = volume.target();
  // The plane of the paper's pipeline when a method uses it, else axis's,
  // else midpoint's.
  r.plane = "none";
  for (const Centres c : {Centres::ArapMidpoint, Centres::VertexAxis, Centres::Planes})
    for (size_t m = 0; m < methods.size(); ++m)
      if (methods[m].centres() == c && methods[m].hasGpuPlan()) r.plane = morphs[m].plan().report.chosenTrial().plane.name;
  r.triangles = pair.triangles.size();
  for (const MethodSpec& m : methods) r.curves.push_back({m.name(), {}, 0.0});

  std::vector<glm::vec3> shape(pair.vertexCount());
  for (int k = 0; k < frames; ++k) {
    const float t = float(k) / float(frames - 1);
    r.t.push_back(t);
    for (size_t m = 0; m < methods.size(); ++m) {
      morphs[m].frame(t, shape.data());
      const double v = volume.volume(shape);
      r.curves[m].volume.push_back(v);
      r.curves[m].max_deviation = std::max(r.curves[m].max_deviation, volume.deviation(t, v));
    }
  }
  return Status::success();
}

PlotChart volumeChart(const VolumeCurves& c, const std::string& title, int width, int height) {
  PlotChart chart;
  chart.width = width;
  chart.height = height;
  chart.title = title;
  const double v0 = c.volume_initial, v1 = c.volume_target;
  const double mean = 0.5 * (std::abs(v0) + std::abs(v1));
  // Relative to the mean volume, unless there is none to speak of (a flat
  // sheet, an open mesh whose caps cancel): then the volume itself.
  double extent = 0.0;
  for (const auto& curve : c.curves)
    for (double v : curve.volume) extent = std::max(extent, std::abs(v));
  const bool relative = mean > 0 && std::isfinite(mean) && mean >= 1e-9 * extent;
  const double factor = relative ? 100.0 / mean : 1.0;

  char sub[256];
  std::snprintf(sub, sizeof sub, "capped volume over t, %zu frames; V0 = %.6g, V1 = %.6g; plane %s; %zu triangles",
                c.t.size(), v0, v1, c.plane.c_str(), c.triangles);
  chart.subtitle = sub;
  chart.x_label = "t";
  chart.y_label = relative ? "volume, % of (V0 + V1)/2" : "capped volume";
  chart.legend_title = "method";
  chart.note_title = "max dev.";
  chart.footnotes = {"max dev.: the largest gap between", "V(t) and lerp, in % of (V0 + V1)/2",
                     "dashed: lerp(V0, V1, t), the volume", "that a faithful morph keeps"};

  struct Style {
    const char* name;
    Rgb colour;
    double width;
  };
  // Circular methods often coincide: wide, then narrower lines on top, so that
  // each stays visible where they overlap.
  const Style styles[] = {{"linear", {214, 39, 40}, 3.0},
                          {"paper", {120, 175, 230}, 9.0},
                          {"uniform", {44, 160, 44}, 5.0},
                          {"axis", {110, 40, 160}, 2.5},
                          {"midpoint", {255, 127, 14}, 1.75},
                          {"keyed", {230, 171, 2}, 3.5},
                          {"arap", {140, 86, 75}, 1.5}};
  for (const auto& curve : c.curves) {
    PlotSeries series;
    series.name = curve.name;
    for (const Style& st : styles)
      if (curve.name == st.name) series.colour = st.colour, series.width = st.width;
    for (size_t k = 0; k < c.t.size() && k < curve.volume.size(); ++k)
      series.points.push_back({c.t[k], curve.volume[k] * factor});
    char note[32];
    std::snprintf(note, sizeof note, "%.2f%%", 100.0 * curve.max_deviation);
    series.note = note;
    chart.series.push_back(std::move(series));
  }
  PlotSeries reference;
  reference.name = "lerp(V0, V1, t)";
  reference.colour = {25, 25, 25};
  reference.width = 1.25;
  reference.dashed = true;
  for (double t : c.t) reference.points.push_back({t, ((1.0 - t) * v0 + t * v1) * factor});
  chart.series.push_back(std::move(reference));
  return chart;
}

// --- `morph plot` -----------------------------------------------------------

namespace {

struct PlotCli {
  PairCli pair;
  std::string png, svg, size = "960x600", methods = "linear,paper,keyed,arap", title;
  int frames = 61;
  bool quiet = false;
};


int runPlot(const PlotCli& o) {
  InterruptScope interrupt_scope("morph plot");  // SIGINT/SIGTERM: nothing written (interrupt.h)
  auto fail = [](int code, const std::string& message) {
    std::fprintf(stderr, "morph plot: %s\n", message.c_str());
    return code;
  };
  if (o.frames < 2 || o.frames > 100000)
    return fail(2, "-n must be between 2 and 100000 (got " + std::to_string(o.frames) + ")");
  int width = 0, height = 0;
  if (Status s = parseSize(o.size, 480, 300, 8192, 8192, &width, &height); !s) return fail(2, s.message);
  PlanOptions plan_options;
  if (Status s = planOptionsFrom(o.pair, &plan_options); !s) return fail(2, s.message);
  std::vector<MethodSpec> methods;
  if (Status s = parseMethodList(o.methods, &methods); !s) return fail(2, "--method: " + s.message);

  OutputCommit outputs({o.pair.input.from, o.pair.input.to});
  std::string png, svg;
  if (Status s = outputs.addFile("-o", o.png, &png); !s) return fail(outputs.failureCode(), s.message);
  if (!o.svg.empty()) {
    if (Status s = outputs.addFile("--svg", o.svg, &svg); !s) return fail(outputs.failureCode(), s.message);
  }
  MeshPair pair;
  if (Status s = loadPair(o.pair.input, &pair); !s) return fail(1, s.message);
  VolumeCurves curves;
  if (Status s = volumeCurves(pair, plan_options, methods, o.frames, &curves); !s)
    return fail(1, explainArapFailure(s, o.pair.input.from).message);
  const std::string title = o.title.empty() ? "Volume over time: " + pairTitle(o.pair.input) : o.title;
  if (Status s = writeChart(volumeChart(curves, title, width, height), png, svg); !s)
    return fail(1, outputs.shown(s.message));
  if (Status s = outputs.commit(); !s) return fail(1, s.message);
  if (const std::string note = pictureFontNote(); !note.empty()) std::fprintf(stderr, "morph plot: %s\n", note.c_str());

  if (o.quiet) return 0;
  std::printf("morph plot: %s%s%s: %d frames, plane %s; max volume deviation", o.png.c_str(),
              o.svg.empty() ? "" : " and ", o.svg.c_str(), o.frames, curves.plane.c_str());
  for (size_t m = 0; m < curves.curves.size(); ++m)
    std::printf("%s %s %.2f %%", m ? "," : "", curves.curves[m].name.c_str(), 100.0 * curves.curves[m].max_deviation);
  std::printf("\n");
  return 0;
}

}  // namespace

void registerPlot(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<PlotCli>();
  CLI::App* cmd = app.add_subcommand(
      "plot",
      "chart the capped volume over t of each method (default: linear, paper, keyed and arap) against "
      "lerp(V0, V1, t), in % of the mean of V0 and V1 (the paper's Fig. 4), as PNG and optionally SVG");
  addPairOptions(cmd, &o->pair);
  cmd->add_option("-o,--output", o->png, "the PNG to write")->required()->check(outputExtension(".png", "PNG"));
  cmd->add_option("--svg", o->svg, "also write the chart as SVG to this file")->check(outputExtension(".svg", "SVG"));
  cmd->add_option("-n,--frames", o->frames, "number of frames, t = k/(N-1)")
      ->check(intRange(2, 100000))
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", o->quiet, "print nothing on success");
  cmd->add_option("--method", o->methods,
                  "comma-separated methods, one curve each (arap: one sparse solve per frame)")
      ->type_name("LIST")
      ->check(methodListOf(methodChoices()))
      ->capture_default_str();
  cmd->add_option("--size", o->size, "picture size WxH in pixels")->capture_default_str();
  cmd->add_option("--title", o->title,
                  "the chart's title (default: \"Volume over time: FROM → TO\", file names only); cut with … to fit");
  cmd->callback([o, exit_code] { *exit_code = runPlot(*o); });
}

}  // namespace morph::tools
