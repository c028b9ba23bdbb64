// tests/vk/resources_test.cpp — morph/vk/resources.h: the memory-type search
// and the tick arithmetic (pure, no device), then buffers, mapping and
// timestamps on the validated device (no validation message allowed).
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <vector>

#include "morph/vk/context.h"
#include "morph/vk/resources.h"
#include "support/gpu_support.h"

namespace morph {
namespace {

constexpr VkMemoryPropertyFlags kLocal = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
constexpr VkMemoryPropertyFlags kHost = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;

VkPhysicalDeviceMemoryProperties memoryTypes(const std::vector<VkMemoryPropertyFlags>& flags) {
  VkPhysicalDeviceMemoryProperties m{};
  m.memoryTypeCount = uint32_t(flags.size());
  for (size_t i = 0; i < flags.size(); ++i) m.memoryTypes[i].propertyFlags = flags[i];
  return m;
}

TEST(FindMemoryType, PrefersATypeWithTheRequiredAndThePreferredFlags) {
  // A discrete GPU's usual list: device-local, host, then both (resizable BAR).
  const auto m = memoryTypes({kLocal, kHost, kHost | VK_MEMORY_PROPERTY_HOST_CACHED_BIT, kLocal | kHost});
  EXPECT_EQ(vk::findMemoryType(m, 0xF, kHost, kLocal), 3u);
  EXPECT_EQ(vk::findMemoryType(m, 0xF, kHost), 1u);
  EXPECT_EQ(vk::findMemoryType(m, 0xF, 0, kLocal), 0u);
  EXPECT_EQ(vk::findMemoryType(m, 0xF, kHost | VK_MEMORY_PROPERTY_HOST_CACHED_BIT), 2u);
}

TEST(FindMemoryType, FallsBackToTheRequiredFlagsWithoutThePreferred) {
  const auto m = memoryTypes({kLocal, kHost, kHost});
  EXPECT_EQ(vk::findMemoryType(m, 0x7, kHost, kLocal), 1u);
  EXPECT_EQ(vk::findMemoryType(m, 0x6, 0, kLocal), 1u) << "any allowed type without a device-local one";
}

TEST(FindMemoryType, TakesOnlyTheTypesTheBitsAllow) {
  const auto m = memoryTypes({kLocal | kHost, kLocal, kHost});
  EXPECT_EQ(vk::findMemoryType(m, 0x4, kHost, kLocal), 2u);
  EXPECT_EQ(vk::findMemoryType(m, 0x2, 0, kLocal), 1u);
  EXPECT_EQ(vk::findMemoryType(m, 0x2, kHost), vk::kNoMemoryType);
  EXPECT_EQ(vk::findMemoryType(m, 0x0, 0), vk::kNoMemoryType);
  EXPECT_EQ(vk::findMemoryType(m, 0x8, 0), vk::kNoMemoryType) << "a bit past memoryTypeCount";
  EXPECT_EQ(vk::findMemoryType(memoryTypes({}), ~0u, 0), vk::kNoMemoryType);
}

// A memory list with heaps: each type's flags and the size of its own heap.
VkPhysicalDeviceMemoryProperties memoryWithHeaps(const std::vector<std::pair<VkMemoryPropertyFlags, VkDeviceSize>>& types) {
  VkPhysicalDeviceMemoryProperties m{};
  m.memoryTypeCount = m.memoryHeapCount = uint32_t(types.size());
  for (size_t i = 0; i < types.size(); ++i) {
    m.memoryTypes[i] = {types[i].first, uint32_t(i)};
    m.memoryHeaps[i].size = types[i].second;
  }
  return m;
}

TEST(FindMappedDeviceLocalType, MapsUnifiedMemoryAndResizableBarOnly) {
  constexpr VkDeviceSize kMiB = 1 << 20;
  constexpr auto kDiscrete = VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU;
  // A discrete GPU without resizable BAR: VRAM, system memory, the 256 MiB window.
  const auto small_bar = memoryWithHeaps({{kLocal, 8192 * kMiB}, {kHost, 16384 * kMiB}, {kLocal | kHost, 256 * kMiB}});
  EXPECT_EQ(vk::findMappedDeviceLocalType(small_bar, 0x7, kDiscrete), vk::kNoMemoryType) << "stage";
  // With resizable BAR the window is all of VRAM.
  const auto rebar = memoryWithHeaps({{kLocal, 8192 * kMiB}, {kHost, 16384 * kMiB}, {kLocal | kHost, 8192 * kMiB}});
  EXPECT_EQ(vk::findMappedDeviceLocalType(rebar, 0x7, kDiscrete), 2u);
  EXPECT_EQ(vk::findMappedDeviceLocalType(rebar, 0x3, kDiscrete), vk::kNoMemoryType) << "the buffer cannot use type 2";
  // An integrated GPU or a CPU (lavapipe): one memory, any heap size.
  const auto unified = memoryWithHeaps({{kLocal, 64 * kMiB}, {kLocal | kHost, 64 * kMiB}});
  EXPECT_EQ(vk::findMappedDeviceLocalType(unified, 0x3, VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU), 1u);
  EXPECT_EQ(vk::findMappedDeviceLocalType(unified, 0x3, VK_PHYSICAL_DEVICE_TYPE_CPU), 1u);
  EXPECT_EQ(vk::findMappedDeviceLocalType(small_bar, 0x7, VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU), 2u);
  // Host-visible but not coherent, or not device-local: never mapped.
  const auto incoherent = memoryWithHeaps({{kLocal | VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT, 8192 * kMiB}, {kHost, 8192 * kMiB}});
  EXPECT_EQ(vk::findMappedDeviceLocalType(incoherent, 0x3, VK_PHYSICAL_DEVICE_TYPE_CPU), vk::kNoMemoryType);
}

TEST(TimestampMs, WrapsAtTheValidBitsAndScalesByThePeriod) {
  EXPECT_DOUBLE_EQ(vk::timestampMs(1000, 3000, 64, 1.0), 2000 * 1e-6);
  EXPECT_DOUBLE_EQ(vk::timestampMs(1000, 3000, 64, 2.5), 5000 * 1e-6);
  // A 36-bit counter that wrapped: 16 ticks before the top to 16 after zero.
  const uint64_t top = uint64_t(1) << 36;
  EXPECT_DOUBLE_EQ(vk::timestampMs(top - 16, 16, 36, 1.0), 32 * 1e-6);
  // Bits above valid_bits are ignored.
  EXPECT_DOUBLE_EQ(vk::timestampMs((uint64_t(7) << 40) | 5, (uint64_t(3) << 40) | 9, 36, 1.0), 4 * 1e-6);
  EXPECT_DOUBLE_EQ(vk::timestampMs(~uint64_t(0), 1, 64, 1.0), 2 * 1e-6);
}

TEST(ResultName, NamesTheDeviceLoss) {
  EXPECT_STREQ(vk::resultName(VK_ERROR_DEVICE_LOST), "VK_ERROR_DEVICE_LOST: the device was lost");
  EXPECT_STREQ(vk::resultName(VK_ERROR_OUT_OF_DEVICE_MEMORY), "VK_ERROR_OUT_OF_DEVICE_MEMORY");
  EXPECT_STREQ(vk::resultName(VK_ERROR_UNKNOWN), "VkResult error");
}

// The validated device of the GPU tests (its evaluator unused).
using ResourcesTest = test::ValidatedGpuTest;

TEST_F(ResourcesTest, WritesAndMapsAHostVisibleBuffer) {
  if (!context_) return;
  const vk::ResourceDevice& d = context_->resources();
  vk::BufferRequest request;
  request.size = 64;
  request.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  request.required = kHost;
  request.preferred = kLocal;
  vk::Buffer b;
  ASSERT_TRUE(vk::createBuffer(d, request, &b).ok());
  EXPECT_NE(b.buffer, VK_NULL_HANDLE);
  EXPECT_EQ(b.size, 64u);
  EXPECT_EQ(b.flags & kHost, kHost);
  std::vector<uint32_t> words(16);
  for (uint32_t i = 0; i < 16; ++i) words[i] = 0x1000u + i;
  ASSERT_TRUE(vk::writeBuffer(d, "the test buffer", b, words.data(), 64).ok());
  EXPECT_EQ(b.mapped, nullptr) << "writeBuffer leaves it unmapped";
  ASSERT_TRUE(vk::mapBuffer(d, "the test buffer", &b).ok());
  ASSERT_NE(b.mapped, nullptr);
  EXPECT_EQ(std::memcmp(b.mapped, words.data(), 64), 0);
  vk::unmapBuffer(d, &b);
  EXPECT_EQ(b.mapped, nullptr);
  vk::destroyBuffer(d, &b);
  EXPECT_EQ(b.buffer, VK_NULL_HANDLE);
  EXPECT_EQ(b.memory, VK_NULL_HANDLE);
}

TEST_F(ResourcesTest, FailsWithoutAMemoryTypeAndLeavesNothing) {
  if (!context_) return;
  vk::ResourceDevice d = context_->resources();
  d.memory.memoryTypeCount = 0;  // no type at all: the search finds none
  vk::BufferRequest request;
  request.size = 0;
  request.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  request.required = kHost;
  request.what = "the test buffer";
  vk::Buffer b;
  const Status s = vk::createBuffer(d, request, &b);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message, context_->deviceName() + ": no host-visible memory type for the test buffer");
  EXPECT_EQ(b.buffer, VK_NULL_HANDLE) << "the buffer created first is destroyed again";
}

TEST_F(ResourcesTest, TimesASubmission) {
  if (!context_) return;
  const vk::ResourceDevice& d = context_->resources();
  uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(context_->physicalDevice(), &n, nullptr);
  std::vector<VkQueueFamilyProperties> families(n);
  vkGetPhysicalDeviceQueueFamilyProperties(context_->physicalDevice(), &n, families.data());
  const uint32_t valid_bits = families[context_->queueFamily()].timestampValidBits;
  if (valid_bits == 0) GTEST_SKIP() << "the queue family has no timestamps";
  vk::TimestampPool pool;
  ASSERT_TRUE(vk::createTimestampPool(d, 2, valid_bits, context_->properties().limits.timestampPeriod, &pool).ok());
  EXPECT_EQ(pool.count, 2u);
  ASSERT_TRUE(context_
                  ->submitAndWait([&](VkCommandBuffer cmd) {
                    vk::cmdResetTimestamps(d, cmd, pool);
                    vk::cmdWriteTimestamp(d, cmd, pool, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0);
                    vk::cmdWriteTimestamp(d, cmd, pool, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, 1);
                  })
                  .ok());
  double ms = -1;
  ASSERT_TRUE(vk::readTimestampMs(d, pool, 0, &ms).ok());
  EXPECT_GE(ms, 0.0);
  EXPECT_LT(ms, 10000.0);
  vk::destroyTimestampPool(d, &pool);
  EXPECT_EQ(pool.pool, VK_NULL_HANDLE);
}

}  // namespace
}  // namespace morph
