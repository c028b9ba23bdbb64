#version 450
// The device's practical bandwidth: copy one vec4 per invocation.
#extension GL_GOOGLE_include_directive : require
#include "morph/vk/gpu_interface.h"

layout(local_size_x = MORPH_WORKGROUP_SIZE) in;

layout(std430, set = 0, binding = MORPH_BINDING_RECORDS) readonly buffer Source { vec4 source[]; };
layout(std430, set = 0, binding = MORPH_BINDING_OUTPUT) writeonly buffer Output { vec4 positions[]; };

void main() {
  uint local = gl_GlobalInvocationID.x;
  if (local >= pc.count) return;
  uint i = pc.first + local;
  positions[i] = source[i];
}
