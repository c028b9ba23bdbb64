#version 450
// Evaluates the packed plan for every vertex: the per-frame path, vec4
// positions (stride 16). The vertex's point is arc_point.glsl's. A keyed
// plan's segment is bound by the host (skew, local time: push constants).
#extension GL_GOOGLE_include_directive : require
#include "morph/plan_layout.h"
#include "morph/vk/gpu_interface.h"

layout(local_size_x = MORPH_WORKGROUP_SIZE) in;

layout(std430, set = 0, binding = MORPH_BINDING_RECORDS) readonly buffer Records { MorphArcRecord records[]; };
layout(std430, set = 0, binding = MORPH_BINDING_AXES) readonly buffer Axes { uint axes[]; };
layout(std430, set = 0, binding = MORPH_BINDING_TARGETS) readonly buffer Targets { vec4 targets[]; };
layout(std430, set = 0, binding = MORPH_BINDING_OUTPUT) writeonly buffer Output { vec4 positions[]; };

#include "arc_point.glsl"

void main() {
  uint local = gl_GlobalInvocationID.x;
  if (local >= pc.count) return;
  uint i = pc.first + local;
  positions[i] = vec4(morphPoint(i + pc.skew, i, pc.method, pc.t, pc.local), 1.0f);
}
