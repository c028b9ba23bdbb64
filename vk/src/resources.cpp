// The Vulkan resources of morph/vk/resources.h. Part of morph_vk: no
// prototypes, every call goes through the caller's ResourceFunctions.
#define VK_NO_PROTOTYPES
#include "morph/vk/resources.h"

#include <algorithm>
#include <cstring>

namespace morph::vk {
namespace {

Status failure(const ResourceDevice& device, const std::string& what, VkResult result) {
  return Status::failure(device.name + ": " + what + " (" + resultName(result) + ")");
}

}  // namespace

uint32_t findMemoryType(const VkPhysicalDeviceMemoryProperties& memory, uint32_t type_bits,
                        VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred) {
  const uint32_t count = std::min<uint32_t>(memory.memoryTypeCount, VK_MAX_MEMORY_TYPES);
  for (VkMemoryPropertyFlags want : {required | preferred, required})
    for (uint32_t i = 0; i < count; ++i)
      if ((type_bits & (1u << i)) && (memory.memoryTypes[i].propertyFlags & want) == want) return i;
  return kNoMemoryType;
}

uint32_t findMappedDeviceLocalType(const VkPhysicalDeviceMemoryProperties& memory, uint32_t type_bits,
                                   VkPhysicalDeviceType device_type) {
  constexpr VkMemoryPropertyFlags kWant = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT | VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                          VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  const bool unified = device_type == VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU || device_type == VK_PHYSICAL_DEVICE_TYPE_CPU;
  const uint32_t count = std::min<uint32_t>(memory.memoryTypeCount, VK_MAX_MEMORY_TYPES);
  for (uint32_t i = 0; i < count; ++i) {
    const VkMemoryType& type = memory.memoryTypes[i];
    if (!(type_bits & (1u << i)) || (type.propertyFlags & kWant) != kWant) continue;
    if (unified || (type.heapIndex < VK_MAX_MEMORY_HEAPS && memory.memoryHeaps[type.heapIndex].size > kSmallBarHeapBytes))
      return i;
  }
  return kNoMemoryType;
}

const char* resultName(VkResult result) {
  switch (result) {
    case VK_ERROR_DEVICE_LOST: return "VK_ERROR_DEVICE_LOST: the device was lost";
    case VK_ERROR_OUT_OF_DEVICE_MEMORY: return "VK_ERROR_OUT_OF_DEVICE_MEMORY";
    case VK_ERROR_OUT_OF_HOST_MEMORY: return "VK_ERROR_OUT_OF_HOST_MEMORY";
    case VK_ERROR_INITIALIZATION_FAILED: return "VK_ERROR_INITIALIZATION_FAILED";
    case VK_ERROR_INCOMPATIBLE_DRIVER: return "VK_ERROR_INCOMPATIBLE_DRIVER";
    case VK_ERROR_MEMORY_MAP_FAILED: return "VK_ERROR_MEMORY_MAP_FAILED";
    case VK_TIMEOUT: return "VK_TIMEOUT";
    case VK_NOT_READY: return "VK_NOT_READY";
    default: return "VkResult error";
  }
}

Status allocateMemory(const ResourceDevice& device, const VkMemoryRequirements& requirements,
                      VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred, const std::string& what,
                      VkDeviceMemory* out, VkMemoryPropertyFlags* type_flags) {
  const uint32_t type = findMemoryType(device.memory, requirements.memoryTypeBits, required, preferred);
  if (type == kNoMemoryType) {
    const bool host = (required & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) != 0;
    return Status::failure(device.name + ": no " + (host ? "host-visible " : "") + "memory type for " + what);
  }
  VkMemoryAllocateInfo a{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  a.allocationSize = requirements.size;
  a.memoryTypeIndex = type;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  if (VkResult r = device.fn.vkAllocateMemory(device.device, &a, device.allocator, &memory); r != VK_SUCCESS)
    return failure(device, "cannot allocate " + std::to_string(requirements.size) + " bytes for " + what, r);
  *out = memory;
  if (type_flags) *type_flags = device.memory.memoryTypes[type].propertyFlags;
  return Status::success();
}

Status createBuffer(const ResourceDevice& device, const BufferRequest& request, Buffer* out) {
  const ResourceFunctions& fn = device.fn;
  Buffer b;
  b.size = request.size;
  VkBufferCreateInfo ci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  ci.size = std::max<VkDeviceSize>(request.size, 16);
  ci.usage = request.usage;
  ci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  if (VkResult r = fn.vkCreateBuffer(device.device, &ci, device.allocator, &b.buffer); r != VK_SUCCESS)
    return failure(device, "cannot create a buffer of " + std::to_string(request.size) + " bytes for " + request.what,
                   r);
  VkMemoryRequirements req;
  fn.vkGetBufferMemoryRequirements(device.device, b.buffer, &req);
  Status s = allocateMemory(device, req, request.required, request.preferred, request.what, &b.memory, &b.flags);
  if (s) {
    if (VkResult r = fn.vkBindBufferMemory(device.device, b.buffer, b.memory, 0); r != VK_SUCCESS)
      s = failure(device, "cannot bind the memory of " + request.what, r);
  }
  if (!s) {
    destroyBuffer(device, &b);
    return s;
  }
  *out = b;
  return Status::success();
}

Status mapBuffer(const ResourceDevice& device, const std::string& what, Buffer* buffer) {
  void* mapped = nullptr;
  if (VkResult r = device.fn.vkMapMemory(device.device, buffer->memory, 0, VK_WHOLE_SIZE, 0, &mapped);
      r != VK_SUCCESS)
    return failure(device, "cannot map the memory of " + what, r);
  buffer->mapped = mapped;
  return Status::success();
}

void unmapBuffer(const ResourceDevice& device, Buffer* buffer) {
  if (!buffer->mapped) return;
  device.fn.vkUnmapMemory(device.device, buffer->memory);
  buffer->mapped = nullptr;
}

Status writeBuffer(const ResourceDevice& device, const std::string& what, const Buffer& buffer, const void* data,
                   VkDeviceSize bytes) {
  Buffer b = buffer;
  if (Status s = mapBuffer(device, what, &b); !s) return s;
  if (bytes) std::memcpy(b.mapped, data, size_t(bytes));
  unmapBuffer(device, &b);
  return Status::success();
}

void destroyBuffer(const ResourceDevice& device, VkBuffer buffer, VkDeviceMemory memory) {
  if (buffer) device.fn.vkDestroyBuffer(device.device, buffer, device.allocator);
  if (memory) device.fn.vkFreeMemory(device.device, memory, device.allocator);
}

void destroyBuffer(const ResourceDevice& device, Buffer* buffer) {
  destroyBuffer(device, buffer->buffer, buffer->memory);
  *buffer = Buffer{};
}

double timestampMs(uint64_t begin, uint64_t end, uint32_t valid_bits, double period_ns) {
  const uint64_t mask = valid_bits >= 64 ? ~uint64_t(0) : (uint64_t(1) << valid_bits) - 1;
  const uint64_t delta = ((end & mask) - (begin & mask)) & mask;  // wraps at valid_bits
  return double(delta) * period_ns * 1e-6;
}

Status createTimestampPool(const ResourceDevice& device, uint32_t count, uint32_t valid_bits, double period_ns,
                           TimestampPool* out) {
  VkQueryPoolCreateInfo q{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  q.queryType = VK_QUERY_TYPE_TIMESTAMP;
  q.queryCount = count;
  TimestampPool p;
  if (VkResult r = device.fn.vkCreateQueryPool(device.device, &q, device.allocator, &p.pool); r != VK_SUCCESS)
    return failure(device, "cannot create a timestamp query pool", r);
  p.count = count;
  p.valid_bits = valid_bits;
  p.period_ns = period_ns;
  *out = p;
  return Status::success();
}

void destroyTimestampPool(const ResourceDevice& device, TimestampPool* pool) {
  if (pool->pool) device.fn.vkDestroyQueryPool(device.device, pool->pool, device.allocator);
  *pool = TimestampPool{};
}

void cmdResetTimestamps(const ResourceDevice& device, VkCommandBuffer cmd, const TimestampPool& pool) {
  device.fn.vkCmdResetQueryPool(cmd, pool.pool, 0, pool.count);
}

void cmdWriteTimestamp(const ResourceDevice& device, VkCommandBuffer cmd, const TimestampPool& pool,
                       VkPipelineStageFlagBits stage, uint32_t query) {
  device.fn.vkCmdWriteTimestamp(cmd, stage, pool.pool, query);
}

Status readTimestampMs(const ResourceDevice& device, const TimestampPool& pool, uint32_t first, double* ms) {
  uint64_t ticks[2] = {0, 0};
  VkResult r = device.fn.vkGetQueryPoolResults(device.device, pool.pool, first, 2, sizeof ticks, ticks,
                                               sizeof(uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT);
  if (r != VK_SUCCESS) return failure(device, "cannot read the timestamps", r);
  *ms = timestampMs(ticks[0], ticks[1], pool.valid_bits, pool.period_ns);
  return Status::success();
}

}  // namespace morph::vk
