// tools/pictures/camera.h — the camera of `morph render`: an orthographic view along
// one of four fixed directions that frames a bounding box.
//
// World axes as in OBJ files: y up. The views look
//   front: along −z (from +z), up +y, right +x;
//   side:  along −x (from +x), up +y, right −z;
//   top:   along −y (from above), up −z, right +x;
//   iso:   along −(1, 1, 1)/√3, up the part of +y perpendicular to that.
// Orthographic, so that areas on the picture are proportional to projected
// areas in the world, the same at every depth (the tests rely on it).
#pragma once

#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace morph::tools {

enum class View { Front, Side, Top, Iso };

/// "front", "side", "top", "iso" → *out; false (and *out untouched) otherwise.
bool parseView(const std::string& name, View* out);
const char* toString(View view);

struct Camera {
  /// World → Vulkan clip space: x right, y down, both in [−1, 1] across the
  /// viewport; z in [0, 1], 0 nearest the camera; w = 1.
  glm::mat4 view_proj{1.0f};
  glm::vec3 forward{0, 0, -1};  ///< unit direction the camera looks along (world)
  glm::vec3 right{1, 0, 0};     ///< unit, world direction of screen x
  glm::vec3 up{0, 1, 0};        ///< unit, world direction of screen −y (up on the picture)
};

/// The camera looking along `view` at the box [lo, hi] (lo ≤ hi per axis) in a
/// viewport of `aspect` = width / height pixels (> 0), scaled alike on both
/// screen axes (a world length is as many pixels across as down): the box's
/// centre lands on the viewport's centre, and its eight corners land inside
/// [−(1 − margin), 1 − margin] on both screen axes, touching that bound on at
/// least one (0 ≤ margin < 1). Depth maps the box's extent along `forward`
/// onto [0, 1] with 1 % slack on each side. A box that is a point or flat
/// facing the camera (no extent on screen) gets a half-height of 1 world unit.
Camera frameBox(const glm::dvec3& lo, const glm::dvec3& hi, View view, double aspect, double margin = 0.06);

/// The camera looking along `view` that frames `points` (all the points of
/// every set) as tightly as frameBox frames a box: the centre of their
/// projections' extent on screen lands on the viewport's centre and the
/// extremes touch [−(1 − margin), 1 − margin] on one screen axis. Tighter
/// than frameBox of their bounding box wherever the view is not along a world
/// axis (iso: the box's corners reach further than the mesh). No points:
/// frameBox of the origin.
Camera framePoints(const std::vector<const std::vector<glm::vec3>*>& points, View view, double aspect,
                   double margin = 0.06);

}  // namespace morph::tools
