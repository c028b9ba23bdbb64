#version 450
// Lambert with flat normals from the position's screen derivatives: the crowd
// needs no normals pass (morph's cmdNormals works per instance, one dispatch
// each: see main.cpp).
layout(location = 0) in vec3 world;
layout(location = 0) out vec4 colour;

void main() {
  const vec3 light = normalize(vec3(0.3, 0.8, 0.6));
  const vec3 normal = normalize(cross(dFdx(world), dFdy(world)));
  float lambert = abs(dot(normal, light));
  colour = vec4(vec3(0.35, 0.6, 0.9) * (0.2 + 0.8 * lambert), 1.0);
}
