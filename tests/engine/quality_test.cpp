// The quality measures on frames whose right values are known analytically.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "morph/quality.h"
#include "morph/shapes.h"
#include "support/common.h"

namespace morph {
namespace {

using test::pairOf;

// x(t) = M(t)·p with M(t) = (1 − t)·I + t·R, R a turn by `angle` about z: the
// straight-line morph of a rigid turn, analytically.
std::vector<glm::vec3> linearOfTurn(const Mesh& m, double angle, double t) {
  const double c = std::cos(angle), s = std::sin(angle);
  std::vector<glm::vec3> out;
  for (const glm::vec3& p : m.positions) {
    const double x = p.x, y = p.y;
    out.emplace_back(float((1 - t) * x + t * (c * x - s * y)), float((1 - t) * y + t * (s * x + c * y)), p.z);
  }
  return out;
}

TEST(Quality, AreaAndEdgesOfKnownShapes) {
  const Mesh cube = cubeMesh(2);  // [-1, 1]^3: area 24
  EXPECT_NEAR(surfaceArea(cube.positions, cube.triangles), 24.0, 1e-9);
  // cubeMesh(1): 8 corners, 12 cube edges + 6 face diagonals.
  EXPECT_EQ(uniqueEdges(cubeMesh(1).triangles).size(), 18u);
  // A repeated-index triangle has no edges; a duplicate adds none.
  EXPECT_EQ(uniqueEdges({{0, 1, 2}, {2, 1, 0}, {0, 0, 1}}).size(), 3u);
}

TEST(Quality, ARigidTurnKeepsEverything) {
  // Frames that turn the cube rigidly (any method should do this): volume,
  // area and every edge length constant → all deviations ≈ 0; and the turned
  // cube itself as reference at t = 0.5.
  const Mesh cube = cubeMesh(3);
  const double angle = 2.0;
  const MeshPair pair = pairOf(cube, rotated(cube, glm::dvec3(1, 2, 3), angle));
  const Mesh half = rotated(cube, glm::dvec3(1, 2, 3), 0.5 * angle);
  QualityMeter meter(pair, &half.positions);
  for (int k = 0; k <= 10; ++k) {
    const double t = k / 10.0;
    meter.add(t, rotated(cube, glm::dvec3(1, 2, 3), t * angle).positions);
  }
  const QualityMeasures& q = meter.result();
  ASSERT_EQ(q.t.size(), 11u);
  EXPECT_LT(q.max_volume_deviation, 1e-6);
  EXPECT_LT(q.max_area_deviation, 1e-6);
  EXPECT_LT(q.max_edge_distortion, 1e-6);
  EXPECT_EQ(q.reference_t, 0.5);
  EXPECT_LT(q.reference_rms, 1e-6);
  EXPECT_LT(q.reference_max, 1e-6);
}

TEST(Quality, LinearInterpolationOfAQuarterTurn) {
  // The cube [-1, 1]^3 turned 90° about z, interpolated linearly: M(t) scales
  // the xy plane by s = sqrt((1 − t)² + t²) (and turns it), keeps z. So
  // V(t) = 8 s², A(t) = 2·4 s² (top, bottom) + 4·4 s (sides), and an edge
  // with direction (dx, dy, dz) gets length sqrt(s²(dx² + dy²) + dz²).
  const Mesh cube = cubeMesh(2);
  const double angle = kPi / 2;
  const MeshPair pair = pairOf(cube, rotated(cube, glm::dvec3(0, 0, 1), angle));
  const std::vector<std::array<uint32_t, 2>> edges = uniqueEdges(cube.triangles);
  QualityMeter meter(pair);
  double max_volume = 0, max_area = 0, max_edges = 0;
  for (int k = 0; k <= 8; ++k) {
    const double t = k / 8.0;
    meter.add(t, linearOfTurn(cube, angle, t));
    const double s2 = (1 - t) * (1 - t) + t * t, s = std::sqrt(s2);
    max_volume = std::max(max_volume, std::abs(8 * s2 - 8) / 8);
    max_area = std::max(max_area, std::abs(8 * s2 + 16 * s - 24) / 24);
    double sum = 0;
    for (const auto& e : edges) {
      const glm::dvec3 d = glm::dvec3(cube.positions[e[1]]) - glm::dvec3(cube.positions[e[0]]);
      const double length = glm::length(d);
      sum += std::abs(std::sqrt(s2 * (d.x * d.x + d.y * d.y) + d.z * d.z) - length) / length;
    }
    max_edges = std::max(max_edges, sum / double(edges.size()));
  }
  const QualityMeasures& q = meter.result();
  EXPECT_NEAR(max_volume, 0.5, 1e-12);  // at t = 0.5: s² = 1/2
  EXPECT_NEAR(q.max_volume_deviation, max_volume, 1e-6);
  EXPECT_NEAR(q.max_area_deviation, max_area, 1e-6);
  EXPECT_NEAR(q.max_edge_distortion, max_edges, 1e-6);
  EXPECT_GT(q.max_edge_distortion, 0.1);
  EXPECT_NEAR(q.volume[4], 4.0, 1e-5);  // t = 0.5
  EXPECT_TRUE(std::isnan(q.reference_rms)) << "no reference given";
}

TEST(Quality, ReferenceDistanceIsRelativeToTheDiagonal) {
  // The reference is the t = 0.5 frame moved by (0.3, 0, 0.4) (length 0.5):
  // every vertex is 0.5 away; the diagonal of both shapes' box is that of
  // [-1, 1]^3 ∪ its copy moved by (2, 0, 0): |(4, 2, 2)| = √24.
  const Mesh cube = cubeMesh(1);
  Mesh moved = cube;
  for (glm::vec3& p : moved.positions) p.x += 2.0f;
  const MeshPair pair = pairOf(cube, moved);
  std::vector<glm::vec3> half, reference;
  for (const glm::vec3& p : cube.positions) {
    half.push_back(p + glm::vec3(1, 0, 0));
    reference.push_back(half.back() + glm::vec3(0.3f, 0, 0.4f));
  }
  QualityMeter meter(pair, &reference);
  meter.add(0.0, pair.from);
  meter.add(0.5, half);
  meter.add(1.0, pair.to);
  const QualityMeasures& q = meter.result();
  EXPECT_EQ(q.reference_t, 0.5);
  EXPECT_NEAR(q.reference_rms, 0.5 / std::sqrt(24.0), 1e-6);
  EXPECT_NEAR(q.reference_max, 0.5 / std::sqrt(24.0), 1e-6);
  EXPECT_LT(q.max_volume_deviation, 1e-6) << "a translation keeps the volume";
}

}  // namespace
}  // namespace morph
