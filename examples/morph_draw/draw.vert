#version 450
// The morphed mesh through the camera: morph's positions (vec4, w = 1) and
// normals (vec4, w = 0), read straight from the buffers the library wrote.
layout(location = 0) in vec4 position;
layout(location = 1) in vec4 normal;
layout(push_constant) uniform Camera { mat4 view_proj; } camera;
layout(location = 0) out vec3 out_normal;

void main() {
  gl_Position = camera.view_proj * vec4(position.xyz, 1.0);
  out_normal = normal.xyz;
}
