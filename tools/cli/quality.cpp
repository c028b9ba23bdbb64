// `morph quality FROM TO [--reference MID.obj]`: every method's frames
// measured side by side (morph/quality.h) — a table, optionally JSON and a
// chart of the volume and area curves.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <tuple>

#include <nlohmann/json.hpp>

#include "chart.h"
#include "commands.h"
#include "filmstrip.h"
#include "interrupt.h"
#include "morph/morph.h"
#include "morph/io.h"
#include "morph/quality.h"
#include "options.h"
#include "output_commit.h"
#include "progress.h"

namespace morph::tools {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

struct QualityCli {
  PairCli pair;
  std::string reference, json, png, svg, methods = "linear,paper,uniform,axis,midpoint,keyed,arap",
      size = "960x600";
  int frames = 31;
  bool quiet = false;
  bool no_path = false;  ///< --no-path: skip the distance to ARAP's frames
};

struct MethodResult {
  std::string name;
  QualityMeasures q;
  double preprocess_ms = 0.0, frame_ms = 0.0;
};

// The chart: volume (solid) and area (dashed) of every method in % of the
// mean of their end values, against t.
PlotChart qualityChart(const std::vector<MethodResult>& results, const std::string& title, int width, int height) {
  static const std::array<uint8_t, 3> colours[] = {
      {214, 39, 40}, {120, 175, 230}, {44, 160, 44}, {110, 40, 160}, {255, 127, 14}, {140, 86, 75}};
  PlotChart chart;
  chart.width = width;
  chart.height = height;
  chart.title = title;
  chart.subtitle = "volume (solid) and surface area (dashed) over t, in % of the mean of their end values";
  chart.x_label = "t";
  chart.y_label = "% of the mean of t = 0 and t = 1";
  chart.legend_title = "method";
  chart.note_title = "max dev.";
  chart.footnotes = {"max dev.: volume / area, the largest", "gap to their straight line, in %"};
  const double v = 0.5 * (std::abs(results[0].q.volume.front()) + std::abs(results[0].q.volume.back()));
  const double a = 0.5 * (results[0].q.area.front() + results[0].q.area.back());
  for (size_t m = 0; m < results.size(); ++m) {
    const MethodResult& r = results[m];
    PlotSeries volume, area;
    volume.name = r.name + " volume";
    area.name = r.name + " area";
    volume.colour = area.colour = colours[m % 6];
    volume.width = 2.5;
    area.width = 1.5;
    area.dashed = true;
    for (size_t k = 0; k < r.q.t.size(); ++k) {
      volume.points.push_back({r.q.t[k], v > 0 ? 100.0 * r.q.volume[k] / v : r.q.volume[k]});
      area.points.push_back({r.q.t[k], a > 0 ? 100.0 * r.q.area[k] / a : r.q.area[k]});
    }
    char note[32];
    std::snprintf(note, sizeof note, "%.2f%%", 100.0 * r.q.max_volume_deviation);
    volume.note = note;
    std::snprintf(note, sizeof note, "%.2f%%", 100.0 * r.q.max_area_deviation);
    area.note = note;
    chart.series.push_back(std::move(volume));
    chart.series.push_back(std::move(area));
  }
  return chart;
}

nlohmann::ordered_json curveJson(const std::vector<double>& v) { return nlohmann::ordered_json(v); }

/// --reference: a mesh with the pair's vertices, all finite.
Status readReference(const std::string& file, const MeshPair& pair, Mesh* reference) {
  if (Status s = readMesh(file, reference); !s) return s;
  if (reference->positions.size() != pair.vertexCount())
    return Status::failure(file + ": has " + std::to_string(reference->positions.size()) + " vertices, the pair has " +
                           std::to_string(pair.vertexCount()));
  for (size_t i = 0; i < reference->positions.size(); ++i) {
    const glm::vec3& p = reference->positions[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return Status::failure(file + ": vertex " + std::to_string(i) + " has a non-finite coordinate");
  }
  return Status::success();
}

/// One method's Morph built and its frames measured and timed.
Status measureMethod(const QualityCli& o, const MeshPair& pair, const MethodSpec& m, const PlanOptions& plan_options,
                     const Mesh& reference, const std::vector<std::vector<glm::vec3>>& path, MethodResult* out) {
  MethodResult r;
  r.name = m.name();
  Morph morph;
  const auto start = Clock::now();
  {
    Progress progress("morph quality: preprocessing for " + r.name, 0);
    if (Status s = Morph::create(pair, m, plan_options, &morph); !s) return explainArapFailure(s, o.pair.input.from);
  }
  r.preprocess_ms = msSince(start);
  QualityMeter meter(pair, o.reference.empty() ? nullptr : &reference.positions);
  Progress progress("morph quality: " + r.name + " frames", size_t(o.frames));
  std::vector<glm::vec3> frame(pair.vertexCount());
  double total = 0.0;
  for (int k = 0; k < o.frames; ++k) {
    progress.update(size_t(k));
    if (Status s = checkInterrupted(); !s) return s;
    const float t = float(k) / float(o.frames - 1);
    const auto t0 = Clock::now();
    morph.frame(t, frame.data());
    total += msSince(t0);
    meter.add(t, frame, path.empty() ? nullptr : &path[size_t(k)]);
  }
  r.frame_ms = total / o.frames;
  r.q = meter.result();
  *out = std::move(r);
  return Status::success();
}

/// The reference path: ARAP's frame at every t of the table (empty with
/// --no-path). Fails where ARAP's factorisation does.
Status arapPath(const QualityCli& o, const MeshPair& pair, std::vector<std::vector<glm::vec3>>* path) {
  if (o.no_path) return Status::success();
  Morph arap;
  MethodSpec spec;
  (void)parseMethod("arap", &spec);
  {
    Progress progress("morph quality: the ARAP path", 0);
    if (Status s = Morph::create(pair, spec, PlanOptions{}, &arap); !s) return explainArapFailure(s, o.pair.input.from);
  }
  Progress progress("morph quality: ARAP path frames", size_t(o.frames));
  path->assign(size_t(o.frames), std::vector<glm::vec3>(pair.vertexCount()));
  for (int k = 0; k < o.frames; ++k) {
    progress.update(size_t(k));
    if (Status s = checkInterrupted(); !s) return s;
    arap.frame(float(k) / float(o.frames - 1), (*path)[size_t(k)].data());
  }
  return Status::success();
}

/// --json: the table and every curve.
nlohmann::ordered_json qualityJson(const QualityCli& o, const MeshPair& pair, const std::vector<MethodResult>& results) {
  nlohmann::ordered_json doc = {{"from", o.pair.input.from}, {"frames", o.frames}, {"vertices", pair.vertexCount()}};
  if (!o.pair.input.to.empty()) doc["to"] = o.pair.input.to;
  if (!o.pair.input.target.empty()) doc["target"] = o.pair.input.target;
  if (!o.reference.empty()) doc["reference"] = o.reference;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const MethodResult& r : results) {
    nlohmann::ordered_json j = {{"method", r.name},
                                {"max_volume_deviation", r.q.max_volume_deviation},
                                {"max_area_deviation", r.q.max_area_deviation},
                                {"max_edge_distortion", r.q.max_edge_distortion},
                                {"max_collapsed_triangles", r.q.max_collapsed},
                                {"preprocess_ms", r.preprocess_ms},
                                {"cpu_ms_per_frame", r.frame_ms},
                                {"t", curveJson(r.q.t)},
                                {"volume", curveJson(r.q.volume)},
                                {"area", curveJson(r.q.area)},
                                {"edge_distortion", curveJson(r.q.edge_distortion)}};
    if (!o.no_path) {
      j["max_path_mean"] = r.q.max_path_mean;
      j["max_path_vertex"] = r.q.max_path_vertex;
      j["path_mean"] = curveJson(r.q.path_mean);
    }
    if (!o.reference.empty()) {
      j["reference_t"] = r.q.reference_t;
      j["reference_rms"] = r.q.reference_rms;
      j["reference_max"] = r.q.reference_max;
    }
    list.push_back(std::move(j));
  }
  doc["methods"] = std::move(list);
  return doc;
}

/// The table on stdout and the summary line.
void printQuality(const QualityCli& o, const MeshPair& pair, const std::vector<MethodResult>& results) {
  std::printf("%-10s %10s %10s %10s %9s", "method", "volume", "area", "edges", "collapsed");
  if (!o.no_path) std::printf(" %11s %11s", "arap mean", "arap max");
  if (!o.reference.empty()) std::printf(" %11s %11s", "ref rms", "ref max");
  std::printf(" %12s %12s\n", "preproc ms", "ms/frame");
  for (const MethodResult& r : results) {
    std::printf("%-10s %9.3f%% %9.3f%% %9.3f%% %9zu", r.name.c_str(), 100.0 * r.q.max_volume_deviation,
                100.0 * r.q.max_area_deviation, 100.0 * r.q.max_edge_distortion, r.q.max_collapsed);
    if (!o.no_path) std::printf(" %10.4f%% %10.4f%%", 100.0 * r.q.max_path_mean, 100.0 * r.q.max_path_vertex);
    if (!o.reference.empty()) std::printf(" %10.4f%% %10.4f%%", 100.0 * r.q.reference_rms, 100.0 * r.q.reference_max);
    std::printf(" %12.2f %12.3f\n", r.preprocess_ms, r.frame_ms);
  }
  std::printf("morph quality: %zu methods, %d frames, %zu vertices%s%s%s%s\n", results.size(), o.frames,
              pair.vertexCount(), o.png.empty() ? "" : "; chart ", o.png.c_str(), o.json.empty() ? "" : "; ",
              o.json.c_str());
}

int runQuality(const QualityCli& o) {
  InterruptScope interrupt_scope("morph quality");
  enableProgress(!o.quiet);
  auto fail = [](int code, const std::string& message) {
    clearProgressLine();
    std::fprintf(stderr, "morph quality: %s\n", message.c_str());
    return exitCodeAfterFailure(code);
  };
  if (o.frames < 2 || o.frames > 100000)
    return fail(2, "-n must be between 2 and 100000 (got " + std::to_string(o.frames) + ")");
  std::vector<MethodSpec> methods;
  if (Status s = parseMethodList(o.methods, &methods); !s) return fail(2, "--method: " + s.message);
  int width = 0, height = 0;
  if (Status s = parseSize(o.size, 480, 300, 8192, 8192, &width, &height); !s) return fail(2, s.message);
  PlanOptions plan_options;
  if (Status s = planOptionsFrom(o.pair, &plan_options); !s) return fail(2, s.message);
  if (!o.svg.empty() && o.png.empty()) return fail(2, "--svg needs --plot (the PNG is written with it)");

  OutputCommit outputs({o.pair.input.from, o.pair.input.to, o.reference});
  std::string png, svg, json;
  for (auto [option, path, staged] : {std::tuple{"--plot", &o.png, &png}, std::tuple{"--svg", &o.svg, &svg},
                                      std::tuple{"--json", &o.json, &json}}) {
    if (path->empty()) continue;
    if (Status s = outputs.addFile(option, *path, staged); !s) return fail(outputs.failureCode(), s.message);
  }
  MeshPair pair;
  if (Status s = loadPair(o.pair.input, &pair); !s) return fail(1, s.message);
  Mesh reference;
  if (!o.reference.empty()) {
    if (Status s = readReference(o.reference, pair, &reference); !s) return fail(1, s.message);
  }

  std::vector<std::vector<glm::vec3>> path;
  bool path_failed = false;
  if (Status s = arapPath(o, pair, &path); !s) {
    // A method that solves ARAP would fail the same way: say it once, now.
    for (const MethodSpec& m : methods)
      if (m.solvesArap()) return fail(1, s.message);
    clearProgressLine();
    std::fprintf(stderr, "morph quality: no distance to the ARAP path: %s\n", s.message.c_str());
    path.clear();
    path_failed = true;
  }
  QualityCli shown = o;
  shown.no_path = o.no_path || path_failed;
  std::vector<MethodResult> results;
  for (const MethodSpec& m : methods) {
    MethodResult r;
    if (Status s = measureMethod(o, pair, m, plan_options, reference, path, &r); !s) return fail(1, s.message);
    results.push_back(std::move(r));
  }

  if (!o.png.empty()) {
    std::string title = "Quality over time: " + o.pair.input.from;
    title += o.pair.input.to.empty() ? " (target " + o.pair.input.target + ")" : " -> " + o.pair.input.to;
    if (Status s = checkInterrupted(); !s) return fail(1, s.message);
    if (Status s = writeChart(qualityChart(results, title, width, height), png, svg); !s)
      return fail(1, outputs.shown(s.message));
  }
  if (!o.json.empty()) {
    const nlohmann::ordered_json doc = qualityJson(shown, pair, results);
    if (Status s = writeFileAtomic(json, doc.dump(2) + "\n"); !s) return fail(1, outputs.shown(s.message));
  }
  if (Status s = checkInterrupted(); !s) return fail(1, s.message);
  if (Status s = outputs.commit(); !s) return fail(1, s.message);
  if (!o.quiet) printQuality(shown, pair, results);
  return 0;
}

}  // namespace

void registerQuality(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<QualityCli>();
  CLI::App* cmd = app.add_subcommand(
      "quality",
      "measure every method side by side: max over t of the volume and surface-area deviation from their "
      "straight lines and of the mean edge-length distortion (all in %), the most collapsed triangles in a "
      "frame, the distance to ARAP's frames, the distance to a reference shape at t = 0.5, and the CPU cost");
  addPairOptions(cmd, &o->pair);
  cmd->add_option("--reference", o->reference,
                  "a mesh with the pair's vertices (e.g. a sculpted t = 0.5 pose): report the RMS and largest "
                  "distance of each method's t = 0.5 frame to it, in % of the bounding diagonal");
  cmd->add_option("--method", o->methods, "comma-separated methods to measure")
      ->type_name("LIST")
      ->check(methodListOf(methodChoices()))
      ->capture_default_str();
  cmd->add_option("-n,--frames", o->frames, "number of frames, t = k/(N-1)")
      ->check(intRange(2, 100000))
      ->capture_default_str();
  cmd->add_option("--json", o->json, "also write the table and every curve to this JSON file")->check(outputExtension(".json", "JSON"));
  cmd->add_option("--plot", o->png, "also chart the volume and area curves as this PNG")->check(outputExtension(".png", "PNG"));
  cmd->add_option("--svg", o->svg, "with --plot: the chart also as SVG")->check(outputExtension(".svg", "SVG"));
  cmd->add_option("--size", o->size, "chart size WxH in pixels")->capture_default_str();
  cmd->add_flag("--no-path", o->no_path,
                "skip the distance to ARAP's frames (max over t of the mean and the largest vertex distance, in % "
                "of the bounding diagonal; costs one ARAP solve per frame)");
  cmd->add_flag("-q,--quiet", o->quiet, "print nothing on success");
  cmd->callback([o, exit_code] { *exit_code = runQuality(*o); });
}

}  // namespace morph::tools
