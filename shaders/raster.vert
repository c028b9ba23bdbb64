#version 450
// The surface of one morph frame: world positions through the camera, the
// normal and the colour scale value passed on for shading (orthographic
// camera: no perspective divide).
#extension GL_GOOGLE_include_directive : require
#include "raster_interface.h"

layout(location = MORPH_RASTER_LOCATION_POSITION) in vec4 in_position;
layout(location = MORPH_RASTER_LOCATION_NORMAL) in vec4 in_normal;
layout(location = 0) out vec3 out_normal;
layout(location = 1) out float out_value;

void main() {
  gl_Position = pc.view_proj * vec4(in_position.xyz, 1.0f);
  out_normal = in_normal.xyz;
  out_value = in_normal.w;
}
