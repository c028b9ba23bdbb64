// tools/camera.h: the orthographic framing camera of `morph render`. The
// expected numbers are worked out by hand from the view conventions in the
// header (front looks along −z with +y up, and so on).
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "camera.h"

namespace morph::tools {
namespace {

glm::dvec4 project(const Camera& c, const glm::dvec3& p) { return glm::dmat4(c.view_proj) * glm::dvec4(p, 1.0); }

std::vector<glm::dvec3> corners(const glm::dvec3& lo, const glm::dvec3& hi) {
  std::vector<glm::dvec3> out;
  for (int k = 0; k < 8; ++k) out.push_back({(k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z});
  return out;
}

TEST(RenderCamera, ParsesTheFourViews) {
  View v = View::Iso;
  EXPECT_TRUE(parseView("front", &v));
  EXPECT_EQ(v, View::Front);
  EXPECT_TRUE(parseView("side", &v));
  EXPECT_EQ(v, View::Side);
  EXPECT_TRUE(parseView("top", &v));
  EXPECT_EQ(v, View::Top);
  EXPECT_TRUE(parseView("iso", &v));
  EXPECT_EQ(v, View::Iso);
  EXPECT_FALSE(parseView("Front", &v));
  EXPECT_FALSE(parseView("", &v));
  EXPECT_EQ(v, View::Iso);  // untouched on failure
  EXPECT_STREQ(toString(View::Side), "side");
}

// Box [−1, 1] × [−2, 2] × [−3, 3], front view, square viewport, no margin:
// the screen sees x (half-extent 1) and y (half-extent 2); y is the larger, so
// the visible half-height is 2 world units and x = 1 maps to 1/2. The corner
// nearest the camera (z = +3, the camera is on +z) has depth 0, z = −3 depth 1,
// each with the 1 % slack: z_clip = 0.5 − z/(6·1.02).
TEST(RenderCamera, FrontViewOfABoxByHand) {
  const Camera c = frameBox({-1, -2, -3}, {1, 2, 3}, View::Front, 1.0, 0.0);
  EXPECT_NEAR(glm::distance(glm::dvec3(c.forward), glm::dvec3(0, 0, -1)), 0.0, 1e-7);
  EXPECT_NEAR(glm::distance(glm::dvec3(c.up), glm::dvec3(0, 1, 0)), 0.0, 1e-7);
  EXPECT_NEAR(glm::distance(glm::dvec3(c.right), glm::dvec3(1, 0, 0)), 0.0, 1e-7);
  const glm::dvec4 p = project(c, {1, 2, 3});
  EXPECT_NEAR(p.x, 0.5, 1e-6);
  EXPECT_NEAR(p.y, -1.0, 1e-6);  // Vulkan: +y is down the picture, world +y is up
  EXPECT_NEAR(p.z, 0.5 - 3.0 / 6.12, 1e-6);
  EXPECT_NEAR(p.w, 1.0, 1e-12);
  const glm::dvec4 q = project(c, {-1, -2, -3});
  EXPECT_NEAR(q.x, -0.5, 1e-6);
  EXPECT_NEAR(q.y, 1.0, 1e-6);
  EXPECT_NEAR(q.z, 0.5 + 3.0 / 6.12, 1e-6);
  // The centre of the box is the centre of the viewport, halfway in depth.
  const glm::dvec4 m = project(c, {0, 0, 0});
  EXPECT_NEAR(m.x, 0.0, 1e-7);
  EXPECT_NEAR(m.y, 0.0, 1e-7);
  EXPECT_NEAR(m.z, 0.5, 1e-7);
}

// A wide viewport (aspect 2) and a margin: the same box, seen from the side
// (along −x, right = −z): screen x sees z (half-extent 3), screen y sees y
// (half-extent 2). Fitting: half-height sv = max(2, 3/2)/(1 − 0.1) = 2/0.9,
// half-width su = 2·sv; so z = −3 (right = −z: +3 to the right) maps to
// x = 3/su = 0.675, and y = 2 to −0.9.
TEST(RenderCamera, SideViewWideViewportWithMargin) {
  const Camera c = frameBox({-1, -2, -3}, {1, 2, 3}, View::Side, 2.0, 0.1);
  EXPECT_NEAR(glm::distance(glm::dvec3(c.right), glm::dvec3(0, 0, -1)), 0.0, 1e-7);
  const glm::dvec4 p = project(c, {0, 2, -3});
  EXPECT_NEAR(p.x, 3.0 / (2.0 * 2.0 / 0.9), 1e-6);
  EXPECT_NEAR(p.y, -0.9, 1e-6);
}

// Top view: looking down −y with −z up the picture, x to the right.
TEST(RenderCamera, TopViewLooksDown) {
  const Camera c = frameBox({0, 0, 0}, {2, 2, 2}, View::Top, 1.0, 0.0);
  const glm::dvec4 far_side = project(c, {1, 1, 0});   // z smallest: top of the picture
  const glm::dvec4 near_side = project(c, {1, 1, 2});
  EXPECT_NEAR(far_side.y, -1.0, 1e-6);
  EXPECT_NEAR(near_side.y, 1.0, 1e-6);
  EXPECT_LT(project(c, {1, 2, 1}).z, project(c, {1, 0, 1}).z);  // higher y is nearer the camera
}

// Iso: forward −(1, 1, 1)/√3; up is +y made perpendicular to it,
// (−1, 2, −1)/√6; right = forward × up = (1, 0, −1)/√2. For the unit cube
// [−1, 1]³ the corners' screen extents are |u| ≤ 2/√2 = √2 (corner (1, ·, −1))
// and |v| ≤ 4/√6 (corner (−1, 1, −1)); v is larger, so with margin 0 those
// corners land exactly on y = ∓1 and x = ±√2/(4/√6) = ±√3/2.
TEST(RenderCamera, IsoViewByHand) {
  const Camera c = frameBox({-1, -1, -1}, {1, 1, 1}, View::Iso, 1.0, 0.0);
  EXPECT_NEAR(glm::distance(glm::dvec3(c.forward), -glm::dvec3(1, 1, 1) / std::sqrt(3.0)), 0.0, 1e-7);
  EXPECT_NEAR(glm::distance(glm::dvec3(c.up), glm::dvec3(-1, 2, -1) / std::sqrt(6.0)), 0.0, 1e-7);
  EXPECT_NEAR(glm::distance(glm::dvec3(c.right), glm::dvec3(1, 0, -1) / std::sqrt(2.0)), 0.0, 1e-7);
  EXPECT_NEAR(project(c, {-1, 1, -1}).y, -1.0, 1e-6);
  EXPECT_NEAR(project(c, {1, -1, 1}).y, 1.0, 1e-6);
  EXPECT_NEAR(project(c, {1, 1, -1}).x, std::sqrt(3.0) / 2.0, 1e-6);
  // Nearest corner (1, 1, 1), farthest (−1, −1, −1).
  EXPECT_NEAR(project(c, {1, 1, 1}).z, 0.5 - std::sqrt(3.0) / (2.0 * std::sqrt(3.0) * 1.02), 1e-6);
}

// Any box, any view: every corner inside the margin, at least one on it, and
// depth within [0, 1].
TEST(RenderCamera, EveryViewFramesAnOffCentreBox) {
  const glm::dvec3 lo(3.0, -7.0, 10.0), hi(3.5, -1.0, 12.0);
  for (View view : {View::Front, View::Side, View::Top, View::Iso})
    for (double aspect : {0.5, 1.0, 1.7}) {
      const double margin = 0.05;
      const Camera c = frameBox(lo, hi, view, aspect, margin);
      double extent = 0.0;
      for (const glm::dvec3& p : corners(lo, hi)) {
        const glm::dvec4 q = project(c, p);
        EXPECT_LE(std::abs(q.x), 1.0 - margin + 1e-6) << toString(view) << " aspect " << aspect;
        EXPECT_LE(std::abs(q.y), 1.0 - margin + 1e-6) << toString(view) << " aspect " << aspect;
        EXPECT_GT(q.z, 0.0);
        EXPECT_LT(q.z, 1.0);
        extent = std::max({extent, std::abs(q.x), std::abs(q.y)});
      }
      EXPECT_NEAR(extent, 1.0 - margin, 1e-6) << toString(view) << " aspect " << aspect;
      const glm::dvec4 centre = project(c, 0.5 * (lo + hi));
      EXPECT_NEAR(centre.x, 0.0, 1e-6);
      EXPECT_NEAR(centre.y, 0.0, 1e-6);
      // Equal scale on both screen axes: a world length along right covers
      // as many pixels as along up (NDC x spans aspect times the pixels of y).
      const double sx = project(c, 0.5 * (lo + hi) + glm::dvec3(c.right)).x - centre.x;
      const double sy = centre.y - project(c, 0.5 * (lo + hi) + glm::dvec3(c.up)).y;
      EXPECT_NEAR(sx * aspect, sy, 1e-6 * sy);
    }
}

TEST(RenderCamera, APointGetsAUnitHalfHeight) {
  const Camera c = frameBox({1, 1, 1}, {1, 1, 1}, View::Front, 1.0, 0.0);
  EXPECT_NEAR(project(c, {1, 2, 1}).y, -1.0, 1e-6);
  EXPECT_TRUE(std::isfinite(project(c, {1, 1, 1}).z));
}

// The octahedron's six vertices (±1 on each axis) seen iso: its bounding
// box's corners (±1, ±1, ±1) reach √(2/3)·√2 ≈ 1.155 on screen, the vertices
// only √(2/3) ≈ 0.816 across (the ±x vertex: |(1, 0, 0) · right| = 1/√2 ≈
// 0.707, up: √(2/3)). framePoints fits the vertices: the farthest touches
// 1 − margin; frameBox leaves them well inside.
TEST(RenderCamera, FramePointsFitsTheMeshNotItsBox) {
  const std::vector<glm::vec3> octahedron = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const double margin = 0.04;
  auto reach = [&](const Camera& c) {
    double r = 0;
    for (const glm::vec3& p : octahedron) {
      const glm::dvec4 q = project(c, glm::dvec3(p));
      r = std::max({r, std::abs(q.x), std::abs(q.y)});
      EXPECT_GE(q.z, 0.0);
      EXPECT_LE(q.z, 1.0);
    }
    return r;
  };
  const double fitted = reach(framePoints({&octahedron}, View::Iso, 1.0, margin));
  EXPECT_NEAR(fitted, 1.0 - margin, 1e-6);
  const double boxed = reach(frameBox({-1, -1, -1}, {1, 1, 1}, View::Iso, 1.0, margin));
  // Box: half-height max(hv, hu) over the corners = 2·√(2/3) ≈ 1.633 (up) → the vertices' 0.816 at half of it.
  EXPECT_NEAR(boxed, (1.0 - margin) * std::sqrt(2.0 / 3.0) / (2.0 * std::sqrt(2.0 / 3.0)), 1e-6);
  // Off-centre points are centred: the extent's middle lands on the screen's.
  const std::vector<glm::vec3> shifted = {{10, 0, 0}, {12, 0, 0}, {11, 3, 0}};
  const Camera c = framePoints({&shifted}, View::Front, 2.0, 0.0);
  EXPECT_NEAR(project(c, {11, 1.5, 0}).x, 0.0, 1e-6);
  EXPECT_NEAR(project(c, {11, 1.5, 0}).y, 0.0, 1e-6);
  EXPECT_NEAR(project(c, {11, 3, 0}).y, -1.0, 1e-6);  // y is the larger (3 against 2 / aspect 2): touches
  // No points: as frameBox of the origin.
  const Camera none = framePoints({}, View::Front, 1.0, 0.1);
  EXPECT_NEAR(project(none, {0, 0, 0}).x, 0.0, 1e-9);
}

}  // namespace
}  // namespace morph::tools
