#version 450
// Headlight Lambert + ambient, two-sided (|n · l|: the back of an open
// surface is lit like its front), of the draw's colour or of the colour
// scale at the vertices' value (raster_interface.h).
#extension GL_GOOGLE_include_directive : require
#include "raster_interface.h"

layout(location = 0) in vec3 in_normal;
layout(location = 1) in float in_value;
layout(location = 0) out vec4 out_colour;

vec3 scaleColour(float v) {
  const vec3 stops[MORPH_RASTER_SCALE_STOPS] =
      vec3[](vec3(MORPH_RASTER_SCALE_0), vec3(MORPH_RASTER_SCALE_1), vec3(MORPH_RASTER_SCALE_2),
             vec3(MORPH_RASTER_SCALE_3), vec3(MORPH_RASTER_SCALE_4));
  float x = clamp(v, 0.0f, 1.0f) * float(MORPH_RASTER_SCALE_STOPS - 1);
  int i = min(int(x), MORPH_RASTER_SCALE_STOPS - 2);
  return mix(stops[i], stops[i + 1], x - float(i));
}

void main() {
  float len = length(in_normal);
  float lambert = len > 0.0f ? abs(dot(in_normal / len, pc.light.xyz)) : 0.0f;
  float shade = pc.light.w + (1.0f - pc.light.w) * lambert;
  vec3 base = in_value >= 0.5f ? scaleColour(in_value - 1.0f) : pc.colour.rgb;
  out_colour = vec4(base * shade, pc.colour.a);
}
