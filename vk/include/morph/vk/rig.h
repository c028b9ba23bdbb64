// morph/vk/rig.h — evaluating a face rig (morph/rig.h) on the GPU inside a
// host renderer: one dispatch per frame for all targets (one per chunk of
// vertices past maxStorageBufferRange).
//
// A sibling of morph/vk/embed.h with the same contract: a RigEvaluator borrows
// an Evaluator's device and function table (the Evaluator must outlive it and
// every GpuRig), defines no global vk* symbol, records into the caller's
// command buffer and never submits or waits. Requirements on the device are
// the Evaluator's.
//
// ## The kernels (shaders/rig.comp, shaders/rig_linear.comp)
// One invocation per vertex of the rig over its entries, vertex-major
// (morph/rig_layout.h): only the vertices a target moves have an entry for
// it; an inactive target (w ≤ 0) costs a branch. No float atomics: each
// vertex is summed by one invocation in the CPU reference's order, so the
// result equals morph::evaluateRig / evaluateRigLinear within
// morph/vk/rig_tolerance.h (bit for bit where a vertex has one active target
// at w ≥ 1, or none).
//   RigKernel::Arc     the rig's method (paper, uniform, linear, keyed) per target
//   RigKernel::Linear  the baseline: classic blend shapes, P + Σ w_k (P'_k − P)
//
// ## Synchronisation contract of cmdEvaluate
// - Weights: the call copies `weights` (as morph/rig_layout.h MorphRigWeight:
//   with each target's segment and local time) into the command buffer
//   (vkCmdUpdateBuffer into the GpuRig's weight buffer) when it is recorded;
//   the caller's array may be reused at once. Around the update it records a
//   barrier from COMPUTE_SHADER / SHADER_READ to TRANSFER / TRANSFER_WRITE (an
//   earlier frame's dispatch of this rig has read its weights before they are
//   overwritten) and one from TRANSFER / TRANSFER_WRITE to COMPUTE_SHADER /
//   SHADER_READ. So a GpuRig may be recorded any number of times into command
//   buffers of one queue; it must not be in use on two queues at once.
// - Output: the same two barriers as Evaluator::cmdEvaluate on
//   [offset, offset + 16·vertexCount()): before, earlier vertex fetch, shader
//   reads and writes of the range finish; after, the range holds the positions
//   (vec4: xyz, w = 1; stride 16) and is ready for vertex-attribute, shader,
//   transfer and host reads (the host after the caller's fence).
// - The layout overload (morph/vk/vertex_layout.h) records the same barriers
//   on the vertices' range of the host's interleaved vertex buffer; the one
//   after is what a draw from it needs.
// - The call changes the bound compute pipeline and push constants.
// - The GpuRig's buffers must stay alive until the command buffer completes.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "morph/rig.h"
#include "morph/status.h"
#include "morph/vk/embed.h"

namespace morph::vk {

/// Which rig kernel cmdEvaluate records.
enum class RigKernel {
  Arc,     ///< every target on its own plan's arc (the rig's method)
  Linear,  ///< baseline: classic blend shapes over the same entries
};

class RigEvaluator;

/// A rig in device memory: the vertex-major entries, the neutral positions
/// and the weights, in one buffer and one allocation of device-local memory,
/// written through a mapping or staged for RigEvaluator::cmdUpload as a
/// GpuPlan is (morph/vk/embed.h). Created by RigEvaluator::upload; owns its
/// buffers and memory; must not outlive the RigEvaluator that made it.
class GpuRig {
 public:
  ~GpuRig();
  GpuRig(const GpuRig&) = delete;
  GpuRig& operator=(const GpuRig&) = delete;
  uint32_t vertexCount() const { return vertices_; }
  uint32_t targetCount() const { return targets_; }
  uint32_t entryCount() const { return entries_; }
  Evaluation method() const { return method_; }
  /// Whether the rig waits in a staging buffer for RigEvaluator::cmdUpload
  /// (as GpuPlan::staged).
  bool staged() const;
  /// Frees the staging buffer once the command buffer with cmdUpload has
  /// completed (as GpuPlan::releaseStaging).
  void releaseStaging();
  /// Records per entry: K for a keyed rig (Rig::segments), else 1.
  uint32_t segments() const { return segments_; }
  /// Bytes the arc kernel reads per entry of an active target (record 32,
  /// axis word 4, entry index 4; one segment's of a keyed rig; the target P'
  /// only at w ≥ 1), and the linear kernel (P' 16, entry index 4).
  static constexpr uint32_t kArcBytesPerEntry = 40;
  static constexpr uint32_t kLinearBytesPerEntry = 20;
  /// Maximum number of targets (their 16-byte weights, morph/rig_layout.h
  /// MorphRigWeight, go in four vkCmdUpdateBuffer calls at most).
  static constexpr uint32_t kMaxTargets = 16384;

  /// A range of vertices bound and dispatched together: its entries, from a
  /// multiple of 64 at or below its first vertex's, fit one storage-buffer
  /// binding (maxStorageBufferRange).
  struct Chunk {
    uint32_t first_vertex = 0, vertices = 0;
    uint64_t entry_base = 0;   ///< first entry bound
    uint64_t entries = 0;      ///< entries bound, from entry_base to the chunk's last
    uint64_t offset_word = 0;  ///< where its relative vertex offsets start in the offsets buffer
  };
  /// The chunks a frame binds: one for a rig whose records fit one binding
  /// (on lavapipe, 128 MiB: about 4.2 million entries), more past that; none
  /// for a rig without vertices.
  size_t chunkCount() const { return chunks_.size(); }

 private:
  friend class RigEvaluator;
  GpuRig() = default;
  const RigEvaluator* owner_ = nullptr;
  uint32_t vertices_ = 0, targets_ = 0, entries_ = 0;
  Evaluation method_ = Evaluation::Uniform;
  uint32_t segments_ = 1;
  static constexpr int kParts = 7;  // records, axes, targets, offsets, entry targets, weights, neutral
  std::vector<Chunk> chunks_;
  std::unique_ptr<DeviceBlock> block_;
};

/// The rig pipelines on an Evaluator's borrowed device.
class RigEvaluator {
 public:
  /// Builds the two rig pipelines with `evaluator`'s device and function
  /// table. Fails with a message naming the device.
  static Status create(const Evaluator& evaluator, std::unique_ptr<RigEvaluator>* out);
  ~RigEvaluator();
  RigEvaluator(const RigEvaluator&) = delete;
  RigEvaluator& operator=(const RigEvaluator&) = delete;

  /// Copies the rig, vertex-major (morph/rig.h rigVertexMajor: a keyed rig's
  /// K segments of every entry, all of them), into a new device buffer,
  /// through a mapping or into a staging buffer for cmdUpload, as
  /// Evaluator::upload does a plan (no commands). Buffers larger than the device's
  /// maxStorageBufferRange are bound in chunks of vertices (GpuRig::Chunk; the
  /// records, 32·K bytes per entry, are the largest: 128 MiB on lavapipe is
  /// about 4.2 million entries, 2.1 million for K = 2). Fails, naming the device, on
  /// an allocation the device refuses (a buffer above maxBufferSize or
  /// maxMemoryAllocationSize, or memory the device lacks), more than
  /// GpuRig::kMaxTargets targets, 2^32 − 1 or more vertices or entries, or
  /// 16 consecutive vertices with more entries than one binding holds.
  Status upload(const Rig& rig, std::unique_ptr<GpuRig>* out) const;

  /// Records one frame of `rig` for `weights` (rig.targetCount() floats; ≤ 0
  /// or NaN inactive, ≥ 1 the whole target; for a keyed rig each target's
  /// segment and local time are computed here, once per target, and travel
  /// with the weights) into `cmd` (recording, outside a
  /// render pass, on a queue of the Evaluator's family): vertexCount() vec4
  /// positions at `output` + `offset` (a multiple of
  /// minStorageBufferOffsetAlignment and of 16). One binding set and
  /// dispatch per GpuRig::Chunk, and several dispatches past
  /// maxComputeWorkGroupCount[0] workgroups. See the
  /// synchronisation contract above. A rig of 0 vertices records nothing.
  void cmdEvaluate(VkCommandBuffer cmd, const GpuRig& rig, const float* weights, VkBuffer output,
                   VkDeviceSize offset, RigKernel kernel = RigKernel::Arc) const;

  /// The same frame (RigKernel::Arc) into the host's interleaved vertex
  /// buffer (morph/vk/vertex_layout.h): each vertex's position as 3 or 4
  /// floats at `out.offset + v·out.stride + out.position_offset`, the other
  /// bytes untouched, the vec4 overload's values bit for bit; the same
  /// weight update and the two output barriers on the vertices' range, after
  /// which the buffer is ready for vertex fetch. Fails, recording nothing,
  /// when Evaluator::checkLayout(out, vertexCount()) fails or a chunk's
  /// vertices (GpuRig::Chunk) at this stride exceed one storage-buffer
  /// binding (chunks are cut for the 16-byte neutral positions, so at a
  /// stride above 16 a chunk of more than maxStorageBufferRange / stride
  /// vertices fails: on lavapipe, 4 million vertices at stride 32).
  Status cmdEvaluate(VkCommandBuffer cmd, const GpuRig& rig, const float* weights,
                     const VertexBufferLayout& out) const;

  /// Records the copy of a staged rig into its device-local buffer and the
  /// barrier that orders it before the rig's later weight updates and
  /// dispatches, as Evaluator::cmdUpload does a plan's; record it once before
  /// the rig's first cmdEvaluate, then GpuRig::releaseStaging once `cmd` has
  /// completed. Records nothing when the rig is not staged.
  void cmdUpload(VkCommandBuffer cmd, const GpuRig& rig) const;

 private:
  friend class GpuRig;
  RigEvaluator() = default;
  const Evaluator* evaluator_ = nullptr;
  VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline arc_ = VK_NULL_HANDLE, linear_ = VK_NULL_HANDLE, strided_ = VK_NULL_HANDLE;
  void record(VkCommandBuffer cmd, const GpuRig& rig, const float* weights, RigKernel kernel,
              const Evaluator::OutputWords& out) const;
};

}  // namespace morph::vk
