#include "run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include <unistd.h>

#include "morph/gltf_export.h"
#include "morph/io.h"
#include "interrupt.h"
#include "progress.h"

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
  plan_options.per_part_planes = o.per_part_planes;
  plan_options.region_planes = o.region_planes;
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
  gltf_options.method = o.method.kernel();
  gltf_options.plan_attributes = o.gltf_plan;
  if (!o.gltf.empty()) {
    // Checked before the work, so that a bad option costs nothing.
    if (!o.method.hasGpuPlan()) {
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
                           export_gltf);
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
                method.c_str(), 100.0 * result.frames.max_deviation_method,
                100.0 * result.frames.max_deviation_linear, result.preprocess_ms, result.frames.evaluate_ms_mean);
    std::printf("morph run: wrote %d frames and report.json to %s%s in %.2f s (%zu vertices, %zu triangles; %s on %s; "
                "plane %s of %zu)\n",
                o.frames, o.out_dir.c_str(), gltf_note.c_str(), msSince(start) / 1000.0, pair.vertexCount(),
                pair.triangles.size(), method.c_str(), result.report["device"].get<std::string>().c_str(),
                result.morph.plan().chosenTrial().plane.name.c_str(), result.morph.plan().trials.size());
  }
  return 0;
}

}  // namespace morph::tools
