// GPU evaluation against the CPU reference, on lavapipe (or MORPH_DEVICE),
// with the Khronos validation layer and synchronisation validation on: any
// validation message fails the test. Without a Vulkan device the tests skip,
// unless MORPH_REQUIRE_GPU is set (CI sets it), when they fail.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <random>

#include <glm/geometric.hpp>

#include "stages/circle.h"
#include "morph/evaluate.h"
#include "morph/shapes.h"
#include "morph/smooth_normals.h"
#include "morph/vk/context.h"
#include "morph/vk/embed.h"
#include "morph/vk/tolerance.h"
#include "support/gpu_support.h"

namespace morph {
namespace {

using test::kSentinel;

class Gpu : public test::ValidatedGpuTest {
 protected:
  // Evaluates on the GPU into a fresh buffer with `pad` sentinel vec4s before
  // and after the output; checks the sentinels and returns the positions.
  // max_groups and max_binding_bytes: EmbedCreateInfo's test caps (0: none).
  std::vector<glm::vec3> run(const Plan& plan, float t, Evaluation m, uint32_t max_groups = 0, uint32_t pad = 4,
                             uint64_t max_binding_bytes = 0) {
    std::unique_ptr<vk::Evaluator> local;
    const vk::Evaluator* ev = evaluator_.get();
    if (max_groups || max_binding_bytes) {
      vk::EmbedCreateInfo info = context_->embedInfo();
      info.max_workgroups_per_dispatch = max_groups;
      info.max_binding_bytes = max_binding_bytes;
      EXPECT_TRUE(vk::Evaluator::create(info, &local).ok());
      ev = local.get();
    }
    std::unique_ptr<vk::GpuPlan> gp;
    Status s = ev->upload(plan, &gp);
    EXPECT_TRUE(s.ok()) << s.message;
    test::SentinelOutput out(context_.get(), plan.vertexCount(), pad);
    s = context_->submitAndWait([&](VkCommandBuffer cmd) { ev->cmdEvaluate(cmd, *gp, t, m, out.buffer(), out.offset()); });
    EXPECT_TRUE(s.ok()) << s.message;
    return out.positions();
  }
};

// A plan of random arcs: positions of magnitude 10^-3 … 10^3, radii from
// 10^-4 to 10^2 of it, angles over (0, π) with many near 0 and near π, random
// axes, axial parts, and one in eight a straight line.
Plan randomPlan(size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), u01(0.0, 1.0);
  Plan plan;
  plan.records.resize(n);
  plan.axes.resize(n);
  plan.targets.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const double scale = std::pow(10.0, -3.0 + 6.0 * u01(rng));
    const glm::vec3 p(glm::dvec3(u(rng), u(rng), u(rng)) * scale);
    plan.targets[i] = test::randomArc(rng, p, scale, &plan.records[i], &plan.axes[i]);
  }
  return plan;
}

// Every vertex within vk::gpuTolerance of the CPU reference (for a keyed
// plan, that of the record of t's segment).
void expectWithinTolerance(const Plan& plan, const std::vector<glm::vec3>& got, float t, Evaluation m) {
  const std::vector<glm::vec3> want = evaluate(plan, t, m);
  ASSERT_EQ(got.size(), want.size());
  const size_t first = m == Evaluation::Keyed ? gpu::morphKeyedSegment(t, plan.segments) * got.size() : 0;
  double worst_ratio = 0.0;
  size_t failures = 0;
  for (size_t i = 0; i < got.size(); ++i) {
    const double err = glm::length(glm::dvec3(got[i]) - glm::dvec3(want[i]));
    const double bound = vk::gpuTolerance(plan.records[first + i], plan.targets[i], m, t);
    worst_ratio = std::max(worst_ratio, bound > 0 ? err / bound : (err > 0 ? 1e30 : 0.0));
    if (!(err <= bound) && failures++ < 5)
      ADD_FAILURE() << toString(m) << " t=" << t << " vertex " << i << ": error " << err << " > bound " << bound;
  }
  EXPECT_EQ(failures, 0u) << toString(m) << " t=" << t;
  ::testing::Test::RecordProperty(std::string(toString(m)) + "_worst_error_over_bound", std::to_string(worst_ratio));
}

TEST_F(Gpu, RandomRecordsMatchTheCpuReference) {
  const Plan plan = randomPlan(100000, 1234);
  for (Evaluation m : {Evaluation::Projection, Evaluation::Uniform, Evaluation::Linear}) {
    for (float t : {0.001f, 0.25f, 0.5f, 0.8f, 0.999f}) expectWithinTolerance(plan, run(plan, t, m), t, m);
  }
}

TEST_F(Gpu, EndpointsAreBitExact) {
  const Plan plan = randomPlan(5000, 99);
  for (Evaluation m : {Evaluation::Projection, Evaluation::Uniform, Evaluation::Linear}) {
    const std::vector<glm::vec3> a = run(plan, 0.0f, m), b = run(plan, 1.0f, m);
    for (size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(std::memcmp(&a[i], &plan.records[i].origin_angle, 12), 0) << toString(m) << " vertex " << i;
      ASSERT_EQ(std::memcmp(&b[i], &plan.targets[i], 12), 0) << toString(m) << " vertex " << i;
    }
  }
}

TEST_F(Gpu, TwoRunsGiveIdenticalOutput) {
  const Plan plan = randomPlan(20000, 5);
  const std::vector<glm::vec3> a = run(plan, 0.37f, Evaluation::Uniform), b = run(plan, 0.37f, Evaluation::Uniform);
  ASSERT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::vec3)), 0);
}

TEST_F(Gpu, EdgeVertexCounts) {
  for (size_t n : {size_t(0), size_t(1), size_t(63), size_t(64), size_t(65), size_t(1000)}) {
    const Plan plan = randomPlan(n, uint32_t(n) + 7);
    expectWithinTolerance(plan, run(plan, 0.6f, Evaluation::Uniform), 0.6f, Evaluation::Uniform);
  }
}

TEST_F(Gpu, LargeWorkSplitsIntoSeveralDispatches) {
  // With at most 2 workgroups per dispatch, 1000 vertices take 8 dispatches;
  // every vertex is still written once, and none past the end.
  const Plan plan = randomPlan(1000, 77);
  for (uint32_t groups : {1u, 2u, 15u}) {
    expectWithinTolerance(plan, run(plan, 0.3f, Evaluation::Projection, groups), 0.3f, Evaluation::Projection);
  }
}

TEST_F(Gpu, SmallBindingRangesGiveTheSameFrames) {
  // Bindings capped at 8 KiB (256 vertices of 32-byte records) split 3,001
  // vertices into 12 chunks, also with one workgroup per dispatch: the same
  // frame bit for bit as one binding.
  const Plan plan = randomPlan(3001, 78);
  for (Evaluation m : {Evaluation::Projection, Evaluation::Uniform, Evaluation::Linear}) {
    const std::vector<glm::vec3> one = run(plan, 0.3f, m);
    for (uint32_t groups : {0u, 1u}) {
      const std::vector<glm::vec3> chunked = run(plan, 0.3f, m, groups, 4, 8192);
      ASSERT_EQ(chunked.size(), one.size());
      EXPECT_EQ(std::memcmp(chunked.data(), one.data(), one.size() * sizeof(glm::vec3)), 0) << toString(m);
    }
  }
}

TEST_F(Gpu, BackToBackFramesInOneCommandBufferAreSynchronised) {
  // Two evaluations into the same output in one command buffer, as a renderer
  // records frame after frame: the barriers cmdEvaluate records must order
  // them, and the second one wins. (Synchronisation validation 1.3.239 does not
  // track shader accesses made through push descriptors — a known limitation
  // of the layer — so here it cannot report a missing barrier; removing the
  // barriers was tried and produced no message. The check is the result.)
  const Plan plan = randomPlan(3000, 3);
  std::unique_ptr<vk::GpuPlan> gp;
  ASSERT_TRUE(evaluator_->upload(plan, &gp).ok());
  vk::HostBuffer out;
  ASSERT_TRUE(context_->createHostBuffer(plan.vertexCount() * 16, &out).ok());
  ASSERT_TRUE(context_
                  ->submitAndWait([&](VkCommandBuffer cmd) {
                    evaluator_->cmdEvaluate(cmd, *gp, 0.2f, Evaluation::Uniform, out.buffer, 0);
                    evaluator_->cmdEvaluate(cmd, *gp, 0.7f, Evaluation::Uniform, out.buffer, 0);
                  })
                  .ok());
  const std::vector<glm::vec3> want = evaluate(plan, 0.7f, Evaluation::Uniform);
  const float* f = static_cast<const float*>(out.mapped);
  std::vector<glm::vec3> got(plan.vertexCount());
  for (size_t i = 0; i < got.size(); ++i) got[i] = glm::vec3(f[4 * i], f[4 * i + 1], f[4 * i + 2]);
  context_->destroyHostBuffer(&out);
  expectWithinTolerance(plan, got, 0.7f, Evaluation::Uniform);
}

TEST_F(Gpu, MoreThan65535WorkgroupsAndMoreThanOneBindingRange) {
  // 65536 · 64 + 1 vertices: one workgroup more than one dispatch may have
  // (maxComputeWorkGroupCount[0] is 65535 on lavapipe), and 32-byte records
  // just past 128 MiB, lavapipe's maxStorageBufferRange: both splits at once.
  // 100,000 distinct random records, tiled.
  const size_t n = size_t(65536) * 64 + 1;
  const Plan base = randomPlan(100000, 4242);
  Plan plan;
  plan.records.resize(n);
  plan.axes.resize(n);
  plan.targets.resize(n);
  for (size_t i = 0; i < n; ++i) {
    plan.records[i] = base.records[i % 100000];
    plan.axes[i] = base.axes[i % 100000];
    plan.targets[i] = base.targets[i % 100000];
  }
  expectWithinTolerance(plan, run(plan, 0.45f, Evaluation::Uniform), 0.45f, Evaluation::Uniform);
}

TEST_F(Gpu, NormalsPassMatchesTheCpuReference) {
  // Evaluate and normals in one command buffer, as a renderer would. The CPU
  // reference takes the GPU's own positions (read back), so the comparison is
  // of the normals pass alone. Bound per vertex, from the precision rules as in
  // tolerance.h: each cross product is a few correctly rounded operations on
  // edge vectors (≤ 3 ULP of |b − a|·|c − a| each), summed over the vertex's
  // faces, then normalised (sqrt, divide: ≤ 6 ULP): |Δn| ≤ 2^-17 · Σ|b − a||c − a|
  // / |Σ cross| + 2^-20.
  const Mesh rod = capsuleMesh(24, 40, 8, 0.3, 4.0);
  MeshPair pair;
  ASSERT_TRUE(validatePair(rod, bent(twisted(rod, 1.0, 4.0), kPi / 2, 1.0, 4.0), &pair).ok());
  Plan plan;
  ASSERT_TRUE(buildPlan(pair, PlanOptions{}, &plan).ok());
  const size_t n = plan.vertexCount();
  std::unique_ptr<vk::GpuPlan> gp;
  std::unique_ptr<vk::GpuTopology> topology;
  ASSERT_TRUE(evaluator_->upload(plan, &gp).ok());
  ASSERT_TRUE(evaluator_->uploadTopology(n, pair.triangles, &topology).ok());
  vk::HostBuffer positions, normals;
  ASSERT_TRUE(context_->createHostBuffer(n * 16, &positions).ok());
  ASSERT_TRUE(context_->createHostBuffer(n * 16 + 64, &normals).ok());
  uint32_t* sentinel = static_cast<uint32_t*>(normals.mapped) + n * 4;
  for (int i = 0; i < 16; ++i) sentinel[i] = kSentinel;
  ASSERT_TRUE(context_
                  ->submitAndWait([&](VkCommandBuffer cmd) {
                    evaluator_->cmdEvaluate(cmd, *gp, 0.5f, Evaluation::Uniform, positions.buffer, 0);
                    evaluator_->cmdNormals(cmd, *topology, positions.buffer, 0, normals.buffer, 0);
                  })
                  .ok());
  for (int i = 0; i < 16; ++i) EXPECT_EQ(sentinel[i], kSentinel);
  const float* pf = static_cast<const float*>(positions.mapped);
  const float* nf = static_cast<const float*>(normals.mapped);
  std::vector<glm::vec3> p(n), want(n);
  for (size_t i = 0; i < n; ++i) p[i] = glm::vec3(pf[4 * i], pf[4 * i + 1], pf[4 * i + 2]);
  const VertexFaces vf = buildVertexFaces(n, pair.triangles);
  smoothNormals(p.data(), pair.triangles, vf, want.data());
  size_t failures = 0;
  for (size_t v = 0; v < n; ++v) {
    double spread = 0.0;
    glm::dvec3 sum(0.0);
    for (uint32_t i = vf.offsets[v]; i < vf.offsets[v + 1]; ++i) {
      const Triangle& t = pair.triangles[vf.faces[i]];
      const glm::dvec3 a(p[t[0]]), b(p[t[1]]), c(p[t[2]]);
      spread += glm::length(b - a) * glm::length(c - a);
      sum += glm::cross(b - a, c - a);
    }
    const double bound = std::ldexp(spread / glm::length(sum), -17) + std::ldexp(1.0, -20);
    const glm::vec3 got(nf[4 * v], nf[4 * v + 1], nf[4 * v + 2]);
    EXPECT_EQ(nf[4 * v + 3], 0.0f);
    if (!(glm::length(glm::dvec3(got) - glm::dvec3(want[v])) <= bound) && failures++ < 5)
      ADD_FAILURE() << "vertex " << v << ": " << glm::length(glm::dvec3(got) - glm::dvec3(want[v])) << " > " << bound;
  }
  EXPECT_EQ(failures, 0u);
  context_->destroyHostBuffer(&positions);
  context_->destroyHostBuffer(&normals);
}

TEST_F(Gpu, RealPlanMatchesTheCpuReference) {
  const Mesh rod = capsuleMesh(24, 40, 8, 0.3, 4.0);
  MeshPair pair;
  ASSERT_TRUE(validatePair(rod, bent(twisted(rod, 1.0, 4.0), kPi / 2, 1.0, 4.0), &pair).ok());
  Plan plan;
  ASSERT_TRUE(buildPlan(pair, PlanOptions{}, &plan).ok());
  for (Evaluation m : {Evaluation::Projection, Evaluation::Uniform, Evaluation::Linear})
    for (float t : {0.1f, 0.5f, 0.9f}) expectWithinTolerance(plan, run(plan, t, m), t, m);
}

TEST_F(Gpu, KeyedSegmentsThroughSmallBindingsMatchTheCpuReference) {
  // A real keyed plan of 3 segments on 1,298 vertices (not a multiple of 64):
  // segment k starts at record 1298·k, 18·k entries past a 64-entry block
  // (k = 1, 2: skews 18 and 36). Bindings capped at 8 KiB (256 records: 192
  // vertices per chunk, a block kept free for the skew) make 7 chunks per
  // frame, and 1 or 2 workgroups per dispatch split each chunk further. At
  // times in every segment (its start, middle, the floats next to its ends)
  // every vertex is within the keyed bound of the CPU reference, the same
  // frame bit for bit as one binding, and the endpoints are P and P'.
  const Mesh rod = capsuleMesh(24, 40, 8, 0.3, 4.0);
  MeshPair pair;
  ASSERT_TRUE(validatePair(rod, bent(twisted(rod, 1.0, 4.0), kPi / 2, 1.0, 4.0), &pair).ok());
  PlanOptions options;
  options.centres = Centres::ArapKeys;
  options.segments = 3;
  Plan plan;
  ASSERT_TRUE(buildPlan(pair, options, &plan).ok());
  ASSERT_EQ(plan.segments, 3u);
  const size_t n = plan.vertexCount();
  ASSERT_EQ(n, 1298u);
  ASSERT_NE(n % 64, 0u);
  std::vector<float> ts;
  for (uint32_t k = 0; k < 3; ++k) {
    const float start = float(k / 3.0), end = float((k + 1) / 3.0);
    ts.push_back(k ? start : 0x1p-24f);
    ts.push_back(std::nextafter(start, 1.0f));
    ts.push_back(float((2 * k + 1) / 6.0));
    ts.push_back(std::nextafter(end, 0.0f));
  }
  for (float t : ts) {
    const uint32_t k = gpu::morphKeyedSegment(t, 3);
    const std::vector<glm::vec3> one = run(plan, t, Evaluation::Keyed);
    expectWithinTolerance(plan, one, t, Evaluation::Keyed);
    for (uint32_t groups : {0u, 1u, 2u}) {
      const std::vector<glm::vec3> chunked = run(plan, t, Evaluation::Keyed, groups, 4, 8192);
      ASSERT_EQ(chunked.size(), n);
      EXPECT_EQ(std::memcmp(chunked.data(), one.data(), n * sizeof(glm::vec3)), 0)
          << "t=" << t << " (segment " << k << "), " << groups << " workgroups per dispatch";
      expectWithinTolerance(plan, chunked, t, Evaluation::Keyed);
    }
  }
  for (float t : {0.0f, 1.0f}) {
    const std::vector<glm::vec3> got = run(plan, t, Evaluation::Keyed, 1, 4, 8192);
    for (size_t i = 0; i < n; ++i) {
      const void* want = t == 0.0f ? static_cast<const void*>(&plan.records[i].origin_angle)
                                   : static_cast<const void*>(&plan.targets[i]);
      ASSERT_EQ(std::memcmp(&got[i], want, 12), 0) << "t=" << t << " vertex " << i;
    }
  }
}

}  // namespace
}  // namespace morph
