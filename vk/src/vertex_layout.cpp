// Interleaved vertex buffers (morph/vk/vertex_layout.h): the checks of a
// layout, and the normals pass that reads and writes one.
#include "evaluator_impl.h"

#include "device_block.h"

namespace morph::vk {

namespace {

enum : int { kTriangles, kFaceOffsets, kFaces };  // the parts of a GpuTopology's block (as embed.cpp)

// "the position (bytes 12–23)"
std::string bytes(const char* what, uint32_t at, uint32_t components) {
  return std::string("the ") + what + " (bytes " + std::to_string(at) + "-" + std::to_string(at + 4 * components - 1) +
         ")";
}

// The fault of one attribute at byte `at` of `components` floats, or "".
std::string attributeFault(const char* what, uint32_t at, uint32_t components, uint32_t stride) {
  if (at % 4) return std::string(what) + "_offset " + std::to_string(at) + " is not a multiple of 4";
  if (uint64_t(at) + 4 * components > stride)
    return "stride " + std::to_string(stride) + " is too small for " + bytes(what, at, components);
  return "";
}

}  // namespace

Status Evaluator::checkLayout(const VertexBufferLayout& l, uint32_t vertex_count, bool normals) const {
  const Impl& m = *impl_;
  const auto fail = [&](const std::string& why) { return Status::failure(m.name + ": vertex layout: " + why); };
  if (!l.buffer) return fail("no buffer");
  if (l.offset % 4) return fail("offset " + std::to_string(l.offset) + " is not a multiple of 4");
  if (l.stride % 4 || l.stride < 4 || l.stride > 2048)
    return fail("stride " + std::to_string(l.stride) + " is not a multiple of 4 from 4 to 2048");
  if (l.position_components != 3 && l.position_components != 4)
    return fail("position_components " + std::to_string(l.position_components) + " is neither 3 nor 4");
  if (std::string f = attributeFault("position", l.position_offset, l.position_components, l.stride); !f.empty())
    return fail(f);
  uint32_t end = l.position_offset + 4 * l.position_components;
  if (normals && l.normal_components == 0) return fail("no normal (normal_components is 0) for the normals pass");
  if (l.normal_components) {
    if (l.normal_components != 3 && l.normal_components != 4)
      return fail("normal_components " + std::to_string(l.normal_components) + " is neither 0, 3 nor 4");
    if (std::string f = attributeFault("normal", l.normal_offset, l.normal_components, l.stride); !f.empty())
      return fail(f);
    const uint32_t normal_end = l.normal_offset + 4 * l.normal_components;
    if (l.position_offset < normal_end && l.normal_offset < end)
      return fail(bytes("position", l.position_offset, l.position_components) + " and " +
                  bytes("normal", l.normal_offset, l.normal_components) + " overlap");
    if (normals) end = std::max(end, normal_end);
  }
  // Room for two 64-vertex blocks of the stride in one binding (only a test's
  // EmbedCreateInfo::max_binding_bytes can make this fail: Vulkan's least
  // maxStorageBufferRange, 2^27, holds 1024 of the largest stride).
  if (2 * 64 * std::max<uint64_t>(32, l.stride) > m.binding_range)
    return fail("stride " + std::to_string(l.stride) + " is too large for bindings of " +
                std::to_string(m.binding_range) + " bytes");
  if (vertex_count == 0) return Status::success();
  const uint64_t need = uint64_t(vertex_count - 1) * l.stride + end;
  if (need > l.size)
    return fail("the buffer's " + std::to_string(l.size) + " bytes from offset " + std::to_string(l.offset) +
                " are too small for " + std::to_string(vertex_count) + " vertices of stride " +
                std::to_string(l.stride) + " (" + std::to_string(need) + " bytes)");
  return Status::success();
}

Status Evaluator::cmdNormals(VkCommandBuffer cmd, const GpuTopology& topology, const VertexBufferLayout& v) const {
  const Impl& m = *impl_;
  const uint32_t n = topology.count_;
  if (Status s = checkLayout(v, n, true); !s) return s;
  if (n == 0) return Status::success();
  const VkDeviceSize align = std::max<VkDeviceSize>(m.properties.limits.minStorageBufferOffsetAlignment, 4);
  const VkDeviceSize at = v.offset / align * align, skew = v.offset - at;
  const uint32_t end = std::max(v.position_offset + 4 * v.position_components, v.normal_offset + 4 * v.normal_components);
  const VkDeviceSize extent = VkDeviceSize(n - 1) * v.stride + end;
  if (skew + extent > m.binding_range)
    return Status::failure(m.name + ": vertex layout: " + std::to_string(n) + " vertices of stride " +
                           std::to_string(v.stride) + " (" + std::to_string(extent) +
                           " bytes) exceed one storage-buffer binding (" + std::to_string(m.binding_range) +
                           " bytes) for the normals pass");
  const DeviceBlock& b = *topology.block_;
  m.barrierBeforeWrite(cmd, v.buffer, v.offset, extent);
  m.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, m.normals_strided);
  const VkDescriptorBufferInfo infos[4] = {
      {v.buffer, at, skew + extent},
      {b.buffer, b.offset[kTriangles], b.range[kTriangles]},
      {b.buffer, b.offset[kFaceOffsets], b.range[kFaceOffsets]},
      {b.buffer, b.offset[kFaces], b.range[kFaces]},
  };
  PushConstants pc{0.0f, 0, 0, 0};
  pc.in_word = uint32_t((skew + v.position_offset) / 4);
  pc.out_word = uint32_t((skew + v.normal_offset) / 4);
  pc.out_stride = v.stride / 4;
  pc.out_components = v.normal_components;
  if (m.pushBuffers(cmd, m.normals_set_layout, m.normals_layout, infos, 4)) m.dispatchSplit(cmd, m.normals_layout, pc, n);
  m.barrierAfterWrite(cmd, v.buffer, v.offset, extent);
  return Status::success();
}

}  // namespace morph::vk
