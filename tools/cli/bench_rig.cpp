// tools/cli/bench_rig.cpp — `morph bench --rig`: the rig kernels' runs.
//
// The rig kernels of morph/vk/rig.h, arc (uniform) against linear (classic
// blend shapes over the same sparse entries), and the CPU reference
// evaluateRig, on:
//   - the face rig: the ICT face kit (neutral + every expression shape beside
//     it, one plan each, default options) when found, else a generated rig of
//     its vertex count (26,719, as near as capsulePair gets: within 1 %) with
//     55 targets built as below;
//   - a generated rig of --rig-vertices vertices (default 500,000) and 55
//     targets: one plan of a capsule twisted by 1 rad and bent by 90°
//     (morph::buildPlan, 3 planes), and target k = that plan on the window of
//     10 % of the vertex indices starting at k·V/55 (wrapping), vertices that
//     do not move dropped — so each vertex is in about 5.5 targets;
// each with two weight patterns per frame: every target active (weights
// 0.05 … 0.95, changing per frame) and 8 targets active (the others 0, which
// cost the kernels a branch each). Timing as for the plans: timestamps around
// each cmdEvaluate, one submit per frame, kernels interleaved frame by frame.
// Bytes per frame: both kernels read per vertex the neutral vec4 (16) and two
// offsets (8) and write 16; per entry its target index (4) and, if active,
// the arc kernel its record and axis word (36; P' only at w ≥ 1), the linear
// kernel P' (16).
#include <algorithm>
#include <cstdio>
#include <memory>

#include "bench.h"
#include "morph/vk/rig.h"

namespace morph::tools::bench {
namespace {

Status timeRig(const BenchOptions& o, vk::Context* c, const vk::RigEvaluator& ev, TimestampTimer* timer,
               const Rig& rig, size_t active, RigCase* out) {
  const size_t n = rig.vertexCount();
  out->vertices = n;
  out->targets = rig.targets.size();
  out->entries = rig.entryCount();
  out->active = active;
  std::unique_ptr<vk::GpuRig> gpu;
  if (Status s = ev.upload(rig, &gpu); !s) return s;
  if (Status s = c->finishUpload(ev, gpu.get()); !s) return s;
  OutputBuffer output(c);
  if (Status s = output.create(VkDeviceSize(n) * kOutputBytes); !s) return s;
  out->arc.kernel = "rig-arc-uniform";
  out->linear.kernel = "rig-linear";
  out->cpu.kernel = "cpu-rig-uniform";
  out->arc.clock = out->linear.clock = "gpu-timestamp";
  out->cpu.clock = "cpu-chrono";
  std::vector<glm::vec3> positions(n);
  for (int f = 0; f < o.warmup + o.frames; ++f) {
    const std::vector<float> w = rigWeights(rig.targets.size(), active, f);
    for (KernelResult* r : {&out->arc, &out->linear}) {
      const vk::RigKernel kernel = r == &out->arc ? vk::RigKernel::Arc : vk::RigKernel::Linear;
      double ms = 0;
      if (Status s = timer->time(
              [&](VkCommandBuffer cmd) { ev.cmdEvaluate(cmd, *gpu, w.data(), output.buffer(), 0, kernel); }, &ms);
          !s)
        return s;
      if (f >= o.warmup) r->samples_ms.push_back(ms);
    }
    const auto t0 = std::chrono::steady_clock::now();
    evaluateRig(rig, w.data(), positions.data());
    const double ms = msSince(t0);
    if (f >= o.warmup) out->cpu.samples_ms.push_back(ms);
  }
  volatile float sink = positions.empty() ? 0.0f : positions[n / 2].x;
  (void)sink;
  for (KernelResult* r : {&out->arc, &out->linear, &out->cpu}) finish(r, n);
  if (out->linear.stats.median > 0) out->arc_over_linear = out->arc.stats.median / out->linear.stats.median;
  return Status::success();
}

}  // namespace

Status runRigBench(const BenchOptions& o, vk::Context* c, const vk::Evaluator& evaluator, TimestampTimer* timer,
                   const std::string& face_dir, std::vector<RigCase>* out) {
  std::unique_ptr<vk::RigEvaluator> ev;
  if (Status s = vk::RigEvaluator::create(evaluator, &ev); !s) return s;
  struct Source {
    std::string mesh;
    size_t vertices;  // 0: the ICT face kit
  };
  std::vector<Source> sources;
  if (!face_dir.empty())
    sources.push_back({"ict-face", 0});
  else
    sources.push_back({"generated-face-size", 26719});
  sources.push_back({"generated", o.rig_vertices});
  for (const Source& src : sources) {
    Rig rig;
    if (!o.quiet) std::fprintf(stderr, "morph bench --rig: %s: building the rig\n", src.mesh.c_str());
    const auto t0 = std::chrono::steady_clock::now();
    if (Status s = src.vertices ? generatedRig(src.vertices, &rig) : faceRig(face_dir, &rig); !s) return s;
    const double build_ms = msSince(t0);
    for (size_t active : {rig.targets.size(), std::min<size_t>(8, rig.targets.size())}) {
      if (!o.quiet) std::fprintf(stderr, "morph bench --rig: %s, %zu active: timing\n", src.mesh.c_str(), active);
      RigCase rc;
      rc.mesh = src.mesh;
      rc.build_ms = build_ms;
      rc.weights = active == rig.targets.size() ? "all" : std::to_string(active);
      if (Status s = timeRig(o, c, *ev, timer, rig, active, &rc); !s) return s;
      out->push_back(std::move(rc));
    }
  }
  return Status::success();
}

}  // namespace morph::tools::bench
