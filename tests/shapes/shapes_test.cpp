// Contract tests for morph/shapes.h: the synthetic meshes and their transforms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "morph/shapes.h"
#include "stages/volume.h"
#include "support/common.h"

namespace morph {
namespace {

using test::expectVecNear;

using V = glm::dvec3;

bool valid(const Mesh& m) { return validateMesh(m).ok(); }

double twiceArea(const Mesh& m, const Triangle& t) {
  const V a(m.positions[t[0]]), b(m.positions[t[1]]), c(m.positions[t[2]]);
  return glm::length(glm::cross(b - a, c - a));
}

// --- cubeMesh ------------------------------------------------------------------

TEST(Shapes, CubeCounts) {
  // 6 faces × n² quads × 2 = 12n² triangles. Welded and closed, so Euler's
  // V − E + F = 2 holds with E = 3F/2 (every edge in two triangles):
  // V = 2 + 18n² − 12n² = 6n² + 2.
  for (int n : {1, 2, 3, 5}) {
    const Mesh m = cubeMesh(n);
    EXPECT_TRUE(valid(m));
    EXPECT_EQ(m.triangles.size(), size_t(12 * n * n)) << n;
    EXPECT_EQ(m.positions.size(), size_t(6 * n * n + 2)) << n;
    EXPECT_TRUE(findBoundary(m.positions.size(), m.triangles).closed()) << n;
  }
}

TEST(Shapes, CubeGeometry) {
  // On the surface of [-1,1]^3 (largest |coordinate| = 1), no two vertices in
  // one place (welded), every triangle half a (2/n)² quad: twice-area 4/n²,
  // with its normal pointing away from the centre (CCW seen from outside).
  const int n = 3;
  const Mesh m = cubeMesh(n);
  for (const glm::vec3& p : m.positions) {
    const float big = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    EXPECT_NEAR(big, 1.0f, 1e-6f);
  }
  for (size_t i = 0; i < m.positions.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      EXPECT_GT(glm::length(m.positions[i] - m.positions[j]), 0.1f) << i << " " << j;
  for (const Triangle& t : m.triangles) {
    EXPECT_NEAR(twiceArea(m, t), 4.0 / (n * n), 1e-5);
    const V a(m.positions[t[0]]), b(m.positions[t[1]]), c(m.positions[t[2]]);
    EXPECT_GT(glm::dot(glm::cross(b - a, c - a), (a + b + c) / 3.0), 0.0);
  }
}

// --- rodMesh ---------------------------------------------------------------------

TEST(Shapes, RodCounts) {
  // The paper's rod: 2·4·(10 − 1) + 2·(4 − 2) = 72 + 4 = 76 triangles.
  const Mesh rod = rodMesh(4, 10, 1.0, 5.0);
  EXPECT_TRUE(valid(rod));
  EXPECT_EQ(rod.triangles.size(), 76u);
  // `sides` vertices per ring, no extra cap vertices (fans from a ring vertex).
  EXPECT_EQ(rod.positions.size(), 40u);
  EXPECT_TRUE(findBoundary(rod.positions.size(), rod.triangles).closed());
  for (auto [s, r] : {std::pair{3, 2}, std::pair{7, 4}, std::pair{16, 3}}) {
    const Mesh m = rodMesh(s, r, 0.5, 2.0);
    EXPECT_EQ(m.triangles.size(), size_t(2 * s * (r - 1) + 2 * (s - 2))) << s << "," << r;
    EXPECT_EQ(m.positions.size(), size_t(s * r)) << s << "," << r;
    EXPECT_TRUE(findBoundary(m.positions.size(), m.triangles).closed()) << s << "," << r;
  }
}

TEST(Shapes, RodGeometryAndVolume) {
  // Vertices on the circle of radius r about the z axis, z from 0 to L. The
  // prism over the inscribed regular s-gon has volume (s/2)·r²·sin(2π/s)·L:
  // for s = 4, r = 1, L = 5 that is 2·5 = 10; for s = 6, r = 0.5, L = 3 it is
  // 3·0.25·(√3/2)·3.
  const Mesh rod = rodMesh(4, 10, 1.0, 5.0);
  float zmin = 1e9f, zmax = -1e9f;
  for (const glm::vec3& p : rod.positions) {
    EXPECT_NEAR(std::hypot(p.x, p.y), 1.0, 1e-6);
    zmin = std::min(zmin, p.z);
    zmax = std::max(zmax, p.z);
  }
  EXPECT_NEAR(zmin, 0.0f, 1e-6f);
  EXPECT_NEAR(zmax, 5.0f, 1e-6f);
  EXPECT_NEAR(signedVolume(rod.positions, rod.triangles), 10.0, 1e-5);
  const Mesh hex = rodMesh(6, 3, 0.5, 3.0);
  EXPECT_NEAR(signedVolume(hex.positions, hex.triangles), 3 * 0.25 * std::sqrt(3.0) / 2 * 3,
              1e-5);
}

// --- capsuleMesh ------------------------------------------------------------------

TEST(Shapes, CapsuleClosedWithNearAnalyticVolume) {
  // A capsule of radius r and axis length L has volume πr²L + (4/3)πr³.
  // Every vertex lies on its surface (distance r from the axis segment), and
  // the mesh is convex-ish, inscribed: its volume is at most the analytic one.
  // Bound from below: with s sides the cylinder cross-section keeps
  // sin(2π/s)/(2π/s) ≥ 1 − (2π/s)²/6 of its area (s = 32: 0.6 % lost); the
  // caps lose a comparable fraction with the latitude step. 3 % is a loose
  // bound for s = 32, cap_rings = 8.
  const double r = 0.8, L = 3.0;
  const Mesh m = capsuleMesh(32, 6, 8, r, L);
  ASSERT_TRUE(valid(m));
  EXPECT_TRUE(findBoundary(m.positions.size(), m.triangles).closed());
  for (const glm::vec3& p : m.positions) {
    const double z = std::clamp(double(p.z), 0.0, L);
    EXPECT_NEAR(glm::length(V(p) - V(0, 0, z)), r, 1e-5);
  }
  const double exact = kPi * r * r * L + 4.0 / 3.0 * kPi * r * r * r;
  const double v = signedVolume(m.positions, m.triangles);
  EXPECT_GT(v, 0.0);
  EXPECT_LE(v, exact * (1 + 1e-6));
  EXPECT_GT(v, exact * 0.97);
  // Finer → closer (still inscribed).
  const Mesh fine = capsuleMesh(64, 6, 16, r, L);
  const double vf = signedVolume(fine.positions, fine.triangles);
  EXPECT_LE(vf, exact * (1 + 1e-6));
  EXPECT_GT(vf, v);
  EXPECT_GT(vf, exact * 0.99);
  // Reaches the poles' neighbourhood: z spans about [−r, L + r].
  float zmin = 1e9f, zmax = -1e9f;
  for (const glm::vec3& p : m.positions) {
    zmin = std::min(zmin, p.z);
    zmax = std::max(zmax, p.z);
  }
  EXPECT_LT(zmin, -0.95 * r);
  EXPECT_GT(zmax, L + 0.95 * r);
}

// --- rotated, twisted, bent ------------------------------------------------------

TEST(Shapes, RotatedKnownPoints) {
  // 90° about z through the origin: (x, y, z) → (−y, x, z). The axis is
  // normalised: (0,0,5) is the same.
  const Mesh cube = cubeMesh(1);
  const Mesh r = rotated(cube, {0, 0, 5}, kPi / 2);
  ASSERT_EQ(r.positions.size(), cube.positions.size());
  EXPECT_EQ(r.triangles, cube.triangles);
  for (size_t i = 0; i < cube.positions.size(); ++i) {
    const glm::vec3 p = cube.positions[i];
    expectVecNear(V(r.positions[i]), V(-p.y, p.x, p.z), 1e-6);
  }
  // About z through (1,1,0): (2,1,0) − (1,1,0) = (1,0,0) → (0,1,0) → (1,2,0).
  Mesh one;
  one.positions = {{2, 1, 0}, {1, 1, 0}};
  const Mesh o = rotated(one, {0, 0, 1}, kPi / 2, {1, 1, 0});
  expectVecNear(V(o.positions[0]), V(1, 2, 0), 1e-6);
  expectVecNear(V(o.positions[1]), V(1, 1, 0), 1e-6);  // on the axis: fixed
  // 120° about (1,1,1) permutes the axes: x → y → z → x.
  Mesh e;
  e.positions = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const Mesh p = rotated(e, {1, 1, 1}, 2 * kPi / 3);
  expectVecNear(V(p.positions[0]), V(0, 1, 0), 1e-6);
  expectVecNear(V(p.positions[1]), V(0, 0, 1), 1e-6);
  expectVecNear(V(p.positions[2]), V(1, 0, 0), 1e-6);
}

TEST(Shapes, RotatedPreservesAllDistancesAndVolume) {
  const Mesh rod = rodMesh(5, 4, 0.7, 2.0);
  const Mesh r = rotated(rod, {0.3, -1.0, 2.0}, 1.234, {0.5, 2.0, -1.0});
  for (size_t i = 0; i < rod.positions.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      EXPECT_NEAR(glm::length(r.positions[i] - r.positions[j]),
                  glm::length(rod.positions[i] - rod.positions[j]), 1e-5);
  EXPECT_NEAR(signedVolume(r.positions, r.triangles),
              signedVolume(rod.positions, rod.triangles), 1e-5);
}

TEST(Shapes, TwistedTurnsEachHeightByItsShare) {
  // A point at height z turns about z by a·z/L: z and the distance from the
  // axis are kept, the polar angle grows by a·z/L; the bottom ring (z = 0)
  // does not move.
  const double L = 5.0, a = kPi / 2;
  const Mesh rod = rodMesh(4, 10, 1.0, L);
  const Mesh t = twisted(rod, a, L);
  ASSERT_EQ(t.positions.size(), rod.positions.size());
  EXPECT_EQ(t.triangles, rod.triangles);
  for (size_t i = 0; i < rod.positions.size(); ++i) {
    const glm::vec3 p = rod.positions[i];
    const double phi = a * p.z / L;
    const V want(p.x * std::cos(phi) - p.y * std::sin(phi),
                 p.x * std::sin(phi) + p.y * std::cos(phi), p.z);
    expectVecNear(V(t.positions[i]), want, 1e-5, std::to_string(i));
  }
  // Cross-sections turn rigidly: distances within one ring are kept.
  for (size_t i = 0; i < rod.positions.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (rod.positions[i].z == rod.positions[j].z) {
        EXPECT_NEAR(glm::length(t.positions[i] - t.positions[j]),
                    glm::length(rod.positions[i] - rod.positions[j]), 1e-5);
      }
}

TEST(Shapes, BentKeepsTheLowerPartAndTheAxisLength) {
  // Bend above z0 on a circle of radius R = (L − z0)/a so that the end turns
  // by a about +y (right-hand rule: the tangent z turns towards +x). The axis
  // point at height z > z0, arc length s = z − z0, angle β = s/R, lands at
  // (R(1 − cos β), 0, z0 + R sin β); the cross-section turns with it, so
  // (x, y, z) → axis point + x·(cos β, 0, −sin β) + y·(0, 1, 0).
  // Below z0: unchanged.
  const double L = 5.0, z0 = 2.0, a = kPi / 2;
  const Mesh rod = rodMesh(6, 11, 0.5, L);
  const Mesh b = bent(rod, a, z0, L);
  ASSERT_EQ(b.positions.size(), rod.positions.size());
  EXPECT_EQ(b.triangles, rod.triangles);
  const double R = (L - z0) / a;
  for (size_t i = 0; i < rod.positions.size(); ++i) {
    const glm::vec3 p = rod.positions[i];
    if (p.z <= z0) {
      EXPECT_EQ(b.positions[i], p) << i;
      continue;
    }
    const double beta = (p.z - z0) / R;
    const V axis(R * (1 - std::cos(beta)), 0, z0 + R * std::sin(beta));
    const V want = axis + double(p.x) * V(std::cos(beta), 0, -std::sin(beta)) + V(0, p.y, 0);
    expectVecNear(V(b.positions[i]), want, 1e-5, std::to_string(i));
  }
  // Rings stay rigid (distances within a ring kept), and the top ring's
  // centroid is the end of the bent axis, (R, 0, z0 + R) for a = 90°.
  V top(0.0);
  int count = 0;
  for (size_t i = 0; i < rod.positions.size(); ++i) {
    if (std::abs(rod.positions[i].z - L) < 1e-6) {
      top += V(b.positions[i]);
      ++count;
    }
    for (size_t j = 0; j < i; ++j) {
      if (rod.positions[i].z == rod.positions[j].z) {
        EXPECT_NEAR(glm::length(b.positions[i] - b.positions[j]),
                    glm::length(rod.positions[i] - rod.positions[j]), 1e-5);
      }
    }
  }
  ASSERT_EQ(count, 6);
  expectVecNear(top / double(count), V(R, 0, z0 + R), 1e-5, "end of the axis");
}

}  // namespace
}  // namespace morph
