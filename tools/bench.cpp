// tools/bench.cpp — `morph bench`: GPU kernel timings against each other and the CPU.
//
// For each mesh size, one run times, on the same device:
//   - the arc kernel (methods uniform and paper), the linear-lerp kernel and a
//     plain copy kernel, by a timestamp query pair around each cmdEvaluate
//     (ticks masked to the queue family's timestampValidBits, × timestampPeriod);
//     one record → submit → wait per frame; `warmup` frames discarded, then
//     `frames` measured;
//   - the CPU reference, morph::evaluate(…, Method::Uniform), by std::chrono
//     (one core);
// and, once, the fixed per-frame overhead: the wall clock of a whole
// record + submit + wait of the arc kernel at 1 and 1,000 vertices.
//
// Bytes moved per vertex per frame (the GB/s figures): arc 36 read (the
// 32-byte record + the 4-byte axis word, morph/plan_layout.h) + 16 written;
// lerp 32 + 16; copy 16 + 16; the CPU reference 36 + 12 (it writes vec3).
// GB/s = bytes · vertices / median time. On lavapipe the "GPU" time is CPU
// time: compare the kernels with each other in one run, never with a GPU.
//
// Meshes: closed capsules (morph::capsuleMesh) bent by 90° (morph::bent),
// sized to the requested vertex count within 1 %, plan by morph::buildPlan
// with the default options; plus the ICT face rig (neutral → jawOpen) when the
// shared data is found (--data, else $MORPH_SHARED_DATA, else ../shared/data).
//
// `morph bench --rig` times the rig kernels instead (see "rigs" below).
//
// The output buffer is device-local memory the bench allocates itself (the
// Context's host buffers would put a discrete GPU's writes across the bus).
#include <volk.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <sys/stat.h>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "morph/evaluate.h"
#include "morph/io.h"
#include "morph/plan.h"
#include "morph/plan_layout.h"
#include "morph/rig.h"
#include "morph/rig_io.h"
#include "morph/shapes.h"
#include "morph/vk/context.h"
#include "morph/vk/embed.h"
#include "morph/vk/rig.h"

namespace morph::tools {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr uint32_t kRecordBytes = uint32_t(sizeof(gpu::MorphArcRecord));
constexpr uint32_t kAxisBytes = uint32_t(sizeof(uint32_t));
static_assert(kRecordBytes + kAxisBytes == vk::GpuPlan::kArcBytesPerVertex,
              "the arc kernel reads one record and one axis word per vertex");
constexpr uint32_t kOutputBytes = 16;  // vec4 positions

struct BenchOptions {
  std::string device;
  std::vector<size_t> sizes{10000, 100000, 1000000, 4000000};
  int frames = 50;
  int warmup = 5;
  std::string json, csv, data;
  bool no_face = false;
  bool quiet = false;
  bool rig = false;              // --rig: the rig kernels instead (runRigBench)
  size_t rig_vertices = 500000;  // --rig-vertices: the generated rig's size
};

// ---------------------------------------------------------------- statistics

struct Stats {
  double min = 0, median = 0, p95 = 0, max = 0, mean = 0;  // ms
};

Stats summarize(std::vector<double> ms) {
  Stats s;
  if (ms.empty()) return s;
  std::sort(ms.begin(), ms.end());
  const size_t n = ms.size();
  s.min = ms.front();
  s.max = ms.back();
  s.median = n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
  // Nearest rank: the smallest sample with at least 95 % of them at or below it.
  const size_t rank = size_t(std::ceil(0.95 * double(n)));
  s.p95 = ms[std::min(n, std::max<size_t>(rank, 1)) - 1];
  double sum = 0;
  for (double v : ms) sum += v;
  s.mean = sum / double(n);
  return s;
}

struct KernelResult {
  std::string kernel;  // arc-uniform, arc-paper, lerp, copy, cpu-uniform
  std::string clock;   // gpu-timestamp or cpu-chrono
  uint32_t bytes_read = 0, bytes_written = 0;
  std::vector<double> samples_ms;
  Stats stats;
  double mvertices_per_s = 0, gb_per_s = 0;
};

struct MeshResult {
  std::string mesh;  // capsule or face
  size_t requested = 0, vertices = 0, triangles = 0;
  double preprocess_ms = 0;
  std::string plane;
  std::vector<KernelResult> kernels;
  double arc_over_lerp = 0;       // time of arc-uniform / time of lerp
  double arc_over_copy_gbs = 0;   // GB/s of arc-uniform / GB/s of copy

  const KernelResult* find(const std::string& k) const {
    for (const KernelResult& r : kernels)
      if (r.kernel == k) return &r;
    return nullptr;
  }
};

struct OverheadResult {
  size_t vertices = 0;
  std::vector<double> samples_ms;
  Stats stats;
};

void finish(KernelResult* r, size_t vertices) {
  r->stats = summarize(r->samples_ms);
  const double seconds = r->stats.median * 1e-3;
  if (seconds > 0) {
    r->mvertices_per_s = double(vertices) / seconds * 1e-6;
    r->gb_per_s = double(r->bytes_read + r->bytes_written) * double(vertices) / seconds * 1e-9;
  }
}

// The t of frame k: inside (0, 1), where every method does its full work
// (t ≤ 0 and t ≥ 1 are copies), and changing from frame to frame.
float frameT(int k) { return 0.05f + 0.9f * float(k % 19) / 18.0f; }

// ---------------------------------------------------------------- Vulkan helpers

// A device-local storage buffer for the kernels' output (any memory type if
// the device has no device-local one the buffer can use).
class OutputBuffer {
 public:
  explicit OutputBuffer(vk::Context* c) : c_(c) {}
  ~OutputBuffer() { release(); }
  OutputBuffer(const OutputBuffer&) = delete;
  OutputBuffer& operator=(const OutputBuffer&) = delete;

  Status create(VkDeviceSize size) {
    release();
    vk::BufferRequest request;
    request.size = size;
    request.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
    request.preferred = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
    request.what = "the output";
    return vk::createBuffer(c_->resources(), request, &buffer_);
  }
  void release() { vk::destroyBuffer(c_->resources(), &buffer_); }
  VkBuffer buffer() const { return buffer_.buffer; }
  bool deviceLocal() const { return (buffer_.flags & VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT) != 0; }

 private:
  vk::Context* c_;
  vk::Buffer buffer_;
};

// A pair of timestamp queries around whatever a frame records. One frame is
// in flight at a time (each submission is waited for), so one pool serves.
class TimestampTimer {
 public:
  explicit TimestampTimer(vk::Context* c) : c_(c) {}
  ~TimestampTimer() { vk::destroyTimestampPool(c_->resources(), &pool_); }
  TimestampTimer(const TimestampTimer&) = delete;
  TimestampTimer& operator=(const TimestampTimer&) = delete;

  Status create() {
    uint32_t n = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(c_->physicalDevice(), &n, nullptr);
    std::vector<VkQueueFamilyProperties> families(n);
    vkGetPhysicalDeviceQueueFamilyProperties(c_->physicalDevice(), &n, families.data());
    const uint32_t family = c_->queueFamily();
    valid_bits_ = family < n ? families[family].timestampValidBits : 0;
    period_ns_ = double(c_->properties().limits.timestampPeriod);
    if (valid_bits_ == 0)
      return Status::failure(c_->deviceName() + ": queue family " + std::to_string(family) +
                             " does not support timestamps (timestampValidBits = 0" +
                             (c_->properties().limits.timestampComputeAndGraphics ? "" : ", timestampComputeAndGraphics = false") +
                             "); cannot time the kernels");
    if (period_ns_ <= 0) return Status::failure(c_->deviceName() + ": timestampPeriod is 0; cannot time the kernels");
    return vk::createTimestampPool(c_->resources(), 2, valid_bits_, period_ns_, &pool_);
  }

  /// One frame: reset, timestamp, `record`, timestamp; submit, wait; the
  /// elapsed device time in ms.
  Status time(const std::function<void(VkCommandBuffer)>& record, double* ms) {
    const vk::ResourceDevice& d = c_->resources();
    Status s = c_->submitAndWait([&](VkCommandBuffer cmd) {
      vk::cmdResetTimestamps(d, cmd, pool_);
      vk::cmdWriteTimestamp(d, cmd, pool_, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0);
      record(cmd);
      vk::cmdWriteTimestamp(d, cmd, pool_, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, 1);
    });
    if (!s) return s;
    return vk::readTimestampMs(d, pool_, 0, ms);
  }

  uint32_t validBits() const { return valid_bits_; }
  double periodNs() const { return period_ns_; }

 private:
  vk::Context* c_;
  vk::TimestampPool pool_;
  uint32_t valid_bits_ = 0;
  double period_ns_ = 0;
};

// ---------------------------------------------------------------- meshes

// A closed capsule bent by 90°, with 2 + sides·profile vertices (profile =
// 2·cap + rings − 2) as near `target` as a profile about twice as long as
// the ring can make it (within 1 % for target ≥ 1,000).
Status capsulePair(size_t target, MeshPair* out) {
  const double ideal = std::sqrt(std::max(1.0, double(target) - 2.0) / 2.0);
  int best_sides = 3, best_profile = 2;
  double best_error = 1e300;
  for (int sides = std::max(3, int(ideal * 0.8)); sides <= std::max(4, int(ideal * 1.2) + 1); ++sides) {
    const long long profile = std::max<long long>(2, std::llround((double(target) - 2.0) / sides));
    const double error = std::fabs(2.0 + double(sides) * double(profile) - double(target));
    if (error < best_error) {
      best_error = error;
      best_sides = sides;
      best_profile = int(profile);
    }
  }
  const int cap = std::max(1, best_profile / 20);
  const int rings = best_profile - 2 * cap + 2;
  const Mesh from = capsuleMesh(best_sides, std::max(2, rings), cap, 0.3, 4.0);
  const Mesh to = bent(from, kPi / 2, 1.0, 4.0);
  return validatePair(from, to, out);
}

// The first `n` vertices of a plan: enough for the GPU (records, axes, targets).
Plan slicePlan(const Plan& plan, size_t n) {
  Plan p;
  n = std::min(n, plan.vertexCount());
  p.records.assign(plan.records.begin(), plan.records.begin() + n);
  p.axes.assign(plan.axes.begin(), plan.axes.begin() + n);
  p.targets.assign(plan.targets.begin(), plan.targets.begin() + n);
  return p;
}

bool isFile(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

// ---------------------------------------------------------------- the runs

class Bench {
 public:
  Bench(const BenchOptions& o, vk::Context* c, const vk::Evaluator* e)
      : o_(o), c_(c), e_(e), timer_(c), output_(c) {}

  Status init() { return timer_.create(); }
  const TimestampTimer& timer() const { return timer_; }

  void progress(const char* fmt, const std::string& a, size_t n) const {
    if (o_.quiet) return;
    std::fprintf(stderr, fmt, a.c_str(), n);
    std::fflush(stderr);
  }

  Status runMesh(const std::string& mesh, size_t requested, MeshPair pair, MeshResult* out) {
    out->mesh = mesh;
    out->requested = requested;
    out->vertices = pair.vertexCount();
    out->triangles = pair.triangles.size();
    progress("morph bench: %s, %zu vertices: preprocessing\n", mesh, out->vertices);
    Plan plan;
    const auto t0 = std::chrono::steady_clock::now();
    if (Status s = buildPlan(pair, PlanOptions{}, &plan); !s) return s;
    out->preprocess_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    out->plane = plan.chosenTrial().plane.name;
    pair = MeshPair{};  // the plan is all that is needed from here
    return runPlan(plan, out);
  }

  Status runPlan(const Plan& plan, MeshResult* out) {
    const size_t n = plan.vertexCount();
    progress("morph bench: %s, %zu vertices: timing\n", out->mesh, n);
    std::unique_ptr<vk::GpuPlan> gpu;
    if (Status s = e_->upload(plan, &gpu, /*baselines=*/true); !s) return s;
    if (Status s = output_.create(VkDeviceSize(n) * kOutputBytes); !s) return s;

    struct Spec {
      const char* name;
      vk::Kernel kernel;
      Method method;
      uint32_t read;
    };
    const Spec specs[] = {
        {"arc-uniform", vk::Kernel::Arc, Method::Uniform, kRecordBytes + kAxisBytes},
        {"arc-paper", vk::Kernel::Arc, Method::Paper, kRecordBytes + kAxisBytes},
        {"lerp", vk::Kernel::Lerp, Method::Linear, 2 * 16},
        {"copy", vk::Kernel::Copy, Method::Linear, 16},
    };
    // Frame by frame, every kernel once (one submit each), then the CPU
    // reference: a slow spell of a shared machine hits them all alike.
    const size_t gpu_kernels = sizeof specs / sizeof specs[0];
    std::vector<KernelResult> rs(gpu_kernels + 1);
    for (size_t i = 0; i < gpu_kernels; ++i) {
      rs[i].kernel = specs[i].name;
      rs[i].clock = "gpu-timestamp";
      rs[i].bytes_read = specs[i].read;
      rs[i].bytes_written = kOutputBytes;
    }
    KernelResult& cpu = rs[gpu_kernels];  // one core
    cpu.kernel = "cpu-uniform";
    cpu.clock = "cpu-chrono";
    cpu.bytes_read = kRecordBytes + kAxisBytes;
    cpu.bytes_written = 12;
    std::vector<glm::vec3> positions(n);
    for (int k = 0; k < o_.warmup + o_.frames; ++k) {
      const float t = frameT(k);
      for (size_t i = 0; i < gpu_kernels; ++i) {
        const Spec& spec = specs[i];
        double ms = 0;
        Status s = timer_.time(
            [&](VkCommandBuffer cmd) { e_->cmdEvaluate(cmd, *gpu, t, spec.method, output_.buffer(), 0, spec.kernel); },
            &ms);
        if (!s) return s;
        if (k >= o_.warmup) rs[i].samples_ms.push_back(ms);
      }
      const auto t0 = std::chrono::steady_clock::now();
      evaluate(plan, t, Method::Uniform, positions.data());
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      if (k >= o_.warmup) cpu.samples_ms.push_back(ms);
    }
    volatile float sink = positions.empty() ? 0.0f : positions[n / 2].x;
    (void)sink;
    gpu.reset();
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
    return Status::success();
  }

  // The wall clock of a whole record + submit + wait of the arc kernel.
  Status overhead(const Plan& plan, OverheadResult* out) {
    out->vertices = plan.vertexCount();
    std::unique_ptr<vk::GpuPlan> gpu;
    if (Status s = e_->upload(plan, &gpu); !s) return s;
    if (Status s = output_.create(VkDeviceSize(plan.vertexCount()) * kOutputBytes); !s) return s;
    for (int k = 0; k < o_.warmup + o_.frames; ++k) {
      const float t = frameT(k);
      const auto t0 = std::chrono::steady_clock::now();
      Status s = c_->submitAndWait([&](VkCommandBuffer cmd) {
        e_->cmdEvaluate(cmd, *gpu, t, Method::Uniform, output_.buffer(), 0, vk::Kernel::Arc);
      });
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      if (!s) return s;
      if (k >= o_.warmup) out->samples_ms.push_back(ms);
    }
    out->stats = summarize(out->samples_ms);
    gpu.reset();
    output_.release();
    return Status::success();
  }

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
  TimestampTimer timer_;
  OutputBuffer output_;
};

// ---------------------------------------------------------------- reports

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string apiVersion(uint32_t v) {
  return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
         std::to_string(VK_API_VERSION_PATCH(v));
}

void addStats(nlohmann::ordered_json* j, const Stats& s) {
  (*j)["min_ms"] = s.min;
  (*j)["median_ms"] = s.median;
  (*j)["p95_ms"] = s.p95;
  (*j)["max_ms"] = s.max;
  (*j)["mean_ms"] = s.mean;
}

struct Targets {
  bool any = false;  // some size ≥ 1M was measured
  bool arc_vs_lerp = true, arc_vs_copy = true;
  double worst_arc_vs_lerp = 0, worst_arc_vs_copy = 1e300;
};

constexpr size_t kTargetVertices = 1000000;
constexpr double kArcOverLerpMax = 1.25;
constexpr double kArcOverCopyMin = 0.85;

Targets checkTargets(const std::vector<MeshResult>& results) {
  Targets t;
  for (const MeshResult& r : results) {
    if (r.vertices < kTargetVertices) continue;
    t.any = true;
    t.worst_arc_vs_lerp = std::max(t.worst_arc_vs_lerp, r.arc_over_lerp);
    t.worst_arc_vs_copy = std::min(t.worst_arc_vs_copy, r.arc_over_copy_gbs);
    t.arc_vs_lerp = t.arc_vs_lerp && r.arc_over_lerp <= kArcOverLerpMax;
    t.arc_vs_copy = t.arc_vs_copy && r.arc_over_copy_gbs >= kArcOverCopyMin;
  }
  return t;
}

// ---------------------------------------------------------------- rigs (morph bench --rig)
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

struct RigCase {
  std::string mesh, weights;  // weights: "all" or "8"
  size_t vertices = 0, targets = 0, entries = 0, active = 0;
  double build_ms = 0;
  KernelResult arc, linear, cpu;
  double arc_over_linear = 0;
};

constexpr size_t kRigTargets = 55;

// The generated rig described above.
Status generatedRig(size_t vertices, Rig* out) {
  MeshPair pair;
  if (Status s = capsulePair(vertices, &pair); !s) return s;
  // capsulePair bends its capsule; twist it first so that every vertex moves.
  Mesh from{pair.from, pair.triangles};
  const Mesh to = bent(twisted(from, 1.0, 4.0), kPi / 2, 1.0, 4.0);
  if (Status s = validatePair(from, to, &pair); !s) return s;
  PlanOptions options;
  options.planes = candidatePlanes(3);
  Plan plan;
  if (Status s = buildPlan(pair, options, &plan); !s) return s;
  Rig rig;
  rig.neutral = pair.from;
  rig.triangles = pair.triangles;
  const size_t n = rig.neutral.size(), window = std::max<size_t>(1, n / 10);
  for (size_t k = 0; k < kRigTargets; ++k) {
    RigTarget t;
    t.name = "generated" + std::to_string(k);
    const size_t start = k * n / kRigTargets;
    for (size_t i = 0; i < n; ++i) {
      if ((i + n - start) % n >= window || plan.targets[i] == rig.neutral[i]) continue;
      t.vertices.push_back(uint32_t(i));
      t.records.push_back(plan.records[i]);
      t.axes.push_back(plan.axes[i]);
      t.targets.push_back(plan.targets[i]);
    }
    rig.targets.push_back(std::move(t));
  }
  *out = std::move(rig);
  return Status::success();
}

Status faceRig(const std::string& dir, Rig* out) {
  std::vector<std::string> paths;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
    if (entry.path().extension() == ".obj" && entry.path().filename() != "generic_neutral_mesh.obj")
      paths.push_back(entry.path().string());
  std::sort(paths.begin(), paths.end());
  Mesh neutral;
  std::vector<NamedMesh> targets;
  if (Status s = readRigMeshes(dir + "/generic_neutral_mesh.obj", paths, &neutral, &targets); !s) return s;
  return buildRig(neutral, targets, PlanOptions{}, Method::Uniform, out);
}

// Weights of frame f: target k's weight changes from frame to frame within
// [0.05, 0.95]; with `active` < K, only targets (f + j·K/active) mod K for j <
// active are non-zero.
std::vector<float> rigWeights(size_t k_count, size_t active, int f) {
  std::vector<float> w(k_count, 0.0f);
  for (size_t j = 0; j < active; ++j) {
    const size_t k = active >= k_count ? j : (size_t(f) + j * k_count / active) % k_count;
    w[k] = 0.05f + 0.9f * float((k + size_t(f)) % 19) / 18.0f;
  }
  return w;
}

Status timeRig(const BenchOptions& o, vk::Context* c, const vk::RigEvaluator& ev, TimestampTimer* timer,
               const Rig& rig, size_t active, RigCase* out) {
  const size_t n = rig.vertexCount();
  out->vertices = n;
  out->targets = rig.targets.size();
  out->entries = rig.entryCount();
  out->active = active;
  std::unique_ptr<vk::GpuRig> gpu;
  if (Status s = ev.upload(rig, &gpu); !s) return s;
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
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (f >= o.warmup) out->cpu.samples_ms.push_back(ms);
  }
  volatile float sink = positions.empty() ? 0.0f : positions[n / 2].x;
  (void)sink;
  for (KernelResult* r : {&out->arc, &out->linear, &out->cpu}) finish(r, n);
  if (out->linear.stats.median > 0) out->arc_over_linear = out->arc.stats.median / out->linear.stats.median;
  return Status::success();
}

int runRigBench(const BenchOptions& o, vk::Context* c, const vk::Evaluator& evaluator, const std::string& face_dir) {
  auto fail = [](const Status& s) {
    std::fprintf(stderr, "morph bench: %s\n", s.message.c_str());
    return 1;
  };
  std::unique_ptr<vk::RigEvaluator> ev;
  if (Status s = vk::RigEvaluator::create(evaluator, &ev); !s) return fail(s);
  TimestampTimer timer(c);
  if (Status s = timer.create(); !s) return fail(s);
  std::vector<RigCase> cases;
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
    if (Status s = src.vertices ? generatedRig(src.vertices, &rig) : faceRig(face_dir, &rig); !s) return fail(s);
    const double build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    for (size_t active : {rig.targets.size(), std::min<size_t>(8, rig.targets.size())}) {
      if (!o.quiet) std::fprintf(stderr, "morph bench --rig: %s, %zu active: timing\n", src.mesh.c_str(), active);
      RigCase rc;
      rc.mesh = src.mesh;
      rc.build_ms = build_ms;
      rc.weights = active == rig.targets.size() ? "all" : std::to_string(active);
      if (Status s = timeRig(o, c, *ev, &timer, rig, active, &rc); !s) return fail(s);
      cases.push_back(std::move(rc));
    }
  }
  if (!o.quiet) {
    std::printf("device: %s; driver: %s; %d frames after %d warm-up, one submit per frame\n", c->deviceName().c_str(),
                c->driverInfo().c_str(), o.frames, o.warmup);
    std::printf("\n%-20s %9s %7s %9s %7s %-16s %9s %9s %9s\n", "rig", "vertices", "targets", "entries", "active",
                "kernel", "min ms", "median ms", "p95 ms");
    for (const RigCase& rc : cases)
      for (const KernelResult* k : {&rc.arc, &rc.linear, &rc.cpu})
        std::printf("%-20s %9zu %7zu %9zu %7zu %-16s %9.3f %9.3f %9.3f\n", rc.mesh.c_str(), rc.vertices, rc.targets,
                    rc.entries, rc.active, k->kernel.c_str(), k->stats.min, k->stats.median, k->stats.p95);
    std::printf("\n");
    for (const RigCase& rc : cases)
      std::printf("%s, %zu vertices, %zu targets (%zu entries, built in %.0f ms), %zu active: arc / linear rig "
                  "kernel time %.2fx\n",
                  rc.mesh.c_str(), rc.vertices, rc.targets, rc.entries, rc.build_ms, rc.active, rc.arc_over_linear);
  }
  if (!o.json.empty()) {
    using J = nlohmann::ordered_json;
    J list = J::array();
    for (const RigCase& rc : cases) {
      J kernels = J::array();
      for (const KernelResult* k : {&rc.arc, &rc.linear, &rc.cpu}) {
        J kj = {{"kernel", k->kernel}, {"clock", k->clock}};
        addStats(&kj, k->stats);
        kj["samples_ms"] = k->samples_ms;
        kernels.push_back(std::move(kj));
      }
      list.push_back({{"rig", rc.mesh}, {"vertices", rc.vertices}, {"targets", rc.targets}, {"entries", rc.entries},
                      {"active_targets", rc.active}, {"build_ms", rc.build_ms}, {"kernels", std::move(kernels)},
                      {"arc_over_linear_time", rc.arc_over_linear}});
    }
    const J doc = {{"tool", "morph bench --rig"},
                   {"device", {{"name", c->deviceName()}, {"driver", c->driverInfo()}}},
                   {"settings", {{"frames", o.frames}, {"warmup", o.warmup}, {"submits_per_frame", 1}}},
                   {"bytes_read_per_active_entry",
                    {{"arc", vk::GpuRig::kArcBytesPerEntry}, {"linear", vk::GpuRig::kLinearBytesPerEntry}}},
                   {"bytes_per_vertex", {{"read", 16 + 8}, {"written", kOutputBytes}}},
                   {"rigs", std::move(list)}};
    if (Status s = writeFileAtomic(o.json, doc.dump(2) + "\n"); !s) return fail(s);
  }
  return 0;
}

int run(const BenchOptions& o) {
  if (o.frames < 1) {
    std::fprintf(stderr, "morph bench: --frames must be at least 1 (got %d)\n", o.frames);
    return 2;
  }
  if (o.warmup < 0) {
    std::fprintf(stderr, "morph bench: --warmup must not be negative (got %d)\n", o.warmup);
    return 2;
  }
  for (size_t n : o.sizes)
    if (n < 1 || n > 500000000) {
      std::fprintf(stderr, "morph bench: --sizes must be between 1 and 500000000 vertices (got %zu)\n", n);
      return 2;
    }

  vk::ContextOptions co;
  co.device = o.device;  // validation stays off: it would be timed too
  std::unique_ptr<vk::Context> context;
  if (Status s = vk::Context::create(co, &context); !s) {
    std::fprintf(stderr, "morph bench: no Vulkan device: %s\n", s.message.c_str());
    return 1;
  }
  std::unique_ptr<vk::Evaluator> evaluator;
  if (Status s = vk::Evaluator::create(context->embedInfo(), &evaluator); !s) {
    std::fprintf(stderr, "morph bench: %s\n", s.message.c_str());
    return 1;
  }
  Bench bench(o, context.get(), evaluator.get());
  if (Status s = bench.init(); !s) {
    std::fprintf(stderr, "morph bench: %s\n", s.message.c_str());
    return 1;
  }
  // The face rig, if the shared data is there.
  std::string face_dir;
  if (!o.no_face) {
    std::string root = o.data;
    if (root.empty()) {
      const char* env = std::getenv("MORPH_SHARED_DATA");
      root = env && *env ? env : "../shared/data";
    }
    const std::string dir = root + "/ict-facekit";
    if (isFile(dir + "/generic_neutral_mesh.obj") && isFile(dir + "/jawOpen.obj")) {
      face_dir = dir;
    } else if (!o.data.empty()) {
      std::fprintf(stderr, "morph bench: --data %s: no ict-facekit/generic_neutral_mesh.obj and jawOpen.obj there\n",
                   o.data.c_str());
      return 2;
    } else if (!o.quiet) {
      std::fprintf(stderr, "morph bench: no face rig at %s (set --data or MORPH_SHARED_DATA); skipping it\n", dir.c_str());
    }
  }

  if (o.rig) return runRigBench(o, context.get(), *evaluator, face_dir);
  const VkPhysicalDeviceProperties& props = context->properties();
  const std::string device_name = context->deviceName();
  const std::string driver = context->driverInfo();
  const bool cpu_device = props.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
  const bool output_local = bench.outputDeviceLocal();

  std::vector<MeshResult> results;
  std::vector<OverheadResult> overheads;
  auto fail = [&](const Status& s) {
    std::fprintf(stderr, "morph bench: %s\n", s.message.c_str());
    return 1;
  };

  // The per-frame overhead, on slices of a small capsule's plan.
  {
    MeshPair pair;
    if (Status s = capsulePair(1000, &pair); !s) return fail(s);
    Plan plan;
    if (Status s = buildPlan(pair, PlanOptions{}, &plan); !s) return fail(s);
    for (size_t n : {size_t(1), size_t(1000)}) {
      OverheadResult r;
      if (Status s = bench.overhead(slicePlan(plan, n), &r); !s) return fail(s);
      overheads.push_back(std::move(r));
    }
  }

  for (size_t n : o.sizes) {
    MeshResult r;
    if (n < 1000) {
      // Too small for a capsule within 1 %: the first n vertices of a 1,000-vertex plan.
      MeshPair pair;
      if (Status s = capsulePair(1000, &pair); !s) return fail(s);
      Plan plan;
      if (Status s = buildPlan(pair, PlanOptions{}, &plan); !s) return fail(s);
      r.mesh = "capsule-slice";
      r.requested = n;
      r.vertices = n;
      r.plane = plan.chosenTrial().plane.name;
      if (Status s = bench.runPlan(slicePlan(plan, n), &r); !s) return fail(s);
    } else {
      MeshPair pair;
      if (Status s = capsulePair(n, &pair); !s) return fail(s);
      if (Status s = bench.runMesh("capsule", n, std::move(pair), &r); !s) return fail(s);
    }
    results.push_back(std::move(r));
  }
  if (!face_dir.empty()) {
    Mesh from, to;
    MeshPair pair;
    const std::string a = face_dir + "/generic_neutral_mesh.obj", b = face_dir + "/jawOpen.obj";
    if (Status s = readMesh(a, &from); !s) return fail(s);
    if (Status s = readMesh(b, &to); !s) return fail(s);
    if (Status s = validatePair(from, to, &pair); !s) return fail(Status::failure(a + ", " + b + ": " + s.message));
    MeshResult r;
    if (Status s = bench.runMesh("face", pair.vertexCount(), std::move(pair), &r); !s) return fail(s);
    results.push_back(std::move(r));
  }
  const Targets targets = checkTargets(results);

  // ---- stdout
  if (!o.quiet) {
    std::printf("device: %s (%s); driver: %s; Vulkan %s\n", device_name.c_str(),
                cpu_device ? "a CPU implementation: its \"GPU\" time is CPU time, compare kernels only with each other"
                           : "GPU",
                driver.c_str(), apiVersion(props.apiVersion).c_str());
    std::printf("timestamps: period %.3g ns, %u valid bits; %d frames after %d warm-up, one submit per frame; output %s\n",
                bench.timer().periodNs(), bench.timer().validBits(), o.frames, o.warmup,
                output_local ? "device-local" : "not device-local");
    std::printf("bytes per vertex per frame: arc %u read (plan record %u + axis word %u) + %u written; "
                "lerp 32 + 16; copy 16 + 16; cpu 36 + 12\n",
                kRecordBytes + kAxisBytes, kRecordBytes, kAxisBytes, kOutputBytes);
    std::printf("\n%-13s %9s %-12s %9s %9s %9s %9s %9s %8s\n", "mesh", "vertices", "kernel", "min ms", "median ms",
                "p95 ms", "max ms", "Mvert/s", "GB/s");
    for (const MeshResult& r : results)
      for (const KernelResult& k : r.kernels)
        std::printf("%-13s %9zu %-12s %9.3f %9.3f %9.3f %9.3f %9.1f %8.2f\n", r.mesh.c_str(), r.vertices,
                    k.kernel.c_str(), k.stats.min, k.stats.median, k.stats.p95, k.stats.max, k.mvertices_per_s,
                    k.gb_per_s);
    std::printf("\n");
    for (const MeshResult& r : results)
      std::printf("%s %zu vertices (%zu triangles, plane %s, preprocess %.0f ms): arc-uniform / lerp time %.2fx%s; "
                  "arc GB/s / copy GB/s %.0f%%%s\n",
                  r.mesh.c_str(), r.vertices, r.triangles, r.plane.c_str(), r.preprocess_ms, r.arc_over_lerp,
                  r.vertices >= kTargetVertices ? (r.arc_over_lerp <= kArcOverLerpMax ? " (<= 1.25x: met)" : " (<= 1.25x: NOT met)") : "",
                  100.0 * r.arc_over_copy_gbs,
                  r.vertices >= kTargetVertices ? (r.arc_over_copy_gbs >= kArcOverCopyMin ? " (>= 85%: met)" : " (>= 85%: NOT met)") : "");
    for (const OverheadResult& r : overheads)
      std::printf("overhead: record + submit + wait of the arc kernel, %zu vertex(es), wall clock: min %.3f, median %.3f, "
                  "p95 %.3f, max %.3f ms\n",
                  r.vertices, r.stats.min, r.stats.median, r.stats.p95, r.stats.max);
    if (targets.any)
      std::printf("targets at >= 1M vertices (benchmarks, not tests): arc <= 1.25x lerp time: %s (worst %.2fx); "
                  "arc >= 85%% of copy GB/s: %s (worst %.0f%%)\n",
                  targets.arc_vs_lerp ? "met" : "NOT met", targets.worst_arc_vs_lerp,
                  targets.arc_vs_copy ? "met" : "NOT met", 100.0 * targets.worst_arc_vs_copy);
    else
      std::printf("targets: no size of >= 1M vertices was measured\n");
  }

  // ---- JSON
  if (!o.json.empty()) {
    using J = nlohmann::ordered_json;
    J meshes = J::array();
    for (const MeshResult& r : results) {
      J kernels = J::array();
      for (const KernelResult& k : r.kernels) {
        J kj = {{"kernel", k.kernel}, {"clock", k.clock}, {"bytes_read_per_vertex", k.bytes_read},
                {"bytes_written_per_vertex", k.bytes_written}};
        addStats(&kj, k.stats);
        kj["mvertices_per_s"] = k.mvertices_per_s;
        kj["gb_per_s"] = k.gb_per_s;
        kj["samples_ms"] = k.samples_ms;
        kernels.push_back(std::move(kj));
      }
      meshes.push_back({{"mesh", r.mesh},
                        {"requested_vertices", r.requested},
                        {"vertices", r.vertices},
                        {"triangles", r.triangles},
                        {"plane", r.plane},
                        {"preprocess_ms", r.preprocess_ms},
                        {"kernels", std::move(kernels)},
                        {"arc_uniform_over_lerp_time", r.arc_over_lerp},
                        {"arc_uniform_over_copy_gb_per_s", r.arc_over_copy_gbs}});
    }
    J over = J::array();
    for (const OverheadResult& r : overheads) {
      J oj = {{"what", "record + submit + wait of the arc kernel (uniform), wall clock"}, {"vertices", r.vertices}};
      addStats(&oj, r.stats);
      oj["samples_ms"] = r.samples_ms;
      over.push_back(std::move(oj));
    }
    J doc = {
        {"tool", "morph bench"},
        {"device",
         {{"name", device_name},
          {"driver", driver},
          {"api_version", apiVersion(props.apiVersion)},
          {"vendor_id", props.vendorID},
          {"device_id", props.deviceID},
          {"cpu_implementation", cpu_device},
          {"timestamp_period_ns", bench.timer().periodNs()},
          {"timestamp_valid_bits", bench.timer().validBits()},
          {"output_device_local", output_local}}},
        {"settings",
         {{"frames", o.frames},
          {"warmup", o.warmup},
          {"sizes", o.sizes},
          {"submits_per_frame", 1},
          {"t", "0.05 + 0.9 * (k mod 19) / 18 for frame k"},
          {"face_rig", face_dir.empty() ? J(nullptr) : J(face_dir)}}},
        {"bytes_per_vertex",
         {{"plan_record", kRecordBytes},
          {"axis_word", kAxisBytes},
          {"arc", {{"read", kRecordBytes + kAxisBytes}, {"written", kOutputBytes}}},
          {"lerp", {{"read", 32}, {"written", kOutputBytes}}},
          {"copy", {{"read", 16}, {"written", kOutputBytes}}},
          {"cpu", {{"read", kRecordBytes + kAxisBytes}, {"written", 12}}}}},
        {"meshes", std::move(meshes)},
        {"overhead", std::move(over)},
        {"targets",
         {{"min_vertices", kTargetVertices},
          {"measured", targets.any},
          {"arc_over_lerp_time_max", kArcOverLerpMax},
          {"arc_over_lerp_time_met", targets.any ? J(targets.arc_vs_lerp) : J(nullptr)},
          {"arc_over_copy_gb_per_s_min", kArcOverCopyMin},
          {"arc_over_copy_gb_per_s_met", targets.any ? J(targets.arc_vs_copy) : J(nullptr)}}},
    };
    if (Status s = writeFileAtomic(o.json, doc.dump(2) + "\n"); !s) return fail(s);
  }

  // ---- CSV: one row per (mesh, kernel), then the overhead rows.
  if (!o.csv.empty()) {
    std::string csv =
        "device,driver,mesh,vertices,triangles,kernel,clock,frames,warmup,bytes_read_per_vertex,"
        "bytes_written_per_vertex,min_ms,median_ms,p95_ms,max_ms,mean_ms,mvertices_per_s,gb_per_s\n";
    const std::string head = csvField(device_name) + "," + csvField(driver) + ",";
    const std::string runs = std::to_string(o.frames) + "," + std::to_string(o.warmup) + ",";
    auto stats = [](const Stats& s) {
      return fmt("%.6f", s.min) + "," + fmt("%.6f", s.median) + "," + fmt("%.6f", s.p95) + "," + fmt("%.6f", s.max) +
             "," + fmt("%.6f", s.mean);
    };
    for (const MeshResult& r : results)
      for (const KernelResult& k : r.kernels)
        csv += head + r.mesh + "," + std::to_string(r.vertices) + "," + std::to_string(r.triangles) + "," + k.kernel +
               "," + k.clock + "," + runs + std::to_string(k.bytes_read) + "," + std::to_string(k.bytes_written) + "," +
               stats(k.stats) + "," + fmt("%.3f", k.mvertices_per_s) + "," + fmt("%.3f", k.gb_per_s) + "\n";
    for (const OverheadResult& r : overheads)
      csv += head + "capsule-slice," + std::to_string(r.vertices) + ",,overhead-arc-uniform,wall-clock," + runs + ",," +
             stats(r.stats) + ",,\n";
    if (Status s = writeFileAtomic(o.csv, csv); !s) return fail(s);
  }
  return 0;
}

}  // namespace

void registerBench(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench",
      "time the arc kernel against the lerp and copy kernels and the CPU reference (GPU timestamps; "
      "on lavapipe the GPU time is CPU time)");
  cmd->add_option("--device", o->device,
                  "Vulkan device: 0-based index or name substring (default: $MORPH_DEVICE, else lavapipe, else 0)");
  cmd->add_option("--sizes", o->sizes, "vertex counts of the generated bent capsules")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--frames", o->frames, "measured frames per kernel and size")->capture_default_str();
  cmd->add_option("--warmup", o->warmup, "warm-up frames discarded before measuring")->capture_default_str();
  cmd->add_option("--json", o->json, "write everything (device, sizes, stats, per-frame samples) to this JSON file");
  cmd->add_option("--csv", o->csv, "write one row per (size, kernel) to this CSV file");
  cmd->add_option("--data", o->data,
                  "shared data folder holding ict-facekit/ (default: $MORPH_SHARED_DATA, else ../shared/data)");
  cmd->add_flag("--no-face", o->no_face, "skip the ICT face rig (neutral -> jawOpen)");
  cmd->add_flag("-q,--quiet", o->quiet, "print nothing on success (use with --json or --csv)");
  cmd->add_flag("--rig", o->rig,
                "time the rig kernels instead (morph/vk/rig.h): arc against linear rig, 55 targets at the face "
                "rig's size (the ICT face kit if found) and at --rig-vertices");
  cmd->add_option("--rig-vertices", o->rig_vertices, "with --rig: vertices of the generated rig")->capture_default_str();
  cmd->callback([o, exit_code] { *exit_code = run(*o); });
}

}  // namespace morph::tools
