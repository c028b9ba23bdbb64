// morphPair (tools/run.h): a Morph, its frames on the CPU or the GPU, their
// volumes and times, written into a staging folder — shared by `morph run` and
// `morph demo`.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "morph/evaluate.h"
#include "morph/io.h"
#include "morph/obj_frame.h"
#include "morph/quality.h"
#include "morph/smooth_normals.h"
#include "morph/vk/gpu_frames.h"
#include "interrupt.h"
#include "output.h"
#include "progress.h"
#include "run.h"

namespace fs = std::filesystem;

namespace morph::tools {
namespace {

using vk::GpuFrames;

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Evaluates and measures every frame, writing each to `sink`. A device error
// of `gpu` returns its status with *gpu_failed set, so that the caller may
// start again on the CPU (all frames then come from one device).
// `inputs` names the pair in messages.
Status evaluateFrames(const MeshPair& pair, const Morph& morph, GpuFrames* gpu, int frames, const FrameFolder& sink,
                      const std::string& inputs, FrameMeasures* r, bool* gpu_failed) {
  *r = FrameMeasures{};
  *gpu_failed = false;
  const Plan& plan = morph.plan();
  const bool arcs_beside = !morph.method().hasGpuPlan();  // arap: also time its midpoint arcs
  // Volume, area and edge lengths of every frame, the method's and linear's.
  QualityMeter method_meter(pair), linear_meter(pair);
  std::vector<glm::vec3> shape(pair.vertexCount()), line(pair.vertexCount());
  std::vector<glm::vec3> arcs(arcs_beside ? pair.vertexCount() : 0);
  double eval_total = 0.0, linear_total = 0.0, arc_total = 0.0;
  // Fresh normals for frames whose layout has them (morph/obj_frame.h).
  const bool normals_needed = !sink.staged.empty() && (sink.ply != nullptr ? sink.ply->has_normals
                                                                            : sink.layout != nullptr && sink.layout->hasNormals());
  const VertexFaces faces = normals_needed ? buildVertexFaces(pair.vertexCount(), pair.triangles) : VertexFaces{};
  std::vector<glm::vec3> normals(normals_needed ? pair.vertexCount() : 0);
  Progress progress(sink.staged.empty() ? "evaluating frames" : "writing frames to " + sink.shown, size_t(frames));
  for (int k = 0; k < frames; ++k) {
    progress.update(size_t(k));
    if (Status s = checkInterrupted(); !s) return s;
    const float t = float(k) / float(frames - 1);
    auto t0 = Clock::now();
    if (gpu) {
      if (Status s = gpu->evaluate(t, morph.evaluation(), shape.data()); !s) {
        *gpu_failed = true;
        return s;
      }
    } else {
      morph.frame(t, shape.data());
    }
    const double ms = msSince(t0);
    eval_total += ms;
    r->evaluate_ms_max = std::max(r->evaluate_ms_max, ms);
    auto t1 = Clock::now();
    evaluate(plan, t, Evaluation::Linear, line.data());
    linear_total += msSince(t1);
    if (arcs_beside) {
      auto t2 = Clock::now();
      evaluate(plan, t, morph.evaluation(), arcs.data());
      arc_total += msSince(t2);
    }
    method_meter.add(t, shape);
    linear_meter.add(t, line);
    if (Status s = checkFrameFinite(shape, inputs, size_t(k), t, morph.method().name()); !s) return s;
    if (!sink.staged.empty()) {
      const std::string path = sink.staged + "/" + frameName(size_t(k), sink.ply != nullptr ? ".ply" : ".obj");
      char comment[96];
      std::snprintf(comment, sizeof comment, "morph %s frame %d of %d, t = %.9g", toString(morph.evaluation()), k,
                    frames, double(t));
      if (normals_needed) smoothNormals(shape.data(), pair.triangles, faces, normals.data());
      // The message names the staged path; the caller shows the output's own.
      if (Status s = sink.ply != nullptr      ? writePlyFrame(path, shape, normals, *sink.ply, comment)
                     : sink.layout != nullptr ? writeObjFrame(path, shape, normals, *sink.layout, comment)
                                              : writeObj(path, shape, pair.triangles, comment);
          !s)
        return s;
    }
  }
  r->method = method_meter.result();
  r->linear = linear_meter.result();
  r->evaluate_ms_mean = eval_total / frames;
  r->linear_ms_mean = linear_total / frames;
  r->arcs_ms_mean = arc_total / frames;
  return Status::success();
}

// The method's Morph, timed, under a progress line; ARAP failures explained.
Status createMorph(const MeshPair& pair, const PlanOptions& plan_options, const MethodSpec& method,
                   const std::string& from, MorphResult* r) {
  const auto start = Clock::now();
  const size_t planes = plan_options.planes.size();
  Progress progress("preprocessing " + std::to_string(pair.vertexCount()) + " vertices" +
                        (method.hasGpuPlan() ? ", " + std::to_string(planes) + " plane" + (planes == 1 ? "" : "s")
                                             : std::string(", ARAP")),
                    0);
  if (Status s = Morph::create(pair, method, plan_options, &r->morph); !s) return explainArapFailure(s, from);
  r->preprocess_ms = msSince(start);
  return Status::success();
}

}  // namespace

Status morphPair(const MeshPair& pair, const PlanOptions& plan_options, const MethodSpec& method, int frames,
                 const FrameFolder& out, nlohmann::ordered_json inputs, MorphResult* r,
                 const std::string& device, const std::string& vk_device, const BeforeCommit& before_commit) {
  if (frames < 2) return Status::failure("-n must be at least 2 (got " + std::to_string(frames) + ")");
  if (device != "cpu" && device != "gpu" && device != "auto")
    return Status::failure("--device must be cpu, gpu or auto (got '" + device + "')");
  if (!method.hasGpuPlan() && device != "cpu")
    return Status::failure("--method arap runs on the CPU only (a sparse solve per frame): drop --device " + device);
  if (!out.staged.empty()) {
    std::error_code ec;
    fs::create_directories(out.staged, ec);
    if (ec) return Status::failure(out.shown + ": cannot write (" + ec.message() + ")");
  }
  const std::string from = inputs.value("from", std::string("the initial mesh"));
  if (Status s = createMorph(pair, plan_options, method, from, r); !s) return s;
  if (Status s = checkInterrupted(); !s) return s;

  // --device gpu fails on any device error; --device auto says so in one line
  // on stderr and evaluates every frame on the CPU instead.
  std::unique_ptr<GpuFrames> gpu;
  std::string fallback;
  auto fallBack = [&](const std::string& why) {
    fallback = why;
    gpu.reset();
    clearProgressLine();
    std::fprintf(stderr, "morph run: --device auto: %s; evaluating on the CPU\n", why.c_str());
  };
  if (device != "cpu") {
    vk::ContextOptions context_options;
    context_options.device = vk_device;
    if (Status s = GpuFrames::create(r->morph.plan(), context_options, &gpu); !s) {
      if (device == "gpu") return Status::failure("--device gpu: " + s.message);
      fallBack(s.message);
    }
  }
  bool gpu_failed = false;
  const std::string named = inputs.contains("to") ? from + " and " + inputs["to"].get<std::string>() : from;
  Status s = evaluateFrames(pair, r->morph, gpu.get(), frames, out, named, &r->frames, &gpu_failed);
  if (!s && gpu_failed && device == "auto") {
    fallBack(s.message);
    s = evaluateFrames(pair, r->morph, nullptr, frames, out, named, &r->frames, &gpu_failed);
  }
  if (!s) return s;
  r->device = gpu ? "gpu: " + gpu->deviceName() + " (" + gpu->driverInfo() + ")"
                  : fallback.empty() ? std::string("cpu") : "cpu (--device auto: " + fallback + ")";
  r->straight = straightPaths(pair, r->morph);
  r->report = runReport(pair, *r, frames, inputs);
  if (Status s = checkInterrupted(); !s) return s;
  if (before_commit) {
    if (Status s = before_commit(r->morph, &r->report); !s) return s;
  }
  if (!out.staged.empty()) {
    if (Status s = writeFileAtomic(out.staged + "/report.json", r->report.dump(2) + "\n"); !s) return s;
  }
  return checkInterrupted();
}

}  // namespace morph::tools
