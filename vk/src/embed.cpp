// The embeddable evaluator: a private function table over the host's device.
// No prototypes: every call goes through the table loaded from the host.
#include "evaluator_impl.h"

#include "device_block.h"

#include "shaders/arc_comp.h"
#include "shaders/arc_instances_comp.h"
#include "shaders/arc_strided_comp.h"
#include "shaders/copy_comp.h"
#include "shaders/lerp_comp.h"
#include "shaders/normals_comp.h"
#include "shaders/normals_strided_comp.h"
#include "morph/smooth_normals.h"

namespace morph::vk {

Status Evaluator::create(const EmbedCreateInfo& info, std::unique_ptr<Evaluator>* out) {
  if (!info.instance || !info.physical_device || !info.device || !info.get_instance_proc_addr)
    return Status::failure("morph::vk::Evaluator: instance, physical device, device and vkGetInstanceProcAddr are required");
  if (!info.buffer_allocator.allocate != !info.buffer_allocator.free)
    return Status::failure("morph::vk::Evaluator: buffer_allocator needs both allocate and free, or neither");
  std::unique_ptr<Evaluator> e(new Evaluator());
  e->impl_ = std::make_unique<Impl>();
  Impl& m = *e->impl_;
  m.info = info;
#define MORPH_LOAD_INSTANCE(fn) m.fn = reinterpret_cast<PFN_##fn>(info.get_instance_proc_addr(info.instance, #fn));
  MORPH_VK_INSTANCE_FUNCTIONS(MORPH_LOAD_INSTANCE)
#undef MORPH_LOAD_INSTANCE
  if (info.get_device_proc_addr) m.vkGetDeviceProcAddr = info.get_device_proc_addr;
  if (info.debug_utils)
    m.vkSetDebugUtilsObjectNameEXT = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
        info.get_instance_proc_addr(info.instance, "vkSetDebugUtilsObjectNameEXT"));
  if (!m.vkGetPhysicalDeviceProperties || !m.vkGetDeviceProcAddr)
    return Status::failure("morph::vk::Evaluator: vkGetInstanceProcAddr returned no instance functions");
  m.vkGetPhysicalDeviceProperties(info.physical_device, &m.properties);
  m.name = m.properties.deviceName;
  ResourceDevice& res = m.resources;
  m.vkGetPhysicalDeviceMemoryProperties(info.physical_device, &res.memory);
  res.device = info.device;
  res.allocator = info.allocator;
  res.name = m.name;
#define MORPH_LOAD_DEVICE(fn) m.fn = reinterpret_cast<PFN_##fn>(m.vkGetDeviceProcAddr(info.device, #fn));
  MORPH_VK_DEVICE_FUNCTIONS(MORPH_LOAD_DEVICE)
#undef MORPH_LOAD_DEVICE
#define MORPH_LOAD_RESOURCE(name) \
  res.fn.name = reinterpret_cast<PFN_##name>(m.vkGetDeviceProcAddr(info.device, #name));
  MORPH_VK_MEMORY_FUNCTIONS(MORPH_LOAD_RESOURCE)
#undef MORPH_LOAD_RESOURCE
  m.push = m.vkCmdPushDescriptorSetKHR && !info.no_push_descriptor;
  m.frame_pools.resize(info.frames_in_flight ? info.frames_in_flight : 2);
  if (!m.vkCreateComputePipelines || !m.vkCmdDispatch)
    return Status::failure(m.name + ": vkGetDeviceProcAddr returned no device functions");
  uint32_t families = 0;
  m.vkGetPhysicalDeviceQueueFamilyProperties(info.physical_device, &families, nullptr);
  std::vector<VkQueueFamilyProperties> props(families);
  m.vkGetPhysicalDeviceQueueFamilyProperties(info.physical_device, &families, props.data());
  if (info.queue_family >= families || !(props[info.queue_family].queueFlags & VK_QUEUE_COMPUTE_BIT))
    return Status::failure(m.name + ": queue family " + std::to_string(info.queue_family) + " does not support compute");
  m.graphics_queue = (props[info.queue_family].queueFlags & VK_QUEUE_GRAPHICS_BIT) != 0;
  m.max_groups = m.properties.limits.maxComputeWorkGroupCount[0];
  if (info.max_workgroups_per_dispatch) m.max_groups = std::min(m.max_groups, info.max_workgroups_per_dispatch);
  m.binding_range = m.properties.limits.maxStorageBufferRange;
  if (info.max_binding_bytes) m.binding_range = std::min<uint64_t>(m.binding_range, std::max<uint64_t>(info.max_binding_bytes, 8192));

  if (Status s = m.layouts("evaluation", 4, &m.set_layout, &m.layout); !s) return s;
  if (Status s = m.layouts("normals", 5, &m.normals_set_layout, &m.normals_layout); !s) return s;
  if (Status s = m.pipeline(kArcComp, sizeof(kArcComp), "arc", m.layout, &m.arc); !s) return s;
  if (Status s = m.pipeline(kLerpComp, sizeof(kLerpComp), "lerp", m.layout, &m.lerp); !s) return s;
  if (Status s = m.pipeline(kCopyComp, sizeof(kCopyComp), "copy", m.layout, &m.copy); !s) return s;
  if (Status s = m.pipeline(kNormalsComp, sizeof(kNormalsComp), "normals", m.normals_layout, &m.normals); !s)
    return s;
  if (Status s = m.pipeline(kArcStridedComp, sizeof(kArcStridedComp), "arc (interleaved)", m.layout, &m.arc_strided); !s)
    return s;
  if (Status s = m.pipeline(kNormalsStridedComp, sizeof(kNormalsStridedComp), "normals (interleaved)",
                            m.normals_layout, &m.normals_strided);
      !s)
    return s;
  if (Status s = m.layouts("instances", 6, &m.instances_set_layout, &m.instances_layout,
                           sizeof(InstancePushConstants));
      !s)
    return s;
  if (Status s = m.pipeline(kArcInstancesComp, sizeof(kArcInstancesComp), "instances", m.instances_layout,
                            &m.instances);
      !s)
    return s;
  *out = std::move(e);
  return Status::success();
}

Evaluator::~Evaluator() {
  if (impl_) impl_->destroy();
}

const std::string& Evaluator::deviceName() const { return impl_->name; }

void Evaluator::beginFrame() const { impl_->nextFrame(); }

bool Evaluator::pushDescriptors() const { return impl_->push; }

namespace {
// The parts of a GpuPlan's block.
enum : int { kRecords, kAxes, kTargets, kInitial };
// The parts of a GpuTopology's block.
enum : int { kTriangles, kFaceOffsets, kFaces };
}  // namespace

GpuPlan::~GpuPlan() {
  if (owner_ && block_) destroyBlock(*owner_->impl_, block_.get());
}

bool GpuPlan::staged() const { return block_ && block_->staging; }

void GpuPlan::releaseStaging() {
  if (owner_ && block_) vk::releaseStaging(*owner_->impl_, block_.get());
}

Status Evaluator::upload(const Plan& plan, std::unique_ptr<GpuPlan>* out, bool baselines) const {
  const Impl& m = *impl_;
  const uint64_t n = plan.vertexCount();
  if (n > UINT32_MAX) return Status::failure(m.name + ": a plan of " + std::to_string(n) + " vertices is too large");
  std::unique_ptr<GpuPlan> g(new GpuPlan());
  g->owner_ = this;
  g->count_ = uint32_t(n);
  g->segments_ = std::max<uint32_t>(plan.segments, 1);
  g->baselines_ = baselines;
  const uint64_t entries = uint64_t(g->segments_) * n;  // every segment's records, segment-major
  std::vector<glm::vec4> targets(n), initial;
  for (uint64_t i = 0; i < n; ++i) targets[i] = glm::vec4(plan.targets[i], 1.0f);
  if (baselines) {
    initial.resize(n);
    for (uint64_t i = 0; i < n; ++i) initial[i] = glm::vec4(glm::vec3(plan.records[i].origin_angle), 1.0f);
  }
  const BlockPart parts[4] = {
      {plan.records.data(), entries * sizeof(gpu::MorphArcRecord)},
      {plan.axes.data(), entries * sizeof(uint32_t)},
      {targets.data(), n * sizeof(glm::vec4)},
      {initial.data(), initial.size() * sizeof(glm::vec4)},
  };
  g->block_ = std::make_unique<DeviceBlock>();
  if (Status s = createBlock(m, "the plan", parts, baselines ? 4 : 3, g->block_.get()); !s) return s;
  *out = std::move(g);
  return Status::success();
}

void Evaluator::cmdUpload(VkCommandBuffer cmd, const GpuPlan& plan) const { cmdUploadBlock(*impl_, cmd, *plan.block_); }

void Evaluator::cmdUpload(VkCommandBuffer cmd, const GpuTopology& topology) const {
  cmdUploadBlock(*impl_, cmd, *topology.block_);
}

void Evaluator::cmdEvaluate(VkCommandBuffer cmd, const GpuPlan& plan, float t, Evaluation method, VkBuffer output,
                            VkDeviceSize offset, Kernel kernel) const {
  if (kernel != Kernel::Arc && !plan.baselines_) return;
  recordEvaluation(cmd, plan, t, method, kernel, OutputWords{output, offset, 16, 0, 4, false});
}

Status Evaluator::cmdEvaluate(VkCommandBuffer cmd, const GpuPlan& plan, float t, Evaluation method,
                              const VertexBufferLayout& out) const {
  if (Status s = checkLayout(out, plan.count_); !s) return s;
  recordEvaluation(cmd, plan, t, method, Kernel::Arc,
                   OutputWords{out.buffer, out.offset, out.stride, out.position_offset, out.position_components, true});
  return Status::success();
}

void Evaluator::recordEvaluation(VkCommandBuffer cmd, const GpuPlan& plan, float t, Evaluation method, Kernel kernel,
                                 const OutputWords& out) const {
  const Impl& m = *impl_;
  const uint32_t n = plan.count_;
  if (n == 0) return;
  const DeviceBlock& b = *plan.block_;
  const VkDeviceSize out_size = out.extent(n);

  m.barrierBeforeWrite(cmd, out.buffer, out.offset, out_size);

  const VkPipeline pipe = kernel == Kernel::Arc ? (out.strided ? m.arc_strided : m.arc)
                          : kernel == Kernel::Lerp ? m.lerp
                                                   : m.copy;
  m.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipe);

  // Each binding may span at most maxStorageBufferRange bytes: bind the plan
  // in chunks of whole 64-entry blocks (so every descriptor offset is a
  // multiple of 256 bytes, the largest minStorageBufferOffsetAlignment Vulkan
  // allows, even for the 4-byte axis words), the largest binding being the
  // 32-byte records (or an interleaved output's stride, if larger). A keyed
  // plan's segment starts at record k·n, which need not be so aligned: its
  // bindings start at the block below and the kernel skips `skew` entries
  // (one block less per chunk leaves room for them, and for an interleaved
  // output's own skew below its first vertex).
  constexpr uint64_t kBlock = 64;
  const uint64_t range = m.binding_range;
  const uint64_t per_vertex = std::max<uint64_t>(sizeof(gpu::MorphArcRecord), out.stride);
  const uint64_t blocks = std::max<uint64_t>(2, (range / per_vertex) / kBlock);
  const uint64_t chunk = (blocks - 1) * kBlock;
  const VkDeviceSize first_binding = b.offset[kernel == Kernel::Arc ? kRecords : kInitial];
  const VkDeviceSize first_stride = kernel == Kernel::Arc ? sizeof(gpu::MorphArcRecord) : 16;
  const VkDeviceSize align = std::max<VkDeviceSize>(m.properties.limits.minStorageBufferOffsetAlignment, 4);
  PushConstants pc{t, uint32_t(method), 0, 0};
  pc.out_stride = out.stride / 4;
  pc.out_components = out.components;
  uint64_t segment_start = 0;  // the segment's first record
  if (method == Evaluation::Keyed && kernel == Kernel::Arc && t > 0.0f && t < 1.0f) {
    const uint32_t k = gpu::morphKeyedSegment(t, plan.segments_);
    segment_start = uint64_t(k) * n;
    pc.local = gpu::morphKeyedLocal(t, plan.segments_, k);
  }
  for (uint64_t base = 0; base < n; base += chunk) {
    const uint64_t count = std::min<uint64_t>(chunk, n - base);
    const uint64_t entry = segment_start + base, aligned = entry / kBlock * kBlock;
    pc.skew = uint32_t(entry - aligned);
    // The output: vec4 from its (aligned) vertex; strided from the aligned
    // byte below, the kernel told the word of the chunk's first position.
    const VkDeviceSize start = out.offset + base * out.stride;
    const VkDeviceSize out_at = out.strided ? start / align * align : start;
    pc.out_word = uint32_t((start - out_at + out.attribute) / 4);
    VkDescriptorBufferInfo infos[4] = {
        {b.buffer, first_binding + aligned * first_stride, (count + pc.skew) * first_stride},
        {b.buffer, b.offset[kAxes] + aligned * 4, (count + pc.skew) * 4},
        {b.buffer, b.offset[kTargets] + base * 16, count * 16},
        {out.buffer, out_at, start - out_at + out.extent(count)},
    };
    if (!m.pushBuffers(cmd, m.set_layout, m.layout, infos, 4)) continue;  // no set: the fallback's pool refused
    // Past maxComputeWorkGroupCount[0] workgroups, several dispatches, each
    // told its first vertex within the chunk.
    m.dispatchSplit(cmd, m.layout, pc, count);
  }

  m.barrierAfterWrite(cmd, out.buffer, out.offset, out_size);
}

GpuTopology::~GpuTopology() {
  if (owner_ && block_) destroyBlock(*owner_->impl_, block_.get());
}

bool GpuTopology::staged() const { return block_ && block_->staging; }

void GpuTopology::releaseStaging() {
  if (owner_ && block_) vk::releaseStaging(*owner_->impl_, block_.get());
}

Status Evaluator::uploadTopology(size_t vertex_count, const std::vector<Triangle>& triangles,
                                 std::unique_ptr<GpuTopology>* out) const {
  const Impl& m = *impl_;
  const VertexFaces vf = buildVertexFaces(vertex_count, triangles);
  const uint64_t limit = m.properties.limits.maxStorageBufferRange;
  const uint64_t largest = std::max<uint64_t>({uint64_t(vertex_count) * 16, triangles.size() * 12, vf.faces.size() * 4});
  if (vertex_count > UINT32_MAX || largest > limit)
    return Status::failure(m.name + ": a mesh of " + std::to_string(vertex_count) + " vertices and " +
                           std::to_string(triangles.size()) + " triangles exceeds maxStorageBufferRange (" +
                           std::to_string(limit) + " bytes) for the normals pass");
  std::unique_ptr<GpuTopology> g(new GpuTopology());
  g->owner_ = this;
  g->count_ = uint32_t(vertex_count);
  const BlockPart parts[3] = {
      {triangles.data(), triangles.size() * 12},
      {vf.offsets.data(), vf.offsets.size() * 4},
      {vf.faces.data(), vf.faces.size() * 4},
  };
  g->block_ = std::make_unique<DeviceBlock>();
  if (Status s = createBlock(m, "the topology", parts, 3, g->block_.get()); !s) return s;
  *out = std::move(g);
  return Status::success();
}

void Evaluator::cmdNormals(VkCommandBuffer cmd, const GpuTopology& topology, VkBuffer positions,
                           VkDeviceSize positions_offset, VkBuffer normals, VkDeviceSize normals_offset) const {
  const Impl& m = *impl_;
  const uint32_t n = topology.count_;
  if (n == 0) return;
  const VkDeviceSize size = VkDeviceSize(n) * 16;
  const DeviceBlock& b = *topology.block_;
  m.barrierBeforeWrite(cmd, normals, normals_offset, size);
  m.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, m.normals);
  VkDescriptorBufferInfo infos[5] = {
      {positions, positions_offset, size},
      {b.buffer, b.offset[kTriangles], b.range[kTriangles]},
      {b.buffer, b.offset[kFaceOffsets], b.range[kFaceOffsets]},
      {b.buffer, b.offset[kFaces], b.range[kFaces]},
      {normals, normals_offset, size},
  };
  if (m.pushBuffers(cmd, m.normals_set_layout, m.normals_layout, infos, 5))
    m.dispatchSplit(cmd, m.normals_layout, PushConstants{0.0f, 0, 0, 0}, n);
  m.barrierAfterWrite(cmd, normals, normals_offset, size);
}

}  // namespace morph::vk
