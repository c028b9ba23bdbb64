// Device faults on the GPU path: host memory allocation failing at every step
// of Evaluator creation and upload (through the host's VkAllocationCallbacks,
// which the library must pass to every call it makes), an injected device
// loss (morph/vk/context.h: ContextOptions::fault), and the queue choice.
// Each must end in a Status naming what failed, never a crash, a leak (the
// ASan build checks) or a validation message.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>

#include "morph/evaluate.h"
#include "morph/shapes.h"
#include "morph/vk/context.h"
#include "morph/vk/embed.h"

namespace morph {
namespace {

// Allocation callbacks that fail every allocation after the first `budget`.
struct FailingAllocator {
  long budget = 0, made = 0, live = 0;
  bool failed = false;

  // One block within the budget (counted in `live`), or nullptr past it.
  void* take(size_t size, size_t alignment) {
    if (made >= budget) {
      failed = true;
      return nullptr;
    }
    ++made;
    void* p = nullptr;
    if (posix_memalign(&p, std::max<size_t>(alignment, sizeof(void*)), size ? size : 1) != 0) return nullptr;
    ++live;
    return p;
  }

  VkAllocationCallbacks callbacks() {
    VkAllocationCallbacks c{};
    c.pUserData = this;
    c.pfnAllocation = [](void* user, size_t size, size_t alignment, VkSystemAllocationScope) -> void* {
      return static_cast<FailingAllocator*>(user)->take(size, alignment);
    };
    c.pfnReallocation = [](void* user, void* old, size_t size, size_t alignment, VkSystemAllocationScope) -> void* {
      auto* self = static_cast<FailingAllocator*>(user);
      void* p = self->take(size, alignment);
      // The old block's size is unknown here; Vulkan implementations only grow
      // blocks they allocated through this allocator, and a copy of `size`
      // bytes could read past a smaller old block, so refuse to guess.
      if (p && old) {
        std::free(p);
        --self->live;
        self->failed = true;
        return nullptr;
      }
      return p;
    };
    c.pfnFree = [](void* user, void* p) {
      if (!p) return;
      --static_cast<FailingAllocator*>(user)->live;
      std::free(p);
    };
    return c;
  }
};

std::unique_ptr<vk::Context> makeContext(const vk::ContextOptions& options) {
  std::unique_ptr<vk::Context> c;
  Status s = vk::Context::create(options, &c);
  if (!s) {
    if (std::getenv("MORPH_REQUIRE_GPU")) ADD_FAILURE() << "MORPH_REQUIRE_GPU is set: " << s.message;
    return nullptr;
  }
  return c;
}

MeshPair cubePair() {
  MeshPair pair;
  const Mesh from = cubeMesh(3), to = rotated(from, glm::dvec3(1, 2, 3), 2.0);
  EXPECT_TRUE(validatePair(from, to, &pair).ok());
  return pair;
}

TEST(DeviceFault, HostAllocationFailureAtEveryStepIsAnError) {
  vk::ContextOptions options;
  options.validation = true;
  std::unique_ptr<vk::Context> context = makeContext(options);
  if (!context) GTEST_SKIP() << "no Vulkan device";
  Plan plan;
  const MeshPair pair = cubePair();
  PlanOptions plan_options;
  ASSERT_TRUE(buildPlan(pair, plan_options, &plan).ok());

  // Allow 0, 1, 2, … allocations until everything succeeds; every earlier
  // attempt must fail cleanly with a message, free all it allocated, and the
  // last one must work.
  long steps = 0;
  bool succeeded = false;
  for (long budget = 0; budget < 2000 && !succeeded; ++budget) {
    FailingAllocator fa;
    fa.budget = budget;
    const VkAllocationCallbacks callbacks = fa.callbacks();
    vk::EmbedCreateInfo info = context->embedInfo();
    info.allocator = &callbacks;
    {
      std::unique_ptr<vk::Evaluator> ev;
      std::unique_ptr<vk::GpuPlan> gp;
      std::unique_ptr<vk::GpuTopology> topology;
      Status s = vk::Evaluator::create(info, &ev);
      if (s) s = ev->upload(plan, &gp, true);
      if (s) s = ev->uploadTopology(pair.vertexCount(), pair.triangles, &topology);
      if (s) {
        succeeded = true;
        EXPECT_FALSE(fa.failed) << "succeeded although an allocation was refused";
      } else {
        ++steps;
        EXPECT_TRUE(fa.failed) << "failed without a refused allocation: " << s.message;
        EXPECT_FALSE(s.message.empty());
        EXPECT_EQ(s.message.find('\n'), std::string::npos) << s.message;
      }
    }
    EXPECT_EQ(fa.live, 0) << "budget " << budget << ": blocks not freed through the callbacks";
  }
  EXPECT_TRUE(succeeded);
  EXPECT_GT(steps, 0) << "no allocation went through the host's callbacks";
  RecordProperty("failure_points", std::to_string(steps));
  // The only messages allowed: the driver reporting the very error it returns
  // (Mesa logs VK_ERROR_OUT_OF_HOST_MEMORY with its source location); nothing
  // from the validation layer (VUID-…, UNASSIGNED-…, SYNC-…).
  for (const vk::Context::Message& m : context->messageLog()) {
    EXPECT_EQ(m.text, "VK_ERROR_OUT_OF_HOST_MEMORY") << "[" << m.id << "] " << m.text;
    EXPECT_TRUE(m.id.rfind("VUID", 0) != 0 && m.id.rfind("UNASSIGNED", 0) != 0 && m.id.rfind("SYNC", 0) != 0)
        << "validation layer message [" << m.id << "] " << m.text;
  }
}

TEST(DeviceFault, InjectedDeviceLossNamesTheDevice) {
  vk::ContextOptions options;
  options.validation = true;
  options.fault = "device-lost:1";
  std::unique_ptr<vk::Context> context = makeContext(options);
  if (!context) GTEST_SKIP() << "no Vulkan device";
  auto nothing = [](VkCommandBuffer) {};
  EXPECT_TRUE(context->submitAndWait(nothing).ok()) << "the first submission is let through";
  const Status lost = context->submitAndWait(nothing);
  ASSERT_FALSE(lost.ok());
  EXPECT_NE(lost.message.find(context->deviceName()), std::string::npos) << lost.message;
  EXPECT_NE(lost.message.find("VK_ERROR_DEVICE_LOST"), std::string::npos) << lost.message;
  EXPECT_EQ(context->validationMessages(), 0u);
}

TEST(DeviceFault, UnknownFaultAndMissingComputeQueueAreErrors) {
  if (!makeContext({})) GTEST_SKIP() << "no Vulkan device";
  std::unique_ptr<vk::Context> c;
  vk::ContextOptions options;
  options.fault = "device-lost:x";
  Status s = vk::Context::create(options, &c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message.find("MORPH_VK_FAULT"), std::string::npos) << s.message;
  options.fault = "no-compute-queue";
  s = vk::Context::create(options, &c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message.find("no queue family supports compute"), std::string::npos) << s.message;
}

TEST(DeviceFault, ComputeQueueChoice) {
  auto family = [](VkQueueFlags flags, uint32_t count) {
    VkQueueFamilyProperties p{};
    p.queueFlags = flags;
    p.queueCount = count;
    return p;
  };
  EXPECT_EQ(vk::chooseComputeQueueFamily({}), -1);
  EXPECT_EQ(vk::chooseComputeQueueFamily({family(VK_QUEUE_TRANSFER_BIT, 2)}), -1);
  EXPECT_EQ(vk::chooseComputeQueueFamily({family(VK_QUEUE_COMPUTE_BIT, 0)}), -1) << "a family without queues";
  EXPECT_EQ(vk::chooseComputeQueueFamily({family(VK_QUEUE_GRAPHICS_BIT, 1), family(VK_QUEUE_COMPUTE_BIT, 1)}), 1);
  EXPECT_EQ(vk::chooseComputeQueueFamily(
                {family(VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT, 1), family(VK_QUEUE_COMPUTE_BIT, 1)}),
            0);
}

}  // namespace
}  // namespace morph
