// The descriptor sets of devices without VK_KHR_push_descriptor (or with
// EmbedCreateInfo::no_push_descriptor): each recorded binding takes a set
// from the current frame's pools; Evaluator::beginFrame moves on to the next
// frame's pools and resets them, the host having waited for the command
// buffers that frame recorded.
#include "evaluator_impl.h"

namespace morph::vk {
namespace {
constexpr uint32_t kSetsPerPool = 256;
constexpr uint32_t kBuffersPerSet = 8;  // the most bindings of a pipeline (the rig's)
}  // namespace

VkDescriptorSet Evaluator::Impl::allocateSet(VkDescriptorSetLayout layout) const {
  std::lock_guard<std::mutex> lock(pool_mutex);
  std::vector<VkDescriptorPool>& pools = frame_pools[current_frame];
  VkDescriptorSetAllocateInfo a{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  a.descriptorSetCount = 1;
  a.pSetLayouts = &layout;
  VkDescriptorSet set = VK_NULL_HANDLE;
  if (!pools.empty()) {
    a.descriptorPool = pools.back();
    if (vkAllocateDescriptorSets(info.device, &a, &set) == VK_SUCCESS) return set;
  }
  // The frame's pools are full (or there is none yet): one more.
  const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kSetsPerPool * kBuffersPerSet};
  VkDescriptorPoolCreateInfo ci{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  ci.maxSets = kSetsPerPool;
  ci.poolSizeCount = 1;
  ci.pPoolSizes = &size;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  if (vkCreateDescriptorPool(info.device, &ci, info.allocator, &pool) != VK_SUCCESS) return VK_NULL_HANDLE;
  setName(VK_OBJECT_TYPE_DESCRIPTOR_POOL, uint64_t(pool), "descriptor pool of frame " + std::to_string(current_frame));
  pools.push_back(pool);
  a.descriptorPool = pool;
  if (vkAllocateDescriptorSets(info.device, &a, &set) != VK_SUCCESS) return VK_NULL_HANDLE;
  return set;
}

void Evaluator::Impl::nextFrame() const {
  if (push) return;
  std::lock_guard<std::mutex> lock(pool_mutex);
  current_frame = (current_frame + 1) % frame_pools.size();
  for (VkDescriptorPool pool : frame_pools[current_frame]) vkResetDescriptorPool(info.device, pool, 0);
}

void Evaluator::Impl::destroyPools() {
  for (std::vector<VkDescriptorPool>& pools : frame_pools)
    for (VkDescriptorPool pool : pools) vkDestroyDescriptorPool(info.device, pool, info.allocator);
  frame_pools.clear();
}

}  // namespace morph::vk
