#include "run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include <unistd.h>

#include "morph/evaluate.h"
#include "morph/gltf_export.h"
#include "morph/io.h"
#include "morph/midpoint.h"
#include "morph/volume.h"
#include "gpu_frames.h"
#include "interrupt.h"
#include "progress.h"
#include "output.h"

namespace morph::tools {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

bool endsWithGltf(const std::string& path) {
  auto lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return lower.size() >= 5 && (lower.substr(lower.size() - 5) == ".gltf" ||
                               lower.substr(lower.size() - 4) == ".glb");
}

nlohmann::ordered_json vec(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

nlohmann::ordered_json countsJson(const KindCounts& c, size_t vertices) {
  return {{"directory", c.directory},
          {"non_directory", vertices - c.directory},
          {"own_circle", c.own},
          {"plane_circle", c.plane},
          {"plane_circle_fallback", c.fallback},
          {"linear", c.linear},
          {"unreached", c.unreached}};
}

}  // namespace

Status loadPair(const RunOptions& o, MeshPair* pair) {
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
    if (Status s = readMesh(o.from, &from); !s) return s;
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
  return Status::failure(from + ": ARAP preprocessing (--method arap, midpoint): " +
                         status.message.substr(kPrefix.size()) + "; try --method axis or uniform, which need no solve");
}

Status morphPair(const MeshPair& pair, const PlanOptions& plan_options, Method method, int frames,
                 const std::string& out_dir, nlohmann::ordered_json inputs, MorphResult* r,
                 const std::string& device, const std::string& vk_device, const BeforeCommit& before_commit,
                 FrameSource source) {
  if (frames < 2) return Status::failure("-n must be at least 2 (got " + std::to_string(frames) + ")");
  if (device != "cpu" && device != "gpu" && device != "auto")
    return Status::failure("--device must be cpu, gpu or auto (got '" + device + "')");
  if (source == FrameSource::Arap && device != "cpu")
    return Status::failure("--method arap runs on the CPU only (a sparse solve per frame): drop --device " + device);
  StagedDirectory out;
  if (!out_dir.empty()) {
    if (Status s = out.open(out_dir); !s) return s;
  }

  auto start = Clock::now();
  std::unique_ptr<ArapInterpolation> arap;  // FrameSource::Arap: frames from here
  {
    Progress progress("preprocessing " + std::to_string(pair.vertexCount()) + " vertices" +
                          (source == FrameSource::Arap ? std::string(", ARAP")
                                                       : ", " + std::to_string(plan_options.planes.size()) +
                                                             " plane" + (plan_options.planes.size() == 1 ? "" : "s")),
                      0);
    const std::string from = inputs.value("from", std::string("the initial mesh"));
    if (source == FrameSource::Arap) {
      arap = std::make_unique<ArapInterpolation>();
      if (Status s = ArapInterpolation::create(pair, arap.get()); !s) return explainArapFailure(s, from);
      if (Status s = buildMidpointPlan(pair, *arap, &r->plan); !s) return explainArapFailure(s, from);
    } else if (Status s = buildPlan(pair, plan_options, &r->plan); !s) {
      return explainArapFailure(s, from);
    }
  }
  r->preprocess_ms = msSince(start);
  if (Status s = checkInterrupted(); !s) return s;
  const Plan& plan = r->plan;
  std::unique_ptr<GpuFrames> gpu;
  // --device gpu fails on any device error; --device auto says so in one line
  // on stderr and evaluates every frame on the CPU instead.
  std::string fallback;
  auto fallBack = [&](const std::string& why) {
    fallback = why;
    gpu.reset();
    clearProgressLine();
    std::fprintf(stderr, "morph run: --device auto: %s; evaluating on the CPU\n", why.c_str());
  };
  if (device != "cpu") {
    if (Status s = GpuFrames::create(plan, vk_device, &gpu); !s) {
      if (device == "gpu") return Status::failure("--device gpu: " + s.message);
      fallBack(s.message);
    }
  }

  const Boundary boundary = findBoundary(pair.vertexCount(), pair.triangles);
  const double v0 = plan.volume_initial, v1 = plan.volume_target;
  const double scale = std::max(0.5 * (std::abs(v0) + std::abs(v1)), 1e-300);
  std::vector<glm::vec3> shape(pair.vertexCount()), line(pair.vertexCount());
  std::vector<glm::vec3> arcs(arap ? pair.vertexCount() : 0);
  double eval_total = 0.0, eval_max = 0.0, linear_total = 0.0, arc_total = 0.0;
  Progress progress(out_dir.empty() ? "evaluating frames" : "writing frames to " + out_dir, size_t(frames));
  for (int k = 0; k < frames; ++k) {
    progress.update(size_t(k));
    if (Status s = checkInterrupted(); !s) return s;
    const float t = float(k) / float(frames - 1);
    auto t0 = Clock::now();
    if (arap) {
      arap->shape(double(t), shape.data());
    } else if (gpu) {
      if (Status s = gpu->evaluate(t, method, shape.data()); !s) {
        if (device == "gpu") return s;
        // All frames then come from one device: start again on the CPU.
        fallBack(s.message);
        r->t.clear();
        r->volume_method.clear();
        r->volume_linear.clear();
        r->max_deviation_method = r->max_deviation_linear = 0.0;
        eval_total = eval_max = linear_total = arc_total = 0.0;
        k = -1;
        continue;
      }
    } else {
      evaluate(plan, t, method, shape.data());
    }
    const double ms = msSince(t0);
    eval_total += ms;
    eval_max = std::max(eval_max, ms);
    auto t1 = Clock::now();
    evaluate(plan, t, Method::Linear, line.data());
    linear_total += msSince(t1);
    if (arap) {  // the midpoint arcs' CPU evaluation of the same frame, for comparison
      auto t2 = Clock::now();
      evaluate(plan, t, Method::Uniform, arcs.data());
      arc_total += msSince(t2);
    }
    const double ref = (1.0 - t) * v0 + t * v1;
    r->t.push_back(t);
    r->volume_method.push_back(cappedVolume(shape, pair.triangles, boundary));
    r->volume_linear.push_back(cappedVolume(line, pair.triangles, boundary));
    r->max_deviation_method = std::max(r->max_deviation_method, std::abs(r->volume_method.back() - ref) / scale);
    r->max_deviation_linear = std::max(r->max_deviation_linear, std::abs(r->volume_linear.back() - ref) / scale);
    if (!out_dir.empty()) {
      std::string path;
      if (Status s = out.stagedPath(frameName(size_t(k)), &path); !s) return s;
      char comment[96];
      std::snprintf(comment, sizeof comment, "morph %s frame %d of %d, t = %.9g", toString(method), k,
                    frames, double(t));
      if (Status s = writeObj(path, shape, pair.triangles, comment); !s)
        return Status::failure(out_dir + "/" + frameName(size_t(k)) + ": cannot write");
    }
  }
  r->evaluate_ms_mean = eval_total / frames;
  r->evaluate_ms_max = eval_max;
  r->linear_ms_mean = linear_total / frames;

  nlohmann::ordered_json planes = nlohmann::ordered_json::array();
  for (const PlaneTrial& trial : plan.trials) {
    planes.push_back({{"name", trial.plane.name},
                      {"normal", vec(trial.plane.normal)},
                      {"volume_half", trial.volume_half},
                      {"deviation", trial.deviation},
                      {"counts", countsJson(trial.counts, pair.vertexCount())}});
  }
  nlohmann::ordered_json volumes = nlohmann::ordered_json::array();
  for (size_t k = 0; k < r->t.size(); ++k)
    volumes.push_back({{"t", r->t[k]}, {"method", r->volume_method[k]}, {"linear", r->volume_linear[k]}});
  r->report = {
      {"inputs", inputs},
      {"method", source == FrameSource::Arap                     ? std::string("arap")
                 : plan_options.centres == Centres::VertexAxis   ? std::string("axis")
                 : plan_options.centres == Centres::ArapMidpoint ? std::string("midpoint")
                                                                 : std::string(toString(method))},
      {"device", gpu ? "gpu: " + gpu->deviceName() + " (" + gpu->driverInfo() + ")"
                     : fallback.empty() ? std::string("cpu") : "cpu (--device auto: " + fallback + ")"},
      {"normals", toString(plan_options.normals)},
      {"frames", frames},
      {"vertices", pair.vertexCount()},
      {"triangles", pair.triangles.size()},
      {"degenerate_triangles", pair.diagnostics.degenerate_triangles},
      {"isolated_vertices", pair.diagnostics.isolated_vertices},
      {"duplicate_triangles", pair.diagnostics.duplicate_triangles},
      {"non_manifold_edges", pair.diagnostics.non_manifold_edges},
      {"missing_normals", plan.missing_normals},
      {"closed", boundary.closed()},
      {"boundary_components", boundary.componentCount()},
      {"volume_initial", v0},
      {"volume_target", v1},
      {"volume_reference_half", 0.5 * (v0 + v1)},
      {"planes", planes},
      {"chosen_plane", plan.chosenTrial().plane.name},
      {"counts", countsJson(plan.part_planes.empty() && plan.region_planes.empty() ? plan.chosenTrial().counts
                                                                                : plan.part_counts,
                            pair.vertexCount())},
      {"volume_per_frame", volumes},
      {"max_volume_deviation", {{"method", r->max_deviation_method}, {"linear", r->max_deviation_linear}}},
      {"timing_ms",
       {{"preprocess", r->preprocess_ms},
        {"evaluate_per_frame_mean", r->evaluate_ms_mean},
        {"evaluate_per_frame_max", r->evaluate_ms_max},
        {"linear_per_frame_mean", r->linear_ms_mean}}},
  };
  if (Status s = checkInterrupted(); !s) return s;
  if (!plan.part_planes.empty()) {
    // The packed plan uses these; "chosen_plane" stays the best single plane.
    nlohmann::ordered_json parts = nlohmann::ordered_json::array();
    for (const PartPlane& pp : plan.part_planes)
      parts.push_back({{"vertices", pp.vertices}, {"plane", plan.trials[pp.trial].plane.name},
                       {"deviation", pp.deviation}});
    r->report["per_part_planes"] = std::move(parts);
  }
  if (!plan.region_planes.empty()) {
    // As per_part_planes, per region of morph/regions.h.
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const RegionPlane& rp : plan.region_planes)
      list.push_back({{"vertices", rp.vertices}, {"part", rp.part}, {"plane", plan.trials[rp.trial].plane.name},
                      {"deviation", rp.deviation}, {"axis", vec(rp.axis)},
                      {"angle_degrees", rp.angle * 180.0 / 3.14159265358979323846}});
    r->report["regions"] = {{"count", plan.region_planes.size()}, {"per_region", std::move(list)}};
  }
  if (plan.midpoint.used) {
    const double diagonal = boundingDiagonal(pair);
    const ArapStats& a = plan.midpoint.arap;
    r->report["midpoint"] = {{"residual_max", plan.midpoint.residual_max},
                             {"residual_mean", plan.midpoint.residual_mean},
                             {"residual_max_over_diagonal", diagonal > 0.0 ? plan.midpoint.residual_max / diagonal : 0.0},
                             {"clamped", plan.midpoint.clamped},
                             {"arap_components", a.components},
                             {"arap_linear_vertices", a.linear_vertices},
                             {"arap_skipped_triangles", a.skipped_triangles},
                             {"arap_singular_triangles", a.singular_triangles},
                             {"arap_half_turn_triangles", a.half_turns},
                             {"arap_max_angle_degrees", a.max_angle * 180.0 / 3.14159265358979323846}};
  }
  if (arap) {
    r->report["timing_ms"]["arap_solve_per_frame_mean"] = r->evaluate_ms_mean;
    r->report["timing_ms"]["midpoint_arcs_per_frame_mean"] = arc_total / frames;
  }
  if (before_commit) {
    if (Status s = before_commit(plan, &r->report); !s) return s;
  }
  if (!out_dir.empty()) {
    std::string path;
    if (Status s = out.stagedPath("report.json", &path); !s) return s;
    if (Status s = writeFileAtomic(path, r->report.dump(2) + "\n"); !s)
      return Status::failure(out_dir + "/report.json: cannot write");
    if (Status s = checkInterrupted(); !s) return s;
    if (Status s = out.commit(); !s) return s;
  }
  return Status::success();
}

int runCommand(const RunOptions& o) {
  InterruptScope interrupt_scope;
  enableProgress(!o.quiet);
  MeshPair pair;
  if (Status s = loadPair(o, &pair); !s) {
    std::fprintf(stderr, "morph run: %s\n", s.message.c_str());
    return 1;
  }
  PlanOptions plan_options;
  plan_options.normals = o.normals;
  plan_options.centres = o.centres;
  plan_options.per_part_planes = o.per_part_planes;
  plan_options.region_planes = o.region_planes;
  for (const auto& [flag, set] : {std::pair{"--per-part-planes", o.per_part_planes},
                                  std::pair{"--region-planes", o.region_planes}}) {
    if (set && (o.centres != Centres::Paper || o.frames_from != FrameSource::Plan)) {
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
    plan_options.planes = {plane};
  } else {
    plan_options.planes = candidatePlanes(o.plane_count);
    if (plan_options.planes.empty()) {
      std::fprintf(stderr, "morph run: --planes must be 3, 9 or 12 (got %d)\n", o.plane_count);
      return 2;
    }
  }
  GltfExportOptions gltf_options;
  gltf_options.tolerance = o.gltf_tolerance;
  gltf_options.method = o.method;
  gltf_options.plan_attributes = o.gltf_plan;
  if (!o.gltf.empty()) {
    // Checked before the work, so that a bad option costs nothing.
    if (o.frames_from == FrameSource::Arap) {
      std::fprintf(stderr, "morph run: %s: --gltf bakes a plan's arcs, not --method arap's solves (use --method midpoint)\n",
                   o.gltf.c_str());
      return 2;
    }
    if (!endsWithGltf(o.gltf)) {
      std::fprintf(stderr, "morph run: %s: --gltf needs a .glb or .gltf file name\n", o.gltf.c_str());
      return 2;
    }
    if (!(o.gltf_tolerance > 0.0) || !std::isfinite(o.gltf_tolerance)) {
      std::fprintf(stderr, "morph run: %s: --gltf-tolerance must be a positive number (got %g)\n", o.gltf.c_str(),
                   o.gltf_tolerance);
      return 2;
    }
  }
  nlohmann::ordered_json inputs = {{"from", o.from}};
  if (!o.to.empty()) inputs["to"] = o.to;
  if (!o.target.empty()) inputs["target"] = o.target;
  MorphResult result;
  GltfExportReport gltf;
  bool gltf_written = false;
  BeforeCommit export_gltf;
  // The glTF is written under a hidden name beside its destination after
  // everything else is ready, and renamed into place after the frames: a
  // failure or an interrupt before that removes it and leaves an existing
  // file of that name as it was.
  std::string staged_gltf;
  if (!o.gltf.empty()) {
    const size_t slash = o.gltf.find_last_of('/');
    const size_t dot = o.gltf.find_last_of('.');
    staged_gltf = o.gltf.substr(0, slash + 1) + ".morph-partial-" + std::to_string(::getpid()) + "-" +
                  o.gltf.substr(slash + 1, dot - slash - 1) + o.gltf.substr(dot);
    export_gltf = [&](const Plan& plan, nlohmann::ordered_json* report) {
      if (Status s = exportGltf(plan, pair.triangles, gltf_options, staged_gltf, &gltf); !s) {
        if (s.message.rfind(staged_gltf, 0) == 0) s.message = o.gltf + s.message.substr(staged_gltf.size());
        return s;
      }
      gltf_written = true;
      (*report)["gltf"] = {{"path", o.gltf},
                           {"method", toString(gltf_options.method)},
                           {"targets", gltf.targets},
                           {"targets_needed", gltf.targets_needed},
                           {"capped", gltf.capped},
                           {"tolerance", gltf_options.tolerance},
                           {"tolerance_abs", gltf.tolerance_abs},
                           {"chord_error_bound", gltf.bound_error},
                           {"measured_error", gltf.measured_error},
                           {"plan_attributes", gltf_options.plan_attributes},
                           {"bytes", gltf.bytes}};
      return Status::success();
    };
  }
  auto start = Clock::now();
  if (Status s = morphPair(pair, plan_options, o.method, o.frames, o.out_dir, inputs, &result, o.device, o.vk_device,
                           export_gltf, o.frames_from);
      !s) {
    if (gltf_written) std::remove(staged_gltf.c_str());
    std::fprintf(stderr, "morph run: %s\n", s.message.c_str());
    return exitCodeAfterFailure(1);
  }
  if (gltf_written && std::rename(staged_gltf.c_str(), o.gltf.c_str()) != 0) {
    std::fprintf(stderr, "morph run: %s: cannot write (%s)\n", o.gltf.c_str(), std::strerror(errno));
    std::remove(staged_gltf.c_str());
    return 1;
  }
  if (!o.quiet) {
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
    std::printf("morph run: max volume deviation over t: %s %.3f %%, linear %.3f %%; preprocessing %.2f ms, evaluation %.3f ms/frame\n",
                method.c_str(), 100.0 * result.max_deviation_method, 100.0 * result.max_deviation_linear,
                result.preprocess_ms, result.evaluate_ms_mean);
    std::printf("morph run: wrote %d frames and report.json to %s%s in %.2f s (%zu vertices, %zu triangles; %s on %s; "
                "plane %s of %zu)\n",
                o.frames, o.out_dir.c_str(), gltf_note.c_str(), msSince(start) / 1000.0, pair.vertexCount(),
                pair.triangles.size(), method.c_str(), result.report["device"].get<std::string>().c_str(),
                result.plan.chosenTrial().plane.name.c_str(), result.plan.trials.size());
  }
  return 0;
}

}  // namespace morph::tools
