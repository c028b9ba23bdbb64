// The rig kernels (morph/vk/rig.h) against the CPU reference (morph/rig.h),
// validated (test::ValidatedGpuTest). Tolerances: morph/vk/rig_tolerance.h.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>

#include <glm/geometric.hpp>

#include "morph/rig.h"
#include "morph/rig_io.h"
#include "morph/vk/context.h"
#include "morph/vk/rig.h"
#include "morph/vk/rig_tolerance.h"
#include "support/gpu_support.h"

namespace morph {
namespace {

constexpr uint32_t kPad = 4;                 // sentinel vec4s on each side of the output

// One keyed entry's `segments` records from `p` (segment-major into `t`,
// fixed up by keyedTarget): test::randomArc's arcs, three in ten turned past
// π (up to below 2π, as keyed arcs may), each with a timing f that is 1/2,
// an extreme of its domain [2^-20, 1 − 2^-20] or anything between; segment
// k + 1 starts where segment k ends. Returns the last segment's end, P'.
glm::vec3 randomKeyedEntry(std::mt19937& rng, glm::vec3 p, double scale, uint32_t segments, RigTarget* t) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (uint32_t k = 0; k < segments; ++k) {
    gpu::MorphArcRecord rec;
    uint32_t word = 0;
    test::randomArc(rng, p, scale, &rec, &word);
    if (rec.origin_angle.w > 0.0f && u01(rng) < 0.3)
      rec.origin_angle.w = std::min(float(kPi * (1.0 + u01(rng))), 6.28318501f);
    const double pick = u01(rng);
    rec.radius_axial.w = pick < 0.2 ? 0.5f : pick < 0.3 ? 0x1p-20f : pick < 0.4 ? 1.0f - 0x1p-20f
                                                                                 : float(0.001 + 0.998 * u01(rng));
    t->records.push_back(rec);
    t->axes.push_back(word);
    p = gpu::morphArcKeyed(rec, word, 1.0f);
  }
  return p;
}

// Reorders a keyed target's records from entry-major (as randomKeyedEntry
// appends them) to the segment-major order of RigTarget.
void segmentMajor(uint32_t segments, RigTarget* t) {
  const size_t m = t->vertices.size();
  std::vector<gpu::MorphArcRecord> records(t->records.size());
  std::vector<uint32_t> axes(t->axes.size());
  for (size_t e = 0; e < m; ++e)
    for (size_t k = 0; k < segments; ++k) {
      records[k * m + e] = t->records[e * segments + k];
      axes[k * m + e] = t->axes[e * segments + k];
    }
  t->records = std::move(records);
  t->axes = std::move(axes);
}

// A rig of random arcs: neutral positions of magnitude 10^-3 … 10^3, and per
// target a random subset of about `share` of the vertices, each with a random
// arc (test::randomArc), or with `segments` > 0 a keyed rig of that many
// random keyed segments per entry (randomKeyedEntry).
Rig randomRig(size_t n, size_t k_count, double share, uint32_t seed, uint32_t segments = 0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), u01(0.0, 1.0);
  Rig rig;
  rig.neutral.resize(n);
  std::vector<double> scale(n);
  for (size_t i = 0; i < n; ++i) {
    scale[i] = std::pow(10.0, -3.0 + 6.0 * u01(rng));
    rig.neutral[i] = glm::vec3(glm::dvec3(u(rng), u(rng), u(rng)) * scale[i]);
  }
  if (segments) {
    rig.method = Evaluation::Keyed;
    rig.segments = segments;
  }
  for (size_t k = 0; k < k_count; ++k) {
    RigTarget t;
    t.name = "t" + std::to_string(k);
    for (size_t i = 0; i < n; ++i) {
      if (u01(rng) >= share) continue;
      if (segments) {
        t.vertices.push_back(uint32_t(i));
        t.targets.push_back(randomKeyedEntry(rng, rig.neutral[i], scale[i], segments, &t));
        continue;
      }
      gpu::MorphArcRecord rec;
      uint32_t axis_word = 0;
      const glm::vec3 q = test::randomArc(rng, rig.neutral[i], scale[i], &rec, &axis_word);
      if (q == rig.neutral[i]) continue;  // the rig keeps only moved vertices
      t.vertices.push_back(uint32_t(i));
      t.records.push_back(rec);
      t.axes.push_back(axis_word);
      t.targets.push_back(q);
    }
    if (segments) segmentMajor(segments, &t);
    rig.targets.push_back(std::move(t));
  }
  return rig;
}

class GpuRigTest : public test::ValidatedGpuTest {
 protected:
  void SetUp() override {
    ValidatedGpuTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    ASSERT_TRUE(vk::RigEvaluator::create(*evaluator_, &rig_evaluator_).ok());
  }

  // Evaluates one frame on the GPU into a fresh buffer with sentinels before
  // and after the output; checks them and w = 1 everywhere.
  std::vector<glm::vec3> run(const Rig& rig, const std::vector<float>& weights, vk::RigKernel kernel,
                             const vk::RigEvaluator* ev = nullptr) {
    if (!ev) ev = rig_evaluator_.get();
    std::unique_ptr<vk::GpuRig> gr;
    Status s = ev->upload(rig, &gr);
    EXPECT_TRUE(s.ok()) << s.message;
    if (!s) return {};
    test::SentinelOutput out(context_.get(), rig.vertexCount(), kPad);
    s = context_->submitAndWait(
        [&](VkCommandBuffer cmd) { ev->cmdEvaluate(cmd, *gr, weights.data(), out.buffer(), out.offset(), kernel); });
    EXPECT_TRUE(s.ok()) << s.message;
    return out.positions();
  }

  // An Evaluator and RigEvaluator of their own on the context's device, with
  // bindings capped at `binding_bytes` and at most `groups` workgroups per
  // dispatch (0: no cap).
  void cappedEvaluators(uint64_t binding_bytes, uint32_t groups, std::unique_ptr<vk::Evaluator>* ev,
                        std::unique_ptr<vk::RigEvaluator>* rev) {
    vk::EmbedCreateInfo info = context_->embedInfo();
    info.max_binding_bytes = binding_bytes;
    info.max_workgroups_per_dispatch = groups;
    ASSERT_TRUE(vk::Evaluator::create(info, ev).ok());
    ASSERT_TRUE(vk::RigEvaluator::create(**ev, rev).ok());
  }

  std::unique_ptr<vk::RigEvaluator> rig_evaluator_;
};

std::vector<glm::vec3> cpuFrame(const Rig& rig, const std::vector<float>& w, vk::RigKernel kernel) {
  std::vector<glm::vec3> out(rig.vertexCount());
  if (kernel == vk::RigKernel::Arc)
    evaluateRig(rig, w.data(), out.data());
  else
    evaluateRigLinear(rig, w.data(), out.data());
  return out;
}

void expectWithinTolerance(const Rig& rig, const std::vector<float>& w, vk::RigKernel kernel,
                           const std::vector<glm::vec3>& got) {
  const std::vector<glm::vec3> want = cpuFrame(rig, w, kernel);
  ASSERT_EQ(got.size(), want.size());
  const RigCsr csr = rigVertexMajor(rig);
  size_t failures = 0;
  for (uint32_t v = 0; v < got.size(); ++v) {
    const double err = glm::length(glm::dvec3(got[v]) - glm::dvec3(want[v]));
    const double bound = vk::gpuRigTolerance(csr, rig.neutral[v], v, w.data(), rig.method, kernel);
    if (!(err <= bound) && failures++ < 5)
      ADD_FAILURE() << toString(rig.method) << (kernel == vk::RigKernel::Arc ? " arc" : " linear") << " vertex "
                    << v << ": error " << err << " > bound " << bound;
  }
  EXPECT_EQ(failures, 0u);
}

// Weight vectors: random in (0, 1), a third of them 0, some exactly 1, some
// negative or above 1.
std::vector<float> randomWeights(size_t k, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<float> w(k);
  for (float& x : w) {
    const float pick = u(rng);
    x = pick < 0.33f ? 0.0f : pick < 0.4f ? 1.0f : pick < 0.45f ? -0.5f : pick < 0.5f ? 1.5f : u(rng);
  }
  return w;
}

TEST_F(GpuRigTest, RandomRigMatchesTheCpuReference) {
  Rig rig = randomRig(20000, 24, 0.3, 11);
  for (Evaluation m : {Evaluation::Projection, Evaluation::Uniform, Evaluation::Linear}) {
    rig.method = m;
    for (uint32_t seed : {1u, 2u, 3u}) {
      const std::vector<float> w = randomWeights(rig.targets.size(), seed);
      for (vk::RigKernel kernel : {vk::RigKernel::Arc, vk::RigKernel::Linear})
        expectWithinTolerance(rig, w, kernel, run(rig, w, kernel));
    }
  }
}

TEST_F(GpuRigTest, NeutralAndSingleTargetsAreBitExact) {
  const Rig rig = randomRig(3000, 6, 0.5, 5);
  const size_t k = rig.targets.size();
  const std::vector<float> zero(k, 0.0f);
  for (vk::RigKernel kernel : {vk::RigKernel::Arc, vk::RigKernel::Linear}) {
    const std::vector<glm::vec3> got = run(rig, zero, kernel);
    ASSERT_EQ(std::memcmp(got.data(), rig.neutral.data(), got.size() * sizeof(glm::vec3)), 0);
  }
  for (size_t t = 0; t < k; ++t) {
    // One target alone: its arc at w on its vertices, the neutral elsewhere;
    // at w = 1 its positions exactly.
    for (float w : {0.4f, 1.0f}) {
      std::vector<float> weights(k, 0.0f);
      weights[t] = w;
      const std::vector<glm::vec3> got = run(rig, weights, vk::RigKernel::Arc);
      const std::vector<glm::vec3> want = evaluateRig(rig, weights);
      expectWithinTolerance(rig, weights, vk::RigKernel::Arc, got);
      if (w == 1.0f) {
        ASSERT_EQ(std::memcmp(got.data(), want.data(), got.size() * sizeof(glm::vec3)), 0) << "target " << t;
        for (size_t e = 0; e < rig.targets[t].vertices.size(); ++e)
          ASSERT_EQ(std::memcmp(&got[rig.targets[t].vertices[e]], &rig.targets[t].targets[e], 12), 0);
      }
    }
  }
}

TEST_F(GpuRigTest, TwoRunsGiveIdenticalOutput) {
  const Rig rig = randomRig(10000, 10, 0.4, 8);
  const std::vector<float> w = randomWeights(rig.targets.size(), 9);
  const std::vector<glm::vec3> a = run(rig, w, vk::RigKernel::Arc), b = run(rig, w, vk::RigKernel::Arc);
  ASSERT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::vec3)), 0);
}

TEST_F(GpuRigTest, EdgeVertexCountsAndSplitDispatches) {
  for (size_t n : {size_t(1), size_t(63), size_t(64), size_t(65), size_t(1000)}) {
    const Rig rig = randomRig(n, 3, 0.6, uint32_t(n));
    const std::vector<float> w = {0.3f, 0.9f, 0.5f};
    expectWithinTolerance(rig, w, vk::RigKernel::Arc, run(rig, w, vk::RigKernel::Arc));
  }
  // At most 1, 2 or 15 workgroups per dispatch: 1000 vertices take several.
  const Rig rig = randomRig(1000, 4, 0.5, 77);
  const std::vector<float> w = {0.3f, 0.0f, 0.7f, 1.0f};
  for (uint32_t groups : {1u, 2u, 15u}) {
    std::unique_ptr<vk::Evaluator> ev;
    std::unique_ptr<vk::RigEvaluator> rev;
    ASSERT_NO_FATAL_FAILURE(cappedEvaluators(0, groups, &ev, &rev));
    for (vk::RigKernel kernel : {vk::RigKernel::Arc, vk::RigKernel::Linear})
      expectWithinTolerance(rig, w, kernel, run(rig, w, kernel, rev.get()));
  }
  // A rig without vertices records nothing; one without targets is the neutral mesh.
  Rig empty;
  EXPECT_TRUE(run(empty, {}, vk::RigKernel::Arc).empty());
  Rig bare = randomRig(100, 0, 0.0, 1);
  const std::vector<glm::vec3> got = run(bare, {}, vk::RigKernel::Arc);
  ASSERT_EQ(std::memcmp(got.data(), bare.neutral.data(), got.size() * sizeof(glm::vec3)), 0);
}

TEST_F(GpuRigTest, BackToBackFramesInOneCommandBufferTakeTheirOwnWeights) {
  // Two frames of one rig into two outputs in one command buffer, the weights
  // changing in between (vkCmdUpdateBuffer and its barriers): each output has
  // its own frame's weights.
  const Rig rig = randomRig(4000, 8, 0.4, 21);
  const std::vector<float> w1 = randomWeights(8, 22), w2 = randomWeights(8, 23);
  ASSERT_NE(w1, w2);
  std::unique_ptr<vk::GpuRig> gr;
  ASSERT_TRUE(rig_evaluator_->upload(rig, &gr).ok());
  vk::HostBuffer a, b;
  ASSERT_TRUE(context_->createHostBuffer(rig.vertexCount() * 16, &a).ok());
  ASSERT_TRUE(context_->createHostBuffer(rig.vertexCount() * 16, &b).ok());
  ASSERT_TRUE(context_
                  ->submitAndWait([&](VkCommandBuffer cmd) {
                    rig_evaluator_->cmdEvaluate(cmd, *gr, w1.data(), a.buffer, 0);
                    rig_evaluator_->cmdEvaluate(cmd, *gr, w2.data(), b.buffer, 0);
                    rig_evaluator_->cmdEvaluate(cmd, *gr, w1.data(), b.buffer, 0, vk::RigKernel::Linear);
                    rig_evaluator_->cmdEvaluate(cmd, *gr, w2.data(), b.buffer, 0);
                  })
                  .ok());
  for (auto [buffer, w] : {std::pair{&a, &w1}, std::pair{&b, &w2}}) {
    const float* f = static_cast<const float*>(buffer->mapped);
    std::vector<glm::vec3> got(rig.vertexCount());
    for (size_t i = 0; i < got.size(); ++i) got[i] = glm::vec3(f[4 * i], f[4 * i + 1], f[4 * i + 2]);
    expectWithinTolerance(rig, *w, vk::RigKernel::Arc, got);
  }
  context_->destroyHostBuffer(&a);
  context_->destroyHostBuffer(&b);
}

TEST_F(GpuRigTest, TooManyTargetsIsAClearError) {
  Rig rig;
  rig.neutral.assign(4, glm::vec3(1.0f));
  rig.targets.resize(vk::GpuRig::kMaxTargets + 1);
  std::unique_ptr<vk::GpuRig> gr;
  const Status s = rig_evaluator_->upload(rig, &gr);
  EXPECT_NE(s.message.find("16385 targets has more than 16384"), std::string::npos) << s.message;
  EXPECT_FALSE(gr);
}

TEST_F(GpuRigTest, ChunkedBindingsGiveTheSameFrames) {
  // Bindings capped at 16 KiB (512 entries of records, 1,024 vertices) split
  // a rig of about 30,000 entries into dozens of chunks, with every entry
  // base a multiple of 64 at or below the chunk's first entry: the frames are
  // the unchunked ones bit for bit (the same invocations, the same entries),
  // and within tolerance of the CPU reference; also with one workgroup per
  // dispatch, so that the two splits combine.
  const Rig rig = randomRig(5003, 12, 0.5, 31);
  const std::vector<float> w = randomWeights(rig.targets.size(), 32);
  for (uint32_t groups : {0u, 1u}) {
    std::unique_ptr<vk::Evaluator> ev;
    std::unique_ptr<vk::RigEvaluator> rev;
    ASSERT_NO_FATAL_FAILURE(cappedEvaluators(16384, groups, &ev, &rev));
    std::unique_ptr<vk::GpuRig> gr;
    ASSERT_TRUE(rev->upload(rig, &gr).ok());
    EXPECT_GE(gr->chunkCount(), rig.entryCount() / 512);
    std::unique_ptr<vk::GpuRig> whole;
    ASSERT_TRUE(rig_evaluator_->upload(rig, &whole).ok());
    EXPECT_EQ(whole->chunkCount(), 1u);
    for (vk::RigKernel kernel : {vk::RigKernel::Arc, vk::RigKernel::Linear}) {
      const std::vector<glm::vec3> chunked = run(rig, w, kernel, rev.get());
      const std::vector<glm::vec3> one = run(rig, w, kernel);
      ASSERT_EQ(chunked.size(), one.size());
      EXPECT_EQ(std::memcmp(chunked.data(), one.data(), one.size() * sizeof(glm::vec3)), 0);
      expectWithinTolerance(rig, w, kernel, chunked);
    }
  }
}

TEST_F(GpuRigTest, SixteenVerticesPastOneBindingAreAClearError) {
  // With 8 KiB bindings (256 entries of records), 16 vertices moved by 20
  // targets each (320 entries) cannot be bound: refused, naming the range.
  std::unique_ptr<vk::Evaluator> ev;
  std::unique_ptr<vk::RigEvaluator> rev;
  ASSERT_NO_FATAL_FAILURE(cappedEvaluators(8192, 0, &ev, &rev));
  const Rig rig = randomRig(16, 20, 1.0, 41);
  ASSERT_EQ(rig.entryCount(), 320u);
  std::unique_ptr<vk::GpuRig> gr;
  const Status s = rev->upload(rig, &gr);
  EXPECT_NE(s.message.find("rig vertices 0–15 have 320 entries, more than one storage-buffer binding of 8192 bytes holds"),
            std::string::npos)
      << s.message;
  EXPECT_FALSE(gr);
}

TEST_F(GpuRigTest, RecordsPastMaxStorageBufferRangeAreBoundInChunks) {
  // More entries than maxStorageBufferRange / 32 bytes of records (lavapipe:
  // 4,194,304): 65,536 vertices, each moved by all of 66 targets. Uploaded in
  // two or more chunks and evaluated within tolerance of the CPU reference.
  const uint64_t limit = context_->properties().limits.maxStorageBufferRange;
  const Rig rig = randomRig(65536, 66, 1.0, 51);
  ASSERT_GT(rig.entryCount(), limit / sizeof(gpu::MorphArcRecord)) << "the rig must not fit one binding";
  std::unique_ptr<vk::GpuRig> gr;
  ASSERT_TRUE(rig_evaluator_->upload(rig, &gr).ok());
  EXPECT_GE(gr->chunkCount(), 2u);
  gr.reset();
  const std::vector<float> w = randomWeights(rig.targets.size(), 52);
  expectWithinTolerance(rig, w, vk::RigKernel::Arc, run(rig, w, vk::RigKernel::Arc));
}

TEST_F(GpuRigTest, FaceRigMatchesTheCpuReference) {
  const std::string dir = test::sharedDataDir() + "/ict-facekit";
  if (!std::filesystem::exists(dir + "/generic_neutral_mesh.obj")) GTEST_SKIP() << "shared data not found (" << dir << ")";
  std::vector<std::string> paths;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".obj" && entry.path().filename() != "generic_neutral_mesh.obj")
      paths.push_back(entry.path().string());
  std::sort(paths.begin(), paths.end());
  Mesh neutral;
  std::vector<NamedMesh> targets;
  ASSERT_TRUE(readRigMeshes(dir + "/generic_neutral_mesh.obj", paths, &neutral, &targets).ok());
  Rig rig;
  ASSERT_TRUE(buildRig(neutral, targets, PlanOptions{}, Evaluation::Uniform, &rig).ok());
  for (uint32_t seed : {31u, 32u}) {
    const std::vector<float> w = randomWeights(rig.targets.size(), seed);
    for (vk::RigKernel kernel : {vk::RigKernel::Arc, vk::RigKernel::Linear})
      expectWithinTolerance(rig, w, kernel, run(rig, w, kernel));
  }
}

// Keyed rigs: K records per entry, each target's segment and local time
// computed by the host (morph/rig_layout.h morphRigWeight).

// randomWeights, with some weights on segment boundaries (k/K) and next to them.
std::vector<float> keyedWeights(size_t k, uint32_t segments, uint32_t seed) {
  std::vector<float> w = randomWeights(k, seed);
  for (size_t j = 0; j < k; j += 4) {
    const float at = float(1 + j % std::max(segments - 1, 1u)) / float(segments);
    w[j] = j % 8 ? std::nextafter(at, 0.0f) : at;
  }
  return w;
}

TEST_F(GpuRigTest, KeyedRandomRigMatchesTheCpuReference) {
  for (uint32_t segments : {1u, 2u, 3u}) {
    const Rig rig = randomRig(8000, 16, 0.3, 60 + segments, segments);
    for (uint32_t seed : {1u, 2u, 3u}) {
      const std::vector<float> w = keyedWeights(rig.targets.size(), segments, seed);
      for (vk::RigKernel kernel : {vk::RigKernel::Arc, vk::RigKernel::Linear})
        expectWithinTolerance(rig, w, kernel, run(rig, w, kernel));
    }
  }
}

TEST_F(GpuRigTest, KeyedNeutralAndSingleTargetsAreBitExact) {
  const Rig rig = randomRig(3000, 5, 0.5, 65, 2);
  const size_t k = rig.targets.size();
  const std::vector<glm::vec3> zero = run(rig, std::vector<float>(k, 0.0f), vk::RigKernel::Arc);
  ASSERT_EQ(std::memcmp(zero.data(), rig.neutral.data(), zero.size() * sizeof(glm::vec3)), 0);
  for (size_t t = 0; t < k; ++t) {
    std::vector<float> weights(k, 0.0f);
    weights[t] = 1.0f;
    const std::vector<glm::vec3> full = run(rig, weights, vk::RigKernel::Arc), want = evaluateRig(rig, weights);
    ASSERT_EQ(std::memcmp(full.data(), want.data(), full.size() * sizeof(glm::vec3)), 0) << "target " << t;
    for (float w : {0.3f, 0.5f, 0.7f}) {
      weights[t] = w;
      expectWithinTolerance(rig, weights, vk::RigKernel::Arc, run(rig, weights, vk::RigKernel::Arc));
    }
  }
}

TEST_F(GpuRigTest, KeyedChunkedBindingsGiveTheSameFrames) {
  // 16 KiB bindings hold 256 entries of two segments' records: dozens of
  // chunks, bit for bit the single binding's frames.
  const Rig rig = randomRig(4001, 10, 0.5, 66, 2);
  const std::vector<float> w = keyedWeights(rig.targets.size(), 2, 67);
  std::unique_ptr<vk::Evaluator> ev;
  std::unique_ptr<vk::RigEvaluator> rev;
  ASSERT_NO_FATAL_FAILURE(cappedEvaluators(16384, 0, &ev, &rev));
  std::unique_ptr<vk::GpuRig> gr;
  ASSERT_TRUE(rev->upload(rig, &gr).ok());
  EXPECT_EQ(gr->segments(), 2u);
  EXPECT_GE(gr->chunkCount(), rig.entryCount() / 256);
  for (vk::RigKernel kernel : {vk::RigKernel::Arc, vk::RigKernel::Linear}) {
    const std::vector<glm::vec3> chunked = run(rig, w, kernel, rev.get()), one = run(rig, w, kernel);
    EXPECT_EQ(std::memcmp(chunked.data(), one.data(), one.size() * sizeof(glm::vec3)), 0);
    expectWithinTolerance(rig, w, kernel, chunked);
  }
}

TEST_F(GpuRigTest, MostTargetsTakeSeveralWeightUpdates) {
  // kMaxTargets weights of 16 bytes are 256 KiB: four vkCmdUpdateBuffer
  // pieces of 64 KiB. 64 vertices, target j moving vertex j % 64 (K = 2).
  Rig rig = randomRig(64, 0, 0.0, 68, 2);
  std::mt19937 rng(69);
  for (uint32_t j = 0; j < vk::GpuRig::kMaxTargets; ++j) {
    RigTarget t;
    t.name = "t" + std::to_string(j);
    t.vertices.push_back(j % 64);
    t.targets.push_back(randomKeyedEntry(rng, rig.neutral[j % 64], 1.0, 2, &t));
    rig.targets.push_back(std::move(t));
  }
  std::vector<float> w(rig.targets.size(), 0.0f);
  for (size_t j = 0; j < w.size(); j += 997) w[j] = float(j % 10) / 10.0f + 0.05f;
  w.back() = 0.8f;  // the last piece's last weight
  expectWithinTolerance(rig, w, vk::RigKernel::Arc, run(rig, w, vk::RigKernel::Arc));
}

TEST_F(GpuRigTest, KeyedFaceRigMatchesTheCpuReference) {
  const std::string dir = test::sharedDataDir() + "/ict-facekit";
  if (!std::filesystem::exists(dir + "/generic_neutral_mesh.obj")) GTEST_SKIP() << "shared data not found (" << dir << ")";
  std::vector<std::string> paths;
  for (const char* name : {"jawOpen", "eyeBlink_L", "mouthSmile_L", "browInnerUp_R", "cheekPuff_L", "mouthFunnel"})
    paths.push_back(dir + "/" + name + ".obj");
  Mesh neutral;
  std::vector<NamedMesh> targets;
  ASSERT_TRUE(readRigMeshes(dir + "/generic_neutral_mesh.obj", paths, &neutral, &targets).ok());
  PlanOptions options;
  options.centres = Centres::ArapKeys;
  Rig rig;
  ASSERT_TRUE(buildRig(neutral, targets, options, Evaluation::Keyed, &rig).ok());
  for (uint32_t seed : {33u, 34u}) {
    const std::vector<float> w = keyedWeights(rig.targets.size(), 2, seed);
    for (vk::RigKernel kernel : {vk::RigKernel::Arc, vk::RigKernel::Linear})
      expectWithinTolerance(rig, w, kernel, run(rig, w, kernel));
  }
}

}  // namespace
}  // namespace morph
