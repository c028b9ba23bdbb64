// tools/cli/rig.cpp — `morph rig NEUTRAL TARGETS… --weights FILE.csv -o DIR` (or
// `morph rig FILE.gltf --weights …`): a face rig's frames (morph/rig.h), one
// per row of the weights CSV (morph/rig_io.h), on the CPU reference or the GPU
// rig kernel.
#include <cctype>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "options.h"
#include "morph/gltf_rig.h"
#include "morph/io.h"
#include "morph/morph.h"
#include "morph/rig.h"
#include "morph/rig_io.h"
#include "morph/vk/gpu_frames.h"
#include "interrupt.h"
#include "output.h"
#include "output_commit.h"
#include "progress.h"
#include "run.h"
#include "morph/smooth_normals.h"

namespace morph::tools {
namespace {

using vk::GpuRigFrames;

struct RigOptions {
  std::string neutral;
  std::vector<std::string> targets;
  std::string weights, map, out_dir;
  double timecode_fps = 60.0;
  std::string method = "keyed";
  int plane_count = 12;
  int segments = 2;
  std::string device = "cpu", vk_device;
  bool quiet = false;
  bool out_given = false;       ///< -o was on the command line (optional with --gltf)
  std::string gltf;             ///< --gltf OUT.glb|OUT.gltf (morph/gltf_rig.h); empty: none
  double gltf_tolerance = 1e-3;  ///< --gltf-tolerance
  double fps = 30.0;            ///< --fps: the glTF keyframes' rate without a time column
};

bool isGltf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".gltf" || ext == ".glb";
}

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

int fail(const std::string& message, int code = 1) {
  clearProgressLine();
  std::fprintf(stderr, "morph rig: %s\n", message.c_str());
  return exitCodeAfterFailure(code);
}

/// The plan options and kernel of --method, --planes and --segments (their
/// values already checked by the parser's validators, tools/cli/options.h),
/// and the flags' combinations; prints the error and returns 2 on a bad
/// one, else 0.
int rigPlanOptions(const RigOptions& o, PlanOptions* plan_options, Evaluation* method) {
  // A rig's targets are plans evaluated on the GPU: not midpoint or arap
  // (keyed, whose ARAP solve per target gives a plan, is).
  MethodSpec spec;
  if (!parseMethod(o.method, &spec) || spec.id == MethodId::Midpoint || spec.id == MethodId::Arap) {
    std::fprintf(stderr, "morph rig: --method must be keyed, paper, uniform, linear or axis (got '%s')\n",
                 o.method.c_str());
    return 2;
  }
  plan_options->centres = spec.centres();
  *method = spec.evaluation();
  plan_options->segments = uint32_t(o.segments);
  plan_options->planes = candidatePlanes(o.plane_count);
  if (plan_options->planes.empty()) {
    std::fprintf(stderr, "morph rig: --planes must be 3, 9 or 12 (got %d)\n", o.plane_count);
    return 2;
  }
  if (!o.map.empty() && o.weights.empty()) {
    std::fprintf(stderr, "morph rig: --map names the columns of a weights CSV: give --weights FILE.csv too\n");
    return 2;
  }
  if (!(o.timecode_fps >= 1.0 && o.timecode_fps <= 1000.0)) {
    std::fprintf(stderr, "morph rig: --timecode-fps must be 1 to 1000 (got %g)\n", o.timecode_fps);
    return 2;
  }
  if (!o.out_given && o.gltf.empty()) {
    std::fprintf(stderr, "morph rig: give -o DIR (the frames and report.json), --gltf FILE, or both\n");
    return 2;
  }
  if (!o.gltf.empty() && !isGltf(o.gltf)) {
    std::fprintf(stderr, "morph rig: %s: --gltf needs a .glb or .gltf file name\n", o.gltf.c_str());
    return 2;
  }
  if (!(o.gltf_tolerance > 0.0) || !std::isfinite(o.gltf_tolerance) || !(o.fps > 0.0 && o.fps <= 1e6)) {
    std::fprintf(stderr, "morph rig: --gltf-tolerance and --fps must be positive numbers (got %g, %g)\n",
                 o.gltf_tolerance, o.fps);
    return 2;
  }
  return 0;
}

/// What `morph rig` reads: the meshes, the file each target came from (for
/// messages and the report) and the weights.
struct RigInputs {
  Mesh neutral;
  std::vector<NamedMesh> targets;
  std::vector<std::string> target_files;
  RigWeights weights;
  ObjLayout layout;  ///< the neutral's OBJ or PLY structure, which the frames keep (none for glTF)
};

/// The neutral read again with its structure (readMeshWithLayout), its
/// mtllib names relocated to the frame folder; it must still be the mesh
/// the rig was read from.
Status readNeutralLayout(const RigOptions& o, const Mesh& neutral, ObjLayout* layout) {
  Mesh again;
  if (Status s = readMeshWithLayout(o.neutral, &again, layout); !s) return s;
  if (again.positions.size() != neutral.positions.size() || again.triangles != neutral.triangles)
    return Status::failure(o.neutral + ": changed while it was being read");
  relocateMaterialLibraries(o.neutral, o.out_dir, layout);
  return Status::success();
}

/// Reads the meshes (one glTF file, or NEUTRAL and TARGETS), then the
/// weights (--weights, else a glTF's animation): before the plans, so that a
/// bad CSV costs nothing.
Status readRigInputs(const RigOptions& o, RigInputs* in) {
  in->target_files = o.targets;
  if (isGltf(o.neutral)) {
    if (!o.targets.empty())
      return Status::failure(o.neutral + ": a glTF file holds the whole rig: give no target files (got " +
                             o.targets[0] + ")");
    if (Status s = readGltfRig(o.neutral, &in->neutral, &in->targets); !s) return s;
    in->target_files.clear();
    for (const NamedMesh& t : in->targets) in->target_files.push_back(o.neutral + " (target " + t.name + ")");
  } else {
    if (o.targets.empty())
      return Status::failure(o.neutral + ": needs target mesh files (TARGETS), or give one glTF file");
    if (Status s = readRigMeshes(o.neutral, o.targets, &in->neutral, &in->targets); !s) return s;
    if (Status s = readNeutralLayout(o, in->neutral, &in->layout); !s) return s;
  }
  std::vector<std::string> names;
  for (const NamedMesh& t : in->targets) names.push_back(t.name);
  if (!o.weights.empty()) {
    RigNameMap map;
    RigWeightsOptions options;
    options.timecode_fps = o.timecode_fps;
    if (!o.map.empty()) {
      if (Status s = readRigNameMap(o.map, &map); !s) return s;
      options.map = &map;
    }
    if (Status s = readRigWeights(o.weights, names, &in->weights, options); !s) return s;
  } else if (isGltf(o.neutral)) {
    if (Status s = readGltfRigWeights(o.neutral, &in->weights); !s)
      return Status::failure(s.message + " (give --weights)");
  } else {
    return Status::failure(o.neutral +
                           ": --weights FILE.csv is required (only a glTF input can bring its own animation)");
  }
  return Status::success();
}

/// buildRig, its error naming the file: the target's, or NEUTRAL.
Status buildRigFromFiles(const RigOptions& o, const RigInputs& in, const PlanOptions& plan_options, Evaluation method,
                         Rig* rig) {
  Status s = buildRig(in.neutral, in.targets, plan_options, method, rig);
  if (s) return s;
  // buildRig names the target; name its file.
  for (size_t k = 0; k < in.targets.size(); ++k)
    if (s.message.rfind(in.targets[k].name + ": ", 0) == 0)
      return Status::failure(in.target_files[k] + s.message.substr(in.targets[k].name.size()));
  const std::string prefix = "neutral mesh: ";
  const bool neutral_error = s.message.rfind(prefix, 0) == 0;
  return Status::failure(o.neutral + ": " + (neutral_error ? s.message.substr(prefix.size()) : s.message));
}

/// Evaluates every frame_NNNN.obj into the staging folder `out`, in the
/// neutral's structure where it has one (with fresh normals when it has
/// normals); adds the evaluation time to `eval_total`. Sets *gpu_failed when
/// it stopped on a device error (which --device auto answers with the CPU).
Status writeRigFrames(const RigOptions& o, const Rig& rig, const RigInputs& in, GpuRigFrames* gpu,
                      const std::string& out, Progress& progress, double* eval_total, bool* gpu_failed) {
  *gpu_failed = false;
  const RigWeights& weights = in.weights;
  const bool structured = in.layout.faceCount() > 0, normals_needed = structured && in.layout.hasNormals();
  const VertexFaces faces = normals_needed ? buildVertexFaces(rig.vertexCount(), rig.triangles) : VertexFaces{};
  std::vector<glm::vec3> shape(rig.vertexCount()), normals(normals_needed ? rig.vertexCount() : 0);
  for (size_t f = 0; f < weights.frames.size(); ++f) {
    progress.update(f);
    if (Status s = checkInterrupted(); !s) return s;
    const auto t1 = std::chrono::steady_clock::now();
    if (gpu) {
      if (Status s = gpu->evaluate(weights.frames[f], shape.data()); !s) {
        *gpu_failed = true;
        return s;
      }
    } else {
      evaluateRig(rig, weights.frames[f].data(), shape.data());
    }
    *eval_total += msSince(t1);
    if (Status s = checkFrameFinite(shape, {}, f, 0.0f, o.method); !s) return s;
    const std::string path = out + "/" + frameName(f);
    char comment[128];
    std::snprintf(comment, sizeof comment, "morph rig frame %zu of %zu (%s)", f, weights.frames.size(),
                  o.method.c_str());
    if (!weights.times.empty())
      std::snprintf(comment + std::strlen(comment), sizeof comment - std::strlen(comment), ", time %.6f s",
                    weights.times[f]);
    if (normals_needed) smoothNormals(shape.data(), rig.triangles, faces, normals.data());
    if (Status s = structured ? writeObjFrame(path, shape, normals, in.layout, comment)
                              : writeObj(path, shape, rig.triangles, comment);
        !s)
      return s;  // shown by the caller
  }
  return Status::success();
}

/// `--gltf`: the rig and its weights as a glTF (morph/gltf_rig.h), into the
/// staging path; report.json's "gltf".
Status writeRigGltf(const RigOptions& o, const Rig& rig, const RigWeights& weights, const std::string& staged,
                    nlohmann::ordered_json* out) {
  GltfRigExportOptions options;
  options.tolerance = o.gltf_tolerance;
  options.fps = o.fps;
  GltfRigExportReport r;
  if (Status s = exportRigGltf(rig, weights, options, staged, &r); !s) return s;
  *out = {{"path", o.gltf},
          {"targets", r.targets},
          {"inbetweens", r.inbetweens},
          {"capped", r.capped},
          {"tolerance", o.gltf_tolerance},
          {"tolerance_abs", r.tolerance_abs},
          {"chord_error", r.chord_error},
          {"inexact_positions", r.inexact},
          {"times", r.times_from_weights ? "the weights' time column" : "frame / --fps"},
          {"duration_s", r.duration},
          {"bytes", r.bytes}};
  return Status::success();
}

/// report.json's "inputs": the files read.
nlohmann::ordered_json inputsReport(const RigOptions& o) {
  nlohmann::ordered_json in = {{"neutral", o.neutral},
                               {"weights", o.weights.empty() ? o.neutral + " (its weights animation)" : o.weights}};
  if (!o.map.empty()) in["map"] = o.map;
  return in;
}

/// report.json's "weights": what the CSV's time and ignored columns gave.
nlohmann::ordered_json weightsReport(const RigWeights& weights) {
  nlohmann::ordered_json time_column;  // null without one
  if (!weights.time_column.empty()) time_column = weights.time_column;
  return {{"time_column", time_column},
          {"frame_times_s", weights.times},
          {"ignored_columns", weights.ignored_columns}};
}

/// report.json of `morph rig`.
nlohmann::ordered_json rigReport(const RigOptions& o, const Rig& rig, const std::vector<std::string>& target_files,
                                 const RigWeights& weights, const std::string& device, size_t frames,
                                 double preprocess_ms, double eval_total) {
  nlohmann::ordered_json target_list = nlohmann::ordered_json::array();
  for (size_t k = 0; k < rig.targets.size(); ++k)
    target_list.push_back({{"name", rig.targets[k].name},
                           {"file", target_files[k]},
                           {"moved_vertices", rig.targets[k].vertices.size()},
                           {"plane", rig.targets[k].plane}});
  return {
      {"inputs", inputsReport(o)},
      {"method", o.method},
      {"segments", rig.segments},
      {"device", device},
      {"frames", frames},
      {"weights", weightsReport(weights)},
      {"vertices", rig.vertexCount()},
      {"triangles", rig.triangles.size()},
      {"entries", rig.entryCount()},
      {"targets", target_list},
      {"timing_ms", {{"preprocess", preprocess_ms}, {"evaluate_per_frame_mean", eval_total / double(frames)}}},
  };
}

int runRig(const RigOptions& o) {
  InterruptScope interrupt_scope("morph rig");  // SIGINT/SIGTERM: the staged frames go, DIR stays as it was
  enableProgress(!o.quiet);
  PlanOptions plan_options;
  Evaluation method{};
  if (int code = rigPlanOptions(o, &plan_options, &method)) return code;
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::string> input_files = o.targets;
  input_files.push_back(o.neutral);
  input_files.push_back(o.weights);
  if (!o.map.empty()) input_files.push_back(o.map);
  OutputCommit outputs(input_files);
  std::string out, gltf_staged;
  if (o.out_given) {
    if (Status s = outputs.addFolder("-o", o.out_dir, isFrameFolderEntry, &out); !s)
      return fail(s.message, outputs.failureCode());
  }
  if (!o.gltf.empty()) {
    if (Status s = outputs.addFile("--gltf", o.gltf, &gltf_staged); !s) return fail(s.message, outputs.failureCode());
  }
  RigInputs in;
  if (Status s = readRigInputs(o, &in); !s) return fail(s.message);

  Rig rig;
  const auto t0 = std::chrono::steady_clock::now();
  if (Status s = buildRigFromFiles(o, in, plan_options, method, &rig); !s) return fail(s.message);
  const double preprocess_ms = msSince(t0);
  in.targets.clear();
  std::unique_ptr<GpuRigFrames> gpu;
  // --device auto: the CPU, with one line, when the device fails to start or
  // fails during the frames (which are then all evaluated again).
  const auto fallBack = [&](const std::string& why) {
    std::fprintf(stderr, "morph rig: --device auto: %s; evaluating on the CPU\n", why.c_str());
    gpu.reset();
  };
  if (o.device != "cpu") {
    vk::ContextOptions options;
    options.device = o.vk_device;
    if (Status s = GpuRigFrames::create(rig, options, &gpu); !s) {
      if (o.device == "gpu") return fail("--device gpu: " + s.message);
      fallBack(s.message);
    }
  }

  const size_t frames = in.weights.frames.size();
  double eval_total = 0.0;
  if (!out.empty()) {
    auto progress = std::make_unique<Progress>("writing frames to " + o.out_dir, frames);
    bool gpu_failed = false;
    Status written = writeRigFrames(o, rig, in, gpu.get(), out, *progress, &eval_total, &gpu_failed);
    if (!written && gpu_failed && o.device == "auto") {
      fallBack(written.message);
      eval_total = 0.0;
      written = writeRigFrames(o, rig, in, nullptr, out, *progress, &eval_total, &gpu_failed);
    }
    if (!written) return fail(outputs.shown(written.message));
  }
  const std::string device = gpu ? "gpu: " + gpu->deviceName() + " (" + gpu->driverInfo() + ")" : std::string("cpu");
  nlohmann::ordered_json report =
      rigReport(o, rig, in.target_files, in.weights, device, frames, preprocess_ms, eval_total);
  if (in.layout.faceCount() > 0) report["inputs"]["frame_structure"] = objStructureJson(in.layout);
  if (!gltf_staged.empty()) {
    if (Status s = writeRigGltf(o, rig, in.weights, gltf_staged, &report["gltf"]); !s)
      return fail(outputs.shown(s.message));
  }
  if (!out.empty()) {
    if (Status s = writeFileAtomic(out + "/report.json", report.dump(2) + "\n"); !s)
      return fail(outputs.shown(s.message));
  }
  if (Status s = checkInterrupted(); !s) return fail(s.message);
  if (Status s = outputs.commit(); !s) return fail(s.message);
  if (!o.quiet)
    std::printf("morph rig: %zu vertices, %zu targets (%zu entries); %s on %s: %zu frames and report.json in %s "
                "(preprocessing %.0f ms, evaluation %.3f ms/frame, %.0f ms in all)%s\n",
                rig.vertexCount(), rig.targets.size(), rig.entryCount(), o.method.c_str(),
                report["device"].get<std::string>().c_str(), frames, out.empty() ? "(no -o)" : o.out_dir.c_str(),
                preprocess_ms, eval_total / double(frames), msSince(start),
                gltf_staged.empty() ? ""
                                    : ("; " + o.gltf + " with " + std::to_string(report["gltf"]["targets"].get<size_t>()) +
                                       " morph targets").c_str());
  return 0;
}

}  // namespace

void registerRig(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<RigOptions>();
  CLI::App* cmd = app.add_subcommand(
      "rig", "evaluate a face rig: NEUTRAL + one plan per target, blended by the weights in a CSV, one frame per row");
  cmd->add_option("NEUTRAL", o->neutral,
                  "the neutral mesh (.obj, .ply), or a glTF/GLB file whose first mesh with morph targets is the "
                  "whole rig (targets named by extras.targetNames, else by index)")
      ->required();
  cmd->add_option("TARGETS", o->targets,
                  "target meshes with NEUTRAL's vertices and triangles; each named by its file stem");
  cmd->add_option("--weights", o->weights,
                  "CSV: a header row of target names (file stems; unnamed targets weigh 0), then one row of "
                  "weights in [0, 1] per frame (default for a glTF input: its weights animation, one frame per "
                  "keyframe)");
  cmd->add_option("--map", o->map,
                  "with --weights: a CSV of COLUMN,TARGET lines mapping the weights CSV's column names (e.g. ARKit's "
                  "eyeBlinkLeft, ignoring case) to target names (eyeBlink_L); COLUMN alone ignores the column "
                  "(docs/rigs.md)");
  cmd->add_option("--timecode-fps", o->timecode_fps,
                  "frames per second of a Timecode column's HH:MM:SS:FF (Live Link Face), 1 to 1000")
      ->capture_default_str();
  CLI::Option* out_option =
      cmd->add_option("-o,--output", o->out_dir, "output directory for frame_NNNN.obj and report.json (optional with --gltf)");
  cmd->add_option("--gltf", o->gltf,
                  "also write the rig as a glTF 2.0 asset (.glb or .gltf): each target's arcs baked as in-between "
                  "morph targets, the weights as an animation; `morph rig FILE.glb` reads it back as this rig "
                  "(docs/rigs.md)");
  cmd->add_option("--gltf-tolerance", o->gltf_tolerance,
                  "with --gltf: largest chord error per target, relative to the rig's bounding diagonal (at most 64 "
                  "in-betweens per target)")
      ->capture_default_str();
  cmd->add_option("--fps", o->fps, "with --gltf: keyframes per second when the weights have no time column")
      ->capture_default_str();
  cmd->add_option("--method", o->method,
                  "every target's arcs: keyed (default: an ARAP interpolation per target, --segments records per "
                  "entry; on the ICT face 8–14 s of preprocessing against 4 s for uniform), paper, uniform, linear "
                  "or axis (as in morph run)")
      ->check(oneOf({"keyed", "paper", "uniform", "linear", "axis"}))
      ->capture_default_str();
  cmd->add_option("--segments", o->segments, "with --method keyed: arc segments per target and vertex")
      ->check(intRange(1, int(kMaxKeyedSegments)))
      ->capture_default_str();
  cmd->add_option("--planes", o->plane_count, "candidate transformation planes per target")
      ->check(oneOf({"3", "9", "12"}))
      ->capture_default_str();
  cmd->add_option("--device", o->device, "where frames are evaluated: cpu (the reference, default), gpu (the rig "
                                         "kernel, morph/vk/rig.h; any device error fails the run) or auto (gpu "
                                         "when a device works, else the CPU with a one-line notice)")
      ->check(oneOf({"cpu", "gpu", "auto"}))
      ->capture_default_str();
  cmd->add_option("--vk-device", o->vk_device, "with --device gpu: Vulkan device index or name substring (default: MORPH_DEVICE, else a "
                  "discrete GPU, else an integrated one, else lavapipe if present, else device 0)");
  cmd->add_flag("-q,--quiet", o->quiet, "print nothing on success");
  cmd->callback([o, exit_code, out_option] {
    o->out_given = out_option->count() > 0;
    *exit_code = runRig(*o);
  });
}

}  // namespace morph::tools
