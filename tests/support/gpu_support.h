// tests/support/gpu_support.h — what the GPU tests share: random arc records and
// an output buffer guarded by sentinel words, the validated test fixture.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <random>
#include <vector>

#include <glm/geometric.hpp>

#include "stages/circle.h"
#include "morph/morph.h"
#include "morph/plan.h"
#include "morph/rig.h"
#include "morph/shapes.h"
#include "stages/pack.h"
#include "morph/vk/context.h"
#include "morph/vk/embed.h"
#include "support/common.h"
#include "support/validated_context.h"

namespace morph::test {

constexpr uint32_t kSentinel = 0x7fbadbadu;  // a NaN pattern no evaluation writes

/// A test on lavapipe (or MORPH_DEVICE) with the Khronos validation layer and
/// synchronisation validation on: any validation message fails it. Without a
/// Vulkan device it skips, unless MORPH_REQUIRE_GPU is set, when it fails.
class ValidatedGpuTest : public ::testing::Test {
 protected:
  void SetUp() override {
    openValidatedContext(&context_);
    if (!context_) return;
    ASSERT_TRUE(vk::Evaluator::create(context_->embedInfo(), &evaluator_).ok());
  }
  void TearDown() override {
    if (context_) EXPECT_EQ(context_->validationMessages(), 0u) << "validation messages (printed above)";
  }

  std::unique_ptr<vk::Context> context_;
  std::unique_ptr<vk::Evaluator> evaluator_;
};

/// One random arc from `p` (of magnitude `scale`): radius 10^-4 … 10^2 of
/// `scale`, angle over (0, π) with many near 0 and near π, random axis and
/// axial part, one in eight a straight line. Packs its record and axis word
/// and returns its end, P'.
inline glm::vec3 randomArc(std::mt19937& rng, const glm::vec3& p, double scale, gpu::MorphArcRecord* record,
                           uint32_t* axis_word) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), u01(0.0, 1.0);
  Arc arc;
  const double pick = u01(rng);
  arc.theta = pick < 0.1 ? 1e-6 + 1e-3 * u01(rng) : pick < 0.2 ? kPi - 1e-4 - 1e-2 * u01(rng) : kPi * u01(rng);
  glm::dvec3 axis(u(rng), u(rng), u(rng));
  if (glm::length(axis) < 1e-3) axis = glm::dvec3(0, 0, 1);
  arc.axis = glm::normalize(axis);
  glm::dvec3 radial = glm::cross(arc.axis, glm::dvec3(u(rng), u(rng), u(rng)));
  if (glm::length(radial) < 1e-3) radial = glm::cross(arc.axis, glm::dvec3(1, 0, 0)) + glm::dvec3(1e-3);
  radial = glm::normalize(radial - glm::dot(radial, arc.axis) * arc.axis);
  const double r = scale * std::pow(10.0, -4.0 + 6.0 * u01(rng));
  arc.centre = glm::dvec3(p) - r * radial;
  arc.axial = u01(rng) < 0.5 ? 0.0 : r * u(rng);
  if (u01(rng) < 0.125) arc.linear = LinearReason::ZeroAngle;
  const glm::vec3 q(arcPointUniform(arc, glm::dvec3(p), glm::dvec3(p) + glm::dvec3(u(rng), u(rng), u(rng)) * scale, 1.0));
  packArc(arc, p, q, arc.isArc() ? gpu::MORPH_KIND_OWN : gpu::MORPH_KIND_LINE, record, axis_word);
  return q;
}

/// The bent, twisted capsule of the GPU tests (1,298 vertices): the pair, its
/// plan, and a rig of it with the one target "to".
struct BentRod {
  Mesh from, to;
  MeshPair pair;
  Plan plan;
  Rig rig;
};

inline BentRod bentRod() {
  BentRod r;
  r.from = capsuleMesh(24, 40, 8, 0.3, 4.0);
  r.to = bent(twisted(r.from, 1.0, 4.0), kPi / 2, 1.0, 4.0);
  EXPECT_TRUE(validatePair(r.from, r.to, &r.pair).ok());
  EXPECT_TRUE(buildPlan(r.pair, PlanOptions{}, &r.plan).ok());
  EXPECT_TRUE(buildRig(r.from, {{"to", r.to}}, PlanOptions{}, Evaluation::Uniform, &r.rig).ok());
  return r;
}

/// The words of `count` vec4 that `record` writes into a fresh host buffer
/// (filled with 0xff bytes first), recorded into one command buffer,
/// submitted and waited for.
inline std::vector<uint32_t> recordedWords(vk::Context* context, size_t count,
                                           const std::function<void(VkCommandBuffer, VkBuffer)>& record) {
  vk::HostBuffer out;
  EXPECT_TRUE(context->createHostBuffer(count * 16, &out).ok());
  std::memset(out.mapped, 0xff, count * 16);
  EXPECT_TRUE(context->submitAndWait([&](VkCommandBuffer cmd) { record(cmd, out.buffer); }).ok());
  std::vector<uint32_t> words(count * 4);
  std::memcpy(words.data(), out.mapped, count * 16);
  context->destroyHostBuffer(&out);
  return words;
}

/// The words of a fresh host buffer of `bytes` (filled with kSentinel first)
/// after `record`, recorded into one command buffer, submitted and waited for.
inline std::vector<uint32_t> sentinelWords(vk::Context* context, size_t bytes,
                                           const std::function<void(VkCommandBuffer, VkBuffer)>& record) {
  vk::HostBuffer out;
  EXPECT_TRUE(context->createHostBuffer(bytes, &out).ok());
  uint32_t* w = static_cast<uint32_t*>(out.mapped);
  std::fill(w, w + bytes / 4, kSentinel);
  EXPECT_TRUE(context->submitAndWait([&](VkCommandBuffer cmd) { record(cmd, out.buffer); }).ok());
  std::vector<uint32_t> result(w, w + bytes / 4);
  context->destroyHostBuffer(&out);
  return result;
}

/// A host buffer for `count` vec4 outputs with `pad` sentinel vec4s before
/// and after them; write the output at buffer() + offset().
class SentinelOutput {
 public:
  SentinelOutput(vk::Context* context, size_t count, uint32_t pad)
      : context_(context), count_(count), pad_(pad), words_((count + 2 * size_t(pad)) * 4) {
    EXPECT_TRUE(context_->createHostBuffer(words_ * 4, &out_).ok());
    uint32_t* w = static_cast<uint32_t*>(out_.mapped);
    std::fill(w, w + words_, kSentinel);
  }
  ~SentinelOutput() { context_->destroyHostBuffer(&out_); }
  SentinelOutput(const SentinelOutput&) = delete;
  SentinelOutput& operator=(const SentinelOutput&) = delete;
  VkBuffer buffer() const { return out_.buffer; }
  VkDeviceSize offset() const { return VkDeviceSize(pad_) * 16; }

  /// Checks that the sentinels are intact and every w is 1 (test failures
  /// otherwise) and returns the xyz of the outputs.
  std::vector<glm::vec3> positions() const {
    const uint32_t* w = static_cast<const uint32_t*>(out_.mapped);
    for (size_t i = 0; i < size_t(pad_) * 4; ++i) {
      EXPECT_EQ(w[i], kSentinel) << "word " << i << " before the output was written";
      EXPECT_EQ(w[words_ - 1 - i], kSentinel) << "word " << i << " after the end was written";
    }
    std::vector<glm::vec3> result(count_);
    const float* f = reinterpret_cast<const float*>(w) + size_t(pad_) * 4;
    for (size_t i = 0; i < count_; ++i) {
      result[i] = glm::vec3(f[4 * i], f[4 * i + 1], f[4 * i + 2]);
      EXPECT_EQ(f[4 * i + 3], 1.0f);
    }
    return result;
  }

 private:
  vk::Context* context_;
  size_t count_;
  uint32_t pad_;
  size_t words_;
  vk::HostBuffer out_;
};

}  // namespace morph::test
