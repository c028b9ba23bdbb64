// The embeddable evaluator: a private function table over the host's device.
// No prototypes: every call goes through the table loaded from the host.
#define VK_NO_PROTOTYPES
#include "morph/vk/embed.h"

#include <algorithm>
#include <cstring>
#include <vector>

#include "morph/vk/gpu_interface.h"
#include "shaders/arc_comp.h"
#include "shaders/copy_comp.h"
#include "shaders/lerp_comp.h"
#include "shaders/normals_comp.h"
#include "morph/smooth_normals.h"

namespace morph::vk {

// Every Vulkan entry point the library calls, loaded from the host's loader.
#define MORPH_VK_INSTANCE_FUNCTIONS(X)      \
  X(vkGetPhysicalDeviceProperties)          \
  X(vkGetPhysicalDeviceMemoryProperties)    \
  X(vkGetPhysicalDeviceQueueFamilyProperties) \
  X(vkGetDeviceProcAddr)
#define MORPH_VK_DEVICE_FUNCTIONS(X) \
  X(vkCreateShaderModule)            \
  X(vkDestroyShaderModule)           \
  X(vkCreateDescriptorSetLayout)     \
  X(vkDestroyDescriptorSetLayout)    \
  X(vkCreatePipelineLayout)          \
  X(vkDestroyPipelineLayout)         \
  X(vkCreateComputePipelines)        \
  X(vkDestroyPipeline)               \
  X(vkCreateBuffer)                  \
  X(vkDestroyBuffer)                 \
  X(vkGetBufferMemoryRequirements)   \
  X(vkAllocateMemory)                \
  X(vkFreeMemory)                    \
  X(vkBindBufferMemory)              \
  X(vkMapMemory)                     \
  X(vkUnmapMemory)                   \
  X(vkFlushMappedMemoryRanges)       \
  X(vkCmdBindPipeline)               \
  X(vkCmdPushConstants)              \
  X(vkCmdDispatch)                   \
  X(vkCmdPipelineBarrier)            \
  X(vkCmdPushDescriptorSetKHR)

struct Evaluator::Impl {
#define MORPH_DECLARE(name) PFN_##name name = nullptr;
  MORPH_VK_INSTANCE_FUNCTIONS(MORPH_DECLARE)
  MORPH_VK_DEVICE_FUNCTIONS(MORPH_DECLARE)
#undef MORPH_DECLARE
  EmbedCreateInfo info;
  VkPhysicalDeviceProperties properties{};
  VkPhysicalDeviceMemoryProperties memory{};
  std::string name;
  uint32_t max_groups = 65535;
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE, normals_set_layout = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE, normals_layout = VK_NULL_HANDLE;
  VkPipeline arc = VK_NULL_HANDLE, lerp = VK_NULL_HANDLE, copy = VK_NULL_HANDLE, normals = VK_NULL_HANDLE;

  void destroy() {
    VkDevice d = info.device;
    const VkAllocationCallbacks* a = info.allocator;
    for (VkPipeline p : {arc, lerp, copy, normals})
      if (p && vkDestroyPipeline) vkDestroyPipeline(d, p, a);
    for (VkPipelineLayout l : {layout, normals_layout})
      if (l) vkDestroyPipelineLayout(d, l, a);
    for (VkDescriptorSetLayout l : {set_layout, normals_set_layout})
      if (l) vkDestroyDescriptorSetLayout(d, l, a);
  }

  // A push-descriptor set layout of `count` storage buffers and a pipeline
  // layout with the PushConstants range.
  Status layouts(uint32_t count, VkDescriptorSetLayout* set, VkPipelineLayout* pipeline_layout) {
    std::vector<VkDescriptorSetLayoutBinding> bindings(count);
    for (uint32_t i = 0; i < count; ++i) {
      bindings[i] = {};
      bindings[i].binding = i;
      bindings[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
      bindings[i].descriptorCount = 1;
      bindings[i].stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
    }
    VkDescriptorSetLayoutCreateInfo dl{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    dl.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
    dl.bindingCount = count;
    dl.pBindings = bindings.data();
    if (vkCreateDescriptorSetLayout(info.device, &dl, info.allocator, set) != VK_SUCCESS)
      return Status::failure(name + ": cannot create a descriptor set layout");
    VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(PushConstants)};
    VkPipelineLayoutCreateInfo pl{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    pl.setLayoutCount = 1;
    pl.pSetLayouts = set;
    pl.pushConstantRangeCount = 1;
    pl.pPushConstantRanges = &range;
    if (vkCreatePipelineLayout(info.device, &pl, info.allocator, pipeline_layout) != VK_SUCCESS)
      return Status::failure(name + ": cannot create a pipeline layout");
    return Status::success();
  }

  // Before writing [offset, offset + size) of `buffer`: earlier readers
  // (vertex fetch, shaders) and writers (earlier dispatches) finish first.
  void barrierBeforeWrite(VkCommandBuffer cmd, VkBuffer buffer, VkDeviceSize offset, VkDeviceSize size) const {
    VkBufferMemoryBarrier b{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
    b.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    b.dstAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.buffer = buffer;
    b.offset = offset;
    b.size = size;
    vkCmdPipelineBarrier(cmd,
                         VK_PIPELINE_STAGE_VERTEX_INPUT_BIT | VK_PIPELINE_STAGE_VERTEX_SHADER_BIT |
                             VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                         VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 0, nullptr, 1, &b, 0, nullptr);
  }

  // After the dispatches: the written range becomes visible to whoever reads
  // it next — vertex fetch, shaders, transfers, or the host after a fence.
  void barrierAfterWrite(VkCommandBuffer cmd, VkBuffer buffer, VkDeviceSize offset, VkDeviceSize size) const {
    VkBufferMemoryBarrier b{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
    b.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    b.dstAccessMask = VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT |
                      VK_ACCESS_HOST_READ_BIT;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.buffer = buffer;
    b.offset = offset;
    b.size = size;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                         VK_PIPELINE_STAGE_VERTEX_INPUT_BIT | VK_PIPELINE_STAGE_VERTEX_SHADER_BIT |
                             VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT |
                             VK_PIPELINE_STAGE_HOST_BIT,
                         0, 0, nullptr, 1, &b, 0, nullptr);
  }

  // Binds storage buffers 0 … count−1 of set 0 by push descriptors.
  void pushBuffers(VkCommandBuffer cmd, VkPipelineLayout pipeline_layout, const VkDescriptorBufferInfo* infos,
                   uint32_t count) const {
    VkWriteDescriptorSet writes[8];
    for (uint32_t i = 0; i < count; ++i) {
      writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
      writes[i].dstBinding = i;
      writes[i].descriptorCount = 1;
      writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
      writes[i].pBufferInfo = &infos[i];
    }
    vkCmdPushDescriptorSetKHR(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_layout, 0, count, writes);
  }

  // Dispatches `count` invocations in pieces of at most max_groups workgroups.
  void dispatchSplit(VkCommandBuffer cmd, VkPipelineLayout pipeline_layout, PushConstants pc, uint64_t count) const {
    const uint64_t per_dispatch = uint64_t(max_groups) * MORPH_WORKGROUP_SIZE;
    for (uint64_t first = 0; first < count; first += per_dispatch) {
      pc.first = uint32_t(first);
      pc.count = uint32_t(std::min<uint64_t>(per_dispatch, count - first));
      vkCmdPushConstants(cmd, pipeline_layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof pc, &pc);
      vkCmdDispatch(cmd, (pc.count + MORPH_WORKGROUP_SIZE - 1) / MORPH_WORKGROUP_SIZE, 1, 1);
    }
  }

  Status pipeline(const uint32_t* code, size_t bytes, const char* what, VkPipelineLayout pipeline_layout,
                  VkPipeline* out) {
    VkShaderModuleCreateInfo m{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    m.codeSize = bytes;
    m.pCode = code;
    VkShaderModule module = VK_NULL_HANDLE;
    if (vkCreateShaderModule(info.device, &m, info.allocator, &module) != VK_SUCCESS)
      return Status::failure(name + ": cannot create the " + what + " shader module");
    VkComputePipelineCreateInfo c{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    c.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    c.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    c.stage.module = module;
    c.stage.pName = "main";
    c.layout = pipeline_layout;
    VkResult r = vkCreateComputePipelines(info.device, VK_NULL_HANDLE, 1, &c, info.allocator, out);
    vkDestroyShaderModule(info.device, module, info.allocator);
    if (r != VK_SUCCESS) return Status::failure(name + ": cannot create the " + what + " pipeline");
    return Status::success();
  }

  // A buffer with its own memory, host-visible (and device-local if possible).
  Status buffer(VkDeviceSize size, VkBuffer* out, VkDeviceMemory* out_memory, const void* data) const {
    VkBufferCreateInfo b{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    b.size = std::max<VkDeviceSize>(size, 16);
    b.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
    b.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    if (vkCreateBuffer(info.device, &b, info.allocator, out) != VK_SUCCESS)
      return Status::failure(name + ": cannot create a buffer of " + std::to_string(size) + " bytes");
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(info.device, *out, &req);
    uint32_t type = UINT32_MAX;
    const VkMemoryPropertyFlags want[2] = {
        VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT | VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
        VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT};
    for (VkMemoryPropertyFlags flags : want) {
      for (uint32_t i = 0; i < memory.memoryTypeCount && type == UINT32_MAX; ++i)
        if ((req.memoryTypeBits & (1u << i)) && (memory.memoryTypes[i].propertyFlags & flags) == flags) type = i;
      if (type != UINT32_MAX) break;
    }
    if (type == UINT32_MAX) return Status::failure(name + ": no host-visible memory for the plan");
    VkMemoryAllocateInfo a{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    a.allocationSize = req.size;
    a.memoryTypeIndex = type;
    VkResult r = vkAllocateMemory(info.device, &a, info.allocator, out_memory);
    if (r != VK_SUCCESS)
      return Status::failure(name + ": cannot allocate " + std::to_string(req.size) + " bytes of device memory (" +
                             (r == VK_ERROR_OUT_OF_DEVICE_MEMORY ? "out of device memory" : "out of memory") + ")");
    if (vkBindBufferMemory(info.device, *out, *out_memory, 0) != VK_SUCCESS)
      return Status::failure(name + ": cannot bind buffer memory");
    void* mapped = nullptr;
    if (vkMapMemory(info.device, *out_memory, 0, VK_WHOLE_SIZE, 0, &mapped) != VK_SUCCESS)
      return Status::failure(name + ": cannot map buffer memory");
    if (size) std::memcpy(mapped, data, size_t(size));
    vkUnmapMemory(info.device, *out_memory);
    return Status::success();
  }
};

Status Evaluator::create(const EmbedCreateInfo& info, std::unique_ptr<Evaluator>* out) {
  if (!info.instance || !info.physical_device || !info.device || !info.get_instance_proc_addr)
    return Status::failure("morph::vk::Evaluator: instance, physical device, device and vkGetInstanceProcAddr are required");
  std::unique_ptr<Evaluator> e(new Evaluator());
  e->impl_ = std::make_unique<Impl>();
  Impl& m = *e->impl_;
  m.info = info;
#define MORPH_LOAD_INSTANCE(fn) m.fn = reinterpret_cast<PFN_##fn>(info.get_instance_proc_addr(info.instance, #fn));
  MORPH_VK_INSTANCE_FUNCTIONS(MORPH_LOAD_INSTANCE)
#undef MORPH_LOAD_INSTANCE
  if (info.get_device_proc_addr) m.vkGetDeviceProcAddr = info.get_device_proc_addr;
  if (!m.vkGetPhysicalDeviceProperties || !m.vkGetDeviceProcAddr)
    return Status::failure("morph::vk::Evaluator: vkGetInstanceProcAddr returned no instance functions");
  m.vkGetPhysicalDeviceProperties(info.physical_device, &m.properties);
  m.vkGetPhysicalDeviceMemoryProperties(info.physical_device, &m.memory);
  m.name = m.properties.deviceName;
#define MORPH_LOAD_DEVICE(fn) m.fn = reinterpret_cast<PFN_##fn>(m.vkGetDeviceProcAddr(info.device, #fn));
  MORPH_VK_DEVICE_FUNCTIONS(MORPH_LOAD_DEVICE)
#undef MORPH_LOAD_DEVICE
  if (!m.vkCmdPushDescriptorSetKHR)
    return Status::failure(m.name + ": the device was not created with VK_KHR_push_descriptor enabled");
  if (!m.vkCreateComputePipelines || !m.vkCmdDispatch)
    return Status::failure(m.name + ": vkGetDeviceProcAddr returned no device functions");
  uint32_t families = 0;
  m.vkGetPhysicalDeviceQueueFamilyProperties(info.physical_device, &families, nullptr);
  std::vector<VkQueueFamilyProperties> props(families);
  m.vkGetPhysicalDeviceQueueFamilyProperties(info.physical_device, &families, props.data());
  if (info.queue_family >= families || !(props[info.queue_family].queueFlags & VK_QUEUE_COMPUTE_BIT))
    return Status::failure(m.name + ": queue family " + std::to_string(info.queue_family) + " does not support compute");
  m.max_groups = m.properties.limits.maxComputeWorkGroupCount[0];
  if (info.max_workgroups_per_dispatch) m.max_groups = std::min(m.max_groups, info.max_workgroups_per_dispatch);

  if (Status s = m.layouts(4, &m.set_layout, &m.layout); !s) return s;
  if (Status s = m.layouts(5, &m.normals_set_layout, &m.normals_layout); !s) return s;
  if (Status s = m.pipeline(kArcComp, sizeof(kArcComp), "arc", m.layout, &m.arc); !s) return s;
  if (Status s = m.pipeline(kLerpComp, sizeof(kLerpComp), "lerp", m.layout, &m.lerp); !s) return s;
  if (Status s = m.pipeline(kCopyComp, sizeof(kCopyComp), "copy", m.layout, &m.copy); !s) return s;
  if (Status s = m.pipeline(kNormalsComp, sizeof(kNormalsComp), "normals", m.normals_layout, &m.normals); !s)
    return s;
  *out = std::move(e);
  return Status::success();
}

Evaluator::~Evaluator() {
  if (impl_) impl_->destroy();
}

const std::string& Evaluator::deviceName() const { return impl_->name; }

GpuPlan::~GpuPlan() {
  if (!owner_) return;
  const Evaluator::Impl& m = *owner_->impl_;
  for (VkBuffer b : {records_, axes_, targets_, initial_})
    if (b) m.vkDestroyBuffer(m.info.device, b, m.info.allocator);
  for (VkDeviceMemory mem : memories_)
    if (mem) m.vkFreeMemory(m.info.device, mem, m.info.allocator);
}

Status Evaluator::upload(const Plan& plan, std::unique_ptr<GpuPlan>* out, bool baselines) const {
  const Impl& m = *impl_;
  const uint64_t n = plan.vertexCount();
  if (n > UINT32_MAX) return Status::failure(m.name + ": a plan of " + std::to_string(n) + " vertices is too large");
  std::unique_ptr<GpuPlan> g(new GpuPlan());
  g->owner_ = this;
  g->count_ = uint32_t(n);
  std::vector<glm::vec4> targets(n), initial;
  for (uint64_t i = 0; i < n; ++i) targets[i] = glm::vec4(plan.targets[i], 1.0f);
  if (Status s = m.buffer(n * sizeof(gpu::MorphArcRecord), &g->records_, &g->memories_[0], plan.records.data()); !s) return s;
  if (Status s = m.buffer(n * sizeof(uint32_t), &g->axes_, &g->memories_[1], plan.axes.data()); !s) return s;
  if (Status s = m.buffer(n * sizeof(glm::vec4), &g->targets_, &g->memories_[2], targets.data()); !s) return s;
  if (baselines) {
    initial.resize(n);
    for (uint64_t i = 0; i < n; ++i) initial[i] = glm::vec4(glm::vec3(plan.records[i].origin_angle), 1.0f);
    if (Status s = m.buffer(n * sizeof(glm::vec4), &g->initial_, &g->memories_[3], initial.data()); !s) return s;
  }
  *out = std::move(g);
  return Status::success();
}

void Evaluator::cmdEvaluate(VkCommandBuffer cmd, const GpuPlan& plan, float t, Method method, VkBuffer output,
                            VkDeviceSize offset, Kernel kernel) const {
  const Impl& m = *impl_;
  const uint32_t n = plan.count_;
  if (n == 0) return;
  if (kernel != Kernel::Arc && !plan.initial_) return;
  const VkDeviceSize out_size = VkDeviceSize(n) * 16;

  m.barrierBeforeWrite(cmd, output, offset, out_size);

  const VkPipeline pipe = kernel == Kernel::Arc ? m.arc : kernel == Kernel::Lerp ? m.lerp : m.copy;
  m.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipe);

  // Each binding may span at most maxStorageBufferRange bytes: bind the plan
  // in chunks of whole 256-vertex blocks (so every descriptor offset is a
  // multiple of 1024 bytes, above any minStorageBufferOffsetAlignment), the
  // largest binding being the 32-byte records.
  const uint64_t range = m.properties.limits.maxStorageBufferRange;
  const uint64_t chunk = std::max<uint64_t>(256, (range / sizeof(gpu::MorphArcRecord)) / 256 * 256);
  const VkBuffer first_binding = kernel == Kernel::Arc ? plan.records_ : plan.initial_;
  const VkDeviceSize first_stride = kernel == Kernel::Arc ? sizeof(gpu::MorphArcRecord) : 16;
  for (uint64_t base = 0; base < n; base += chunk) {
    const uint64_t count = std::min<uint64_t>(chunk, n - base);
    VkDescriptorBufferInfo infos[4] = {
        {first_binding, base * first_stride, count * first_stride},
        {plan.axes_, base * 4, count * 4},
        {plan.targets_, base * 16, count * 16},
        {output, offset + base * 16, count * 16},
    };
    m.pushBuffers(cmd, m.layout, infos, 4);
    // Past maxComputeWorkGroupCount[0] workgroups, several dispatches, each
    // told its first vertex within the chunk.
    PushConstants pc{t, uint32_t(method), 0, 0};
    m.dispatchSplit(cmd, m.layout, pc, count);
  }

  m.barrierAfterWrite(cmd, output, offset, out_size);
}

GpuTopology::~GpuTopology() {
  if (!owner_) return;
  const Evaluator::Impl& m = *owner_->impl_;
  for (VkBuffer b : {triangles_, offsets_, faces_})
    if (b) m.vkDestroyBuffer(m.info.device, b, m.info.allocator);
  for (VkDeviceMemory mem : memories_)
    if (mem) m.vkFreeMemory(m.info.device, mem, m.info.allocator);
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
  if (Status s = m.buffer(triangles.size() * 12, &g->triangles_, &g->memories_[0], triangles.data()); !s) return s;
  if (Status s = m.buffer(vf.offsets.size() * 4, &g->offsets_, &g->memories_[1], vf.offsets.data()); !s) return s;
  if (Status s = m.buffer(vf.faces.size() * 4, &g->faces_, &g->memories_[2], vf.faces.data()); !s) return s;
  *out = std::move(g);
  return Status::success();
}

void Evaluator::cmdNormals(VkCommandBuffer cmd, const GpuTopology& topology, VkBuffer positions,
                           VkDeviceSize positions_offset, VkBuffer normals, VkDeviceSize normals_offset) const {
  const Impl& m = *impl_;
  const uint32_t n = topology.count_;
  if (n == 0) return;
  const VkDeviceSize size = VkDeviceSize(n) * 16;
  m.barrierBeforeWrite(cmd, normals, normals_offset, size);
  m.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, m.normals);
  VkDescriptorBufferInfo infos[5] = {
      {positions, positions_offset, size},
      {topology.triangles_, 0, VK_WHOLE_SIZE},
      {topology.offsets_, 0, VK_WHOLE_SIZE},
      {topology.faces_, 0, VK_WHOLE_SIZE},
      {normals, normals_offset, size},
  };
  m.pushBuffers(cmd, m.normals_layout, infos, 5);
  m.dispatchSplit(cmd, m.normals_layout, PushConstants{0.0f, 0, 0, 0}, n);
  m.barrierAfterWrite(cmd, normals, normals_offset, size);
}

}  // namespace morph::vk
