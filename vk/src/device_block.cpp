// The device memory of plans, topologies and rigs (device_block.h).
#include "device_block.h"

namespace morph::vk {
namespace {

// A buffer of `size` bytes, unbound, into *out.
Status makeBuffer(const Evaluator::Impl& m, const std::string& what, VkDeviceSize size, VkBufferUsageFlags usage,
                  VkBuffer* out) {
  VkBufferCreateInfo ci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  ci.size = size;
  ci.usage = usage;
  ci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  const ResourceDevice& d = m.resources;
  if (VkResult r = d.fn.vkCreateBuffer(d.device, &ci, d.allocator, out); r != VK_SUCCESS)
    return Status::failure(m.name + ": cannot create a buffer of " + std::to_string(size) + " bytes for " + what +
                           " (" + resultName(r) + ")");
  return Status::success();
}

// Writes the parts at `start` (the block's first byte, mapped), padding zeroed.
void fill(char* start, const DeviceBlock& block, const BlockPart* parts) {
  for (int i = 0; i < block.parts; ++i) {
    char* at = start + (block.offset[i] - block.offset[0]);
    const VkDeviceSize end = i + 1 < block.parts ? block.offset[i + 1] : block.offset[0] + block.size;
    const VkDeviceSize filled = parts[i].data ? parts[i].bytes : 0;
    if (filled) std::memcpy(at, parts[i].data, size_t(filled));
    std::memset(at + filled, 0, size_t(end - block.offset[i] - filled));
  }
}

// Allocates memory of type `type` for `buffer`, binds it and, with `parts`,
// writes them through a mapping.
Status bindAndFill(const Evaluator::Impl& m, const std::string& what, VkBuffer buffer, uint32_t type,
                   VkDeviceMemory* memory, const DeviceBlock& block, const BlockPart* parts) {
  const ResourceDevice& d = m.resources;
  VkMemoryRequirements req;
  d.fn.vkGetBufferMemoryRequirements(d.device, buffer, &req);
  VkMemoryAllocateInfo a{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  a.allocationSize = req.size;
  a.memoryTypeIndex = type;
  if (VkResult r = d.fn.vkAllocateMemory(d.device, &a, d.allocator, memory); r != VK_SUCCESS)
    return Status::failure(m.name + ": cannot allocate " + std::to_string(req.size) + " bytes for " + what + " (" +
                           resultName(r) + ")");
  m.setName(VK_OBJECT_TYPE_BUFFER, uint64_t(buffer), what);
  m.setName(VK_OBJECT_TYPE_DEVICE_MEMORY, uint64_t(*memory), what);
  if (VkResult r = d.fn.vkBindBufferMemory(d.device, buffer, *memory, 0); r != VK_SUCCESS)
    return Status::failure(m.name + ": cannot bind the memory of " + what + " (" + resultName(r) + ")");
  if (!parts) return Status::success();
  void* mapped = nullptr;
  if (VkResult r = d.fn.vkMapMemory(d.device, *memory, 0, VK_WHOLE_SIZE, 0, &mapped); r != VK_SUCCESS)
    return Status::failure(m.name + ": cannot map the memory of " + what + " (" + resultName(r) + ")");
  fill(static_cast<char*>(mapped), block, parts);
  d.fn.vkUnmapMemory(d.device, *memory);
  return Status::success();
}

constexpr VkMemoryPropertyFlags kHostCoherent = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
constexpr VkBufferUsageFlags kBlockUsage =
    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;

// A range of the host's allocator into *out, or its refusal's message.
Status hostRange(const Evaluator::Impl& m, const std::string& what, AllocationRequest request, BufferAllocation* out) {
  request.what = what.c_str();
  const BufferAllocator& a = m.info.buffer_allocator;
  BufferAllocation got;
  if (VkResult r = a.allocate(a.user, request, &got); r != VK_SUCCESS || !got.buffer)
    return Status::failure(m.name + ": the host's allocator refused " + std::to_string(request.size) + " bytes for " +
                           what + " (" + (r != VK_SUCCESS ? resultName(r) : "no buffer") + ")");
  *out = got;
  return Status::success();
}

// The block in the host's ranges: mapped where the host's range is, else staged.
Status createHostBlock(const Evaluator::Impl& m, const char* what, const BlockPart* parts, DeviceBlock* out) {
  DeviceBlock& b = *out;
  const bool mappable = !m.info.staged_upload &&
                        findMappedDeviceLocalType(m.resources.memory, ~0u, m.properties.deviceType) != kNoMemoryType;
  AllocationRequest request;
  request.size = b.size;
  request.alignment = kPartAlignment;
  request.usage = kBlockUsage;
  request.required = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
  request.preferred = mappable ? kHostCoherent : 0;
  if (Status s = hostRange(m, what, request, &b.host); !s) return s;
  b.buffer = b.host.buffer;
  for (int i = 0; i < b.parts; ++i) b.offset[i] += b.host.offset;
  if (!m.info.staged_upload && b.host.mapped && (b.host.flags & kHostCoherent) == kHostCoherent) {
    fill(static_cast<char*>(b.host.mapped), b, parts);
    return Status::success();
  }
  b.staged = true;
  const std::string staging = std::string("the staging buffer of ") + what;
  request.usage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
  request.required = kHostCoherent;
  request.preferred = 0;
  if (Status s = hostRange(m, staging, request, &b.host_staging); !s) return s;
  if (!b.host_staging.mapped || (b.host_staging.flags & kHostCoherent) != kHostCoherent)
    return Status::failure(m.name + ": the host's allocator returned " + staging + " unmapped or not host-coherent");
  b.staging = b.host_staging.buffer;
  b.staging_offset = b.host_staging.offset;
  fill(static_cast<char*>(b.host_staging.mapped), b, parts);
  return Status::success();
}

// The memory type for a buffer of `type_bits` holding `required`, else the
// message naming what lacks it.
Status memoryType(const Evaluator::Impl& m, const std::string& what, uint32_t type_bits,
                  VkMemoryPropertyFlags required, uint32_t* type) {
  *type = findMemoryType(m.resources.memory, type_bits, required);
  if (*type != kNoMemoryType) return Status::success();
  const bool host = (required & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) != 0;
  return Status::failure(m.name + ": no " + (host ? "host-visible " : "device-local ") + "memory type for " + what);
}

}  // namespace

Status createBlock(const Evaluator::Impl& m, const char* what, const BlockPart* parts, int count, DeviceBlock* out) {
  DeviceBlock& b = *out;
  b.parts = count;
  VkDeviceSize at = 0;
  for (int i = 0; i < count; ++i) {
    b.offset[i] = at;
    b.range[i] = std::max<VkDeviceSize>(parts[i].bytes, 16);
    at += (b.range[i] + kPartAlignment - 1) / kPartAlignment * kPartAlignment;
  }
  b.size = at;
  if (m.info.buffer_allocator.allocate) return createHostBlock(m, what, parts, out);
  const ResourceDevice& d = m.resources;
  if (Status s = makeBuffer(m, what, b.size, kBlockUsage, &b.buffer); !s) return s;
  VkMemoryRequirements req;
  d.fn.vkGetBufferMemoryRequirements(d.device, b.buffer, &req);
  uint32_t type = m.info.staged_upload ? kNoMemoryType
                                       : findMappedDeviceLocalType(d.memory, req.memoryTypeBits, m.properties.deviceType);
  if (type != kNoMemoryType) return bindAndFill(m, what, b.buffer, type, &b.memory, b, parts);
  // Staged: the block in device-local memory, its contents in a staging buffer.
  b.staged = true;
  if (Status s = memoryType(m, what, req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, &type); !s) return s;
  if (Status s = bindAndFill(m, what, b.buffer, type, &b.memory, b, nullptr); !s) return s;
  const std::string staging = std::string("the staging buffer of ") + what;
  if (Status s = makeBuffer(m, staging, b.size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, &b.staging); !s) return s;
  d.fn.vkGetBufferMemoryRequirements(d.device, b.staging, &req);
  if (Status s = memoryType(m, staging, req.memoryTypeBits, kHostCoherent, &type); !s) return s;
  return bindAndFill(m, staging, b.staging, type, &b.staging_memory, b, parts);
}

void cmdUploadBlock(const Evaluator::Impl& m, VkCommandBuffer cmd, const DeviceBlock& block) {
  if (!block.staging) return;
  constexpr VkPipelineStageFlags kStages = VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT;
  VkBufferMemoryBarrier b{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
  b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.buffer = block.buffer;
  b.offset = block.offset[0];
  b.size = block.size;
  // A copy recorded again (before the release) waits for the dispatches that
  // read the block and the weight updates that wrote it…
  b.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  b.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  m.vkCmdPipelineBarrier(cmd, kStages, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 1, &b, 0, nullptr);
  const VkBufferCopy region{block.staging_offset, block.offset[0], block.size};
  m.vkCmdCopyBuffer(cmd, block.staging, block.buffer, 1, &region);
  // … and the dispatches and weight updates after it see the copy.
  b.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
  m.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, kStages, 0, 0, nullptr, 1, &b, 0, nullptr);
}

void releaseStaging(const Evaluator::Impl& m, DeviceBlock* block) {
  const BufferAllocator& a = m.info.buffer_allocator;
  if (block->host_staging.buffer) a.free(a.user, block->host_staging);
  else destroyBuffer(m.resources, block->staging, block->staging_memory);
  block->host_staging = BufferAllocation{};
  block->staging = VK_NULL_HANDLE;
  block->staging_memory = VK_NULL_HANDLE;
}

void destroyBlock(const Evaluator::Impl& m, DeviceBlock* block) {
  releaseStaging(m, block);
  const BufferAllocator& a = m.info.buffer_allocator;
  if (block->host.buffer) a.free(a.user, block->host);
  else destroyBuffer(m.resources, block->buffer, block->memory);
  *block = DeviceBlock{};
}

}  // namespace morph::vk
