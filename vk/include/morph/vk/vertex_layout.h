// morph/vk/vertex_layout.h — where in the host's own vertex buffer the GPU
// evaluation writes: an interleaved buffer (position, normal, UV, … in one
// stride) rather than vec4 positions of stride 16.
//
// The evaluation writes each vertex's position as 3 floats (xyz) or 4 (xyz,
// w = 1) at byte `offset + v·stride + position_offset` of `buffer`, and the
// normals pass its normal as 3 or 4 floats (w = 0) at `offset + v·stride +
// normal_offset`; every other byte of the buffer (UVs, colours, …) is left as
// it was. The shaders write 32-bit words with computed indices (no vec4
// array), so the rules are those of 4-byte words:
//   - offset, stride, position_offset and normal_offset are multiples of 4;
//   - 4 ≤ stride ≤ 2048 (the least maxVertexInputBindingStride Vulkan allows);
//   - each attribute lies inside the stride, and position and normal do not
//     overlap;
//   - the vertices written, [offset, offset + (N − 1)·stride + the end of the
//     last attribute written), lie inside `size` bytes from `offset`.
// Evaluator::checkLayout says which rule a layout breaks, in a Status whose
// message names the field and the numbers; the recording calls that take a
// layout check it first and record nothing when it fails.
//
// The buffer must have been created with VK_BUFFER_USAGE_STORAGE_BUFFER_BIT
// (beside VK_BUFFER_USAGE_VERTEX_BUFFER_BIT for the draw). `offset` need not
// be a multiple of minStorageBufferOffsetAlignment: the library binds from the
// aligned byte below it and skips the difference.
//
// Before drawing from it: on a queue family with graphics, nothing — the
// recording call ends with a buffer memory barrier on the vertices' range from
// COMPUTE_SHADER / SHADER_WRITE to VERTEX_INPUT | VERTEX_SHADER |
// COMPUTE_SHADER | TRANSFER | HOST with VERTEX_ATTRIBUTE_READ | SHADER_READ |
// TRANSFER_READ | HOST_READ (morph/vk/embed.h's synchronisation contract).
// That is the barrier a draw needs (compute write → vertex attribute read);
// a host that records its own instead of relying on ours would record exactly
// it. On a compute-only family, the queue handover is the host's, as for vec4
// output.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>

namespace morph::vk {

/// An interleaved vertex buffer the evaluation (and the normals pass) writes
/// into; see the rules above. Zero-initialise, then fill; the defaults are
/// the vec4 layout of cmdEvaluate's other overload (stride 16, xyzw at 0),
/// but for `size`, which the host must give.
struct VertexBufferLayout {
  VkBuffer buffer = VK_NULL_HANDLE;
  /// Byte of `buffer` where vertex 0 begins (a multiple of 4).
  VkDeviceSize offset = 0;
  /// Bytes of `buffer` from `offset` that may be written: the buffer's size
  /// minus `offset`, or less (the check fails when the vertices need more).
  VkDeviceSize size = 0;
  /// Bytes from one vertex to the next (a multiple of 4, 4 … 2048).
  uint32_t stride = 16;
  /// Byte of the position within a vertex (a multiple of 4).
  uint32_t position_offset = 0;
  /// 3: float3 xyz; 4: xyz and w = 1.
  uint32_t position_components = 4;
  /// Byte of the normal within a vertex (a multiple of 4), for cmdNormals.
  uint32_t normal_offset = 0;
  /// 0: no normal in this layout (cmdNormals refuses it); 3: float3; 4: xyz
  /// and w = 0.
  uint32_t normal_components = 0;
};

}  // namespace morph::vk
