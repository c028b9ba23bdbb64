// The rig evaluator: two pipelines on an Evaluator's borrowed device, through
// its function table (evaluator_impl.h).
// evaluator_impl.h first: it defines VK_NO_PROTOTYPES before Vulkan's header.
#include "evaluator_impl.h"

#include "device_block.h"

#include "morph/vk/rig.h"
#include "morph/vk/rig_interface.h"
#include "shaders/rig_comp.h"
#include "shaders/rig_linear_comp.h"
#include "shaders/rig_strided_comp.h"

namespace morph::vk {

Status RigEvaluator::create(const Evaluator& evaluator, std::unique_ptr<RigEvaluator>* out) {
  std::unique_ptr<RigEvaluator> r(new RigEvaluator());
  r->evaluator_ = &evaluator;
  const Evaluator::Impl& m = *evaluator.impl_;
  if (Status s = m.layouts("rig", MORPH_RIG_BINDING_COUNT, &r->set_layout_, &r->layout_); !s) return s;
  if (Status s = m.pipeline(kRigComp, sizeof(kRigComp), "rig", r->layout_, &r->arc_); !s) return s;
  if (Status s = m.pipeline(kRigLinearComp, sizeof(kRigLinearComp), "linear rig", r->layout_, &r->linear_); !s)
    return s;
  if (Status s = m.pipeline(kRigStridedComp, sizeof(kRigStridedComp), "rig (interleaved)", r->layout_, &r->strided_);
      !s)
    return s;
  *out = std::move(r);
  return Status::success();
}

RigEvaluator::~RigEvaluator() {
  const Evaluator::Impl& m = *evaluator_->impl_;
  VkDevice d = m.info.device;
  const VkAllocationCallbacks* a = m.info.allocator;
  for (VkPipeline p : {arc_, linear_, strided_})
    if (p) m.vkDestroyPipeline(d, p, a);
  if (layout_) m.vkDestroyPipelineLayout(d, layout_, a);
  if (set_layout_) m.vkDestroyDescriptorSetLayout(d, set_layout_, a);
}

GpuRig::~GpuRig() {
  if (owner_ && block_) destroyBlock(*owner_->evaluator_->impl_, block_.get());
}

bool GpuRig::staged() const { return block_ && block_->staging; }

void GpuRig::releaseStaging() {
  if (owner_ && block_) vk::releaseStaging(*owner_->evaluator_->impl_, block_.get());
}

void RigEvaluator::cmdUpload(VkCommandBuffer cmd, const GpuRig& rig) const {
  cmdUploadBlock(*evaluator_->impl_, cmd, *rig.block_);
}

namespace {
// The parts of GpuRig's block.
enum : int { kRecords, kAxes, kTargets, kOffsets, kEntryTargets, kWeights, kNeutral };
}  // namespace

// Splits the rig into bindings of at most `range` bytes each (the records,
// 32·K bytes per entry for K segments, are the largest per entry; neutral and
// output, 16 bytes per vertex, per vertex): consecutive blocks of 16 vertices
// (so vertex offsets are multiples of 256 bytes), each chunk's entries bound
// from the multiple of 64 entries at or below its first (so entry offsets are
// multiples of 256 bytes too, 256·K for the records and axis words: above any
// minStorageBufferOffsetAlignment). An entry's K records are adjacent
// (morph/rig_layout.h), so a chunk's entries are one range of records and a
// keyed rig needs no skew (unlike a keyed plan's segment in embed.cpp, which
// starts at record k·n, anywhere).
namespace {
Status planChunks(const std::string& device, const std::vector<uint32_t>& offsets, uint32_t segments, uint64_t range,
                  std::vector<GpuRig::Chunk>* out) {
  constexpr uint64_t kBlock = 16, kEntryAlign = 64;
  const uint64_t n = offsets.size() - 1;
  const uint64_t max_entries = range / (sizeof(gpu::MorphArcRecord) * segments);
  const uint64_t max_vertices = std::max<uint64_t>(kBlock, (range / 16) / kBlock * kBlock);
  uint64_t offset_words = 0;
  for (uint64_t v0 = 0; v0 < n;) {
    GpuRig::Chunk c;
    c.first_vertex = uint32_t(v0);
    c.entry_base = offsets[v0] / kEntryAlign * kEntryAlign;
    uint64_t v1 = v0;
    while (v1 < n) {
      const uint64_t next = std::min<uint64_t>(n, v1 + kBlock);
      if (offsets[next] - c.entry_base > max_entries || next - v0 > max_vertices) break;
      v1 = next;
    }
    if (v1 == v0)
      return Status::failure(device + ": rig vertices " + std::to_string(v0) + "–" +
                             std::to_string(std::min<uint64_t>(n, v0 + kBlock) - 1) + " have " +
                             std::to_string(offsets[std::min<uint64_t>(n, v0 + kBlock)] - offsets[v0]) +
                             " entries, more than one storage-buffer binding of " + std::to_string(range) +
                             " bytes holds");
    c.vertices = uint32_t(v1 - v0);
    c.entries = offsets[v1] - c.entry_base;
    c.offset_word = offset_words;
    offset_words += (c.vertices + 1 + kEntryAlign - 1) / kEntryAlign * kEntryAlign;
    out->push_back(c);
    v0 = v1;
  }
  return Status::success();
}
}  // namespace

Status RigEvaluator::upload(const Rig& rig, std::unique_ptr<GpuRig>* out) const {
  const Evaluator::Impl& m = *evaluator_->impl_;
  const uint64_t n = rig.vertexCount(), k = rig.targets.size(), entries = rig.entryCount();
  if (k > GpuRig::kMaxTargets)
    return Status::failure(m.name + ": a rig of " + std::to_string(k) + " targets has more than " +
                           std::to_string(GpuRig::kMaxTargets));
  if (n >= UINT32_MAX || entries >= UINT32_MAX)
    return Status::failure(m.name + ": a rig of " + std::to_string(n) + " vertices and " + std::to_string(entries) +
                           " entries has more than 2^32 − 1 of one or the other");
  RigCsr csr = rigVertexMajor(rig);
  const uint64_t segments = csr.segments;
  std::unique_ptr<GpuRig> g(new GpuRig());
  if (Status s = planChunks(m.name, csr.offsets, csr.segments, m.binding_range, &g->chunks_); !s) return s;
  // Each chunk's vertex offsets relative to its entry base, padded to 64
  // words; the entry arrays padded by 64 entries, so that every binding's
  // range (at least one element) lies inside its buffer.
  std::vector<uint32_t> offsets(g->chunks_.empty() ? 1 : g->chunks_.back().offset_word + g->chunks_.back().vertices + 1);
  for (const GpuRig::Chunk& c : g->chunks_)
    for (uint32_t i = 0; i <= c.vertices; ++i)
      offsets[c.offset_word + i] = uint32_t(csr.offsets[c.first_vertex + i] - c.entry_base);
  constexpr uint64_t kPadEntries = 64;
  const uint64_t padded = entries + kPadEntries;
  csr.records.resize(padded * segments, gpu::MorphArcRecord{});
  csr.axes.resize(padded * segments, 0u);
  csr.entry_targets.resize(padded, 0u);
  std::vector<glm::vec4> targets(padded, glm::vec4(0.0f)), neutral(n);
  for (uint64_t e = 0; e < entries; ++e) targets[e] = glm::vec4(csr.targets[e], 1.0f);
  for (uint64_t v = 0; v < n; ++v) neutral[v] = glm::vec4(rig.neutral[v], 1.0f);
  const std::vector<gpu::MorphRigWeight> zeros(k, gpu::MorphRigWeight{0.0f, 0.0f, 0u, csr.segments});
  g->owner_ = this;
  g->vertices_ = uint32_t(n);
  g->targets_ = uint32_t(k);
  g->entries_ = uint32_t(entries);
  g->method_ = rig.method;
  g->segments_ = csr.segments;
  const BlockPart parts[GpuRig::kParts] = {
      {csr.records.data(), padded * segments * sizeof(gpu::MorphArcRecord)},
      {csr.axes.data(), padded * segments * 4},
      {targets.data(), padded * 16},
      {offsets.data(), offsets.size() * 4},
      {csr.entry_targets.data(), padded * 4},
      {zeros.data(), k * sizeof(gpu::MorphRigWeight)},
      {neutral.data(), n * 16},
  };
  g->block_ = std::make_unique<DeviceBlock>();
  if (Status s = createBlock(m, "the rig", parts, GpuRig::kParts, g->block_.get()); !s) return s;
  *out = std::move(g);
  return Status::success();
}

void RigEvaluator::cmdEvaluate(VkCommandBuffer cmd, const GpuRig& rig, const float* weights, VkBuffer output,
                               VkDeviceSize offset, RigKernel kernel) const {
  record(cmd, rig, weights, kernel, Evaluator::OutputWords{output, offset, 16, 0, 4, false});
}

Status RigEvaluator::cmdEvaluate(VkCommandBuffer cmd, const GpuRig& rig, const float* weights,
                                 const VertexBufferLayout& out) const {
  const Evaluator::Impl& m = *evaluator_->impl_;
  if (Status s = evaluator_->checkLayout(out, rig.vertices_); !s) return s;
  const Evaluator::OutputWords words{out.buffer, out.offset, out.stride, out.position_offset, out.position_components,
                                     true};
  for (const GpuRig::Chunk& c : rig.chunks_)
    if (c.vertices && words.extent(c.vertices) + 256 > m.binding_range)
      return Status::failure(m.name + ": vertex layout: " + std::to_string(c.vertices) + " vertices of stride " +
                             std::to_string(out.stride) + " exceed one storage-buffer binding (" +
                             std::to_string(m.binding_range) + " bytes) for the rig");
  record(cmd, rig, weights, RigKernel::Arc, words);
  return Status::success();
}

void RigEvaluator::record(VkCommandBuffer cmd, const GpuRig& rig, const float* weights, RigKernel kernel,
                          const Evaluator::OutputWords& out) const {
  const Evaluator::Impl& m = *evaluator_->impl_;
  const uint32_t n = rig.vertices_;
  if (n == 0) return;
  const DeviceBlock& block = *rig.block_;
  const VkBuffer weight_buffer = block.buffer;
  const VkDeviceSize weight_offset = block.offset[kWeights];
  if (rig.targets_) {
    // An earlier frame's dispatch has read the weights before they change…
    VkBufferMemoryBarrier b{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
    b.srcAccessMask = VK_ACCESS_SHADER_READ_BIT;
    b.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.buffer = weight_buffer;
    b.offset = weight_offset;
    b.size = block.range[kWeights];
    m.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 1,
                           &b, 0, nullptr);
    // Each target's weight, segment and local time, once per frame (rig_layout.h
    // morphRigWeight), in pieces of vkCmdUpdateBuffer's 65536 bytes at most.
    std::vector<gpu::MorphRigWeight> frame(rig.targets_);
    rigFrameWeights(rig.method_, rig.segments_, weights, frame.size(), frame.data());
    constexpr VkDeviceSize kPiece = 65536;
    const VkDeviceSize bytes = VkDeviceSize(rig.targets_) * sizeof(gpu::MorphRigWeight);
    for (VkDeviceSize at = 0; at < bytes; at += kPiece)
      m.vkCmdUpdateBuffer(cmd, weight_buffer, weight_offset + at, std::min(kPiece, bytes - at),
                          reinterpret_cast<const char*>(frame.data()) + at);
    // … and this frame's dispatch reads the new ones.
    b.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    b.dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
    m.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 0, nullptr, 1,
                           &b, 0, nullptr);
  }
  const VkDeviceSize out_size = out.extent(n);
  m.barrierBeforeWrite(cmd, out.buffer, out.offset, out_size);
  m.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE,
                      kernel == RigKernel::Arc ? (out.strided ? strided_ : arc_) : linear_);
  const VkDeviceSize align = std::max<VkDeviceSize>(m.properties.limits.minStorageBufferOffsetAlignment, 4);
  PushConstants pc{0.0f, uint32_t(rig.method_), 0, 0};
  pc.out_stride = out.stride / 4;
  pc.out_components = out.components;
  // One binding set and dispatch (or several past maxComputeWorkGroupCount)
  // per chunk, every binding a range of at most binding_range bytes.
  for (const GpuRig::Chunk& c : rig.chunks_) {
    const VkDeviceSize e = c.entry_base, ne = std::max<VkDeviceSize>(c.entries, 1);
    const VkDeviceSize v = c.first_vertex, nv = c.vertices;
    VkDescriptorBufferInfo infos[MORPH_RIG_BINDING_COUNT];
    const VkDeviceSize k = rig.segments_;  // records and axis words per entry
    const VkBuffer buf = block.buffer;
    const VkDeviceSize* at = block.offset;
    infos[MORPH_RIG_BINDING_RECORDS] = {buf, at[kRecords] + e * k * sizeof(gpu::MorphArcRecord),
                                        ne * k * sizeof(gpu::MorphArcRecord)};
    infos[MORPH_RIG_BINDING_AXES] = {buf, at[kAxes] + e * k * 4, ne * k * 4};
    infos[MORPH_RIG_BINDING_TARGETS] = {buf, at[kTargets] + e * 16, ne * 16};
    // The output: vec4 from its (aligned) vertex; strided from the aligned
    // byte below, the kernel told the word of the chunk's first position.
    const VkDeviceSize start = out.offset + v * out.stride;
    const VkDeviceSize out_at = out.strided ? start / align * align : start;
    pc.out_word = uint32_t((start - out_at + out.attribute) / 4);
    infos[MORPH_RIG_BINDING_OUTPUT] = {out.buffer, out_at, start - out_at + out.extent(nv)};
    infos[MORPH_RIG_BINDING_OFFSETS] = {buf, at[kOffsets] + c.offset_word * 4, (nv + 1) * 4};
    infos[MORPH_RIG_BINDING_ENTRY_TARGETS] = {buf, at[kEntryTargets] + e * 4, ne * 4};
    infos[MORPH_RIG_BINDING_WEIGHTS] = {buf, weight_offset, block.range[kWeights]};
    infos[MORPH_RIG_BINDING_NEUTRAL] = {buf, at[kNeutral] + v * 16, nv * 16};
    if (!m.pushBuffers(cmd, set_layout_, layout_, infos, MORPH_RIG_BINDING_COUNT)) continue;
    m.dispatchSplit(cmd, layout_, pc, nv);
  }
  m.barrierAfterWrite(cmd, out.buffer, out.offset, out_size);
}

}  // namespace morph::vk
