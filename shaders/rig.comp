#version 450
// A face rig's frame, one invocation per vertex over its vertex-major entry
// list (morph/rig_layout.h): no float atomics, the same operations in the same
// order as the CPU reference (morph/rig.h evaluateRig). An inactive target
// (w <= 0) costs reading its index and weight and a branch. A keyed rig's
// entry has K records; the weights table says which one this frame reads.
#extension GL_GOOGLE_include_directive : require
#include "morph/rig_layout.h"
#include "morph/vk/gpu_interface.h"
#include "morph/vk/rig_interface.h"

layout(local_size_x = MORPH_WORKGROUP_SIZE) in;

layout(std430, set = 0, binding = MORPH_RIG_BINDING_RECORDS) readonly buffer Records { MorphArcRecord records[]; };
layout(std430, set = 0, binding = MORPH_RIG_BINDING_AXES) readonly buffer Axes { uint axes[]; };
layout(std430, set = 0, binding = MORPH_RIG_BINDING_TARGETS) readonly buffer Targets { vec4 targets[]; };
layout(std430, set = 0, binding = MORPH_RIG_BINDING_OUTPUT) writeonly buffer Output { vec4 positions[]; };
layout(std430, set = 0, binding = MORPH_RIG_BINDING_OFFSETS) readonly buffer Offsets { uint offsets[]; };
layout(std430, set = 0, binding = MORPH_RIG_BINDING_ENTRY_TARGETS) readonly buffer EntryTargets { uint entry_targets[]; };
layout(std430, set = 0, binding = MORPH_RIG_BINDING_WEIGHTS) readonly buffer Weights { MorphRigWeight weights[]; };
layout(std430, set = 0, binding = MORPH_RIG_BINDING_NEUTRAL) readonly buffer Neutral { vec4 neutral[]; };

#include "rig_point.glsl"

void main() {
  uint local = gl_GlobalInvocationID.x;
  if (local >= pc.count) return;
  uint v = pc.first + local;
  positions[v] = vec4(morphRigPoint(v), 1.0f);
}
