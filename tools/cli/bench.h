// tools/cli/bench.h — what the files of `morph bench` share: the options, the
// results, and the functions of each step.
//
//   bench.cpp         the command line and the order of the steps
//   bench_timing.cpp  one frame timed on the device (timestamps, output buffer)
//                     and the statistics of the samples
//   bench_inputs.cpp  the meshes and rigs timed
//   bench_plans.cpp   the plan kernels' runs (arc, lerp, copy, CPU; overhead)
//   bench_instances.cpp  the instance kernel's runs (a crowd in one call)
//   bench_rig.cpp     the rig kernels' runs (`morph bench --rig`)
//   bench_report.cpp  the table on stdout, the JSON and the CSV
//
// What is timed and how is told at the top of bench.cpp.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "morph/plan.h"
#include "morph/plan_layout.h"
#include "morph/rig.h"
#include "morph/status.h"
#include "morph/vk/context.h"
#include "morph/vk/embed.h"

namespace morph::tools::bench {

constexpr uint32_t kRecordBytes = uint32_t(sizeof(gpu::MorphArcRecord));
constexpr uint32_t kAxisBytes = uint32_t(sizeof(uint32_t));
static_assert(kRecordBytes + kAxisBytes == vk::GpuPlan::kArcBytesPerVertex,
              "the arc kernel reads one record and one axis word per vertex");
constexpr uint32_t kOutputBytes = 16;  // vec4 positions

/// The size targets are judged at, and the targets (benchmarks, not tests).
constexpr size_t kTargetVertices = 1000000;
constexpr double kArcOverLerpMax = 1.25;
constexpr double kArcOverCopyMin = 0.85;
constexpr double kKeyedOverUniformMax = 1.1;  // issue 12: the keyed kernel's time
constexpr double kInterleavedOverVec4Max = 1.1;   // issue 15: interleaved output against vec4
constexpr double kInstancesOverSeparateMax = 0.5; // issue 15: one instance call against N calls (lavapipe)
constexpr double kInstancesOverSingleMax = 1.3;   // issue 15: against one N·V-vertex dispatch (a GPU)
/// The vertex layout of the interleaved kernels: float3 position at byte 0
/// of 32 (a normal and a UV after it, left alone).
constexpr uint32_t kInterleavedStride = 32;

/// The targets of the generated rig.
constexpr size_t kRigTargets = 55;

/// The options of `morph bench` (defaults are the command line's).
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
  size_t instances = 1000;       // --instances: characters of the instance kernel's crowd
  std::vector<size_t> instance_vertices{1000};  // --instance-vertices: each one's vertices
};

// ---------------------------------------------------------------- results

struct Stats {
  double min = 0, median = 0, p95 = 0, max = 0, mean = 0;  // ms
};

struct KernelResult {
  std::string kernel;  // arc-uniform, arc-paper, arc-keyed, lerp, copy, cpu-uniform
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
  double arc_over_lerp = 0;      // time of arc-uniform / time of lerp
  double arc_over_copy_gbs = 0;  // GB/s of arc-uniform / GB/s of copy
  double keyed_over_uniform = 0; // time of arc-keyed / time of arc-uniform
  double interleaved_over_uniform = 0;  // time of arc-interleaved / time of arc-uniform (vec4)

  /// The kernel named `k`, or null.
  const KernelResult* find(const std::string& k) const;
};

struct OverheadResult {
  size_t vertices = 0;
  std::vector<double> samples_ms;
  Stats stats;
};

struct Targets {
  bool any = false;  // some size ≥ 1M was measured
  bool arc_vs_lerp = true, arc_vs_copy = true, keyed_vs_uniform = true, interleaved_vs_vec4 = true;
  double worst_arc_vs_lerp = 0, worst_arc_vs_copy = 1e300, worst_keyed_vs_uniform = 0, worst_interleaved_vs_vec4 = 0;
};

/// A crowd of `instances` characters of one plan of `vertices` vertices, each
/// at its own t, into one interleaved vertex buffer, timed three ways
/// (bench_instances.cpp).
struct InstanceResult {
  size_t instances = 0, requested = 0, vertices = 0;  // vertices per instance
  KernelResult instanced;  // cmdUpdateInstances + one cmdEvaluateInstances
  KernelResult separate;   // one cmdEvaluate (layout overload) per instance, its barriers each
  KernelResult single;     // one cmdEvaluate of a plan of instances · vertices vertices
  double over_separate = 0, over_single = 0;  // time of instanced / time of separate, of single
  std::string skipped;     // why this size was not run, or ""
};

/// The device as the plan report describes it.
struct DeviceReport {
  std::string name, driver;
  VkPhysicalDeviceProperties properties{};
  bool cpu = false;  // a CPU implementation (lavapipe): its "GPU" time is CPU time
  double period_ns = 0;
  uint32_t valid_bits = 0;
  bool output_local = false;
};

/// Everything `morph bench` (without --rig) reports.
struct PlanBench {
  DeviceReport device;
  std::vector<MeshResult> meshes;
  std::vector<OverheadResult> overheads;
  std::vector<InstanceResult> instances;
  std::string face_dir;  // empty: no face rig
  Targets targets;
};

/// One rig with one weight pattern, as `morph bench --rig` reports it.
struct RigCase {
  std::string mesh, weights;  // weights: "all" or "8"
  size_t vertices = 0, targets = 0, entries = 0, active = 0;
  double build_ms = 0;
  KernelResult arc, linear, cpu;
  double arc_over_linear = 0;
};

// ---------------------------------------------------------------- bench_timing.cpp

/// Min, median (the mean of the middle two of an even count), nearest-rank
/// 95th percentile, max and mean of `ms`; all 0 for no sample.
Stats summarize(std::vector<double> ms);

/// r->stats from r->samples_ms, and the rates at the median: vertices per
/// second and (bytes_read + bytes_written) · vertices per second.
void finish(KernelResult* r, size_t vertices);

/// The t of frame k: inside (0, 1), where every method does its full work
/// (t ≤ 0 and t ≥ 1 are copies), and changing from frame to frame.
float frameT(int k);

/// Milliseconds of the steady clock since `t0`.
double msSince(std::chrono::steady_clock::time_point t0);

/// A storage (and vertex) buffer for the kernels' output, in device-local
/// memory where the device has a type the buffer can use, else any type (the
/// Context's host buffers would put a discrete GPU's writes across the bus).
/// Owns one buffer at a time; released by release() or the destructor.
class OutputBuffer {
 public:
  explicit OutputBuffer(vk::Context* c) : c_(c) {}
  ~OutputBuffer() { release(); }
  OutputBuffer(const OutputBuffer&) = delete;
  OutputBuffer& operator=(const OutputBuffer&) = delete;

  /// Releases the buffer held, then creates one of `size` bytes (at least
  /// 16). Fails with vk::createBuffer's message ("… for the output").
  Status create(VkDeviceSize size);
  /// Destroys the buffer held, if any.
  void release();
  VkBuffer buffer() const { return buffer_.buffer; }
  /// Whether the buffer held is in device-local memory.
  bool deviceLocal() const { return (buffer_.flags & VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT) != 0; }

 private:
  vk::Context* c_;
  vk::Buffer buffer_;
};

/// A pair of timestamp queries around whatever a frame records. One frame is
/// in flight at a time (each submission is waited for), so one pool serves.
class TimestampTimer {
 public:
  explicit TimestampTimer(vk::Context* c) : c_(c) {}
  ~TimestampTimer() { vk::destroyTimestampPool(c_->resources(), &pool_); }
  TimestampTimer(const TimestampTimer&) = delete;
  TimestampTimer& operator=(const TimestampTimer&) = delete;

  /// Reads the queue family's timestampValidBits and the device's
  /// timestampPeriod and creates the pool. Fails, naming the device, where
  /// either is 0 (the kernels cannot be timed) or the pool is refused.
  Status create();
  /// One frame: reset, timestamp, `record`, timestamp; submit, wait; *ms =
  /// the elapsed device time. Fails with the submission's or the read's
  /// message.
  Status time(const std::function<void(VkCommandBuffer)>& record, double* ms);

  uint32_t validBits() const { return valid_bits_; }
  double periodNs() const { return period_ns_; }

 private:
  vk::Context* c_;
  vk::TimestampPool pool_;
  uint32_t valid_bits_ = 0;
  double period_ns_ = 0;
};

// ---------------------------------------------------------------- bench_inputs.cpp

/// A closed capsule bent by 90°, with 2 + sides·profile vertices (profile =
/// 2·cap + rings − 2) as near `target` as a profile about twice as long as
/// the ring can make it (within 1 % for target ≥ 1,000).
Status capsulePair(size_t target, MeshPair* out);

/// The first `n` vertices of a plan: enough for the GPU (records, axes, targets).
Plan slicePlan(const Plan& plan, size_t n);

/// A keyed plan of 2 segments (Evaluation::Keyed) made of `plan`'s records
/// for the arc-keyed kernel: in each segment every vertex keeps its arc (θ,
/// e1, axis word; lines stay lines) with the timing f in place of h (1/2 in
/// segment 0, 1/4 in segment 1). The keyed kernel then reads and computes per
/// vertex what it does for a plan of buildKeyedPlan (one segment's 36 bytes,
/// the timing's division, the quarter angle), on the same mix of arcs and
/// lines as arc-uniform, without an ARAP solve per size (about 15 s and
/// 1.6 kB per vertex at 1M vertices).
Plan keyedBenchPlan(const Plan& plan);

/// The ICT face kit's folder under --data, else $MORPH_SHARED_DATA, else
/// ../shared/data, into *dir ("" without --data when it is not there, or with
/// --no-face). Returns 0, or 2 (after one line on stderr) when --data names a
/// folder without it.
int findFaceDir(const BenchOptions& o, std::string* dir);

/// The generated rig of `vertices` vertices and kRigTargets targets (see
/// "rigs" at the top of bench_rig.cpp).
Status generatedRig(size_t vertices, Rig* out);

/// The ICT face kit in `dir`: the neutral and every other .obj beside it, one
/// plan each with the default options.
Status faceRig(const std::string& dir, Rig* out);

/// Weights of frame f: target k's weight changes from frame to frame within
/// [0.05, 0.95]; with `active` < K, only targets (f + j·K/active) mod K for j <
/// active are non-zero.
std::vector<float> rigWeights(size_t k_count, size_t active, int f);

// ---------------------------------------------------------------- bench_plans.cpp

/// The plan kernels and the CPU reference on the overhead slices, every size
/// of o.sizes and the face rig at `face_dir` (if not empty), into *out (its
/// device filled from `c` and `timer`). Progress on stderr unless o.quiet.
Status runPlanBench(const BenchOptions& o, vk::Context* c, const vk::Evaluator& e, TimestampTimer* timer,
                    const std::string& face_dir, PlanBench* out);

/// Whether each target is met at the sizes of ≥ kTargetVertices vertices.
Targets checkTargets(const std::vector<MeshResult>& results);

// ---------------------------------------------------------------- bench_instances.cpp

/// The instance kernel against separate calls and one large dispatch, for
/// o.instances characters of each size of o.instance_vertices (see
/// InstanceResult), into *out. Progress on stderr unless o.quiet.
Status runInstanceBench(const BenchOptions& o, vk::Context* c, const vk::Evaluator& e, TimestampTimer* timer,
                        std::vector<InstanceResult>* out);

// ---------------------------------------------------------------- bench_rig.cpp

/// The rig kernels and the CPU reference on the face rig (the kit at
/// `face_dir`, else a generated rig of its size) and the generated rig of
/// o.rig_vertices, each with all and with 8 targets active, into *out.
Status runRigBench(const BenchOptions& o, vk::Context* c, const vk::Evaluator& evaluator, TimestampTimer* timer,
                   const std::string& face_dir, std::vector<RigCase>* out);

// ---------------------------------------------------------------- bench_report.cpp

/// The plan report on stdout: device, settings, one row per (mesh, kernel),
/// the ratios, the overhead and the targets.
void printPlans(const BenchOptions& o, const PlanBench& b);
/// Everything of the plan report, with every sample, to o.json (atomically).
Status writePlansJson(const BenchOptions& o, const PlanBench& b);
/// One row per (mesh, kernel), then the overhead rows, to o.csv (atomically).
Status writePlansCsv(const BenchOptions& o, const PlanBench& b);
/// The rig report on stdout.
void printRigs(const BenchOptions& o, const vk::Context& c, const std::vector<RigCase>& cases);
/// The rig report, with every sample, to o.json (atomically).
Status writeRigsJson(const BenchOptions& o, const vk::Context& c, const std::vector<RigCase>& cases);

}  // namespace morph::tools::bench
