#version 450
// Smooth area-weighted vertex normals of the morphed shape, one invocation per
// vertex over its CSR face list: no float atomics, the same order as the CPU
// reference (morph/smooth_normals.h).
#extension GL_GOOGLE_include_directive : require
#include "morph/plan_layout.h"
#include "morph/vk/gpu_interface.h"

layout(local_size_x = MORPH_WORKGROUP_SIZE) in;

layout(std430, set = 0, binding = MORPH_NORMALS_BINDING_POSITIONS) readonly buffer Positions { vec4 positions[]; };
layout(std430, set = 0, binding = MORPH_NORMALS_BINDING_TRIANGLES) readonly buffer Triangles { uint triangles[]; };
layout(std430, set = 0, binding = MORPH_NORMALS_BINDING_OFFSETS) readonly buffer Offsets { uint face_offsets[]; };
layout(std430, set = 0, binding = MORPH_NORMALS_BINDING_FACES) readonly buffer Faces { uint faces[]; };
layout(std430, set = 0, binding = MORPH_NORMALS_BINDING_OUTPUT) writeonly buffer Normals { vec4 normals[]; };

void main() {
  uint local = gl_GlobalInvocationID.x;
  if (local >= pc.count) return;
  uint v = pc.first + local;
  vec3 sum = vec3(0.0f);
  for (uint i = face_offsets[v]; i < face_offsets[v + 1u]; ++i) {
    uint f = faces[i];
    sum += morphFaceCross(positions[triangles[3u * f]].xyz, positions[triangles[3u * f + 1u]].xyz,
                          positions[triangles[3u * f + 2u]].xyz);
  }
  normals[v] = vec4(morphFinishNormal(sum), 0.0f);
}
