/* morph/vk/gpu_interface.h — bindings, push constants and workgroup size of the
 * morph compute shaders, defined once for C++ and GLSL (the record layout itself
 * is morph/plan_layout.h).
 *
 * Descriptor set 0 of the evaluation pipelines:
 *   binding 0  readonly  MorphArcRecord records[]  (32 bytes per vertex)
 *   binding 1  readonly  uint axes[]               (4 bytes per vertex)
 *   binding 2  readonly  vec4 targets[]            (P', w = 1; read at t = 1 and by linear)
 *   binding 3  writeonly vec4 positions[]          (the output: xyz, w = 1)
 * The lerp baseline kernel reads vec4 initial positions at binding 0 and vec4
 * targets at binding 2; the copy kernel copies binding 0 (as vec4) to binding 3.
 * The strided kernels (arc_strided.comp, arc_instances.comp) declare binding 3
 * as float words[] instead and write each vertex's position at word
 * out_word + vertex·out_stride (out_components = 3: xyz; 4: xyz, w = 1) of it
 * (morph/vk/vertex_layout.h: an interleaved vertex buffer).
 *
 * The instance kernel (arc_instances.comp) binds the evaluation's four and:
 *   binding 4  readonly  MorphPlanEntry plans[]    (the plan set's directory)
 *   binding 5  readonly  MorphInstance instances[] (the host's instance table)
 * with InstancePushConstants; one workgroup row (gl_WorkGroupID.y) per instance.
 */
#ifndef MORPH_VK_GPU_INTERFACE_H
#define MORPH_VK_GPU_INTERFACE_H

#define MORPH_WORKGROUP_SIZE 64

#define MORPH_BINDING_RECORDS 0
#define MORPH_BINDING_AXES 1
#define MORPH_BINDING_TARGETS 2
#define MORPH_BINDING_OUTPUT 3
#define MORPH_BINDING_PLANS 4
#define MORPH_BINDING_INSTANCES 5

/* Descriptor set 0 of the normals pipeline:
 *   binding 0  readonly  vec4 positions[]   (the evaluation's output)
 *   binding 1  readonly  uint triangles[]   (3 indices per triangle)
 *   binding 2  readonly  uint face_offsets[] (CSR: vertex v's faces are
 *                                            faces[face_offsets[v] … face_offsets[v+1]))
 *   binding 3  readonly  uint faces[]
 *   binding 4  writeonly vec4 normals[]     (xyz, w = 0)
 * The strided normals kernel (normals_strided.comp) reads and writes one
 * interleaved vertex buffer at binding 0 (float words[]): positions at word
 * in_word + v·out_stride (3 floats), normals at out_word + v·out_stride
 * (out_components 3 or 4, w = 0); binding 4 is not used. */
#define MORPH_NORMALS_BINDING_POSITIONS 0
#define MORPH_NORMALS_BINDING_TRIANGLES 1
#define MORPH_NORMALS_BINDING_OFFSETS 2
#define MORPH_NORMALS_BINDING_FACES 3
#define MORPH_NORMALS_BINDING_OUTPUT 4

#ifdef __cplusplus
#include <cstdint>
namespace morph::vk {
/// Push constants of every evaluation, normals and rig kernel (48 bytes).
struct PushConstants {
  float t;          ///< 0 ≤ t ≤ 1
  uint32_t method;  ///< MORPH_METHOD_* of morph/plan_layout.h
  uint32_t first;   ///< first vertex of this dispatch (dispatches are split)
  uint32_t count;   ///< vertices in this dispatch
  /// MORPH_METHOD_KEYED: the segment's local time (morphKeyedLocal).
  float local = 0.0f;
  /// MORPH_METHOD_KEYED: records and axis words are read at vertex + skew
  /// (the segment's records start skew entries into their binding, which
  /// begins at an offset aligned to 64 entries); 0 for every other method.
  uint32_t skew = 0;
  uint32_t pad0 = 0, pad1 = 0;
  /// The strided kernels: the word of vertex 0's position (normals: normal)
  /// in the output binding, the words between vertices, and the components
  /// written (3 or 4).
  uint32_t out_word = 0, out_stride = 4, out_components = 4;
  /// The strided normals kernel: the word of vertex 0's position.
  uint32_t in_word = 0;
};
static_assert(sizeof(PushConstants) == 48, "push constants must match the GLSL block");

/// Push constants of the instance kernel (48 bytes).
struct InstancePushConstants {
  uint32_t first_instance = 0;  ///< instance of workgroup row 0 (dispatches are split past the limits)
  uint32_t instance_count = 0;  ///< instances in the table binding: rows past it do nothing
  uint32_t first_vertex = 0;    ///< vertex of workgroup column 0
  uint32_t plan_count = 0;      ///< entries of the plan directory: instances of other plans do nothing
  uint32_t out_word = 0, out_stride = 4, out_components = 4;
  uint32_t out_vertices = 0;    ///< vertices the output binding holds: vertices past it are not written
  uint32_t pad[4] = {0, 0, 0, 0};
};
static_assert(sizeof(InstancePushConstants) == 48, "push constants must match the GLSL block");
}  // namespace morph::vk
#elif defined(MORPH_INSTANCE_PUSH)
/* The instance kernel's block (a stage has one push-constant block). */
layout(push_constant) uniform MorphInstancePush {
  uint first_instance;
  uint instance_count;
  uint first_vertex;
  uint plan_count;
  uint out_word;
  uint out_stride;
  uint out_components;
  uint out_vertices;
  uint pad0;
  uint pad1;
  uint pad2;
  uint pad3;
} ipc;
#else
layout(push_constant) uniform MorphPush {
  float t;
  uint method;
  uint first;
  uint count;
  float local;
  uint skew;
  uint pad0;
  uint pad1;
  uint out_word;
  uint out_stride;
  uint out_components;
  uint in_word;
} pc;
#endif

#endif /* MORPH_VK_GPU_INTERFACE_H */
