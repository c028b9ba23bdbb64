// Plans, topologies and rigs in device memory (morph/vk/embed.h GpuPlan): the
// staged path (EmbedCreateInfo::staged_upload, a copy recorded by cmdUpload)
// gives the same frames bit for bit as the mapped path, before and after the
// staging buffer is released, and each takes one vkAllocateMemory for the
// device block (two while staged), counted through a vkGetDeviceProcAddr
// that wraps vkAllocateMemory and vkFreeMemory. Validated with
// synchronisation validation (test::ValidatedGpuTest): any message fails.
#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <vector>

#include "support/gpu_support.h"  // first: volk before Vulkan's header
#include "morph/rig.h"
#include "morph/shapes.h"
#include "morph/vk/rig.h"
#include "support/memory_counter.h"

namespace morph {
namespace {

using test::g_memory_allocations;
using test::g_memory_frees;

// The bent, twisted rod of the other GPU tests, and its keyed plan.
struct RodCase : test::BentRod {
  Plan keyed;
};

RodCase rodCase() {
  RodCase c;
  static_cast<test::BentRod&>(c) = test::bentRod();
  PlanOptions keyed;
  keyed.centres = Centres::ArapKeys;
  keyed.segments = 3;
  EXPECT_TRUE(buildPlan(c.pair, keyed, &c.keyed).ok());
  return c;
}

class Upload : public test::ValidatedGpuTest {
 protected:
  void SetUp() override {
    ValidatedGpuTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    vk::EmbedCreateInfo info = context_->embedInfo();
    info.staged_upload = true;
    info.get_device_proc_addr = &test::countingDeviceProcAddr;
    ASSERT_TRUE(vk::Evaluator::create(info, &staged_).ok());
    info.staged_upload = false;
    ASSERT_TRUE(vk::Evaluator::create(info, &mapped_).ok());
  }

  std::vector<uint32_t> frame(size_t count, const std::function<void(VkCommandBuffer, VkBuffer)>& record) {
    return test::recordedWords(context_.get(), count, record);
  }

  std::unique_ptr<vk::Evaluator> staged_, mapped_;
};

TEST_F(Upload, AStagedPlanGivesTheMappedFramesBeforeAndAfterTheRelease) {
  const RodCase c = rodCase();
  for (const Plan* plan : {&c.plan, &c.keyed}) {
    const size_t n = plan->vertexCount();
    std::unique_ptr<vk::GpuPlan> s, m;
    ASSERT_TRUE(staged_->upload(*plan, &s, true).ok());
    ASSERT_TRUE(mapped_->upload(*plan, &m, true).ok());
    EXPECT_TRUE(s->staged());
    const Evaluation method = plan->segments > 1 ? Evaluation::Keyed : Evaluation::Uniform;
    // The upload and the first frame in one command buffer, as a host records them.
    const std::vector<uint32_t> first = frame(n, [&](VkCommandBuffer cmd, VkBuffer out) {
      staged_->cmdUpload(cmd, *s);
      staged_->cmdEvaluate(cmd, *s, 0.4f, method, out, 0);
    });
    s->releaseStaging();
    EXPECT_FALSE(s->staged());
    EXPECT_EQ(first, frame(n, [&](VkCommandBuffer cmd, VkBuffer out) {
                mapped_->cmdUpload(cmd, *m);  // records nothing on the mapped path
                mapped_->cmdEvaluate(cmd, *m, 0.4f, method, out, 0);
              }));
    for (vk::Kernel kernel : {vk::Kernel::Arc, vk::Kernel::Lerp, vk::Kernel::Copy})
      for (float t : {0.0f, 0.7f, 1.0f}) {
        const auto later = frame(n, [&](VkCommandBuffer cmd, VkBuffer out) {
          staged_->cmdUpload(cmd, *s);  // released: records nothing
          staged_->cmdEvaluate(cmd, *s, t, method, out, 0, kernel);
        });
        EXPECT_EQ(later, frame(n, [&](VkCommandBuffer cmd, VkBuffer out) {
                    mapped_->cmdEvaluate(cmd, *m, t, method, out, 0, kernel);
                  })) << "t=" << t << " kernel " << int(kernel);
        if (t == 1.0f && kernel == vk::Kernel::Arc)  // P' bit for bit: the copy moved the plan's bytes
          for (size_t i = 0; i < n; ++i) ASSERT_EQ(std::memcmp(&later[4 * i], &plan->targets[i], 12), 0) << i;
      }
  }
}

TEST_F(Upload, AStagedTopologyGivesTheMappedNormals) {
  const RodCase c = rodCase();
  const size_t n = c.plan.vertexCount();
  std::unique_ptr<vk::GpuPlan> plan;
  std::unique_ptr<vk::GpuTopology> s, m;
  ASSERT_TRUE(mapped_->upload(c.plan, &plan).ok());
  ASSERT_TRUE(staged_->uploadTopology(n, c.pair.triangles, &s).ok());
  ASSERT_TRUE(mapped_->uploadTopology(n, c.pair.triangles, &m).ok());
  EXPECT_TRUE(s->staged());
  vk::HostBuffer positions;
  ASSERT_TRUE(context_->createHostBuffer(n * 16, &positions).ok());
  const auto normals = [&](const vk::Evaluator& ev, const vk::GpuTopology& topology) {
    return frame(n, [&](VkCommandBuffer cmd, VkBuffer out) {
      ev.cmdUpload(cmd, topology);
      mapped_->cmdEvaluate(cmd, *plan, 0.5f, Evaluation::Uniform, positions.buffer, 0);
      ev.cmdNormals(cmd, topology, positions.buffer, 0, out, 0);
    });
  };
  const std::vector<uint32_t> want = normals(*mapped_, *m);
  EXPECT_EQ(normals(*staged_, *s), want);
  s->releaseStaging();
  EXPECT_EQ(normals(*staged_, *s), want);
  context_->destroyHostBuffer(&positions);
}

TEST_F(Upload, AStagedRigGivesTheMappedFrames) {
  const Mesh rod = capsuleMesh(24, 40, 8, 0.3, 4.0);
  const std::vector<NamedMesh> targets = {{"bent", bent(rod, kPi / 2, 1.0, 4.0)},
                                          {"twisted", twisted(rod, 1.0, 4.0)}};
  Rig rig;
  ASSERT_TRUE(buildRig(rod, targets, PlanOptions{}, Evaluation::Uniform, &rig).ok());
  std::unique_ptr<vk::RigEvaluator> staged_rigs, mapped_rigs;
  ASSERT_TRUE(vk::RigEvaluator::create(*staged_, &staged_rigs).ok());
  ASSERT_TRUE(vk::RigEvaluator::create(*mapped_, &mapped_rigs).ok());
  std::unique_ptr<vk::GpuRig> s, m;
  ASSERT_TRUE(staged_rigs->upload(rig, &s).ok());
  ASSERT_TRUE(mapped_rigs->upload(rig, &m).ok());
  EXPECT_TRUE(s->staged());
  const size_t n = rig.vertexCount();
  const float w1[2] = {0.3f, 0.8f}, w2[2] = {1.0f, 0.0f};
  // The upload, then two frames of other weights in one command buffer: the
  // copy, the weight updates and the dispatches must be ordered.
  const std::vector<uint32_t> got = frame(n, [&](VkCommandBuffer cmd, VkBuffer out) {
    staged_rigs->cmdUpload(cmd, *s);
    staged_rigs->cmdEvaluate(cmd, *s, w1, out, 0);
    staged_rigs->cmdEvaluate(cmd, *s, w2, out, 0);
  });
  EXPECT_EQ(got, frame(n, [&](VkCommandBuffer cmd, VkBuffer out) { mapped_rigs->cmdEvaluate(cmd, *m, w2, out, 0); }));
  s->releaseStaging();
  EXPECT_EQ(frame(n, [&](VkCommandBuffer cmd, VkBuffer out) { staged_rigs->cmdEvaluate(cmd, *s, w1, out, 0); }),
            frame(n, [&](VkCommandBuffer cmd, VkBuffer out) { mapped_rigs->cmdEvaluate(cmd, *m, w1, out, 0); }));
  const std::vector<glm::vec3> want = evaluateRig(rig, std::vector<float>(w2, w2 + 2));
  for (size_t i = 0; i < n; ++i)  // w = (1, 0): the bent target's P', bit for bit
    if (std::memcmp(&want[i], &rig.neutral[i], 12) != 0) ASSERT_EQ(std::memcmp(&got[4 * i], &want[i], 12), 0) << i;
}

TEST_F(Upload, EachPlanTopologyAndRigIsOneAllocation) {
  const RodCase c = rodCase();
  const Mesh rod = capsuleMesh(24, 40, 8, 0.3, 4.0);
  Rig rig;
  ASSERT_TRUE(buildRig(rod, {{"bent", bent(rod, kPi / 2, 1.0, 4.0)}}, PlanOptions{}, Evaluation::Uniform, &rig).ok());
  for (vk::Evaluator* ev : {mapped_.get(), staged_.get()}) {
    const int per = ev == staged_.get() ? 2 : 1;  // the block, and the staging buffer while staged
    std::unique_ptr<vk::RigEvaluator> own;
    ASSERT_TRUE(vk::RigEvaluator::create(*ev, &own).ok());
    g_memory_allocations = g_memory_frees = 0;
    std::unique_ptr<vk::GpuPlan> plan;
    std::unique_ptr<vk::GpuTopology> topology;
    std::unique_ptr<vk::GpuRig> gpu_rig;
    ASSERT_TRUE(ev->upload(c.plan, &plan, true).ok());
    EXPECT_EQ(g_memory_allocations, per) << "a plan with baselines";
    ASSERT_TRUE(ev->uploadTopology(c.plan.vertexCount(), c.pair.triangles, &topology).ok());
    EXPECT_EQ(g_memory_allocations, 2 * per) << "a topology";
    ASSERT_TRUE(own->upload(rig, &gpu_rig).ok());
    EXPECT_EQ(g_memory_allocations, 3 * per) << "a rig";
    plan->releaseStaging();
    topology->releaseStaging();
    gpu_rig->releaseStaging();
    EXPECT_EQ(g_memory_frees, 3 * (per - 1)) << "the staging buffers";
    plan.reset();
    topology.reset();
    gpu_rig.reset();
    EXPECT_EQ(g_memory_frees, 3 * per);
  }
}

}  // namespace
}  // namespace morph
