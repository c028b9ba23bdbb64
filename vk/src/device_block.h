// vk/src/device_block.h — the device memory of a plan, a topology or a rig:
// one buffer holding all of its parts (records, axis words, targets, …), each
// at a multiple of 256 bytes, in one allocation; written through a mapping
// where device-local memory is host-visible (integrated GPUs, CPUs, resizable
// BAR), else kept in a staging buffer until the host records the copy
// (cmdUpload) and, once that has completed, releases it. Not installed.
#pragma once

#include "evaluator_impl.h"

namespace morph::vk {

/// Every part starts at a multiple of this (the largest
/// minStorageBufferOffsetAlignment Vulkan allows), so that bindings may start
/// at any part plus a multiple of 256 bytes.
constexpr VkDeviceSize kPartAlignment = 256;

/// One part's contents: `bytes` bytes at `data` (null: zeros).
struct BlockPart {
  const void* data = nullptr;
  VkDeviceSize bytes = 0;
};

/// A block of parts on the device. Owned by the GpuPlan, GpuTopology or GpuRig
/// that holds it; freed by destroyBlock.
struct DeviceBlock {
  static constexpr int kMaxParts = 8;
  VkBuffer buffer = VK_NULL_HANDLE;            ///< the block's buffer
  VkDeviceMemory memory = VK_NULL_HANDLE;      ///< its one allocation
  VkDeviceSize size = 0;                       ///< bytes of all parts, padded
  VkDeviceSize offset[kMaxParts] = {};         ///< where each part starts in `buffer`
  VkDeviceSize range[kMaxParts] = {};          ///< each part's bytes, at least 16 (a binding's range)
  int parts = 0;
  /// The staged path: the host-visible copy of the contents, from byte
  /// staging_offset of `staging`, until releaseStaging; null on the mapped
  /// path and after the release.
  VkBuffer staging = VK_NULL_HANDLE;
  VkDeviceMemory staging_memory = VK_NULL_HANDLE;
  VkDeviceSize staging_offset = 0;
  bool staged = false;  ///< made on the staged path (cmdUpload records a copy)
  /// With EmbedCreateInfo::buffer_allocator: the host's ranges holding the
  /// block and its staging copy (buffer null when there is none); `memory`
  /// and `staging_memory` then stay null.
  BufferAllocation host, host_staging;
};

/// Creates the block of `count` parts (≤ DeviceBlock::kMaxParts), usable as
/// storage buffers, transfer source and destination, into *out (destroyBlock
/// it, also after a failure): from the host's BufferAllocator when the
/// create-info has one, else a buffer and an allocation of its own. `what`
/// names it in failure messages.
Status createBlock(const Evaluator::Impl& m, const char* what, const BlockPart* parts, int count, DeviceBlock* out);

/// Records, on the whole block, a barrier from COMPUTE_SHADER | TRANSFER
/// (TRANSFER_WRITE) to TRANSFER (TRANSFER_WRITE), the copy of the staging
/// buffer into the block, and a barrier from TRANSFER (TRANSFER_WRITE) to
/// COMPUTE_SHADER | TRANSFER (SHADER_READ | TRANSFER_WRITE); nothing on the
/// mapped path or once the staging buffer is released.
void cmdUploadBlock(const Evaluator::Impl& m, VkCommandBuffer cmd, const DeviceBlock& block);

/// Frees the staging buffer (the host knows the copy has completed).
void releaseStaging(const Evaluator::Impl& m, DeviceBlock* block);

/// Frees the staging buffer, the buffer and the memory.
void destroyBlock(const Evaluator::Impl& m, DeviceBlock* block);

}  // namespace morph::vk
