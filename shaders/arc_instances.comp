#version 450
// Many instances in one dispatch (morph/vk/embed.h cmdEvaluateInstances):
// workgroup row y is instance first_instance + y of the host's table, column
// x covers its vertices from first_vertex. Each instance reads its plan's
// directory entry (where its records and targets begin in the plan set, its
// vertex count, segments and method) and its own t (and a keyed plan's
// segment and local time, from morphInstanceAt), and writes its vertices at
// output vertex output_vertex onwards as arc_strided.comp does. What the
// table may hold is checked here, since a compute pass of the host may write
// it: instances past the table, of a plan past the directory, and vertices
// past the output binding are skipped, and the segment is clamped to K − 1.
#extension GL_GOOGLE_include_directive : require
#define MORPH_INSTANCE_PUSH 1
#include "morph/plan_layout.h"
#include "morph/vk/gpu_interface.h"

layout(local_size_x = MORPH_WORKGROUP_SIZE) in;

layout(std430, set = 0, binding = MORPH_BINDING_RECORDS) readonly buffer Records { MorphArcRecord records[]; };
layout(std430, set = 0, binding = MORPH_BINDING_AXES) readonly buffer Axes { uint axes[]; };
layout(std430, set = 0, binding = MORPH_BINDING_TARGETS) readonly buffer Targets { vec4 targets[]; };
layout(std430, set = 0, binding = MORPH_BINDING_OUTPUT) writeonly buffer Output { float words[]; };
layout(std430, set = 0, binding = MORPH_BINDING_PLANS) readonly buffer Plans { MorphPlanEntry plans[]; };
layout(std430, set = 0, binding = MORPH_BINDING_INSTANCES) readonly buffer Instances { MorphInstance instances[]; };

#include "arc_point.glsl"

void main() {
  uint index = ipc.first_instance + gl_WorkGroupID.y;
  if (index >= ipc.instance_count) return;
  MorphInstance inst = instances[index];
  if (inst.plan >= ipc.plan_count) return;
  MorphPlanEntry e = plans[inst.plan];
  uint v = ipc.first_vertex + gl_GlobalInvocationID.x;
  if (v >= e.vertex_count) return;
  if (inst.output_vertex >= ipc.out_vertices || v >= ipc.out_vertices - inst.output_vertex) return;
  uint segment = inst.t > 0.0f && inst.t < 1.0f ? min(inst.segment, e.segments - 1u) : 0u;
  uint r = e.first_record + segment * e.vertex_count + v;
  vec3 p = morphPoint(r, e.first_target + v, e.method, inst.t, inst.local);
  uint at = ipc.out_word + (inst.output_vertex + v) * ipc.out_stride;
  words[at] = p.x;
  words[at + 1u] = p.y;
  words[at + 2u] = p.z;
  if (ipc.out_components == 4u) words[at + 3u] = 1.0f;
}
