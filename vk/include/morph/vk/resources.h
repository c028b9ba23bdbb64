// morph/vk/resources.h — the Vulkan resources every part of the project makes
// alike: the memory-type search, buffers with their own memory, mapping, and
// timestamp queries.
//
// One implementation (vk/src/resources.cpp, compiled into morph_vk) for two
// kinds of caller: the embeddable library, which calls Vulkan only through its
// private function table (it defines no global vk* symbol), and the standalone
// context and the tools, which use volk's globals. So the helpers call only the
// entry points in ResourceFunctions, which each caller fills from its own
// loader: morph_vk from vkGetDeviceProcAddr (embed.cpp), morph_vk_util and
// the tools from volk (Context::resources(), morph/vk/context.h).
//
// Project-internal: not installed with morph::vk (vk/CMakeLists.txt).
#pragma once

// Vulkan's types only: the helpers call no vk* prototype. A caller using volk
// includes volk.h before this header.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>

#include "morph/status.h"

namespace morph::vk {

// The entry points of buffers, memory and mapping, and of timestamp queries.
#define MORPH_VK_MEMORY_FUNCTIONS(X) \
  X(vkCreateBuffer)                  \
  X(vkDestroyBuffer)                 \
  X(vkGetBufferMemoryRequirements)   \
  X(vkAllocateMemory)                \
  X(vkFreeMemory)                    \
  X(vkBindBufferMemory)              \
  X(vkMapMemory)                     \
  X(vkUnmapMemory)
#define MORPH_VK_TIMESTAMP_FUNCTIONS(X) \
  X(vkCreateQueryPool)                  \
  X(vkDestroyQueryPool)                 \
  X(vkCmdResetQueryPool)                \
  X(vkCmdWriteTimestamp)                \
  X(vkGetQueryPoolResults)

/// The Vulkan entry points the helpers below call, loaded by the caller. The
/// memory functions are required by every helper; the timestamp functions only
/// by the timestamp helpers (morph_vk leaves them null: it times nothing).
struct ResourceFunctions {
#define MORPH_DECLARE_RESOURCE_FUNCTION(name) PFN_##name name = nullptr;
  MORPH_VK_MEMORY_FUNCTIONS(MORPH_DECLARE_RESOURCE_FUNCTION)
  MORPH_VK_TIMESTAMP_FUNCTIONS(MORPH_DECLARE_RESOURCE_FUNCTION)
#undef MORPH_DECLARE_RESOURCE_FUNCTION
};

/// A device as the helpers see it: its entry points, handle, allocation
/// callbacks (may be null), memory types, and the name that starts every
/// failure message. A plain value: the owner of the device fills it once
/// (after creating the device) and it must not outlive the device.
struct ResourceDevice {
  ResourceFunctions fn;
  VkDevice device = VK_NULL_HANDLE;
  const VkAllocationCallbacks* allocator = nullptr;
  VkPhysicalDeviceMemoryProperties memory{};
  std::string name;
};

/// No memory type fits: findMemoryType's answer then.
constexpr uint32_t kNoMemoryType = UINT32_MAX;

/// The memory type to allocate from: the lowest index allowed by `type_bits`
/// (VkMemoryRequirements::memoryTypeBits) whose properties hold all of
/// `required` and all of `preferred`; failing that, the lowest allowed index
/// with all of `required`; failing that, kNoMemoryType. A pure function.
uint32_t findMemoryType(const VkPhysicalDeviceMemoryProperties& memory, uint32_t type_bits,
                        VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred = 0);

/// Bytes of a host-visible device-local heap above which it is taken for
/// resizable BAR (all of VRAM mapped) rather than the 256 MiB window a
/// discrete GPU without it exposes, which hosts keep for their own data.
constexpr VkDeviceSize kSmallBarHeapBytes = VkDeviceSize(256) << 20;

/// The memory type a plan (topology, rig) is written to through a mapping,
/// with no staged copy: the lowest index allowed by `type_bits` that is
/// DEVICE_LOCAL | HOST_VISIBLE | HOST_COHERENT, on a device of `device_type`
/// INTEGRATED_GPU or CPU (one memory), or whose heap is larger than
/// kSmallBarHeapBytes (resizable BAR); else kNoMemoryType: the plan then goes
/// to device-local memory through a staging buffer. A pure function.
uint32_t findMappedDeviceLocalType(const VkPhysicalDeviceMemoryProperties& memory, uint32_t type_bits,
                                   VkPhysicalDeviceType device_type);

/// A short name of a VkResult for messages: "VK_ERROR_OUT_OF_DEVICE_MEMORY",
/// "VK_ERROR_DEVICE_LOST: the device was lost", …, else "VkResult error". A
/// pure function; the string is static.
const char* resultName(VkResult result);

/// Allocates `requirements.size` bytes of the memory type that
/// findMemoryType(device.memory, requirements.memoryTypeBits, required,
/// preferred) picks, into *out (the caller owns it: vkFreeMemory, or
/// destroyBuffer when bound to a Buffer). *type_flags, if given, receives that
/// type's property flags. Fails, leaving *out untouched, with "NAME: no
/// [host-visible ]memory type for WHAT" or "NAME: cannot allocate N bytes for
/// WHAT (VkResult)"; `what` names the memory's use in those messages.
Status allocateMemory(const ResourceDevice& device, const VkMemoryRequirements& requirements,
                      VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred, const std::string& what,
                      VkDeviceMemory* out, VkMemoryPropertyFlags* type_flags = nullptr);

/// A buffer bound to a memory block of its own, created by createBuffer and
/// owned by whoever holds it, until destroyBuffer.
struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize size = 0;              ///< the bytes asked for (the buffer has at least 16)
  VkMemoryPropertyFlags flags = 0;    ///< the properties of the memory type it got
  void* mapped = nullptr;             ///< the whole memory, while mapped (mapBuffer)
};

/// What createBuffer makes.
struct BufferRequest {
  VkDeviceSize size = 0;                  ///< bytes; a buffer of at least 16 is created (for size 0 too)
  VkBufferUsageFlags usage = 0;           ///< exclusive sharing always
  VkMemoryPropertyFlags required = 0;     ///< the memory type must have these…
  VkMemoryPropertyFlags preferred = 0;    ///< …and these if any allowed type has both
  std::string what = "a buffer";          ///< its use, for the failure messages
};

/// Creates a buffer of max(request.size, 16) bytes, allocates its memory
/// (allocateMemory) and binds it, into *out, which the caller then owns. On
/// failure whatever was created is destroyed again, *out is left empty and the
/// message names the device, the step, the size and `what`: "NAME: cannot
/// create a buffer of N bytes for WHAT (VkResult)", the messages of
/// allocateMemory, "NAME: cannot bind the memory of WHAT (VkResult)".
Status createBuffer(const ResourceDevice& device, const BufferRequest& request, Buffer* out);

/// Maps the whole memory of `buffer` (host-visible memory only) and sets
/// buffer->mapped. Fails with "NAME: cannot map the memory of WHAT (VkResult)",
/// buffer->mapped left null.
Status mapBuffer(const ResourceDevice& device, const std::string& what, Buffer* buffer);

/// Unmaps the memory mapBuffer mapped and clears buffer->mapped; nothing if it
/// is not mapped.
void unmapBuffer(const ResourceDevice& device, Buffer* buffer);

/// Copies `bytes` bytes from `data` to the start of `buffer` (host-visible,
/// host-coherent memory, not mapped): map, copy, unmap; bytes ≤ buffer.size,
/// `data` may be null when bytes is 0. Fails as mapBuffer does.
Status writeBuffer(const ResourceDevice& device, const std::string& what, const Buffer& buffer, const void* data,
                   VkDeviceSize bytes);

/// Destroys `buffer` and frees `memory` (either may be null; memory still
/// mapped is unmapped by the freeing). The caller must know that no pending
/// command uses them.
void destroyBuffer(const ResourceDevice& device, VkBuffer buffer, VkDeviceMemory memory);

/// destroyBuffer of buffer's handles, then *buffer = Buffer{}.
void destroyBuffer(const ResourceDevice& device, Buffer* buffer);

/// A timestamp query pool and how to read its ticks.
struct TimestampPool {
  VkQueryPool pool = VK_NULL_HANDLE;
  uint32_t count = 0;       ///< queries in the pool
  uint32_t valid_bits = 0;  ///< the queue family's timestampValidBits
  double period_ns = 0;     ///< VkPhysicalDeviceLimits::timestampPeriod
};

/// The milliseconds from tick `begin` to tick `end` of a timestamp counter of
/// `valid_bits` bits (1 to 64) that wraps past its top: ((end − begin) mod
/// 2^valid_bits) × period_ns × 1e-6, both ticks masked to valid_bits first. A
/// pure function.
double timestampMs(uint64_t begin, uint64_t end, uint32_t valid_bits, double period_ns);

/// Creates a pool of `count` timestamp queries into *out, which the caller
/// owns (destroyTimestampPool). `valid_bits` and `period_ns` are the queue
/// family's timestampValidBits and the device's timestampPeriod: the caller
/// checks them (non-zero) first, as only it knows what a missing timer stops.
/// Needs the timestamp functions. Fails with "NAME: cannot create a timestamp
/// query pool (VkResult)".
Status createTimestampPool(const ResourceDevice& device, uint32_t count, uint32_t valid_bits, double period_ns,
                           TimestampPool* out);

/// Destroys the pool (if any) and clears *pool.
void destroyTimestampPool(const ResourceDevice& device, TimestampPool* pool);

/// Records the reset of every query of `pool` into `cmd` (outside a render
/// pass, before the first cmdWriteTimestamp of the submission).
void cmdResetTimestamps(const ResourceDevice& device, VkCommandBuffer cmd, const TimestampPool& pool);

/// Records a timestamp write of query `query` (< pool.count) once the commands
/// before it have passed `stage`.
void cmdWriteTimestamp(const ResourceDevice& device, VkCommandBuffer cmd, const TimestampPool& pool,
                       VkPipelineStageFlagBits stage, uint32_t query);

/// Waits for the queries `first` and `first` + 1 (< pool.count) of `pool`,
/// written by a submission the caller has made, and sets *ms to the time from
/// the first to the second: timestampMs(tick first, tick first + 1,
/// pool.valid_bits, pool.period_ns). Fails with "NAME: cannot read the
/// timestamps (VkResult)", *ms untouched.
Status readTimestampMs(const ResourceDevice& device, const TimestampPool& pool, uint32_t first, double* ms);

}  // namespace morph::vk
