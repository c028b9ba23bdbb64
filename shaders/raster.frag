#version 450
// Headlight Lambert + ambient, two-sided (|n · l|: the back of an open
// surface is lit like its front).
#extension GL_GOOGLE_include_directive : require
#include "raster_interface.h"

layout(location = 0) in vec3 in_normal;
layout(location = 0) out vec4 out_colour;

void main() {
  float len = length(in_normal);
  float lambert = len > 0.0f ? abs(dot(in_normal / len, pc.light.xyz)) : 0.0f;
  float shade = pc.light.w + (1.0f - pc.light.w) * lambert;
  out_colour = vec4(pc.colour.rgb * shade, pc.colour.a);
}
