#version 450
// Lambert from one directional light plus ambient, two-sided.
layout(location = 0) in vec3 normal;
layout(location = 0) out vec4 colour;

void main() {
  const vec3 light = normalize(vec3(0.3, 0.8, 0.6));
  float lambert = abs(dot(normalize(normal), light));
  colour = vec4(vec3(0.9, 0.55, 0.3) * (0.2 + 0.8 * lambert), 1.0);
}
