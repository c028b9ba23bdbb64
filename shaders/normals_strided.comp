#version 450
// normals.comp on an interleaved vertex buffer (morph/vk/vertex_layout.h):
// positions read at word in_word + v·out_stride, normals written as 3 or 4
// floats (w = 0) at word out_word + v·out_stride of the same binding. The
// same sums in the same order as the CPU reference.
#extension GL_GOOGLE_include_directive : require
#include "morph/plan_layout.h"
#include "morph/vk/gpu_interface.h"

layout(local_size_x = MORPH_WORKGROUP_SIZE) in;

layout(std430, set = 0, binding = MORPH_NORMALS_BINDING_POSITIONS) buffer Vertices { float words[]; };
layout(std430, set = 0, binding = MORPH_NORMALS_BINDING_TRIANGLES) readonly buffer Triangles { uint triangles[]; };
layout(std430, set = 0, binding = MORPH_NORMALS_BINDING_OFFSETS) readonly buffer Offsets { uint face_offsets[]; };
layout(std430, set = 0, binding = MORPH_NORMALS_BINDING_FACES) readonly buffer Faces { uint faces[]; };

vec3 position(uint v) {
  uint at = pc.in_word + v * pc.out_stride;
  return vec3(words[at], words[at + 1u], words[at + 2u]);
}

void main() {
  uint local = gl_GlobalInvocationID.x;
  if (local >= pc.count) return;
  uint v = pc.first + local;
  vec3 sum = vec3(0.0f);
  for (uint i = face_offsets[v]; i < face_offsets[v + 1u]; ++i) {
    uint f = faces[i];
    sum += morphFaceCross(position(triangles[3u * f]), position(triangles[3u * f + 1u]),
                          position(triangles[3u * f + 2u]));
  }
  vec3 n = morphFinishNormal(sum);
  uint at = pc.out_word + v * pc.out_stride;
  words[at] = n.x;
  words[at + 1u] = n.y;
  words[at + 2u] = n.z;
  if (pc.out_components == 4u) words[at + 3u] = 0.0f;
}
