#version 450
// The bandwidth baseline: (1 − t)·P + t·P' from two vec4 position buffers.
#extension GL_GOOGLE_include_directive : require
#include "morph/vk/gpu_interface.h"

layout(local_size_x = MORPH_WORKGROUP_SIZE) in;

layout(std430, set = 0, binding = MORPH_BINDING_RECORDS) readonly buffer Initial { vec4 initial[]; };
layout(std430, set = 0, binding = MORPH_BINDING_TARGETS) readonly buffer Targets { vec4 targets[]; };
layout(std430, set = 0, binding = MORPH_BINDING_OUTPUT) writeonly buffer Output { vec4 positions[]; };

void main() {
  uint local = gl_GlobalInvocationID.x;
  if (local >= pc.count) return;
  uint i = pc.first + local;
  positions[i] = (1.0f - pc.t) * initial[i] + pc.t * targets[i];
}
