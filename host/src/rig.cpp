// The rig evaluator: two pipelines on an Evaluator's borrowed device, through
// its function table (evaluator_impl.h).
// evaluator_impl.h first: it defines VK_NO_PROTOTYPES before Vulkan's header.
#include "evaluator_impl.h"

#include "morph/vk/rig.h"
#include "morph/vk/rig_interface.h"
#include "shaders/rig_comp.h"
#include "shaders/rig_linear_comp.h"

namespace morph::vk {

Status RigEvaluator::create(const Evaluator& evaluator, std::unique_ptr<RigEvaluator>* out) {
  std::unique_ptr<RigEvaluator> r(new RigEvaluator());
  r->evaluator_ = &evaluator;
  const Evaluator::Impl& m = *evaluator.impl_;
  if (Status s = m.layouts(MORPH_RIG_BINDING_COUNT, &r->set_layout_, &r->layout_); !s) return s;
  if (Status s = m.pipeline(kRigComp, sizeof(kRigComp), "rig", r->layout_, &r->arc_); !s) return s;
  if (Status s = m.pipeline(kRigLinearComp, sizeof(kRigLinearComp), "linear rig", r->layout_, &r->linear_); !s)
    return s;
  *out = std::move(r);
  return Status::success();
}

RigEvaluator::~RigEvaluator() {
  const Evaluator::Impl& m = *evaluator_->impl_;
  VkDevice d = m.info.device;
  const VkAllocationCallbacks* a = m.info.allocator;
  for (VkPipeline p : {arc_, linear_})
    if (p) m.vkDestroyPipeline(d, p, a);
  if (layout_) m.vkDestroyPipelineLayout(d, layout_, a);
  if (set_layout_) m.vkDestroyDescriptorSetLayout(d, set_layout_, a);
}

GpuRig::~GpuRig() {
  if (!owner_) return;
  const Evaluator::Impl& m = *owner_->evaluator_->impl_;
  for (VkBuffer b : buffers_)
    if (b) m.vkDestroyBuffer(m.info.device, b, m.info.allocator);
  for (VkDeviceMemory mem : memories_)
    if (mem) m.vkFreeMemory(m.info.device, mem, m.info.allocator);
}

namespace {
// Indices into GpuRig::buffers_.
enum : int { kRecords, kAxes, kTargets, kOffsets, kEntryTargets, kWeights, kNeutral };
}  // namespace

Status RigEvaluator::upload(const Rig& rig, std::unique_ptr<GpuRig>* out) const {
  const Evaluator::Impl& m = *evaluator_->impl_;
  const uint64_t n = rig.vertexCount(), k = rig.targets.size(), entries = rig.entryCount();
  if (k > GpuRig::kMaxTargets)
    return Status::failure(m.name + ": a rig of " + std::to_string(k) + " targets has more than " +
                           std::to_string(GpuRig::kMaxTargets));
  const uint64_t limit = m.properties.limits.maxStorageBufferRange;
  const uint64_t largest = std::max<uint64_t>(entries * sizeof(gpu::MorphArcRecord), (n + 1) * 16);
  if (n >= UINT32_MAX || entries >= UINT32_MAX || largest > limit)
    return Status::failure(m.name + ": a rig of " + std::to_string(n) + " vertices and " + std::to_string(entries) +
                           " entries needs a " + std::to_string(largest) + "-byte buffer, more than maxStorageBufferRange (" +
                           std::to_string(limit) + " bytes)");
  const RigCsr csr = rigVertexMajor(rig);
  std::vector<glm::vec4> targets(entries), neutral(n);
  for (uint64_t e = 0; e < entries; ++e) targets[e] = glm::vec4(csr.targets[e], 1.0f);
  for (uint64_t v = 0; v < n; ++v) neutral[v] = glm::vec4(rig.neutral[v], 1.0f);
  const std::vector<float> zeros(k, 0.0f);
  std::unique_ptr<GpuRig> g(new GpuRig());
  g->owner_ = this;
  g->vertices_ = uint32_t(n);
  g->targets_ = uint32_t(k);
  g->entries_ = uint32_t(entries);
  g->method_ = rig.method;
  struct Data {
    uint64_t bytes;
    const void* data;
  };
  const Data data[GpuRig::kBuffers] = {
      {entries * sizeof(gpu::MorphArcRecord), csr.records.data()},
      {entries * 4, csr.axes.data()},
      {entries * 16, targets.data()},
      {(n + 1) * 4, csr.offsets.data()},
      {entries * 4, csr.entry_targets.data()},
      {k * 4, zeros.data()},
      {n * 16, neutral.data()},
  };
  for (int i = 0; i < GpuRig::kBuffers; ++i) {
    const VkBufferUsageFlags extra = i == kWeights ? VK_BUFFER_USAGE_TRANSFER_DST_BIT : 0;
    if (Status s = m.buffer(data[i].bytes, &g->buffers_[i], &g->memories_[i], data[i].data, extra); !s) return s;
  }
  *out = std::move(g);
  return Status::success();
}

void RigEvaluator::cmdEvaluate(VkCommandBuffer cmd, const GpuRig& rig, const float* weights, VkBuffer output,
                               VkDeviceSize offset, RigKernel kernel) const {
  const Evaluator::Impl& m = *evaluator_->impl_;
  const uint32_t n = rig.vertices_;
  if (n == 0) return;
  const VkBuffer weight_buffer = rig.buffers_[kWeights];
  if (rig.targets_) {
    // An earlier frame's dispatch has read the weights before they change…
    VkBufferMemoryBarrier b{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
    b.srcAccessMask = VK_ACCESS_SHADER_READ_BIT;
    b.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.buffer = weight_buffer;
    b.offset = 0;
    b.size = VK_WHOLE_SIZE;
    m.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 1,
                           &b, 0, nullptr);
    m.vkCmdUpdateBuffer(cmd, weight_buffer, 0, VkDeviceSize(rig.targets_) * 4, weights);
    // … and this frame's dispatch reads the new ones.
    b.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    b.dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
    m.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 0, nullptr, 1,
                           &b, 0, nullptr);
  }
  const VkDeviceSize out_size = VkDeviceSize(n) * 16;
  m.barrierBeforeWrite(cmd, output, offset, out_size);
  m.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, kernel == RigKernel::Arc ? arc_ : linear_);
  VkDescriptorBufferInfo infos[MORPH_RIG_BINDING_COUNT];
  for (int i = 0; i < MORPH_RIG_BINDING_COUNT; ++i) infos[i] = {VK_NULL_HANDLE, 0, VK_WHOLE_SIZE};
  infos[MORPH_RIG_BINDING_RECORDS].buffer = rig.buffers_[kRecords];
  infos[MORPH_RIG_BINDING_AXES].buffer = rig.buffers_[kAxes];
  infos[MORPH_RIG_BINDING_TARGETS].buffer = rig.buffers_[kTargets];
  infos[MORPH_RIG_BINDING_OUTPUT] = {output, offset, out_size};
  infos[MORPH_RIG_BINDING_OFFSETS].buffer = rig.buffers_[kOffsets];
  infos[MORPH_RIG_BINDING_ENTRY_TARGETS].buffer = rig.buffers_[kEntryTargets];
  infos[MORPH_RIG_BINDING_WEIGHTS].buffer = weight_buffer;
  infos[MORPH_RIG_BINDING_NEUTRAL].buffer = rig.buffers_[kNeutral];
  m.pushBuffers(cmd, layout_, infos, MORPH_RIG_BINDING_COUNT);
  m.dispatchSplit(cmd, layout_, PushConstants{0.0f, uint32_t(rig.method_), 0, 0}, n);
  m.barrierAfterWrite(cmd, output, offset, out_size);
}

}  // namespace morph::vk
