// tools/cli/bench_instances.cpp — `morph bench`: the instance kernel. A crowd
// of o.instances characters of one capsule plan of V vertices (each size of
// o.instance_vertices), each at its own t, into one interleaved vertex buffer
// (stride kInterleavedStride, float3 positions), timed frame by frame by a
// timestamp pair around each of:
//   instance-call   cmdUpdateInstances (the frame's table, 32 bytes per
//                   character, by vkCmdUpdateBuffer) + one cmdEvaluateInstances;
//   separate-calls  one cmdEvaluate (layout overload) per character, each with
//                   its two barriers: what a host does without instances;
//   one-dispatch    one cmdEvaluate of a plan of instances · V vertices (the
//                   capsule's records tiled), at one t: the same work in one
//                   dispatch, the yardstick on a GPU.
// A size whose output exceeds one storage-buffer binding is skipped, with the
// reason in the report.
#include <cmath>
#include <cstdio>
#include <memory>

#include "bench.h"

namespace morph::tools::bench {
namespace {

// Character i's t in frame k: inside (0, 1), different for every character.
float characterT(int k, size_t i) {
  const double x = 0.37 * k + 0.6180339887 * double(i);
  return float(0.05 + 0.9 * (x - std::floor(x)));
}

// The capsule plan of about `v` vertices (slices below 1,000).
Status crowdPlan(size_t v, Plan* out) {
  MeshPair pair;
  if (Status s = capsulePair(std::max<size_t>(v, 1000), &pair); !s) return s;
  Plan plan;
  if (Status s = buildPlan(pair, PlanOptions{}, &plan); !s) return s;
  *out = v < 1000 ? slicePlan(plan, v) : std::move(plan);
  return Status::success();
}

// `plan` repeated `times` times (records, axes, targets).
Plan tiled(const Plan& plan, size_t times) {
  Plan t;
  for (size_t i = 0; i < times; ++i) {
    t.records.insert(t.records.end(), plan.records.begin(), plan.records.end());
    t.axes.insert(t.axes.end(), plan.axes.begin(), plan.axes.end());
    t.targets.insert(t.targets.end(), plan.targets.begin(), plan.targets.end());
  }
  return t;
}

KernelResult emptyResult(const char* name) {
  KernelResult r;
  r.kernel = name;
  r.clock = "gpu-timestamp";
  r.bytes_read = kRecordBytes + kAxisBytes;
  r.bytes_written = 12;
  return r;
}

// One size: the three timings of InstanceResult.
Status runCrowd(const BenchOptions& o, vk::Context* c, const vk::Evaluator& e, TimestampTimer* timer, size_t v,
                InstanceResult* r) {
  const size_t n = o.instances;
  Plan plan;
  if (Status s = crowdPlan(v, &plan); !s) return s;
  r->instances = n;
  r->requested = v;
  r->vertices = plan.vertexCount();
  r->instanced = emptyResult("instance-call");
  r->separate = emptyResult("separate-calls");
  r->single = emptyResult("one-dispatch");
  const size_t total = n * r->vertices;
  const VkDeviceSize bytes = VkDeviceSize(total) * kInterleavedStride;
  if (bytes > c->properties().limits.maxStorageBufferRange) {
    r->skipped = std::to_string(bytes) + " bytes of output exceed maxStorageBufferRange";
    return Status::success();
  }
  if (!o.quiet) std::fprintf(stderr, "morph bench: instances, %zu x %zu vertices: timing\n", n, r->vertices);
  std::unique_ptr<vk::GpuPlan> one, big;
  std::unique_ptr<vk::GpuPlanSet> set;
  if (Status s = e.upload(plan, &one); !s) return s;
  if (Status s = e.upload(tiled(plan, n), &big); !s) return s;
  if (Status s = e.upload({vk::PlanRef{&plan, Evaluation::Uniform}}, &set); !s) return s;
  if (Status s = c->finishUpload(e, one.get()); !s) return s;
  if (Status s = c->finishUpload(e, big.get()); !s) return s;
  if (Status s = c->submitAndWait([&](VkCommandBuffer cmd) { e.cmdUpload(cmd, *set); }); !s) return s;
  set->releaseStaging();
  OutputBuffer output(c), table(c);
  if (Status s = output.create(bytes); !s) return s;
  if (Status s = table.create(VkDeviceSize(n) * sizeof(gpu::MorphInstance)); !s) return s;
  vk::VertexBufferLayout layout;
  layout.buffer = output.buffer();
  layout.size = bytes;
  layout.stride = kInterleavedStride;
  layout.position_components = 3;
  std::vector<gpu::MorphInstance> instances(n);
  for (int k = 0; k < o.warmup + o.frames; ++k) {
    for (size_t i = 0; i < n; ++i)
      instances[i] = gpu::morphInstanceAt(0, uint32_t(i * r->vertices), characterT(k, i), 1);
    Status recorded;
    double ms[3] = {0, 0, 0};
    Status s = timer->time(
        [&](VkCommandBuffer cmd) {
          e.cmdUpdateInstances(cmd, table.buffer(), 0, instances.data(), uint32_t(n));
          recorded = e.cmdEvaluateInstances(cmd, *set, table.buffer(), 0, uint32_t(n), layout);
        },
        &ms[0]);
    if (s && recorded)
      s = timer->time(
          [&](VkCommandBuffer cmd) {
            for (size_t i = 0; i < n && recorded; ++i) {
              vk::VertexBufferLayout l = layout;
              l.offset = VkDeviceSize(i) * r->vertices * kInterleavedStride;
              l.size = bytes - l.offset;
              recorded = e.cmdEvaluate(cmd, *one, instances[i].t, Evaluation::Uniform, l);
            }
          },
          &ms[1]);
    if (s && recorded)
      s = timer->time(
          [&](VkCommandBuffer cmd) { recorded = e.cmdEvaluate(cmd, *big, frameT(k), Evaluation::Uniform, layout); },
          &ms[2]);
    if (!s || !recorded) return s ? recorded : s;
    if (k < o.warmup) continue;
    r->instanced.samples_ms.push_back(ms[0]);
    r->separate.samples_ms.push_back(ms[1]);
    r->single.samples_ms.push_back(ms[2]);
  }
  for (KernelResult* k : {&r->instanced, &r->separate, &r->single}) finish(k, total);
  if (r->separate.stats.median > 0) r->over_separate = r->instanced.stats.median / r->separate.stats.median;
  if (r->single.stats.median > 0) r->over_single = r->instanced.stats.median / r->single.stats.median;
  return Status::success();
}

}  // namespace

Status runInstanceBench(const BenchOptions& o, vk::Context* c, const vk::Evaluator& e, TimestampTimer* timer,
                        std::vector<InstanceResult>* out) {
  if (o.instances == 0) return Status::success();
  for (size_t v : o.instance_vertices) {
    InstanceResult r;
    if (Status s = runCrowd(o, c, e, timer, v, &r); !s) return s;
    out->push_back(std::move(r));
  }
  return Status::success();
}

}  // namespace morph::tools::bench
