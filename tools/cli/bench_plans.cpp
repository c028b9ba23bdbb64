// tools/cli/bench_plans.cpp — `morph bench` (without --rig): the plan kernels'
// runs. For each mesh, frame by frame, the arc kernel (methods uniform and
// paper, and keyed on keyedBenchPlan's 2 segments), the lerp and the copy kernel, each timed by a timestamp pair around
// its cmdEvaluate with one submit and wait per frame, then the CPU reference
// by the steady clock; and, once, the wall clock of a whole record + submit +
// wait of the arc kernel on slices of 1 and 1,000 vertices.
#include <cstdio>
#include <memory>

#include "bench.h"
#include "morph/evaluate.h"
#include "morph/io.h"

namespace morph::tools::bench {

const KernelResult* MeshResult::find(const std::string& k) const {
  for (const KernelResult& r : kernels)
    if (r.kernel == k) return &r;
  return nullptr;
}

namespace {

// One GPU kernel of a plan run.
struct KernelSpec {
  const char* name;
  vk::Kernel kernel;
  Evaluation method;
  uint32_t read;  // bytes per vertex
};
constexpr KernelSpec kSpecs[] = {
    {"arc-uniform", vk::Kernel::Arc, Evaluation::Uniform, kRecordBytes + kAxisBytes},
    {"arc-paper", vk::Kernel::Arc, Evaluation::Projection, kRecordBytes + kAxisBytes},
    {"arc-keyed", vk::Kernel::Arc, Evaluation::Keyed, kRecordBytes + kAxisBytes},  // one segment's records
    {"lerp", vk::Kernel::Lerp, Evaluation::Linear, 2 * 16},
    {"copy", vk::Kernel::Copy, Evaluation::Linear, 16},
};
constexpr size_t kGpuKernels = sizeof kSpecs / sizeof kSpecs[0];

constexpr size_t kInterleaved = kGpuKernels, kCpu = kGpuKernels + 1;  // the results after kSpecs'

// The results of kSpecs, then of arc-interleaved (the uniform arcs into a
// vertex buffer of stride kInterleavedStride, float3 positions at byte 0)
// and of the CPU reference (one core), without samples.
std::vector<KernelResult> emptyResults() {
  std::vector<KernelResult> rs(kGpuKernels + 2);
  for (size_t i = 0; i < kGpuKernels; ++i) {
    rs[i].kernel = kSpecs[i].name;
    rs[i].clock = "gpu-timestamp";
    rs[i].bytes_read = kSpecs[i].read;
    rs[i].bytes_written = kOutputBytes;
  }
  rs[kInterleaved] = rs[0];
  rs[kInterleaved].kernel = "arc-interleaved";
  rs[kInterleaved].bytes_written = 12;
  KernelResult& cpu = rs[kCpu];
  cpu.kernel = "cpu-uniform";
  cpu.clock = "cpu-chrono";
  cpu.bytes_read = kRecordBytes + kAxisBytes;
  cpu.bytes_written = 12;
  return rs;
}

class Bench {
 public:
  Bench(const BenchOptions& o, vk::Context* c, const vk::Evaluator* e, TimestampTimer* timer)
      : o_(o), c_(c), e_(e), timer_(timer), output_(c) {}

  void progress(const char* fmt, const std::string& a, size_t n) const {
    if (o_.quiet) return;
    std::fprintf(stderr, fmt, a.c_str(), n);
    std::fflush(stderr);
  }

  // Preprocesses the pair (timed), then runPlan.
  Status runMesh(const std::string& mesh, size_t requested, MeshPair pair, MeshResult* out) {
    out->mesh = mesh;
    out->requested = requested;
    out->vertices = pair.vertexCount();
    out->triangles = pair.triangles.size();
    progress("morph bench: %s, %zu vertices: preprocessing\n", mesh, out->vertices);
    Plan plan;
    const auto t0 = std::chrono::steady_clock::now();
    if (Status s = buildPlan(pair, PlanOptions{}, &plan); !s) return s;
    out->preprocess_ms = msSince(t0);
    out->plane = plan.report.chosenTrial().plane.name;
    pair = MeshPair{};  // the plan is all that is needed from here
    return runPlan(plan, out);
  }

  // Every kernel of kSpecs and the CPU reference on `plan`, into out->kernels
  // and the ratios.
  Status runPlan(const Plan& plan, MeshResult* out) {
    const size_t n = plan.vertexCount();
    progress("morph bench: %s, %zu vertices: timing\n", out->mesh, n);
    std::unique_ptr<vk::GpuPlan> gpu, keyed;
    if (Status s = e_->upload(plan, &gpu, /*baselines=*/true); !s) return s;
    if (Status s = e_->upload(keyedBenchPlan(plan), &keyed); !s) return s;
    if (Status s = c_->finishUpload(*e_, gpu.get()); !s) return s;
    if (Status s = c_->finishUpload(*e_, keyed.get()); !s) return s;
    if (Status s = output_.create(VkDeviceSize(n) * kInterleavedStride); !s) return s;
    vk::VertexBufferLayout interleaved;
    interleaved.buffer = output_.buffer();
    interleaved.size = VkDeviceSize(n) * kInterleavedStride;
    interleaved.stride = kInterleavedStride;
    interleaved.position_components = 3;
    // Frame by frame, every kernel once (one submit each), then the CPU
    // reference: a slow spell of a shared machine hits them all alike.
    std::vector<KernelResult> rs = emptyResults();
    KernelResult& cpu = rs[kCpu];
    std::vector<glm::vec3> positions(n);
    for (int k = 0; k < o_.warmup + o_.frames; ++k) {
      const float t = frameT(k);
      for (size_t i = 0; i < kGpuKernels; ++i) {
        const KernelSpec& spec = kSpecs[i];
        const vk::GpuPlan& g = spec.method == Evaluation::Keyed ? *keyed : *gpu;
        double ms = 0;
        Status s = timer_->time(
            [&](VkCommandBuffer cmd) { e_->cmdEvaluate(cmd, g, t, spec.method, output_.buffer(), 0, spec.kernel); },
            &ms);
        if (!s) return s;
        if (k >= o_.warmup) rs[i].samples_ms.push_back(ms);
      }
      double ms = 0;
      Status recorded;
      Status s = timer_->time(
          [&](VkCommandBuffer cmd) { recorded = e_->cmdEvaluate(cmd, *gpu, t, Evaluation::Uniform, interleaved); }, &ms);
      if (!s || !recorded) return s ? recorded : s;
      if (k >= o_.warmup) rs[kInterleaved].samples_ms.push_back(ms);
      const auto t0 = std::chrono::steady_clock::now();
      evaluate(plan, t, Evaluation::Uniform, positions.data());
      ms = msSince(t0);
      if (k >= o_.warmup) cpu.samples_ms.push_back(ms);
    }
    volatile float sink = positions.empty() ? 0.0f : positions[n / 2].x;
    (void)sink;
    gpu.reset();
    keyed.reset();
    output_.release();
    for (KernelResult& r : rs) {
      finish(&r, n);
      out->kernels.push_back(std::move(r));
    }

    const KernelResult* arc = out->find("arc-uniform");
    const KernelResult* lerp = out->find("lerp");
    const KernelResult* copy = out->find("copy");
    if (lerp->stats.median > 0) out->arc_over_lerp = arc->stats.median / lerp->stats.median;
    if (copy->gb_per_s > 0) out->arc_over_copy_gbs = arc->gb_per_s / copy->gb_per_s;
    const KernelResult* arc_keyed = out->find("arc-keyed");
    if (arc->stats.median > 0) out->keyed_over_uniform = arc_keyed->stats.median / arc->stats.median;
    if (arc->stats.median > 0) out->interleaved_over_uniform = out->find("arc-interleaved")->stats.median / arc->stats.median;
    return Status::success();
  }

  // The wall clock of a whole record + submit + wait of the arc kernel.
  Status overhead(const Plan& plan, OverheadResult* out) {
    out->vertices = plan.vertexCount();
    std::unique_ptr<vk::GpuPlan> gpu;
    if (Status s = e_->upload(plan, &gpu); !s) return s;
    if (Status s = c_->finishUpload(*e_, gpu.get()); !s) return s;
    if (Status s = output_.create(VkDeviceSize(plan.vertexCount()) * kOutputBytes); !s) return s;
    for (int k = 0; k < o_.warmup + o_.frames; ++k) {
      const float t = frameT(k);
      const auto t0 = std::chrono::steady_clock::now();
      Status s = c_->submitAndWait([&](VkCommandBuffer cmd) {
        e_->cmdEvaluate(cmd, *gpu, t, Evaluation::Uniform, output_.buffer(), 0, vk::Kernel::Arc);
      });
      const double ms = msSince(t0);
      if (!s) return s;
      if (k >= o_.warmup) out->samples_ms.push_back(ms);
    }
    out->stats = summarize(out->samples_ms);
    gpu.reset();
    output_.release();
    return Status::success();
  }

  // Whether the device gives the output device-local memory.
  bool outputDeviceLocal() {
    if (Status s = output_.create(16); !s) return false;
    const bool local = output_.deviceLocal();
    output_.release();
    return local;
  }

 private:
  const BenchOptions& o_;
  vk::Context* c_;
  const vk::Evaluator* e_;
  TimestampTimer* timer_;
  OutputBuffer output_;
};

// A 1,000-vertex capsule's plan, sliced for the sizes below 1,000.
Status smallPlan(Plan* plan) {
  MeshPair pair;
  if (Status s = capsulePair(1000, &pair); !s) return s;
  return buildPlan(pair, PlanOptions{}, plan);
}

// One size of o.sizes: a capsule of n vertices, or a slice below 1,000.
Status runSize(Bench* bench, size_t n, MeshResult* r) {
  if (n < 1000) {
    // Too small for a capsule within 1 %: the first n vertices of a 1,000-vertex plan.
    Plan plan;
    if (Status s = smallPlan(&plan); !s) return s;
    r->mesh = "capsule-slice";
    r->requested = n;
    r->vertices = n;
    r->plane = plan.report.chosenTrial().plane.name;
    return bench->runPlan(slicePlan(plan, n), r);
  }
  MeshPair pair;
  if (Status s = capsulePair(n, &pair); !s) return s;
  return bench->runMesh("capsule", n, std::move(pair), r);
}

// The ICT face rig, neutral → jawOpen.
Status runFace(Bench* bench, const std::string& face_dir, MeshResult* r) {
  Mesh from, to;
  MeshPair pair;
  const std::string a = face_dir + "/generic_neutral_mesh.obj", b = face_dir + "/jawOpen.obj";
  if (Status s = readMesh(a, &from); !s) return s;
  if (Status s = readMesh(b, &to); !s) return s;
  if (Status s = validatePair(from, to, &pair); !s) return Status::failure(a + ", " + b + ": " + s.message);
  return bench->runMesh("face", pair.vertexCount(), std::move(pair), r);
}

}  // namespace

Status runPlanBench(const BenchOptions& o, vk::Context* c, const vk::Evaluator& e, TimestampTimer* timer,
                    const std::string& face_dir, PlanBench* out) {
  Bench bench(o, c, &e, timer);
  DeviceReport& d = out->device;
  d.properties = c->properties();
  d.name = c->deviceName();
  d.driver = c->driverInfo();
  d.cpu = d.properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
  d.output_local = bench.outputDeviceLocal();
  d.period_ns = timer->periodNs();
  d.valid_bits = timer->validBits();
  out->face_dir = face_dir;

  // The per-frame overhead, on slices of a small capsule's plan.
  Plan plan;
  if (Status s = smallPlan(&plan); !s) return s;
  for (size_t n : {size_t(1), size_t(1000)}) {
    OverheadResult r;
    if (Status s = bench.overhead(slicePlan(plan, n), &r); !s) return s;
    out->overheads.push_back(std::move(r));
  }
  for (size_t n : o.sizes) {
    MeshResult r;
    if (Status s = runSize(&bench, n, &r); !s) return s;
    out->meshes.push_back(std::move(r));
  }
  if (!face_dir.empty()) {
    MeshResult r;
    if (Status s = runFace(&bench, face_dir, &r); !s) return s;
    out->meshes.push_back(std::move(r));
  }
  out->targets = checkTargets(out->meshes);
  return runInstanceBench(o, c, e, timer, &out->instances);
}

Targets checkTargets(const std::vector<MeshResult>& results) {
  Targets t;
  for (const MeshResult& r : results) {
    if (r.vertices < kTargetVertices) continue;
    t.any = true;
    t.worst_arc_vs_lerp = std::max(t.worst_arc_vs_lerp, r.arc_over_lerp);
    t.worst_arc_vs_copy = std::min(t.worst_arc_vs_copy, r.arc_over_copy_gbs);
    t.arc_vs_lerp = t.arc_vs_lerp && r.arc_over_lerp <= kArcOverLerpMax;
    t.arc_vs_copy = t.arc_vs_copy && r.arc_over_copy_gbs >= kArcOverCopyMin;
    t.worst_keyed_vs_uniform = std::max(t.worst_keyed_vs_uniform, r.keyed_over_uniform);
    t.keyed_vs_uniform = t.keyed_vs_uniform && r.keyed_over_uniform <= kKeyedOverUniformMax;
    t.worst_interleaved_vs_vec4 = std::max(t.worst_interleaved_vs_vec4, r.interleaved_over_uniform);
    t.interleaved_vs_vec4 = t.interleaved_vs_vec4 && r.interleaved_over_uniform <= kInterleavedOverVec4Max;
  }
  return t;
}

}  // namespace morph::tools::bench
