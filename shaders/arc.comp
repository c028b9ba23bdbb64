#version 450
// Evaluates the packed plan for every vertex: the per-frame path.
// t ≤ 0 copies P and t ≥ 1 copies P' (bit-exact endpoints); otherwise the
// shared functions of morph/plan_layout.h, exactly as the CPU reference. A
// keyed plan's segment is bound by the host (skew, local time: push constants).
#extension GL_GOOGLE_include_directive : require
#include "morph/plan_layout.h"
#include "morph/vk/gpu_interface.h"

layout(local_size_x = MORPH_WORKGROUP_SIZE) in;

layout(std430, set = 0, binding = MORPH_BINDING_RECORDS) readonly buffer Records { MorphArcRecord records[]; };
layout(std430, set = 0, binding = MORPH_BINDING_AXES) readonly buffer Axes { uint axes[]; };
layout(std430, set = 0, binding = MORPH_BINDING_TARGETS) readonly buffer Targets { vec4 targets[]; };
layout(std430, set = 0, binding = MORPH_BINDING_OUTPUT) writeonly buffer Output { vec4 positions[]; };

void main() {
  uint local = gl_GlobalInvocationID.x;
  if (local >= pc.count) return;
  uint i = pc.first + local;
  vec3 p;
  if (!(pc.t > 0.0f)) {
    p = records[i].origin_angle.xyz;
  } else if (!(pc.t < 1.0f)) {
    p = targets[i].xyz;
  } else if (pc.method == MORPH_METHOD_LINEAR) {
    p = (1.0f - pc.t) * records[i].origin_angle.xyz + pc.t * targets[i].xyz;
  } else if (pc.method == MORPH_METHOD_KEYED) {
    p = morphArcKeyed(records[i + pc.skew], axes[i + pc.skew], pc.local);
  } else if (pc.method == MORPH_METHOD_PAPER) {
    p = morphArcPaper(records[i], axes[i], pc.t);
  } else {
    p = morphArcUniform(records[i], axes[i], pc.t);
  }
  positions[i] = vec4(p, 1.0f);
}
