// Connected parts and per-part planes (regions/parts.h, PlanOptions::per_part_planes).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "morph/evaluate.h"
#include "regions/parts.h"
#include "morph/morph.h"
#include "morph/plan.h"
#include "morph/shapes.h"
#include "support/common.h"

namespace morph {
namespace {


Mesh moved(Mesh m, const glm::vec3& by) {
  for (glm::vec3& p : m.positions) p += by;
  return m;
}

// Two meshes side by side as one (the second's indices shifted).
Mesh joined(const Mesh& a, const Mesh& b) {
  Mesh m = a;
  const uint32_t base = uint32_t(a.positions.size());
  m.positions.insert(m.positions.end(), b.positions.begin(), b.positions.end());
  for (Triangle t : b.triangles) m.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  return m;
}

TEST(Parts, ComponentsVolumesAndIsolatedVertices) {
  // Two cubes [-1, 1]^3 (volume 8), the second moved and scaled by 2 (volume
  // 64), and one vertex in no triangle.
  Mesh big = cubeMesh(2);
  for (glm::vec3& p : big.positions) p = 2.0f * p + glm::vec3(10, 0, 0);
  Mesh m = joined(cubeMesh(2), big);
  m.positions.push_back({5, 5, 5});
  const MeshParts parts = findParts(m.positions.size(), m.triangles);
  ASSERT_EQ(parts.parts.size(), 3u);
  EXPECT_EQ(parts.parts[0].vertices.size(), cubeMesh(2).positions.size());
  EXPECT_EQ(parts.parts[0].vertices.front(), 0u);
  EXPECT_EQ(parts.parts[2].vertices.size(), 1u);
  EXPECT_TRUE(parts.parts[2].triangles.empty());
  EXPECT_NEAR(partVolume(parts.parts[0], m.positions), 8.0, 1e-9);
  EXPECT_NEAR(partVolume(parts.parts[1], m.positions), 64.0, 1e-6);
  EXPECT_EQ(partVolume(parts.parts[2], m.positions), 0.0);
  EXPECT_EQ(parts.part_of.back(), 2u);
  EXPECT_TRUE(parts.parts[0].boundary.edges.empty()) << "a cube is closed";
}

TEST(Parts, EachRodGetsItsOwnBendPlane) {
  // Rod A bent in XOZ; rod B the same rod turned 90° about z, i.e. bent in
  // YOZ, beside it. Among the 3 basic planes one plane cannot serve both;
  // per part, each rod picks its own bend's plane (as a single bent rod does,
  // plan_test.cpp Plan.ABendInTheXozPlanePicksXoz).
  const Mesh rod = capsuleMesh(16, 24, 6, 0.25, 4.0);
  const Mesh bentRod = bent(rod, 60.0 * kPi / 180.0, 1.5, 4.0);
  const Mesh a0 = moved(rod, {-3, 0, 0}), a1 = moved(bentRod, {-3, 0, 0});
  const Mesh b0 = moved(rotated(rod, {0, 0, 1}, kPi / 2), {3, 0, 0});
  const Mesh b1 = moved(rotated(bentRod, {0, 0, 1}, kPi / 2), {3, 0, 0});
  MeshPair pair;
  ASSERT_TRUE(validatePair(joined(a0, b0), joined(a1, b1), &pair).ok());
  PlanOptions options;
  options.planes = candidatePlanes(3);
  options.scope = PlaneScope::Parts;
  Plan plan;
  ASSERT_TRUE(buildPlan(pair, options, &plan).ok());
  ASSERT_EQ(plan.report.part_planes.size(), 2u);
  EXPECT_EQ(plan.report.trials[plan.report.part_planes[0].trial].plane.name, "XOZ");
  EXPECT_EQ(plan.report.trials[plan.report.part_planes[1].trial].plane.name, "YOZ");
  EXPECT_EQ(plan.report.part_planes[0].vertices + plan.report.part_planes[1].vertices, pair.vertexCount());

  // Each rod's arcs are those of the whole-mesh plan for its plane.
  for (size_t p = 0; p < 2; ++p) {
    PlanOptions one = options;
    one.scope = PlaneScope::Mesh;
    one.planes = {plan.report.trials[plan.report.part_planes[p].trial].plane};
    Plan single;
    ASSERT_TRUE(buildPlan(pair, one, &single).ok());
    const size_t first = p == 0 ? 0 : a0.positions.size(), count = p == 0 ? a0.positions.size() : b0.positions.size();
    EXPECT_EQ(std::memcmp(&plan.records[first], &single.records[first], count * sizeof(plan.records[0])), 0) << p;
  }
  // And the whole keeps its volume better than with the best single plane.
  PlanOptions global = options;
  global.scope = PlaneScope::Mesh;
  Plan best;
  ASSERT_TRUE(buildPlan(pair, global, &best).ok());
  const MeshParts parts = findParts(pair.vertexCount(), pair.triangles);
  double worst_part = 0.0, worst_global = 0.0;
  for (size_t p = 0; p < 2; ++p) {
    const double ref = 0.5 * (partVolume(parts.parts[p], pair.from) + partVolume(parts.parts[p], pair.to));
    worst_part = std::max(worst_part, std::abs(partVolume(parts.parts[p], evaluate(plan, 0.5f, Evaluation::Uniform)) - ref) / ref);
    worst_global = std::max(worst_global, std::abs(partVolume(parts.parts[p], evaluate(best, 0.5f, Evaluation::Uniform)) - ref) / ref);
  }
  EXPECT_LT(worst_part, 0.5 * worst_global) << "per part " << worst_part << ", one plane " << worst_global;
}

TEST(Parts, OnePartGivesTheSamePlanAsWithoutTheOption) {
  const Mesh rod = rodMesh(8, 12, 0.3, 4.0);
  MeshPair pair;
  ASSERT_TRUE(validatePair(rod, bent(twisted(rod, 1.2, 4.0), 1.5, 1.0, 4.0), &pair).ok());
  PlanOptions options;
  Plan a, b;
  ASSERT_TRUE(buildPlan(pair, options, &a).ok());
  options.scope = PlaneScope::Parts;
  ASSERT_TRUE(buildPlan(pair, options, &b).ok());
  ASSERT_EQ(b.report.part_planes.size(), 1u);
  EXPECT_EQ(b.report.part_planes[0].trial, a.report.chosen);
  EXPECT_EQ(std::memcmp(a.records.data(), b.records.data(), a.records.size() * sizeof(a.records[0])), 0);
  EXPECT_EQ(a.axes, b.axes);
  EXPECT_EQ(b.report.part_counts.directory, a.report.chosenTrial().counts.directory);
  EXPECT_EQ(b.report.part_counts.own + b.report.part_counts.plane + b.report.part_counts.fallback + b.report.part_counts.linear,
            pair.vertexCount());
}

}  // namespace
}  // namespace morph
