// vk/src/evaluator_impl.h — the embeddable evaluator's private state: the
// function table loaded from the host, the pipelines, and the helpers that
// record barriers, push descriptors and split dispatches. Shared by embed.cpp
// (the Evaluator) and rig.cpp (its sibling, the RigEvaluator); not installed.
#pragma once

#define VK_NO_PROTOTYPES
#include "morph/vk/embed.h"

#include <algorithm>
#include <cstring>
#include <mutex>
#include <string>
#include <vector>

#include "morph/vk/gpu_interface.h"
#include "morph/vk/resources.h"

namespace morph::vk {

// Every Vulkan entry point the library calls, loaded from the host's loader:
// these, and the buffer and memory functions of morph/vk/resources.h
// (MORPH_VK_MEMORY_FUNCTIONS, in Impl::resources).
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
  X(vkCmdBindPipeline)               \
  X(vkCmdPushConstants)              \
  X(vkCmdDispatch)                   \
  X(vkCmdDispatchIndirect)           \
  X(vkCmdPipelineBarrier)            \
  X(vkCmdUpdateBuffer)               \
  X(vkCmdCopyBuffer)                 \
  X(vkCmdPushDescriptorSetKHR)      \
  X(vkCreateDescriptorPool)         \
  X(vkDestroyDescriptorPool)        \
  X(vkResetDescriptorPool)          \
  X(vkAllocateDescriptorSets)       \
  X(vkUpdateDescriptorSets)         \
  X(vkCmdBindDescriptorSets)

/// Where an evaluation writes: vec4 positions (stride 16, the old path: the
/// offset aligned by the caller) or an interleaved vertex buffer's words
/// (strided: bound from the aligned byte below, morph/vk/vertex_layout.h).
struct Evaluator::OutputWords {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceSize offset = 0;   ///< byte of vertex 0
  uint32_t stride = 16;      ///< bytes per vertex
  uint32_t attribute = 0;    ///< byte of the attribute written within a vertex
  uint32_t components = 4;   ///< floats written per vertex
  bool strided = false;      ///< the strided kernels (float words[])
  /// Bytes from `offset` to the end of vertex n − 1's attribute (n ≥ 1).
  VkDeviceSize extent(uint64_t n) const { return (n - 1) * stride + attribute + 4 * components; }
};

struct Evaluator::Impl {
#define MORPH_DECLARE(name) PFN_##name name = nullptr;
  MORPH_VK_INSTANCE_FUNCTIONS(MORPH_DECLARE)
  MORPH_VK_DEVICE_FUNCTIONS(MORPH_DECLARE)
#undef MORPH_DECLARE
  EmbedCreateInfo info;
  VkPhysicalDeviceProperties properties{};
  std::string name;
  /// The device for the helpers of morph/vk/resources.h: the memory
  /// functions of this table, the host's device, allocator and memory types.
  ResourceDevice resources;
  uint32_t max_groups = 65535;
  /// Bytes one storage-buffer binding may span: maxStorageBufferRange, or
  /// less with EmbedCreateInfo::max_binding_bytes.
  uint64_t binding_range = 1u << 27;
  /// Whether buffers are bound by push descriptors (VK_KHR_push_descriptor
  /// enabled, and not EmbedCreateInfo::no_push_descriptor); else by
  /// descriptor sets from the frames' pools (descriptor_frames.cpp).
  bool push = true;
  /// The fallback's pools: frames_in_flight lists, sets of the current one
  /// handed out, beginFrame moving on and resetting the next. Guarded by
  /// pool_mutex (recording may happen on several threads).
  mutable std::mutex pool_mutex;
  mutable std::vector<std::vector<VkDescriptorPool>> frame_pools;
  mutable size_t current_frame = 0;
  /// A descriptor set of `layout` from the current frame's pools (a new pool
  /// when they are full), or VK_NULL_HANDLE when the device refuses one.
  VkDescriptorSet allocateSet(VkDescriptorSetLayout layout) const;
  /// Moves to the next frame's pools and resets them.
  void nextFrame() const;
  void destroyPools();

  /// vkSetDebugUtilsObjectNameEXT where EmbedCreateInfo::debug_utils is set.
  PFN_vkSetDebugUtilsObjectNameEXT vkSetDebugUtilsObjectNameEXT = nullptr;
  /// Whether the queue family has graphics: only then may barriers name the
  /// vertex stages and vertex-attribute reads (a compute-only family cannot).
  bool graphics_queue = true;

  VkPipelineStageFlags vertexStages() const {
    return graphics_queue ? VK_PIPELINE_STAGE_VERTEX_INPUT_BIT | VK_PIPELINE_STAGE_VERTEX_SHADER_BIT : 0;
  }
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE, normals_set_layout = VK_NULL_HANDLE,
                        instances_set_layout = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE, normals_layout = VK_NULL_HANDLE, instances_layout = VK_NULL_HANDLE;
  VkPipeline arc = VK_NULL_HANDLE, lerp = VK_NULL_HANDLE, copy = VK_NULL_HANDLE, normals = VK_NULL_HANDLE;
  /// The interleaved-output kernels (arc_strided.comp, normals_strided.comp)
  /// and the instance kernel (arc_instances.comp).
  VkPipeline arc_strided = VK_NULL_HANDLE, normals_strided = VK_NULL_HANDLE, instances = VK_NULL_HANDLE;

  // Names `handle` "morph: WHAT" for capture tools and validation messages,
  // where the host enabled VK_EXT_debug_utils (EmbedCreateInfo::debug_utils).
  void setName(VkObjectType type, uint64_t handle, const std::string& what) const {
    if (!vkSetDebugUtilsObjectNameEXT || !handle) return;
    const std::string name = "morph: " + what;
    VkDebugUtilsObjectNameInfoEXT n{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
    n.objectType = type;
    n.objectHandle = handle;
    n.pObjectName = name.c_str();
    vkSetDebugUtilsObjectNameEXT(info.device, &n);
  }

  void destroy() {
    destroyPools();
    VkDevice d = info.device;
    const VkAllocationCallbacks* a = info.allocator;
    for (VkPipeline p : {arc, lerp, copy, normals, arc_strided, normals_strided, instances})
      if (p && vkDestroyPipeline) vkDestroyPipeline(d, p, a);
    for (VkPipelineLayout l : {layout, normals_layout, instances_layout})
      if (l) vkDestroyPipelineLayout(d, l, a);
    for (VkDescriptorSetLayout l : {set_layout, normals_set_layout, instances_set_layout})
      if (l) vkDestroyDescriptorSetLayout(d, l, a);
  }

  // A push-descriptor set layout of `count` storage buffers and a pipeline
  // layout with a push-constant range of `push_bytes` (PushConstants'),
  // named after `what`'s kernels.
  Status layouts(const char* what, uint32_t count, VkDescriptorSetLayout* set, VkPipelineLayout* pipeline_layout,
                 uint32_t push_bytes = sizeof(PushConstants)) const {
    std::vector<VkDescriptorSetLayoutBinding> bindings(count);
    for (uint32_t i = 0; i < count; ++i) {
      bindings[i] = {};
      bindings[i].binding = i;
      bindings[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
      bindings[i].descriptorCount = 1;
      bindings[i].stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
    }
    VkDescriptorSetLayoutCreateInfo dl{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    dl.flags = push ? VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR : 0;
    dl.bindingCount = count;
    dl.pBindings = bindings.data();
    if (vkCreateDescriptorSetLayout(info.device, &dl, info.allocator, set) != VK_SUCCESS)
      return Status::failure(name + ": cannot create a descriptor set layout");
    VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, push_bytes};
    VkPipelineLayoutCreateInfo pl{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    pl.setLayoutCount = 1;
    pl.pSetLayouts = set;
    pl.pushConstantRangeCount = 1;
    pl.pPushConstantRanges = &range;
    if (vkCreatePipelineLayout(info.device, &pl, info.allocator, pipeline_layout) != VK_SUCCESS)
      return Status::failure(name + ": cannot create a pipeline layout");
    setName(VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT, uint64_t(*set), std::string(what) + " set layout");
    setName(VK_OBJECT_TYPE_PIPELINE_LAYOUT, uint64_t(*pipeline_layout), std::string(what) + " pipeline layout");
    return Status::success();
  }

  // One buffer memory barrier on [offset, offset + size) of `buffer`.
  void bufferBarrier(VkCommandBuffer cmd, VkBuffer buffer, VkDeviceSize offset, VkDeviceSize size,
                     VkPipelineStageFlags src_stage, VkAccessFlags src, VkPipelineStageFlags dst_stage,
                     VkAccessFlags dst) const {
    VkBufferMemoryBarrier b{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
    b.srcAccessMask = src;
    b.dstAccessMask = dst;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.buffer = buffer;
    b.offset = offset;
    b.size = size;
    vkCmdPipelineBarrier(cmd, src_stage, dst_stage, 0, 0, nullptr, 1, &b, 0, nullptr);
  }

  // Before writing [offset, offset + size) of `buffer`: earlier readers
  // (vertex fetch, shaders) and writers (earlier dispatches) finish first.
  void barrierBeforeWrite(VkCommandBuffer cmd, VkBuffer buffer, VkDeviceSize offset, VkDeviceSize size) const {
    bufferBarrier(cmd, buffer, offset, size, vertexStages() | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                  VK_ACCESS_SHADER_WRITE_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT);
  }

  // After the dispatches: the written range becomes visible to whoever reads
  // it next — vertex fetch, shaders, transfers, or the host after a fence.
  void barrierAfterWrite(VkCommandBuffer cmd, VkBuffer buffer, VkDeviceSize offset, VkDeviceSize size) const {
    bufferBarrier(cmd, buffer, offset, size, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                  vertexStages() | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT |
                      VK_PIPELINE_STAGE_HOST_BIT,
                  (graphics_queue ? VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT : 0) | VK_ACCESS_SHADER_READ_BIT |
                      VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_HOST_READ_BIT);
  }

  // Binds storage buffers 0 … count−1 of set 0 of `set_layout`: by push
  // descriptors, else in a set of the current frame's pools. False (nothing
  // bound) when the device refuses a set.
  bool pushBuffers(VkCommandBuffer cmd, VkDescriptorSetLayout set_layout, VkPipelineLayout pipeline_layout,
                   const VkDescriptorBufferInfo* infos, uint32_t count) const {
    VkDescriptorSet set = VK_NULL_HANDLE;
    if (!push && !(set = allocateSet(set_layout))) return false;
    VkWriteDescriptorSet writes[8];
    for (uint32_t i = 0; i < count; ++i) {
      writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
      writes[i].dstBinding = i;
      writes[i].descriptorCount = 1;
      writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
      writes[i].pBufferInfo = &infos[i];
      writes[i].dstSet = set;
    }
    if (push) {
      vkCmdPushDescriptorSetKHR(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_layout, 0, count, writes);
      return true;
    }
    vkUpdateDescriptorSets(info.device, count, writes, 0, nullptr);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_layout, 0, 1, &set, 0, nullptr);
    return true;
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
                  VkPipeline* out) const {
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
    VkResult r = vkCreateComputePipelines(info.device, info.pipeline_cache, 1, &c, info.allocator, out);
    vkDestroyShaderModule(info.device, module, info.allocator);
    if (r != VK_SUCCESS) return Status::failure(name + ": cannot create the " + what + " pipeline");
    setName(VK_OBJECT_TYPE_PIPELINE, uint64_t(*out), std::string(what) + " pipeline");
    return Status::success();
  }
};

}  // namespace morph::vk
