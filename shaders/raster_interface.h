/* raster_interface.h — vertex inputs and push constants of the surface shaders
 * of `morph render` (raster.vert, raster.frag), defined once for C++
 * (tools/raster.cpp) and GLSL.
 *
 * Vertex input: one binding, 32 bytes per vertex: vec4 position (xyz, w
 * unused) at location 0, vec4 normal (xyz, need not be unit; zero: unlit) at
 * location 1. The normal's w selects the vertex's colour: 0, the draw's
 * colour; 1 + v for v in [0, 1], the colour scale below at v (interpolated
 * across triangles, `morph render --diff`).
 */
#ifndef MORPH_RASTER_INTERFACE_H
#define MORPH_RASTER_INTERFACE_H

#define MORPH_RASTER_LOCATION_POSITION 0
#define MORPH_RASTER_LOCATION_NORMAL 1
#define MORPH_RASTER_VERTEX_STRIDE 32

/* The colour scale: linear RGB at v = 0, 0.25, 0.5, 0.75, 1, linearly in
 * between — pale grey-blue (no difference), yellow, orange, red, plum. */
#define MORPH_RASTER_SCALE_STOPS 5
#define MORPH_RASTER_SCALE_0 0.80f, 0.84f, 0.90f
#define MORPH_RASTER_SCALE_1 0.98f, 0.86f, 0.30f
#define MORPH_RASTER_SCALE_2 0.96f, 0.52f, 0.12f
#define MORPH_RASTER_SCALE_3 0.82f, 0.16f, 0.14f
#define MORPH_RASTER_SCALE_4 0.42f, 0.04f, 0.36f

/* Lambert shading with a headlight, two-sided:
 *   colour.rgb · (ambient + (1 − ambient) · |n · light|), alpha = colour.a. */
#ifdef __cplusplus
#include <cstdint>
namespace morph::tools {
/// Push constants of the surface pipeline (96 bytes; 128 are guaranteed).
struct RasterPush {
  float view_proj[16];  ///< world → clip, column-major (glm layout)
  float colour[4];      ///< linear RGB in [0, 1] and opacity
  float light[4];       ///< xyz: unit direction towards the light (world); w: ambient in [0, 1]
};
static_assert(sizeof(RasterPush) == 96, "push constants must match the GLSL block");
}  // namespace morph::tools
#else
layout(push_constant) uniform RasterPush {
  mat4 view_proj;
  vec4 colour;
  vec4 light;
} pc;
#endif

#endif /* MORPH_RASTER_INTERFACE_H */
