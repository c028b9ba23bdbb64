// The fallback for devices without VK_KHR_push_descriptor, forced by
// EmbedCreateInfo::no_push_descriptor: descriptor sets from the Evaluator's
// per-frame pools give the push path's frames bit for bit — chunked plans
// (many sets a call), more sets in one command buffer than one pool holds,
// frames cycling through the pools with beginFrame, the normals pass and a
// rig. Validated with synchronisation validation (test::ValidatedGpuTest).
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "support/gpu_support.h"  // first: volk before Vulkan's header
#include "morph/rig.h"
#include "morph/shapes.h"
#include "morph/vk/rig.h"

namespace morph {
namespace {

class DescriptorFallback : public test::ValidatedGpuTest {
 protected:
  void SetUp() override {
    ValidatedGpuTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    vk::EmbedCreateInfo info = context_->embedInfo();
    info.max_binding_bytes = 8192;  // 256 records a binding: a 3,001-vertex plan binds 12 chunks
    ASSERT_TRUE(vk::Evaluator::create(info, &pushed_).ok());
    info.no_push_descriptor = true;
    ASSERT_TRUE(vk::Evaluator::create(info, &sets_).ok());
    ASSERT_TRUE(pushed_->pushDescriptors());
    ASSERT_FALSE(sets_->pushDescriptors());
  }
  std::vector<uint32_t> frame(size_t count, const std::function<void(VkCommandBuffer, VkBuffer)>& record) {
    return test::recordedWords(context_.get(), count, record);
  }
  std::unique_ptr<vk::Evaluator> pushed_, sets_;
};

TEST_F(DescriptorFallback, DescriptorSetsGiveThePushedFrames) {
  std::mt19937 rng(17);
  Plan plan;
  const size_t n = 3001;
  plan.records.resize(n);
  plan.axes.resize(n);
  plan.targets.resize(n);
  for (size_t i = 0; i < n; ++i)
    plan.targets[i] = test::randomArc(rng, glm::vec3(float(i % 7), 1.0f, -2.0f), 3.0, &plan.records[i], &plan.axes[i]);
  std::unique_ptr<vk::GpuPlan> a, b;
  ASSERT_TRUE(pushed_->upload(plan, &a, true).ok());
  ASSERT_TRUE(sets_->upload(plan, &b, true).ok());
  // Three frames, each its own submission and beginFrame, cycling through
  // the two frames' pools (reset and reused); the first records 30 frames of
  // 12 chunks, 360 sets, past one pool's 256.
  for (int f = 0; f < 3; ++f) {
    const float t = 0.2f + 0.3f * float(f);
    const int calls = f == 0 ? 30 : 2;
    sets_->beginFrame();
    pushed_->beginFrame();  // does nothing with push descriptors
    const std::vector<uint32_t> got = frame(n, [&](VkCommandBuffer cmd, VkBuffer out) {
      for (int k = 0; k < calls; ++k) sets_->cmdEvaluate(cmd, *b, t + 0.01f * float(k), Evaluation::Uniform, out, 0);
      sets_->cmdEvaluate(cmd, *b, t, Evaluation::Uniform, out, 0);
    });
    EXPECT_EQ(got, frame(n, [&](VkCommandBuffer cmd, VkBuffer out) {
                pushed_->cmdEvaluate(cmd, *a, t, Evaluation::Uniform, out, 0);
              })) << "frame " << f;
  }
  sets_->beginFrame();
  for (vk::Kernel kernel : {vk::Kernel::Lerp, vk::Kernel::Copy})
    EXPECT_EQ(frame(n, [&](VkCommandBuffer cmd, VkBuffer out) {
                sets_->cmdEvaluate(cmd, *b, 0.6f, Evaluation::Uniform, out, 0, kernel);
              }),
              frame(n, [&](VkCommandBuffer cmd, VkBuffer out) {
                pushed_->cmdEvaluate(cmd, *a, 0.6f, Evaluation::Uniform, out, 0, kernel);
              }));
}

TEST_F(DescriptorFallback, NormalsAndRigsBindBySetsToo) {
  const test::BentRod rod = test::bentRod();
  const MeshPair& pair = rod.pair;
  const Plan& plan = rod.plan;
  const Rig& rig = rod.rig;
  const size_t n = plan.vertexCount();
  vk::HostBuffer positions;
  ASSERT_TRUE(context_->createHostBuffer(n * 16, &positions).ok());
  std::vector<std::vector<uint32_t>> results;
  for (const vk::Evaluator* ev : {pushed_.get(), sets_.get()}) {
    ev->beginFrame();
    std::unique_ptr<vk::GpuPlan> gp;
    std::unique_ptr<vk::GpuTopology> topology;
    std::unique_ptr<vk::RigEvaluator> rigs;
    std::unique_ptr<vk::GpuRig> gr;
    ASSERT_TRUE(ev->upload(plan, &gp).ok());
    ASSERT_TRUE(ev->uploadTopology(n, pair.triangles, &topology).ok());
    ASSERT_TRUE(vk::RigEvaluator::create(*ev, &rigs).ok());
    ASSERT_TRUE(rigs->upload(rig, &gr).ok());
    const float w[1] = {0.7f};
    results.push_back(frame(n, [&](VkCommandBuffer cmd, VkBuffer out) {
      ev->cmdEvaluate(cmd, *gp, 0.5f, Evaluation::Uniform, positions.buffer, 0);
      ev->cmdNormals(cmd, *topology, positions.buffer, 0, out, 0);
    }));
    results.push_back(frame(n, [&](VkCommandBuffer cmd, VkBuffer out) { rigs->cmdEvaluate(cmd, *gr, w, out, 0); }));
  }
  EXPECT_EQ(results[2], results[0]) << "normals";
  EXPECT_EQ(results[3], results[1]) << "rig";
  context_->destroyHostBuffer(&positions);
}

}  // namespace
}  // namespace morph
