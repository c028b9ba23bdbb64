// morph/vk/embed.h — evaluating a plan on the GPU inside a host renderer.
//
// The library borrows the host's Vulkan objects, in the manner of
// VulkanMemoryAllocator and imgui_impl_vulkan: the host passes its instance,
// physical device, device, queue family and vkGetInstanceProcAddr; the library
// loads its own function pointers from them (it defines no global vk* symbol
// and links no Vulkan loader) and never creates a device, never submits, never
// waits. It owns only what it creates: pipelines, its layouts, the buffers
// and memory of the plans it uploads (unless the host's buffer_allocator
// hands out their ranges: morph/vk/allocation.h) and, without push
// descriptors, its descriptor pools.
//
// ## Requirements on the host's device
// - Vulkan 1.1 or later.
// - The queue family passed must support compute.
// - VK_KHR_push_descriptor is used where the host enabled it on the device
//   (the dispatch binds the caller's output buffer by push descriptors, so
//   nothing has to be updated between frames). Without it the library binds
//   ordinary descriptor sets, taken from pools of its own, one list of pools
//   per frame in flight (EmbedCreateInfo::frames_in_flight): the host then
//   calls Evaluator::beginFrame at the start of each frame's recording, once
//   the command buffers recorded frames_in_flight frames before have
//   completed (beginFrame resets that frame's pools).
//
// ## Synchronisation contract of cmdEvaluate
// Before: the caller must not have the output range in use by commands that
// are not ordered before this call. The call itself records, first, a buffer
// memory barrier on the output range from VERTEX_INPUT | VERTEX_SHADER |
// COMPUTE_SHADER (SHADER_WRITE) to COMPUTE_SHADER (SHADER_WRITE), so last
// frame's vertex fetch, shader reads and earlier dispatches of the output
// finish before it is overwritten; then the dispatches; then a buffer memory
// barrier on the output
// range from COMPUTE_SHADER / SHADER_WRITE to VERTEX_INPUT | VERTEX_SHADER |
// COMPUTE_SHADER | TRANSFER | HOST with VERTEX_ATTRIBUTE_READ | SHADER_READ |
// TRANSFER_READ | HOST_READ. After the call the output range holds the
// positions (vec4: xyz, w = 1; stride 16) and is ready to be read as a vertex
// buffer, by a shader, by a transfer, or by the host once the caller's fence
// has signalled.
// The same holds for the overloads that write into the host's interleaved
// vertex buffer (morph/vk/vertex_layout.h): both barriers cover the vertices'
// range [offset, offset + (N − 1)·stride + the last attribute's end), bytes
// between the attributes included (they are not written). The barrier after
// is the one a draw from that buffer needs (COMPUTE_SHADER / SHADER_WRITE →
// VERTEX_INPUT / VERTEX_ATTRIBUTE_READ): on a graphics queue the host records
// none of its own before drawing. The buffer needs
// VK_BUFFER_USAGE_STORAGE_BUFFER_BIT beside VERTEX_BUFFER_BIT.
// On a queue family without graphics (a dedicated compute queue) the vertex
// stages and VERTEX_ATTRIBUTE_READ are left out of both barriers — such a
// queue cannot name them — and making the output visible to vertex fetch on
// the graphics queue is the host's part of the queue handover (a semaphore
// and, with exclusive sharing, a queue-family ownership transfer).
// The call changes the command buffer's bound compute pipeline and push
// constants; a host that relies on its own compute state must bind it again.
// The plan's buffers must stay alive until the command buffer has completed.
// A staged plan (GpuPlan::staged) must have had its cmdUpload recorded before
// this call, earlier in submission order on the same queue (its barrier makes
// the copy visible to the dispatch).
//
// ## Lifetimes
// The host's instance and device outlive the Evaluator; the Evaluator
// outlives every GpuPlan and GpuTopology it uploads and every RigEvaluator
// made on it (morph/vk/rig.h); each plan, topology and rig stays alive until
// the command buffers that use it have completed.
//
// ## Thread safety
// An Evaluator may record into several command buffers from several threads at
// once (it keeps no per-call state but the fallback's descriptor pools, which
// a mutex guards; beginFrame must not run while another thread records).
// Creating and destroying plans is not synchronised with recording that uses
// the same plan.
#pragma once

// Vulkan's types only: the library calls no vk* prototype (embed.cpp defines
// VK_NO_PROTOTYPES). A host using volk includes volk.h before this header.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "morph/vk/allocation.h"
#include "morph/vk/vertex_layout.h"
#include "morph/morph.h"
#include "morph/mesh.h"
#include "morph/plan.h"
#include "morph/plan_layout.h"
#include "morph/status.h"

namespace morph::vk {

/// What the host lends. Zero-initialise, then fill.
struct EmbedCreateInfo {
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  uint32_t queue_family = 0;
  PFN_vkGetInstanceProcAddr get_instance_proc_addr = nullptr;
  /// Optional; loaded through get_instance_proc_addr when null.
  PFN_vkGetDeviceProcAddr get_device_proc_addr = nullptr;
  /// Optional; passed to every Vulkan call that takes allocation callbacks.
  const VkAllocationCallbacks* allocator = nullptr;
  /// Optional (allocate null: the library allocates itself): the host's
  /// allocator for the device memory of plans, topologies and rigs
  /// (morph/vk/allocation.h); it must outlive the Evaluator and all it uploads.
  BufferAllocator buffer_allocator;
  /// Optional: the host's pipeline cache, passed to vkCreateComputePipelines
  /// (it must outlive Evaluator::create and RigEvaluator::create; the host
  /// saves and restores its data).
  VkPipelineCache pipeline_cache = VK_NULL_HANDLE;
  /// Set when the host enabled VK_EXT_debug_utils on the instance: the
  /// library then names its pipelines, layouts, buffers and memory "morph: …"
  /// (vkSetDebugUtilsObjectNameEXT, loaded through get_instance_proc_addr)
  /// for capture tools and validation messages. Ranges of the host's
  /// buffer_allocator are the host's to name.
  bool debug_utils = false;
  /// For tests: bind by descriptor sets (the fallback for devices without
  /// VK_KHR_push_descriptor) even where push descriptors are enabled.
  bool no_push_descriptor = false;
  /// Without push descriptors: the frames the host records before waiting
  /// for the oldest (0: 2); see Evaluator::beginFrame.
  uint32_t frames_in_flight = 0;
  /// For tests: cap on workgroups per dispatch (0: the device's limit), so
  /// that the splitting of large dispatches can be exercised on small inputs.
  uint32_t max_workgroups_per_dispatch = 0;
  /// For tests: cap on the bytes of one storage-buffer binding (0: the
  /// device's maxStorageBufferRange; values below 8192 count as 8192), so
  /// that the chunked binding of large plans and rigs can be exercised on
  /// small inputs.
  uint64_t max_binding_bytes = 0;
  /// Take the staged path (device-local memory filled by a copy that
  /// cmdUpload records) for every plan, topology and rig, also where
  /// device-local memory is host-visible and they would be written through a
  /// mapping: for tests of that path on integrated GPUs and lavapipe, and for
  /// hosts that keep a small host-visible device-local heap for other data.
  bool staged_upload = false;
};

/// Which kernel cmdEvaluate records.
enum class Kernel {
  Arc,   ///< the plan's records (methods paper, uniform, linear)
  Lerp,  ///< baseline: (1 − t)·P + t·P' from two vec4 buffers
  Copy,  ///< baseline: copy the initial vec4 positions (the practical bandwidth)
};

class Evaluator;
struct DeviceBlock;  // vk/src/device_block.h: the buffer and memory of a plan, topology or rig

/// A mesh's connectivity in device memory for the normals pass (triangles and
/// the CSR vertex → face list of morph/smooth_normals.h), in one buffer and
/// one allocation, placed as a GpuPlan is (staged() and cmdUpload alike).
/// Created by Evaluator::uploadTopology; owns its buffer and memory; must not
/// outlive the Evaluator that made it.
class GpuTopology {
 public:
  ~GpuTopology();
  GpuTopology(const GpuTopology&) = delete;
  GpuTopology& operator=(const GpuTopology&) = delete;
  uint32_t vertexCount() const { return count_; }
  /// Whether the topology waits in a staging buffer for Evaluator::cmdUpload
  /// (see GpuPlan::staged).
  bool staged() const;
  /// Frees the staging buffer, once the command buffer with cmdUpload has
  /// completed (see GpuPlan::releaseStaging).
  void releaseStaging();

 private:
  friend class Evaluator;
  GpuTopology() = default;
  const Evaluator* owner_ = nullptr;
  uint32_t count_ = 0;
  std::unique_ptr<DeviceBlock> block_;
};

/// A plan in device memory: all of it in one buffer and one allocation of
/// device-local memory. Where that memory is host-visible (integrated GPUs,
/// CPUs, resizable BAR: see EmbedCreateInfo::staged_upload) upload writes it
/// through a mapping and it is ready at once; else (a discrete GPU) its
/// contents wait in a host-visible staging buffer until the host records
/// Evaluator::cmdUpload and, once that command buffer has completed, calls
/// releaseStaging. Created by Evaluator::upload; owns its buffers and memory;
/// must not outlive the Evaluator that made it, and must stay alive until
/// every command buffer that uses it has completed.
class GpuPlan {
 public:
  ~GpuPlan();
  GpuPlan(const GpuPlan&) = delete;
  GpuPlan& operator=(const GpuPlan&) = delete;
  uint32_t vertexCount() const { return count_; }
  /// Whether the plan waits in a staging buffer for Evaluator::cmdUpload
  /// (true from upload on the staged path until releaseStaging; false on the
  /// mapped path).
  bool staged() const;
  /// Frees the staging buffer. Call it once the command buffer into which
  /// cmdUpload recorded the copy has completed (the host's fence); nothing on
  /// the mapped path or when already released. Not synchronised with
  /// recording that uses the plan.
  void releaseStaging();
  /// Plan::segments of the plan uploaded (1 but for keyed plans, whose
  /// segments are all uploaded; a frame reads one).
  uint32_t segments() const { return segments_; }
  /// Bytes the arc kernel reads per vertex per frame (records + axis words).
  static constexpr uint32_t kArcBytesPerVertex = 36;

 private:
  friend class Evaluator;
  GpuPlan() = default;
  const Evaluator* owner_ = nullptr;
  uint32_t count_ = 0;
  uint32_t segments_ = 1;
  bool baselines_ = false;
  std::unique_ptr<DeviceBlock> block_;  // parts: records, axes, targets, initial (with baselines)
};

/// Several plans in device memory together, for Evaluator::cmdEvaluateInstances
/// (a crowd: many instances of a few plans, each at its own t, in one
/// dispatch): their records and axis words plan after plan (a keyed plan's K
/// segments each), their targets, and a directory of one
/// morph/plan_layout.h MorphPlanEntry per plan (where its records and targets
/// begin, its vertex count, segments and method), in one buffer and one
/// allocation placed as a GpuPlan is (staged() and cmdUpload alike). Created
/// by Evaluator::upload (the PlanRef overload); owns its buffers and memory;
/// must not outlive the Evaluator that made it.
class GpuPlanSet {
 public:
  ~GpuPlanSet();
  GpuPlanSet(const GpuPlanSet&) = delete;
  GpuPlanSet& operator=(const GpuPlanSet&) = delete;
  /// Plans in the set (the directory's entries): an instance names one by
  /// its index in the vector given to upload.
  uint32_t planCount() const { return uint32_t(entries_.size()); }
  /// Plan `i`'s directory entry (as the shader reads it).
  const gpu::MorphPlanEntry& entry(uint32_t i) const { return entries_[i]; }
  /// The largest vertex count of the set's plans: the width of the
  /// instance dispatch (see cmdEvaluateInstances).
  uint32_t maxVertexCount() const { return max_vertices_; }
  /// As GpuPlan::staged.
  bool staged() const;
  /// As GpuPlan::releaseStaging.
  void releaseStaging();

 private:
  friend class Evaluator;
  GpuPlanSet() = default;
  const Evaluator* owner_ = nullptr;
  std::vector<gpu::MorphPlanEntry> entries_;
  uint32_t max_vertices_ = 0;
  std::unique_ptr<DeviceBlock> block_;  // parts: records, axes, targets, directory
};

/// One plan of a GpuPlanSet and the evaluation it is evaluated with
/// (Morph::plan() and Morph::evaluation()).
struct PlanRef {
  const Plan* plan = nullptr;
  Evaluation method = Evaluation::Uniform;
};

/// The compute pipelines on a borrowed device.
class Evaluator {
 public:
  /// Checks the requirements above and builds the pipelines. Fails with a
  /// message naming the device and what it lacks.
  static Status create(const EmbedCreateInfo& info, std::unique_ptr<Evaluator>* out);
  ~Evaluator();
  Evaluator(const Evaluator&) = delete;
  Evaluator& operator=(const Evaluator&) = delete;

  /// Copies the plan into a new device buffer (see GpuPlan): through a
  /// mapping where device-local memory is host-visible, else into a staging
  /// buffer, the copy to be recorded by cmdUpload. No commands, no
  /// submission. Fails on an allocation the device refuses (the message
  /// names the device and the size).
  /// With `baselines`, also uploads the initial positions as vec4 for the
  /// Lerp and Copy kernels (16 more bytes per vertex).
  Status upload(const Plan& plan, std::unique_ptr<GpuPlan>* out, bool baselines = false) const;

  /// Records the copy of a staged plan from its staging buffer into its
  /// device-local buffer into `cmd` (recording, outside a render pass, on a
  /// queue of the family given at creation), with two buffer memory barriers
  /// on the plan's buffer: before the copy, from COMPUTE_SHADER | TRANSFER
  /// (TRANSFER_WRITE) to TRANSFER (TRANSFER_WRITE), so that a copy recorded
  /// again waits for earlier frames' use of the plan; after it, from TRANSFER
  /// (TRANSFER_WRITE) to COMPUTE_SHADER | TRANSFER (SHADER_READ |
  /// TRANSFER_WRITE), so that every cmdEvaluate recorded after it, in this or
  /// a later command buffer of the queue, reads the plan. Record it before
  /// the plan's first cmdEvaluate (once, or every frame until the release);
  /// call releaseStaging once a command buffer with it has completed. Records
  /// nothing when the plan is not staged (mapped, or released): a host may
  /// call it always.
  void cmdUpload(VkCommandBuffer cmd, const GpuPlan& plan) const;
  /// The same for a topology, before its first cmdNormals.
  void cmdUpload(VkCommandBuffer cmd, const GpuTopology& topology) const;

  /// Records the evaluation of `plan` at `t` into `cmd` (which must be in the
  /// recording state, outside a render pass, on a queue of the family given at
  /// creation): `plan.vertexCount()` vec4 positions written to `output` from
  /// byte `offset` (a multiple of the device's minStorageBufferOffsetAlignment
  /// and of 16). Lerp and Copy need a plan uploaded with baselines (else nothing
  /// is recorded). Splits the work into several dispatches past
  /// maxComputeWorkGroupCount[0], and binds the buffers in chunks past
  /// maxStorageBufferRange. See the synchronisation contract above.
  /// A plan of 0 vertices records nothing.
  void cmdEvaluate(VkCommandBuffer cmd, const GpuPlan& plan, float t, Evaluation method,
                   VkBuffer output, VkDeviceSize offset, Kernel kernel = Kernel::Arc) const;

  /// The same evaluation (the Arc kernel) into the host's interleaved vertex
  /// buffer (morph/vk/vertex_layout.h): each vertex's position as 3 or 4
  /// floats at `out.offset + v·out.stride + out.position_offset`, the other
  /// bytes untouched. The two barriers of the synchronisation contract are
  /// recorded on the vertices' range [out.offset, out.offset + (N − 1)·stride
  /// + the position's end); after the call the buffer is ready for vertex
  /// fetch (no further barrier on a graphics queue). Fails, recording
  /// nothing, when checkLayout(out, plan.vertexCount()) fails. Every method
  /// the plan's evaluation may be (paper, uniform, linear, keyed: the same
  /// results bit for bit as the vec4 overload's xyz).
  Status cmdEvaluate(VkCommandBuffer cmd, const GpuPlan& plan, float t, Evaluation method,
                     const VertexBufferLayout& out) const;

  /// Whether `layout` is a valid destination for `vertex_count` vertices
  /// (the rules of morph/vk/vertex_layout.h, the normal attribute's too with
  /// `normals`): else a failure whose message names the device, the field at
  /// fault and the numbers ("stride 20 is too small for the position at byte
  /// 12 (16 bytes)", "the buffer's 1024 bytes from offset 0 are too small for
  /// 100 vertices of stride 32 (3180 bytes)", …).
  Status checkLayout(const VertexBufferLayout& layout, uint32_t vertex_count, bool normals = false) const;

  /// Copies several plans into one new device buffer as a GpuPlanSet, for
  /// cmdEvaluateInstances (mapped, or staged for cmdUpload, as upload does
  /// one plan). Fails, naming the device, on an empty list or a null plan, a
  /// plan of several segments not evaluated as Keyed, records past one storage-buffer binding
  /// (maxStorageBufferRange: on lavapipe 128 MiB, 4 million records of all
  /// the plans' segments together) or past 2^32 − 1 vertices, and on an
  /// allocation the device refuses.
  Status upload(const std::vector<PlanRef>& plans, std::unique_ptr<GpuPlanSet>* out) const;
  /// The staged copy of a plan set, as cmdUpload does a plan's.
  void cmdUpload(VkCommandBuffer cmd, const GpuPlanSet& set) const;

  /// Records the copy of `count` instances (morph/plan_layout.h
  /// MorphInstance, 32 bytes each; morphInstanceAt makes one) into the host's
  /// instance table at `table` + `offset` (a multiple of 4; the buffer with
  /// VK_BUFFER_USAGE_TRANSFER_DST_BIT) by vkCmdUpdateBuffer, in pieces of
  /// 65536 bytes, into `cmd` (the caller's array may be reused at once), with
  /// a barrier before, from COMPUTE_SHADER / SHADER_READ to TRANSFER /
  /// TRANSFER_WRITE (an earlier frame's dispatch has read the table), and
  /// one after, from TRANSFER / TRANSFER_WRITE to COMPUTE_SHADER / SHADER_READ
  /// (the following cmdEvaluateInstances reads the new one). A host that
  /// writes the table itself (a mapping, or a compute pass of its own: the
  /// table is a plain storage buffer) makes its writes visible to
  /// COMPUTE_SHADER / SHADER_READ instead.
  void cmdUpdateInstances(VkCommandBuffer cmd, VkBuffer table, VkDeviceSize offset,
                          const gpu::MorphInstance* instances, uint32_t count) const;

  /// Records the evaluation of `instance_count` instances in one call: the
  /// instance table at `table` + `table_offset` (a multiple of
  /// minStorageBufferOffsetAlignment, the buffer with
  /// VK_BUFFER_USAGE_STORAGE_BUFFER_BIT) holds one MorphInstance each: which
  /// plan of `set`, its t (and for keyed plans the segment and local time of
  /// morphInstanceAt), and the vertex of `out` (morph/vk/vertex_layout.h)
  /// where its vertex 0 goes; instance i writes its plan's vertexCount
  /// vertices from there, the positions as cmdEvaluate's layout overload
  /// writes them (the same values bit for bit). One dispatch of
  /// ⌈set.maxVertexCount() / 64⌉ × instance_count workgroups (a workgroup row
  /// per instance; split past maxComputeWorkGroupCount), whatever the plans'
  /// methods. The kernel checks what the table holds: an instance of a plan
  /// past the set, and vertices past the end of `out`, are not written, and
  /// a segment past its plan's last is clamped; instances whose ranges
  /// overlap write the same bytes in no defined order. Synchronisation: the
  /// table must be visible to COMPUTE_SHADER reads (cmdUpdateInstances
  /// leaves it so); on `out` the call records the two barriers of
  /// cmdEvaluate's layout overload on the range of the vertices that fit in
  /// out.size.
  /// Fails, recording nothing, where checkLayout(out, 1) fails, out.size
  /// exceeds one storage-buffer binding, or table_offset is not aligned.
  /// 0 instances record nothing.
  Status cmdEvaluateInstances(VkCommandBuffer cmd, const GpuPlanSet& set, VkBuffer table, VkDeviceSize table_offset,
                              uint32_t instance_count, const VertexBufferLayout& out) const;

  /// The same, the workgroup counts read by vkCmdDispatchIndirect from a
  /// VkDispatchIndirectCommand at `indirect` + `indirect_offset` (a multiple
  /// of 4; the buffer with VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT) that the host
  /// or its compute pass writes: x = ⌈the largest vertex count used / 64⌉,
  /// y = the instances to evaluate, z = 1, each within
  /// maxComputeWorkGroupCount. The table binding holds `max_instances`
  /// records (rows past it do nothing). The command must be visible to
  /// DRAW_INDIRECT / INDIRECT_COMMAND_READ before the call (the host's
  /// barrier, or a submission after its host write).
  Status cmdEvaluateInstancesIndirect(VkCommandBuffer cmd, const GpuPlanSet& set, VkBuffer table,
                                      VkDeviceSize table_offset, uint32_t max_instances, VkBuffer indirect,
                                      VkDeviceSize indirect_offset, const VertexBufferLayout& out) const;

  /// Copies a mesh's triangles and its vertex → face lists to the device, for
  /// cmdNormals, as upload does a plan (mapped, or staged for cmdUpload).
  /// Fails like upload, or when a buffer would exceed the
  /// device's maxStorageBufferRange.
  Status uploadTopology(size_t vertex_count, const std::vector<Triangle>& triangles,
                        std::unique_ptr<GpuTopology>* out) const;

  /// Records the smooth-normals pass: for every vertex the normalised sum of
  /// its triangles' cross products, computed from the vec4 positions at
  /// `positions` + `positions_offset` (e.g. cmdEvaluate's output) and written
  /// as vec4 (xyz, w = 0) to `normals` + `normals_offset` (offsets as for
  /// cmdEvaluate). Synchronisation: the positions must be visible to
  /// COMPUTE_SHADER reads (cmdEvaluate leaves them so); on the normals range
  /// the call records the same two barriers as cmdEvaluate does on its output,
  /// and leaves the normals ready for vertex-attribute, shader, transfer and
  /// host reads.
  void cmdNormals(VkCommandBuffer cmd, const GpuTopology& topology, VkBuffer positions,
                  VkDeviceSize positions_offset, VkBuffer normals, VkDeviceSize normals_offset) const;

  /// The smooth-normals pass on an interleaved vertex buffer: reads each
  /// vertex's position (the xyz at `vertices.position_offset`, e.g. as the
  /// layout overload of cmdEvaluate left it) and writes its normal as 3 or 4
  /// floats (w = 0) at `vertices.normal_offset` of the same buffer, the
  /// other bytes untouched; the same results as the vec4 overload.
  /// Synchronisation: the positions must be visible to COMPUTE_SHADER reads
  /// (cmdEvaluate leaves them so); the call records cmdEvaluate's two
  /// barriers on the vertices' range and leaves the normals ready for vertex
  /// fetch. Fails, recording nothing, when checkLayout(vertices,
  /// topology.vertexCount(), true) fails (normal_components 0 included) or
  /// the vertices' range exceeds one storage-buffer binding
  /// (maxStorageBufferRange).
  Status cmdNormals(VkCommandBuffer cmd, const GpuTopology& topology, const VertexBufferLayout& vertices) const;

  /// Without push descriptors (see the requirements above): moves to the
  /// next frame's descriptor pools and resets them. Call it before recording
  /// each frame, once the frame recorded frames_in_flight frames before has
  /// completed (a host that waits for every frame may call it any time
  /// between frames). Not to be called while another thread records with this
  /// Evaluator or a RigEvaluator on it. Does nothing where push descriptors
  /// are used, so a host may call it always.
  void beginFrame() const;

  /// Whether buffers are bound by push descriptors (else by descriptor sets:
  /// beginFrame matters).
  bool pushDescriptors() const;

  /// The device's name, as reported by the driver.
  const std::string& deviceName() const;

  struct Impl;

 private:
  friend class GpuPlan;
  friend class GpuTopology;
  friend class GpuPlanSet;
  struct OutputWords;  // evaluator_impl.h
  struct InstanceCall;  // instances.cpp
  Status recordInstances(VkCommandBuffer cmd, const GpuPlanSet& set, const InstanceCall& call,
                         const VertexBufferLayout& out) const;
  void recordEvaluation(VkCommandBuffer cmd, const GpuPlan& plan, float t, Evaluation method, Kernel kernel,
                        const OutputWords& out) const;
  friend class RigEvaluator;  // morph/vk/rig.h: a sibling on the same borrowed device
  friend class GpuRig;
  Evaluator() = default;
  std::unique_ptr<Impl> impl_;
};

}  // namespace morph::vk
