// Many instances per dispatch (morph/vk/embed.h GpuPlanSet,
// cmdEvaluateInstances): plans uploaded together with their directory, the
// host's instance table, and the 2D dispatch of arc_instances.comp (a
// workgroup row per instance).
#include "evaluator_impl.h"

#include "device_block.h"

namespace morph::vk {

namespace {
// The parts of a GpuPlanSet's block.
enum : int { kSetRecords, kSetAxes, kSetTargets, kSetDirectory };
constexpr VkDeviceSize kInstanceBytes = sizeof(gpu::MorphInstance);
}  // namespace

/// What one instance call dispatches: its table binding and either direct
/// counts or an indirect command.
struct Evaluator::InstanceCall {
  VkBuffer table = VK_NULL_HANDLE;
  VkDeviceSize table_offset = 0;
  uint32_t instances = 0;             ///< records in the table binding
  VkBuffer indirect = VK_NULL_HANDLE;  ///< null: direct, ⌈max vertices / 64⌉ × instances
  VkDeviceSize indirect_offset = 0;
};

GpuPlanSet::~GpuPlanSet() {
  if (owner_ && block_) destroyBlock(*owner_->impl_, block_.get());
}

bool GpuPlanSet::staged() const { return block_ && block_->staging; }

void GpuPlanSet::releaseStaging() {
  if (owner_ && block_) vk::releaseStaging(*owner_->impl_, block_.get());
}

Status Evaluator::upload(const std::vector<PlanRef>& plans, std::unique_ptr<GpuPlanSet>* out) const {
  const Impl& m = *impl_;
  const std::string what = m.name + ": a plan set";
  if (plans.empty()) return Status::failure(what + " needs at least one plan");
  std::unique_ptr<GpuPlanSet> g(new GpuPlanSet());
  g->owner_ = this;
  uint64_t records = 0, targets = 0;
  for (size_t i = 0; i < plans.size(); ++i) {
    const Plan* p = plans[i].plan;
    const std::string which = what + ", plan " + std::to_string(i);
    if (!p) return Status::failure(which + ": no plan");
    const uint64_t n = p->vertexCount(), k = std::max<uint32_t>(p->segments, 1);
    if (k > 1 && plans[i].method != Evaluation::Keyed)
      return Status::failure(which + ": a plan of " + std::to_string(k) + " segments evaluated as " +
                             toString(plans[i].method));
    if (p->records.size() < k * n || p->axes.size() < k * n)
      return Status::failure(which + ": fewer records than its segments and vertices");
    gpu::MorphPlanEntry e{};
    e.first_record = uint32_t(records);
    e.first_target = uint32_t(targets);
    e.vertex_count = uint32_t(n);
    e.segments = uint32_t(k);
    e.method = uint32_t(plans[i].method);
    records += k * n;
    targets += n;
    if (records > UINT32_MAX) return Status::failure(what + " of more than 2^32 - 1 records is too large");
    g->entries_.push_back(e);
    g->max_vertices_ = std::max(g->max_vertices_, e.vertex_count);
  }
  if (records * sizeof(gpu::MorphArcRecord) > m.binding_range)
    return Status::failure(what + " of " + std::to_string(records) + " records (" +
                           std::to_string(records * sizeof(gpu::MorphArcRecord)) +
                           " bytes) exceeds one storage-buffer binding (" + std::to_string(m.binding_range) +
                           " bytes)");
  std::vector<gpu::MorphArcRecord> all_records;
  std::vector<uint32_t> all_axes;
  std::vector<glm::vec4> all_targets;
  all_records.reserve(records);
  all_axes.reserve(records);
  all_targets.reserve(targets);
  for (size_t i = 0; i < plans.size(); ++i) {
    const Plan& p = *plans[i].plan;
    const size_t count = size_t(g->entries_[i].segments) * g->entries_[i].vertex_count;
    all_records.insert(all_records.end(), p.records.begin(), p.records.begin() + count);
    all_axes.insert(all_axes.end(), p.axes.begin(), p.axes.begin() + count);
    for (const glm::vec3& t : p.targets) all_targets.push_back(glm::vec4(t, 1.0f));
  }
  const BlockPart parts[4] = {
      {all_records.data(), all_records.size() * sizeof(gpu::MorphArcRecord)},
      {all_axes.data(), all_axes.size() * 4},
      {all_targets.data(), all_targets.size() * 16},
      {g->entries_.data(), g->entries_.size() * sizeof(gpu::MorphPlanEntry)},
  };
  g->block_ = std::make_unique<DeviceBlock>();
  if (Status s = createBlock(m, "the plan set", parts, 4, g->block_.get()); !s) return s;
  *out = std::move(g);
  return Status::success();
}

void Evaluator::cmdUpload(VkCommandBuffer cmd, const GpuPlanSet& set) const {
  cmdUploadBlock(*impl_, cmd, *set.block_);
}

void Evaluator::cmdUpdateInstances(VkCommandBuffer cmd, VkBuffer table, VkDeviceSize offset,
                                   const gpu::MorphInstance* instances, uint32_t count) const {
  const Impl& m = *impl_;
  if (count == 0) return;
  const VkDeviceSize bytes = VkDeviceSize(count) * kInstanceBytes;
  m.bufferBarrier(cmd, table, offset, bytes, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT,
                  VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
  constexpr VkDeviceSize kPiece = 65536;  // vkCmdUpdateBuffer's most
  for (VkDeviceSize at = 0; at < bytes; at += kPiece)
    m.vkCmdUpdateBuffer(cmd, table, offset + at, std::min(kPiece, bytes - at),
                        reinterpret_cast<const char*>(instances) + at);
  m.bufferBarrier(cmd, table, offset, bytes, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT);
}

Status Evaluator::cmdEvaluateInstances(VkCommandBuffer cmd, const GpuPlanSet& set, VkBuffer table,
                                       VkDeviceSize table_offset, uint32_t instance_count,
                                       const VertexBufferLayout& out) const {
  return recordInstances(cmd, set, InstanceCall{table, table_offset, instance_count}, out);
}

Status Evaluator::cmdEvaluateInstancesIndirect(VkCommandBuffer cmd, const GpuPlanSet& set, VkBuffer table,
                                               VkDeviceSize table_offset, uint32_t max_instances, VkBuffer indirect,
                                               VkDeviceSize indirect_offset, const VertexBufferLayout& out) const {
  if (!indirect || indirect_offset % 4)
    return Status::failure(impl_->name + ": instances: the indirect command needs a buffer and an offset that is a "
                                         "multiple of 4 (got " + std::to_string(indirect_offset) + ")");
  return recordInstances(cmd, set, InstanceCall{table, table_offset, max_instances, indirect, indirect_offset}, out);
}

Status Evaluator::recordInstances(VkCommandBuffer cmd, const GpuPlanSet& set, const InstanceCall& call,
                                  const VertexBufferLayout& out) const {
  const Impl& m = *impl_;
  const auto fail = [&](const std::string& why) { return Status::failure(m.name + ": instances: " + why); };
  if (Status s = checkLayout(out, 1); !s) return s;
  const VkDeviceSize align = std::max<VkDeviceSize>(m.properties.limits.minStorageBufferOffsetAlignment, 4);
  if (!call.table || call.table_offset % align)
    return fail("the instance table needs a buffer and an offset that is a multiple of " + std::to_string(align) +
                " (got " + std::to_string(call.table_offset) + ")");
  if (VkDeviceSize(call.instances) * kInstanceBytes > m.binding_range)
    return fail(std::to_string(call.instances) + " instances exceed one storage-buffer binding");
  const uint32_t end = out.position_offset + 4 * out.position_components;
  const VkDeviceSize at = out.offset / align * align, skew = out.offset - at;
  if (skew + out.size > m.binding_range)
    return fail("the layout's " + std::to_string(out.size) + " bytes exceed one storage-buffer binding (" +
                std::to_string(m.binding_range) + " bytes): give a smaller size");
  if (call.instances == 0 || set.max_vertices_ == 0) return Status::success();
  const VkDeviceSize capacity = (out.size - end) / out.stride + 1;  // vertices whose position fits
  const VkDeviceSize extent = (capacity - 1) * out.stride + end;
  const DeviceBlock& b = *set.block_;

  m.barrierBeforeWrite(cmd, out.buffer, out.offset, extent);
  m.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, m.instances);
  const VkDescriptorBufferInfo infos[6] = {
      {b.buffer, b.offset[kSetRecords], b.range[kSetRecords]},
      {b.buffer, b.offset[kSetAxes], b.range[kSetAxes]},
      {b.buffer, b.offset[kSetTargets], b.range[kSetTargets]},
      {out.buffer, at, skew + extent},
      {b.buffer, b.offset[kSetDirectory], b.range[kSetDirectory]},
      {call.table, call.table_offset, VkDeviceSize(call.instances) * kInstanceBytes},
  };
  if (m.pushBuffers(cmd, m.instances_set_layout, m.instances_layout, infos, 6)) {
    InstancePushConstants pc;
    pc.instance_count = call.instances;
    pc.plan_count = set.planCount();
    pc.out_word = uint32_t((skew + out.position_offset) / 4);
    pc.out_stride = out.stride / 4;
    pc.out_components = out.position_components;
    pc.out_vertices = uint32_t(std::min<VkDeviceSize>(capacity, UINT32_MAX));
    const auto push = [&] {
      m.vkCmdPushConstants(cmd, m.instances_layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof pc, &pc);
    };
    if (call.indirect) {
      push();
      m.vkCmdDispatchIndirect(cmd, call.indirect, call.indirect_offset);
    } else {
      // Columns of vertices past maxComputeWorkGroupCount[0] workgroups, rows
      // of instances past [1]: several dispatches, each told its first.
      const uint64_t columns = (uint64_t(set.max_vertices_) + MORPH_WORKGROUP_SIZE - 1) / MORPH_WORKGROUP_SIZE;
      const uint64_t max_rows = std::min<uint64_t>(m.properties.limits.maxComputeWorkGroupCount[1], m.max_groups);
      for (uint64_t col = 0; col < columns; col += m.max_groups)
        for (uint64_t row = 0; row < call.instances; row += max_rows) {
          pc.first_vertex = uint32_t(col * MORPH_WORKGROUP_SIZE);
          pc.first_instance = uint32_t(row);
          push();
          m.vkCmdDispatch(cmd, uint32_t(std::min<uint64_t>(m.max_groups, columns - col)),
                          uint32_t(std::min<uint64_t>(max_rows, call.instances - row)), 1);
        }
    }
  }
  m.barrierAfterWrite(cmd, out.buffer, out.offset, extent);
  return Status::success();
}

}  // namespace morph::vk
