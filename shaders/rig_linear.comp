#version 450
// The baseline rig kernel: classic blend shapes, P + Σ w_k·(P'_k − P), over the
// same vertex-major entries as shaders/rig.comp (morph/rig_layout.h), the same
// order as the CPU reference (morph/rig.h evaluateRigLinear).
#extension GL_GOOGLE_include_directive : require
#include "morph/rig_layout.h"
#include "morph/vk/gpu_interface.h"
#include "morph/vk/rig_interface.h"

layout(local_size_x = MORPH_WORKGROUP_SIZE) in;

layout(std430, set = 0, binding = MORPH_RIG_BINDING_TARGETS) readonly buffer Targets { vec4 targets[]; };
layout(std430, set = 0, binding = MORPH_RIG_BINDING_OUTPUT) writeonly buffer Output { vec4 positions[]; };
layout(std430, set = 0, binding = MORPH_RIG_BINDING_OFFSETS) readonly buffer Offsets { uint offsets[]; };
layout(std430, set = 0, binding = MORPH_RIG_BINDING_ENTRY_TARGETS) readonly buffer EntryTargets { uint entry_targets[]; };
layout(std430, set = 0, binding = MORPH_RIG_BINDING_WEIGHTS) readonly buffer Weights { MorphRigWeight weights[]; };
layout(std430, set = 0, binding = MORPH_RIG_BINDING_NEUTRAL) readonly buffer Neutral { vec4 neutral[]; };

void main() {
  uint local = gl_GlobalInvocationID.x;
  if (local >= pc.count) return;
  uint v = pc.first + local;
  vec3 p = neutral[v].xyz;
  vec3 sum = p;
  uint end = offsets[v + 1u];
  for (uint e = offsets[v]; e < end; ++e) {
    float w = weights[entry_targets[e]].w;
    if (!(w > 0.0f)) continue;
    sum = morphRigLinearAdd(sum, p, targets[e].xyz, w);
  }
  positions[v] = vec4(sum, 1.0f);
}
