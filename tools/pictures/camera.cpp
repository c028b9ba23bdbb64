// tools/pictures/camera.cpp — the orthographic framing camera of `morph render`.
#include "camera.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace morph::tools {

bool parseView(const std::string& name, View* out) {
  if (name == "front") *out = View::Front;
  else if (name == "side") *out = View::Side;
  else if (name == "top") *out = View::Top;
  else if (name == "iso") *out = View::Iso;
  else return false;
  return true;
}

const char* toString(View view) {
  switch (view) {
    case View::Front: return "front";
    case View::Side: return "side";
    case View::Top: return "top";
    case View::Iso: return "iso";
  }
  return "?";
}

namespace {

void viewAxes(View view, glm::dvec3* forward, glm::dvec3* up) {
  switch (view) {
    case View::Front: *forward = {0, 0, -1}, *up = {0, 1, 0}; break;
    case View::Side: *forward = {-1, 0, 0}, *up = {0, 1, 0}; break;
    case View::Top: *forward = {0, -1, 0}, *up = {0, 0, -1}; break;
    case View::Iso:
      *forward = -glm::normalize(glm::dvec3(1, 1, 1));
      *up = glm::normalize(glm::dvec3(0, 1, 0) - forward->y * *forward);
      break;
  }
}

/// The camera whose screen centre is `centre` (world), seeing half-extents
/// hu, hv on screen and hw in depth about it.
Camera cameraAbout(const glm::dvec3& forward, const glm::dvec3& up, const glm::dvec3& centre, double hu, double hv,
                   double hw, double aspect, double margin) {
  const glm::dvec3 right = glm::cross(forward, up);
  double sv = std::max(hv, hu / aspect) / (1.0 - margin);  // visible half-height in world units
  if (!(sv > 0) || !std::isfinite(sv)) sv = 1.0;
  const double su = sv * aspect;
  double depth = 2.0 * hw * 1.02;  // the extent along forward, with slack
  if (!(depth > 0) || !std::isfinite(depth)) depth = 1.0;

  // Rows of the affine map; glm is column-major (m[column][row]).
  const glm::dvec3 rows[3] = {right / su, -up / sv, forward / depth};
  const double offsets[3] = {-glm::dot(right, centre) / su, glm::dot(up, centre) / sv,
                             0.5 - glm::dot(forward, centre) / depth};
  glm::dmat4 m(1.0);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m[c][r] = rows[r][c];
    m[3][r] = offsets[r];
  }
  Camera camera;
  camera.view_proj = glm::mat4(m);
  camera.forward = glm::vec3(forward);
  camera.right = glm::vec3(right);
  camera.up = glm::vec3(up);
  return camera;
}

}  // namespace

Camera frameBox(const glm::dvec3& lo, const glm::dvec3& hi, View view, double aspect, double margin) {
  glm::dvec3 forward(0, 0, -1), up(0, 1, 0);
  viewAxes(view, &forward, &up);
  const glm::dvec3 right = glm::cross(forward, up);
  const glm::dvec3 centre = 0.5 * (lo + hi);
  // The box is symmetric about its centre, and so are its corners' projections.
  double hu = 0, hv = 0, hw = 0;
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 corner((k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z);
    const glm::dvec3 d = corner - centre;
    hu = std::max(hu, std::abs(glm::dot(d, right)));
    hv = std::max(hv, std::abs(glm::dot(d, up)));
    hw = std::max(hw, std::abs(glm::dot(d, forward)));
  }
  return cameraAbout(forward, up, centre, hu, hv, hw, aspect, margin);
}

Camera framePoints(const std::vector<const std::vector<glm::vec3>*>& points, View view, double aspect, double margin) {
  glm::dvec3 forward(0, 0, -1), up(0, 1, 0);
  viewAxes(view, &forward, &up);
  const glm::dvec3 right = glm::cross(forward, up);
  glm::dvec3 lo(INFINITY), hi(-INFINITY);  // along right, up, forward
  for (const std::vector<glm::vec3>* set : points)
    for (const glm::vec3& p : *set) {
      const glm::dvec3 q(glm::dot(glm::dvec3(p), right), glm::dot(glm::dvec3(p), up), glm::dot(glm::dvec3(p), forward));
      lo = glm::min(lo, q);
      hi = glm::max(hi, q);
    }
  if (!(lo.x <= hi.x)) return frameBox(glm::dvec3(0.0), glm::dvec3(0.0), view, aspect, margin);
  const glm::dvec3 c = 0.5 * (lo + hi), h = 0.5 * (hi - lo);
  return cameraAbout(forward, up, c.x * right + c.y * up + c.z * forward, h.x, h.y, h.z, aspect, margin);
}

}  // namespace morph::tools
