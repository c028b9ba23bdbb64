/* morph/vk/rig_interface.h — bindings of the rig kernels (shaders/rig.comp,
 * shaders/rig_linear.comp), defined once for C++ and GLSL. The push constants
 * and workgroup size are those of morph/vk/gpu_interface.h (t unused; method =
 * the rig's MORPH_METHOD_*; first, count = the vertices of this dispatch). The
 * vertex-major layout the buffers hold is morph/rig_layout.h's.
 *
 * Descriptor set 0 of both rig pipelines:
 *   binding 0  readonly  MorphArcRecord records[]  per entry K of them (32 bytes each)
 *   binding 1  readonly  uint axes[]               per entry K of them
 *   binding 2  readonly  vec4 targets[]            per entry: P' (w = 1)
 *   binding 3  writeonly vec4 positions[]          per vertex: the output (xyz, w = 1)
 *   binding 4  readonly  uint offsets[]            vertex v's entries: offsets[v] … offsets[v + 1]
 *   binding 5  readonly  uint entry_targets[]      per entry: its target index
 *   binding 6  readonly  MorphRigWeight weights[]  per target (16 bytes, morph/rig_layout.h)
 *   binding 7  readonly  vec4 neutral[]            per vertex: P (w = 1)
 * The linear rig kernel reads bindings 2–7 only.
 */
#ifndef MORPH_VK_RIG_INTERFACE_H
#define MORPH_VK_RIG_INTERFACE_H

#define MORPH_RIG_BINDING_RECORDS 0
#define MORPH_RIG_BINDING_AXES 1
#define MORPH_RIG_BINDING_TARGETS 2
#define MORPH_RIG_BINDING_OUTPUT 3
#define MORPH_RIG_BINDING_OFFSETS 4
#define MORPH_RIG_BINDING_ENTRY_TARGETS 5
#define MORPH_RIG_BINDING_WEIGHTS 6
#define MORPH_RIG_BINDING_NEUTRAL 7
#define MORPH_RIG_BINDING_COUNT 8

#endif /* MORPH_VK_RIG_INTERFACE_H */
