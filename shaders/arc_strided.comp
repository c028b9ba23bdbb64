#version 450
// arc.comp into an interleaved vertex buffer (morph/vk/vertex_layout.h): the
// same point per vertex, written as 3 or 4 floats (w = 1) at word
// out_word + vertex·out_stride of the output binding, so that the position
// may sit at any 4-byte offset of any 4-byte-multiple stride.
#extension GL_GOOGLE_include_directive : require
#include "morph/plan_layout.h"
#include "morph/vk/gpu_interface.h"

layout(local_size_x = MORPH_WORKGROUP_SIZE) in;

layout(std430, set = 0, binding = MORPH_BINDING_RECORDS) readonly buffer Records { MorphArcRecord records[]; };
layout(std430, set = 0, binding = MORPH_BINDING_AXES) readonly buffer Axes { uint axes[]; };
layout(std430, set = 0, binding = MORPH_BINDING_TARGETS) readonly buffer Targets { vec4 targets[]; };
layout(std430, set = 0, binding = MORPH_BINDING_OUTPUT) writeonly buffer Output { float words[]; };

#include "arc_point.glsl"

void main() {
  uint local = gl_GlobalInvocationID.x;
  if (local >= pc.count) return;
  uint i = pc.first + local;
  vec3 p = morphPoint(i + pc.skew, i, pc.method, pc.t, pc.local);
  uint at = pc.out_word + i * pc.out_stride;
  words[at] = p.x;
  words[at + 1u] = p.y;
  words[at + 2u] = p.z;
  if (pc.out_components == 4u) words[at + 3u] = 1.0f;
}
