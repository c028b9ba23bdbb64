#version 450
// Many instances in one dispatch (morph/vk/embed.h cmdEvaluateInstances):
// workgroup row y is instance first_instance + y of the host's table, column
// x covers MORPH_INSTANCE_COLUMN of its vertices from first_vertex, each
// invocation MORPH_INSTANCE_VERTICES_PER_INVOCATION of them, 64 apart. Each instance reads its plan's
// directory entry (where its records and targets begin in the plan set, its
// vertex count, segments and method) and its own t (and a keyed plan's
// segment and local time, from morphInstanceAt), and writes its vertices at
// output vertex output_vertex onwards as arc_strided.comp does. What the
// table may hold is checked here, since a compute pass of the host may write
// it: instances past the table, of a plan past the directory, and vertices
// past the output binding are skipped, and the segment is clamped to K − 1.
// The buffers are restrict (the table, the plan set and the output do not
// overlap): the instance's and its plan entry's loads, whose index is the
// same for the whole workgroup, are then known not to change and are read
// once per workgroup where the compiler can (llvmpipe: the instance call went
// from 1.47x to about 1.15x the time of one dispatch of all the vertices).
#extension GL_GOOGLE_include_directive : require
#define MORPH_INSTANCE_PUSH 1
#include "morph/plan_layout.h"
#include "morph/vk/gpu_interface.h"

layout(local_size_x = MORPH_WORKGROUP_SIZE) in;

layout(std430, set = 0, binding = MORPH_BINDING_RECORDS) restrict readonly buffer Records { MorphArcRecord records[]; };
layout(std430, set = 0, binding = MORPH_BINDING_AXES) restrict readonly buffer Axes { uint axes[]; };
layout(std430, set = 0, binding = MORPH_BINDING_TARGETS) restrict readonly buffer Targets { vec4 targets[]; };
layout(std430, set = 0, binding = MORPH_BINDING_OUTPUT) restrict writeonly buffer Output { float words[]; };
layout(std430, set = 0, binding = MORPH_BINDING_PLANS) restrict readonly buffer Plans { MorphPlanEntry plans[]; };
layout(std430, set = 0, binding = MORPH_BINDING_INSTANCES) restrict readonly buffer Instances { MorphInstance instances[]; };

#include "arc_point.glsl"

void main() {
  uint index = ipc.first_instance + gl_WorkGroupID.y;
  if (index >= ipc.instance_count) return;
  MorphInstance inst = instances[index];
  if (inst.plan >= ipc.plan_count) return;
  MorphPlanEntry e = plans[inst.plan];
  uint segment = inst.t > 0.0f && inst.t < 1.0f ? min(inst.segment, e.segments - 1u) : 0u;
  uint first = ipc.first_vertex + gl_WorkGroupID.x * MORPH_INSTANCE_COLUMN + gl_LocalInvocationID.x;
  // Vertices past the plan, or past the output binding, are not written.
  uint count = e.vertex_count;
  if (inst.output_vertex >= ipc.out_vertices) return;
  count = min(count, ipc.out_vertices - inst.output_vertex);
  for (uint j = 0u; j < MORPH_INSTANCE_VERTICES_PER_INVOCATION; ++j) {
    uint v = first + j * MORPH_WORKGROUP_SIZE;
    if (v >= count) return;
    vec3 p = morphPoint(e.first_record + segment * e.vertex_count + v, e.first_target + v, e.method, inst.t,
                        inst.local);
    uint at = ipc.out_word + (inst.output_vertex + v) * ipc.out_stride;
    words[at] = p.x;
    words[at + 1u] = p.y;
    words[at + 2u] = p.z;
    if (ipc.out_components == 4u) words[at + 3u] = 1.0f;
  }
}
