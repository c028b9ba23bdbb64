#version 450
// One member of the crowd: its morphed position (the instance call wrote it
// into the interleaved buffer, xyz at byte 0 of a 16-byte vertex) moved to
// its cell of the grid, gl_InstanceIndex being the member's index.
layout(location = 0) in vec3 position;
layout(push_constant) uniform Camera {
  mat4 view_proj;
  vec4 cell;  // x: columns, y: spacing
} camera;
layout(location = 0) out vec3 world;

void main() {
  const int columns = int(camera.cell.x);
  const vec2 grid = vec2(gl_InstanceIndex % columns, gl_InstanceIndex / columns) - 0.5 * (camera.cell.x - 1.0);
  world = position + vec3(grid.x, 0.0, grid.y) * camera.cell.y;
  gl_Position = camera.view_proj * vec4(world, 1.0);
}
