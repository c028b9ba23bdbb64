// morph/vk/allocation.h — the host's allocator for the device memory of
// plans, topologies and rigs (EmbedCreateInfo::buffer_allocator).
//
// A host that sub-allocates all device memory itself (VulkanMemoryAllocator
// and the like) fills a BufferAllocator: the library then asks it for every
// buffer range it needs instead of calling vkAllocateMemory, and gives each
// range back when the plan (topology, rig) is destroyed or its staging buffer
// released. Left empty (allocate null), the library allocates itself: one
// vkAllocateMemory per plan, topology or rig (one more while it is staged).
//
// Per plan the library asks for one range of device-local memory holding all
// of it; where the host returns that range mapped and host-coherent, the plan
// is written through the mapping, else the library asks for a second,
// host-visible range (the staging buffer, returned mapped) and the copy is
// recorded by cmdUpload (morph/vk/embed.h), the range given back by
// releaseStaging.
#pragma once

#include <vulkan/vulkan.h>

namespace morph::vk {

/// What the library asks for: a range of `size` bytes of a buffer created
/// with (at least) `usage`, in memory with all of `required` and, where the
/// host can, `preferred`, starting at a multiple of `alignment`.
struct AllocationRequest {
  VkDeviceSize size = 0;               ///< bytes the library uses, from the range's offset
  VkDeviceSize alignment = 256;        ///< the offset must be a multiple of this (256)
  VkBufferUsageFlags usage = 0;        ///< STORAGE_BUFFER | TRANSFER_SRC | TRANSFER_DST, or TRANSFER_SRC for staging
  VkMemoryPropertyFlags required = 0;  ///< DEVICE_LOCAL, or HOST_VISIBLE | HOST_COHERENT for staging
  /// HOST_VISIBLE | HOST_COHERENT where the library would map the plan
  /// (integrated, CPU, resizable BAR), else 0.
  VkMemoryPropertyFlags preferred = 0;
  const char* what = "";               ///< "the plan", "the staging buffer of the rig", … (valid during the call)
};

/// The range the host hands out: the library uses [offset, offset + size)
/// of `buffer` until it gives the range back through BufferAllocator::free.
struct BufferAllocation {
  VkBuffer buffer = VK_NULL_HANDLE;   ///< the host's buffer (not destroyed by the library)
  VkDeviceSize offset = 0;            ///< first byte of the range in `buffer`
  /// The range's first byte mapped into host memory, for as long as it is
  /// allocated, or null. Staging ranges must be mapped.
  void* mapped = nullptr;
  VkMemoryPropertyFlags flags = 0;    ///< the properties of the range's memory
  void* handle = nullptr;             ///< the host's own (a VmaAllocation, …), given back to free
};

/// The host's allocator. Both functions may be called from any thread that
/// calls upload, releaseStaging or a destructor; the library serialises
/// nothing. The allocator must outlive the Evaluator and everything it uploads.
struct BufferAllocator {
  void* user = nullptr;  ///< passed to both functions
  /// Fills *out and returns VK_SUCCESS, or returns an error (the upload then
  /// fails with "DEVICE: the host's allocator refused N bytes for WHAT
  /// (VkResult)"). Null: the library allocates itself.
  VkResult (*allocate)(void* user, const AllocationRequest& request, BufferAllocation* out) = nullptr;
  /// Gives back a range allocate returned; no command that uses it is pending.
  void (*free)(void* user, const BufferAllocation& allocation) = nullptr;
};

}  // namespace morph::vk
