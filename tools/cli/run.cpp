#include "run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "morph/gltf_asset.h"
#include "morph/gltf_export.h"
#include "morph/io.h"
#include "interrupt.h"
#include "output_commit.h"
#include "progress.h"

namespace morph::tools {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Whether `path` ends with `extension` (".obj"), in any case.
bool endsWith(const std::string& path, const char* extension) {
  const size_t n = std::strlen(extension);
  if (path.size() < n) return false;
  auto lower = path.substr(path.size() - n);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return lower == extension;
}

bool endsWithGltf(const std::string& path) { return endsWith(path, ".gltf") || endsWith(path, ".glb"); }

}  // namespace

Status readMeshWithLayout(const std::string& path, Mesh* mesh, ObjLayout* layout, PlyLayout* ply) {
  if (layout != nullptr && endsWith(path, ".obj")) return readObj(path, mesh, layout);
  if (layout != nullptr && endsWith(path, ".ply"))
    return ply != nullptr ? readPly(path, mesh, layout, ply) : readPly(path, mesh, layout);
  return readMesh(path, mesh);
}

Status loadPair(const RunOptions& o, MeshPair* pair, ObjLayout* layout, PlyLayout* ply) {
  Mesh from, to;
  std::string from_name = o.from, to_name = o.to;
  if (endsWithGltf(o.from)) {
    if (!o.to.empty())
      return Status::failure(o.from + ": a glTF file holds both shapes: give --target, not a second file");
    if (o.target.empty())
      return Status::failure(o.from + ": a glTF input needs --target NAME|INDEX");
    if (Status s = readGltfPair(o.from, o.target, &from, &to); !s) return s;
    to_name = o.from + " (target " + o.target + ")";
  } else {
    if (o.to.empty()) return Status::failure(o.from + ": needs a second mesh file (TO)");
    if (!o.target.empty())
      return Status::failure("--target applies to a glTF input only (" + o.from + " is not one)");
    if (Status s = readMeshWithLayout(o.from, &from, layout, ply); !s) return s;
    if (Status s = readMesh(o.to, &to); !s) return s;
  }
  if (Status s = validatePair(from, to, pair); !s) {
    const std::string& m = s.message;
    if (m.rfind("initial mesh: ", 0) == 0) return Status::failure(from_name + ": " + m.substr(14));
    if (m.rfind("target mesh: ", 0) == 0) return Status::failure(to_name + ": " + m.substr(13));
    return Status::failure(from_name + " and " + to_name + ": " + m);
  }
  return Status::success();
}

Status explainArapFailure(const Status& status, const std::string& from) {
  static const std::string kPrefix = "arap: ";
  if (status.ok() || status.message.rfind(kPrefix, 0) != 0) return status;
  return Status::failure(from + ": ARAP preprocessing (--method keyed, midpoint, arap): " +
                         status.message.substr(kPrefix.size()) + "; try --method axis or uniform, which need no solve");
}

Status segmentsOption(int segments, PlanOptions* plan_options) {
  if (segments < 1 || segments > int(kMaxKeyedSegments))
    return Status::failure("--segments must be between 1 and " + std::to_string(kMaxKeyedSegments) + " (got " +
                           std::to_string(segments) + ")");
  plan_options->segments = uint32_t(segments);
  return Status::success();
}

namespace {

/// The plan options of `morph run` from its flags; prints the error and
/// returns the exit code (2) on bad flags, 0 when they are good.
int runPlanOptions(const RunOptions& o, PlanOptions* plan_options) {
  plan_options->normals = o.normals;
  if (Status s = segmentsOption(o.segments, plan_options); !s) {
    std::fprintf(stderr, "morph run: %s\n", s.message.c_str());
    return 2;
  }
  if (o.per_part_planes) plan_options->scope = PlaneScope::Parts;
  if (o.region_planes) plan_options->scope = PlaneScope::Regions;
  for (const auto& [flag, set] : {std::pair{"--per-part-planes", o.per_part_planes},
                                  std::pair{"--region-planes", o.region_planes}}) {
    if (set && !o.method.usesPlanes()) {
      std::fprintf(stderr, "morph run: %s applies to --method paper, uniform or linear (the others use no planes)\n",
                   flag);
      return 2;
    }
  }
  if (o.per_part_planes && o.region_planes) {
    std::fprintf(stderr, "morph run: --region-planes already keeps regions inside parts: drop --per-part-planes\n");
    return 2;
  }
  if (!o.plane.empty()) {
    Plane plane;
    std::string error;
    if (!parsePlane(o.plane, &plane, &error)) {
      std::fprintf(stderr, "morph run: --plane: %s\n", error.c_str());
      return 2;
    }
    plan_options->planes = {plane};
  } else {
    plan_options->planes = candidatePlanes(o.plane_count);
    if (plan_options->planes.empty()) {
      std::fprintf(stderr, "morph run: --planes must be 3, 9 or 12 (got %d)\n", o.plane_count);
      return 2;
    }
  }
  return 0;
}

/// --gltf's flags, checked before the work so that a bad option costs
/// nothing; prints the error and returns 2, or 0 when they are good.
int checkGltfOptions(const RunOptions& o) {
  if (o.gltf.empty() && (o.gltf_duration != 0.0 || o.gltf_fps != 0.0)) {
    std::fprintf(stderr, "morph run: --duration and --fps set the glTF animation: give --gltf FILE too\n");
    return 2;
  }
  if (o.gltf.empty()) return 0;
  if (o.gltf_plan && !o.method.hasGpuPlan()) {
    std::fprintf(stderr, "morph run: %s: --gltf-plan stores a plan's records, --method arap's frames come from no plan "
                 "(drop --gltf-plan, or use --method midpoint)\n", o.gltf.c_str());
    return 2;
  }
  if (o.gltf_quantize && endsWithGltf(o.from)) {
    std::fprintf(stderr, "morph run: %s: --gltf-quantize writes a minimal asset, not into the input asset %s (its "
                 "nodes' transforms would change)\n", o.gltf.c_str(), o.from.c_str());
    return 2;
  }
  if (o.gltf_plan && endsWithGltf(o.from)) {
    std::fprintf(stderr, "morph run: %s: --gltf-plan writes a minimal asset, not into the input asset %s (drop "
                 "--gltf-plan, or give an OBJ or PLY pair)\n", o.gltf.c_str(), o.from.c_str());
    return 2;
  }
  if (o.gltf_plan && o.method.id == MethodId::Keyed) {
    std::fprintf(stderr, "morph run: %s: --gltf-plan stores one record per vertex, --method keyed has one per "
                 "segment (drop --gltf-plan, or use --method midpoint)\n", o.gltf.c_str());
    return 2;
  }
  if (!endsWithGltf(o.gltf)) {
    std::fprintf(stderr, "morph run: %s: --gltf needs a .glb or .gltf file name\n", o.gltf.c_str());
    return 2;
  }
  if (o.gltf_duration != 0.0 && o.gltf_fps != 0.0) {
    std::fprintf(stderr, "morph run: %s: give --duration or --fps, not both\n", o.gltf.c_str());
    return 2;
  }
  for (const auto& [flag, value] : {std::pair{"--duration", o.gltf_duration}, std::pair{"--fps", o.gltf_fps}}) {
    if (value != 0.0 && !(value > 0.0 && value <= 1e6)) {
      std::fprintf(stderr, "morph run: %s: %s must be a positive number up to 1e6 (got %g)\n", o.gltf.c_str(), flag,
                   value);
      return 2;
    }
  }
  if (!(o.gltf_tolerance > 0.0) || !std::isfinite(o.gltf_tolerance)) {
    std::fprintf(stderr, "morph run: %s: --gltf-tolerance must be a positive number (got %g)\n", o.gltf.c_str(),
                 o.gltf_tolerance);
    return 2;
  }
  return 0;
}

/// The glTF of `morph run --gltf`: exported into its staging path (an
/// OutputCommit's, output_commit.h) after everything else is ready and
/// committed together with the frames.
struct GltfStage {
  GltfExportOptions options;
  GltfExportReport report;
  std::string staged;  // empty without --gltf

  explicit GltfStage(const RunOptions& o) {
    options.tolerance = o.gltf_tolerance;
    options.method = o.method.evaluation();
    options.plan_attributes = o.gltf_plan;
    options.quantize = o.gltf_quantize;
    options.seconds = float(o.gltf_duration > 0.0 ? o.gltf_duration
                            : o.gltf_fps > 0.0    ? double(o.frames - 1) / o.gltf_fps
                                                  : 2.0);
  }

  /// morphPair's BeforeCommit: exports to the hidden name and adds "gltf" to
  /// the report; none without --gltf. Keeps a reference to this stage.
  BeforeCommit exporter(const RunOptions& o, const MeshPair& pair) {
    if (o.gltf.empty()) return {};
    return [this, &o, &pair](const Morph& morph, nlohmann::ordered_json* out) {
      // A glTF input: its own asset with the morph added; else a minimal one.
      const bool into = endsWithGltf(o.from);
      if (Status s = into ? exportMorphIntoGltf(morph, pair, o.from, options, staged, &report)
                          : exportMorphGltf(morph, pair, options, staged, &report);
          !s)
        return s;
      (*out)["gltf"] = {{"path", o.gltf},
                        {"asset", into ? o.from + " with the morph added" : std::string("minimal")},
                        {"method", morph.method().name()},
                        {"duration_s", options.seconds},
                        {"targets", report.targets},
                        {"targets_needed", report.targets_needed},
                        {"capped", report.capped},
                        {"tolerance", options.tolerance},
                        {"tolerance_abs", report.tolerance_abs},
                        {"chord_error_bound", report.bound_error},
                        {"measured_error", report.measured_error},
                        {"plan_attributes", options.plan_attributes},
                        {"quantized", options.quantize},
                        {"quantization_error", report.quantization_error},
                        {"bytes", report.bytes}};
      return Status::success();
    };
  }
};

/// A method distorts edges "more than linear" when its mean relative edge-length
/// change exceeds linear's by more than 10 % and by more than 0.1 % of the
/// lengths: below that the difference is rounding and sampling, not shape.
bool stretchesMoreThanLinear(const FrameMeasures& f) {
  const double m = f.method.max_edge_distortion, l = f.linear.max_edge_distortion;
  return m > 1.1 * l && m - l > 1e-3;
}

/// What to try instead of a method that stretches edges more than linear.
const char* betterMethod(const MethodSpec& method) {
  switch (method.id) {
    case MethodId::Keyed: return "--segments 8 (closer to the as-rigid-as-possible path) or --method arap";
    case MethodId::Arap: return nullptr;  // the reference itself
    default: return "--method keyed (arcs along the as-rigid-as-possible path, GPU) or arap";
  }
}

/// The shape line: edge-length distortion, volume and area deviation of the
/// method and of linear, maxima over t, and the times; and, when the method
/// stretches edges more than linear does, one line saying so with a better
/// method.
void printShapeSummary(const MorphResult& result) {
  const std::string method = result.morph.method().name();
  const FrameMeasures& f = result.frames;
  std::printf("morph run: max over t, %s / linear: edge-length distortion %.3f %% / %.3f %%, volume deviation "
              "%.3f %% / %.3f %%, area deviation %.3f %% / %.3f %%; preprocessing %.2f ms, evaluation %.3f ms/frame\n",
              method.c_str(), 100.0 * f.method.max_edge_distortion, 100.0 * f.linear.max_edge_distortion,
              100.0 * f.method.max_volume_deviation, 100.0 * f.linear.max_volume_deviation,
              100.0 * f.method.max_area_deviation, 100.0 * f.linear.max_area_deviation, result.preprocess_ms,
              f.evaluate_ms_mean);
  if (!result.straight.message.empty()) std::printf("morph run: %s\n", result.straight.message.c_str());
  if (result.morph.method().id == MethodId::Linear || !stretchesMoreThanLinear(f)) return;
  const char* better = betterMethod(result.morph.method());
  std::printf("morph run: %s stretches edges more than linear does (%.3g %% against %.3g %%)%s%s\n",
              method.c_str(), 100.0 * f.method.max_edge_distortion, 100.0 * f.linear.max_edge_distortion,
              better ? ": try " : "", better ? better : "");
}

/// The lines `morph run` prints on success.
void printRunSummary(const RunOptions& o, const MeshPair& pair, const MorphResult& result,
                     const GltfExportReport& gltf, double ms) {
  const std::string method = result.report["method"].get<std::string>();
  std::string gltf_note;
  if (!o.gltf.empty()) {
    char note[512];
    std::snprintf(note, sizeof note, ", %s with %d morph target%s (chord error %.3g = %.3g x diagonal%s)",
                  o.gltf.c_str(), gltf.targets, gltf.targets == 1 ? "" : "s", gltf.bound_error,
                  gltf.diagonal > 0.0 ? gltf.bound_error / gltf.diagonal : 0.0,
                  gltf.capped ? ("; capped: the tolerance needs " + std::to_string(gltf.targets_needed)).c_str()
                              : "");
    gltf_note = note;
  }
  printShapeSummary(result);
  const PlanReport& report = result.morph.plan().report;
  std::string plan_note;  // what the plan chose: a plane, segments, or the method's own arcs
  if (result.morph.method().usesPlanes())
    plan_note = "plane " + report.chosenTrial().plane.name + " of " + std::to_string(report.trials.size());
  else if (report.keyed.used)
    plan_note = std::to_string(report.keyed.segments) + (report.keyed.segments == 1 ? " segment" : " segments");
  else
    plan_note = report.chosenTrial().plane.name;
  const std::string written = o.out_given ? std::to_string(o.frames) + " frames and report.json to " + o.out_dir + gltf_note
                                         : gltf_note.substr(2);  // --gltf alone
  std::printf("morph run: wrote %s in %.2f s (%zu vertices, %zu triangles; %s on %s; %s)\n", written.c_str(),
              ms / 1000.0, pair.vertexCount(),
              pair.triangles.size(), method.c_str(), result.report["device"].get<std::string>().c_str(),
              plan_note.c_str());
}

}  // namespace

nlohmann::ordered_json plyStructureJson(const PlyLayout& ply) {
  const char* encoding = ply.encoding == PlyLayout::Encoding::Ascii                ? "ascii"
                         : ply.encoding == PlyLayout::Encoding::BinaryLittleEndian ? "binary_little_endian"
                                                                                   : "binary_big_endian";
  return {{"format", "ply"},
          {"encoding", encoding},
          {"kept", "every element, property and comment of FROM"},
          {"replaced", ply.has_normals ? "x, y, z and nx, ny, nz (fresh normals)" : "x, y, z"}};
}

nlohmann::ordered_json objStructureJson(const ObjLayout& layout) {
  size_t groups = 0, materials = 0, smoothing = 0;
  for (size_t i = 0; i < layout.statement_offsets.size(); ++i) {
    const char first = layout.statements[layout.statement_offsets[i]];
    const bool usemtl = layout.statements.compare(layout.statement_offsets[i], 6, "usemtl") == 0;
    groups += first == 'g' || first == 'o';
    materials += usemtl;
    smoothing += first == 's';
  }
  return {{"polygons", layout.faceCount()}, {"corners", layout.corner_vertex.size()},
          {"texcoords", layout.texcoord_count}, {"normals", layout.hasNormals() ? "fresh, one per vertex" : "none"},
          {"group_statements", groups}, {"usemtl_statements", materials}, {"smoothing_statements", smoothing}};
}

int runCommand(const RunOptions& o) {
  InterruptScope interrupt_scope("morph run");
  enableProgress(!o.quiet);
  PlanOptions plan_options;
  if (int code = runPlanOptions(o, &plan_options)) return code;
  if (int code = checkGltfOptions(o)) return code;
  OutputCommit outputs({o.from, o.to});
  FrameFolder frames{{}, o.out_dir};
  GltfStage gltf(o);
  auto fail = [&outputs](const Status& s, int code) {
    clearProgressLine();
    std::fprintf(stderr, "morph run: %s\n", outputs.shown(s.message).c_str());
    return exitCodeAfterFailure(code);
  };
  if (!o.out_given && o.gltf.empty()) {
    std::fprintf(stderr, "morph run: give -o DIR (the frames and report.json), --gltf FILE, or both\n");
    return 2;
  }
  if (o.out_given) {
    if (Status s = outputs.addFolder("-o", o.out_dir, isFrameFolderEntry, &frames.staged); !s)
      return fail(s, outputs.failureCode());
  }
  if (!o.gltf.empty()) {
    if (Status s = outputs.addFile("--gltf", o.gltf, &gltf.staged); !s) return fail(s, outputs.failureCode());
  }
  MeshPair pair;
  ObjLayout layout;
  PlyLayout ply;
  if (Status s = loadPair(o, &pair, &layout, &ply); !s) return fail(s, 1);
  nlohmann::ordered_json inputs = {{"from", o.from}};
  if (!o.to.empty()) inputs["to"] = o.to;
  if (!o.target.empty()) inputs["target"] = o.target;
  if (ply.usable() && o.frame_format == "from") {  // the frames are FROM's PLY with new numbers in it
    frames.ply = &ply;
    inputs["frame_structure"] = plyStructureJson(ply);
  } else if (layout.faceCount() > 0) {  // the frames keep FROM's OBJ or PLY structure
    relocateMaterialLibraries(o.from, o.out_dir, &layout);
    frames.layout = &layout;
    inputs["frame_structure"] = objStructureJson(layout);
  }
  MorphResult result;
  auto start = Clock::now();
  if (Status s = morphPair(pair, plan_options, o.method, o.frames, frames, inputs, &result, o.device, o.vk_device,
                           gltf.exporter(o, pair));
      !s)
    return fail(s, 1);
  if (Status s = outputs.commit(); !s) return fail(s, 1);
  if (!o.quiet) printRunSummary(o, pair, result, gltf.report, msSince(start));
  return 0;
}

}  // namespace morph::tools
