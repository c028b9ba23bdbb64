// The host's allocator (morph/vk/allocation.h, EmbedCreateInfo::
// buffer_allocator): a bump allocator over two buffers of the test's, as a
// VMA-based host sub-allocates, hands out the ranges of plans, topologies and
// rigs. The frames equal those of the library's own allocations bit for bit,
// the library calls vkAllocateMemory not once, every range is given back,
// and a refused range fails the upload cleanly. Validated with
// synchronisation validation (test::ValidatedGpuTest).
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "support/gpu_support.h"  // first: volk before Vulkan's header
#include "morph/rig.h"
#include "morph/shapes.h"
#include "morph/vk/rig.h"
#include "support/memory_counter.h"

namespace morph {
namespace {

constexpr VkMemoryPropertyFlags kHost = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;

// Two buffers of the test's, device ranges and staging ranges bumped from
// byte 768 (so that every range has an offset to honour), never reused.
struct BumpAllocator {
  vk::Buffer device, staging;
  VkDeviceSize device_top = 768, staging_top = 768;
  bool hand_out_mapped = true;  ///< device ranges mapped (the mapped path) or not (staged)
  int refuse_at = -1;           ///< the allocate call (0-based) that fails, −1: none
  int calls = 0, live = 0;
  std::vector<vk::AllocationRequest> requests;  ///< each with `what` cleared (valid during the call only)…
  std::vector<std::string> whats;                ///< … and kept here

  static VkResult allocate(void* user, const vk::AllocationRequest& r, vk::BufferAllocation* out) {
    auto& a = *static_cast<BumpAllocator*>(user);
    a.requests.push_back(r);
    a.requests.back().what = "";
    a.whats.push_back(r.what);
    if (a.calls++ == a.refuse_at) return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    const bool staging = r.usage == VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
    vk::Buffer& b = staging ? a.staging : a.device;
    VkDeviceSize& top = staging ? a.staging_top : a.device_top;
    top = (top + r.alignment - 1) / r.alignment * r.alignment;
    if (top + r.size > b.size) return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    out->buffer = b.buffer;
    out->offset = top;
    out->flags = b.flags;
    out->mapped = staging || a.hand_out_mapped ? static_cast<char*>(b.mapped) + top : nullptr;
    top += r.size;
    ++a.live;
    return VK_SUCCESS;
  }
  static void free(void* user, const vk::BufferAllocation&) { --static_cast<BumpAllocator*>(user)->live; }
};

class HostAllocator : public test::ValidatedGpuTest {
 protected:
  void SetUp() override {
    ValidatedGpuTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    const vk::ResourceDevice& d = context_->resources();
    vk::BufferRequest request;
    request.size = 16 << 20;
    request.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    request.required = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT | kHost;  // lavapipe's one memory: mappable for the test
    ASSERT_TRUE(vk::createBuffer(d, request, &bump_.device).ok());
    ASSERT_TRUE(vk::mapBuffer(d, "the device pool", &bump_.device).ok());
    request.usage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
    request.required = kHost;
    ASSERT_TRUE(vk::createBuffer(d, request, &bump_.staging).ok());
    ASSERT_TRUE(vk::mapBuffer(d, "the staging pool", &bump_.staging).ok());
    vk::EmbedCreateInfo info = context_->embedInfo();
    info.get_device_proc_addr = &test::countingDeviceProcAddr;
    info.buffer_allocator = {&bump_, &BumpAllocator::allocate, &BumpAllocator::free};
    ASSERT_TRUE(vk::Evaluator::create(info, &hosted_).ok());
  }
  void TearDown() override {
    hosted_.reset();
    if (context_) {
      vk::destroyBuffer(context_->resources(), &bump_.device);
      vk::destroyBuffer(context_->resources(), &bump_.staging);
    }
    ValidatedGpuTest::TearDown();
  }

  std::vector<uint32_t> frame(size_t count, const std::function<void(VkCommandBuffer, VkBuffer)>& record) {
    return test::recordedWords(context_.get(), count, record);
  }

  BumpAllocator bump_;
  std::unique_ptr<vk::Evaluator> hosted_;
};

TEST_F(HostAllocator, HostRangesGiveTheFramesOfTheLibrarysOwnMemory) {
  const test::BentRod rod = test::bentRod();
  const MeshPair& pair = rod.pair;
  const Plan& plan = rod.plan;
  const Rig& rig = rod.rig;
  const size_t n = plan.vertexCount();
  std::unique_ptr<vk::RigEvaluator> own_rigs, hosted_rigs;
  ASSERT_TRUE(vk::RigEvaluator::create(*evaluator_, &own_rigs).ok());
  ASSERT_TRUE(vk::RigEvaluator::create(*hosted_, &hosted_rigs).ok());
  vk::HostBuffer positions;
  ASSERT_TRUE(context_->createHostBuffer(n * 16, &positions).ok());
  const float w[1] = {0.6f};
  // Positions, normals and a rig frame in one command buffer, uploads first.
  const auto frames = [&](const vk::Evaluator& ev, const vk::RigEvaluator& rigs, const vk::GpuPlan& p,
                          const vk::GpuTopology& t, const vk::GpuRig& r) {
    std::vector<uint32_t> normals = frame(n, [&](VkCommandBuffer cmd, VkBuffer out) {
      ev.cmdUpload(cmd, p);
      ev.cmdUpload(cmd, t);
      ev.cmdEvaluate(cmd, p, 0.4f, Evaluation::Uniform, positions.buffer, 0);
      ev.cmdNormals(cmd, t, positions.buffer, 0, out, 0);
    });
    std::vector<uint32_t> all(static_cast<const uint32_t*>(positions.mapped),
                              static_cast<const uint32_t*>(positions.mapped) + n * 4);
    all.insert(all.end(), normals.begin(), normals.end());
    const std::vector<uint32_t> rig_frame = frame(n, [&](VkCommandBuffer cmd, VkBuffer out) {
      rigs.cmdUpload(cmd, r);
      rigs.cmdEvaluate(cmd, r, w, out, 0);
    });
    all.insert(all.end(), rig_frame.begin(), rig_frame.end());
    return all;
  };
  std::unique_ptr<vk::GpuPlan> own_plan;
  std::unique_ptr<vk::GpuTopology> own_topology;
  std::unique_ptr<vk::GpuRig> own_rig;
  ASSERT_TRUE(evaluator_->upload(plan, &own_plan).ok());
  ASSERT_TRUE(evaluator_->uploadTopology(n, pair.triangles, &own_topology).ok());
  ASSERT_TRUE(own_rigs->upload(rig, &own_rig).ok());
  const std::vector<uint32_t> want = frames(*evaluator_, *own_rigs, *own_plan, *own_topology, *own_rig);
  for (bool mapped : {true, false}) {
    bump_.hand_out_mapped = mapped;
    bump_.calls = 0;
    bump_.requests.clear();
    bump_.whats.clear();
    test::g_memory_allocations = 0;
    std::unique_ptr<vk::GpuPlan> p;
    std::unique_ptr<vk::GpuTopology> t;
    std::unique_ptr<vk::GpuRig> r;
    ASSERT_TRUE(hosted_->upload(plan, &p).ok());
    ASSERT_TRUE(hosted_->uploadTopology(n, pair.triangles, &t).ok());
    ASSERT_TRUE(hosted_rigs->upload(rig, &r).ok());
    EXPECT_EQ(p->staged(), !mapped);
    EXPECT_EQ(r->staged(), !mapped);
    EXPECT_EQ(bump_.calls, mapped ? 3 : 6) << "one range each, and its staging range when unmapped";
    EXPECT_EQ(test::g_memory_allocations, 0) << "the library allocated memory of its own";
    for (size_t i = 0; i < bump_.requests.size(); ++i) {
      const vk::AllocationRequest& q = bump_.requests[i];
      const std::string& what = bump_.whats[i];
      EXPECT_EQ(q.alignment, 256u);
      const bool staging = what.rfind("the staging buffer of ", 0) == 0;
      EXPECT_EQ(q.required, staging ? kHost : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT) << what;
      if (!staging) EXPECT_TRUE(q.usage & VK_BUFFER_USAGE_STORAGE_BUFFER_BIT) << what;
    }
    EXPECT_EQ(bump_.whats[0], "the plan");
    EXPECT_EQ(frames(*hosted_, *hosted_rigs, *p, *t, *r), want) << (mapped ? "mapped" : "staged");
    p->releaseStaging();
    t->releaseStaging();
    r->releaseStaging();
    EXPECT_EQ(bump_.live, 3) << "the staging ranges are given back";
    EXPECT_EQ(frames(*hosted_, *hosted_rigs, *p, *t, *r), want) << "after the release";
    p.reset();
    t.reset();
    r.reset();
    EXPECT_EQ(bump_.live, 0);
  }
  context_->destroyHostBuffer(&positions);
}

TEST_F(HostAllocator, ARefusedRangeFailsTheUploadAndKeepsNothing) {
  const Mesh rod = capsuleMesh(8, 8, 4, 0.3, 4.0);
  MeshPair pair;
  ASSERT_TRUE(validatePair(rod, bent(rod, kPi / 2, 1.0, 4.0), &pair).ok());
  Plan plan;
  ASSERT_TRUE(buildPlan(pair, PlanOptions{}, &plan).ok());
  bump_.hand_out_mapped = false;  // staged: two ranges, either may be refused
  for (int refuse : {0, 1}) {
    bump_.calls = 0;
    bump_.refuse_at = refuse;
    std::unique_ptr<vk::GpuPlan> p;
    const Status s = hosted_->upload(plan, &p);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(p, nullptr);
    const std::string what = refuse ? "the staging buffer of the plan" : "the plan";
    EXPECT_NE(s.message.find(context_->deviceName() + ": the host's allocator refused "), std::string::npos) << s.message;
    EXPECT_NE(s.message.find(" bytes for " + what + " (VK_ERROR_OUT_OF_DEVICE_MEMORY)"), std::string::npos)
        << s.message;
    EXPECT_EQ(bump_.live, 0) << "a range handed out before the refusal is given back";
  }
}

TEST_F(HostAllocator, AnAllocatorWithoutFreeIsRefused) {
  vk::EmbedCreateInfo info = context_->embedInfo();
  info.buffer_allocator.allocate = &BumpAllocator::allocate;
  std::unique_ptr<vk::Evaluator> ev;
  const Status s = vk::Evaluator::create(info, &ev);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message, "morph::vk::Evaluator: buffer_allocator needs both allocate and free, or neither");
}

}  // namespace
}  // namespace morph
