// The whole preprocessing on shapes whose right answer is known analytically.
#include <gtest/gtest.h>

#include <cstring>

#include <cmath>

#include <glm/geometric.hpp>

#include "morph/evaluate.h"
#include "morph/morph.h"
#include "morph/plan.h"
#include "morph/shapes.h"
#include "stages/volume.h"
#include "support/common.h"

namespace morph {
namespace {

using test::pairOf;
using test::planOf;

// Largest distance between the plan's positions at t and the initial cube
// turned by t·angle about z.
double pathError(const Plan& plan, const Mesh& cube, double angle, float t, Evaluation m) {
  const std::vector<glm::vec3> got = evaluate(plan, t, m);
  const Mesh want = rotated(cube, {0, 0, 1}, double(t) * angle);
  double worst = 0.0;
  for (size_t i = 0; i < got.size(); ++i)
    worst = std::max(worst, glm::length(glm::dvec3(got[i]) - glm::dvec3(want.positions[i])));
  return worst;
}

class CubeTurn : public ::testing::TestWithParam<double> {};

TEST_P(CubeTurn, UniformFollowsTheExactRotation) {
  const double angle = GetParam() * kPi / 180.0;
  const Mesh cube = cubeMesh(4);
  const MeshPair pair = pairOf(cube, rotated(cube, {0, 0, 1}, angle));
  const Plan plan = planOf(pair);
  EXPECT_EQ(plan.report.chosenTrial().plane.name, "XOY");
  const double diag = boundingDiagonal(pair);
  const double v0 = cappedVolume(pair.from, pair.triangles, findBoundary(pair.vertexCount(), pair.triangles));
  EXPECT_NEAR(v0, 8.0, 1e-9);
  for (int k = 0; k <= 20; ++k) {
    const float t = float(k) / 20.0f;
    EXPECT_LE(pathError(plan, cube, angle, t, Evaluation::Uniform), 1e-5 * diag) << "t = " << t;
    const std::vector<glm::vec3> shape = evaluate(plan, t, Evaluation::Uniform);
    EXPECT_NEAR(signedVolume(shape, pair.triangles), 8.0, 8.0 * 1e-6) << "t = " << t;
  }
}

TEST_P(CubeTurn, LinearLosesTheKnownVolume) {
  // (1 − t)·I + t·R(θ) scales the cross-section by (1 − t + t cos θ)² + (t sin θ)².
  const double angle = GetParam() * kPi / 180.0;
  const Mesh cube = cubeMesh(2);
  const MeshPair pair = pairOf(cube, rotated(cube, {0, 0, 1}, angle));
  const Plan plan = planOf(pair);
  for (float t : {0.25f, 0.5f, 0.75f}) {
    const double c = 1.0 - t + t * std::cos(angle), s = t * std::sin(angle);
    const double want = 8.0 * (c * c + s * s);
    EXPECT_NEAR(signedVolume(evaluate(plan, t, Evaluation::Linear), pair.triangles), want, 1e-5);
  }
}

INSTANTIATE_TEST_SUITE_P(Angles, CubeTurn, ::testing::Values(30.0, 90.0, 170.0));

TEST(CubeTurn, LinearLosesHalfTheVolumeAt90Degrees) {
  const Mesh cube = cubeMesh(3);
  const MeshPair pair = pairOf(cube, rotated(cube, {0, 0, 1}, kPi / 2));
  const Plan plan = planOf(pair);
  EXPECT_NEAR(signedVolume(evaluate(plan, 0.5f, Evaluation::Linear), pair.triangles), 4.0, 1e-5);
}

TEST(CubeTurn, PaperKeepsTheVolumeButNotTheTimingAt170Degrees) {
  const double angle = 170.0 * kPi / 180.0;
  const Mesh cube = cubeMesh(3);
  const MeshPair pair = pairOf(cube, rotated(cube, {0, 0, 1}, angle));
  const Plan plan = planOf(pair);
  const double diag = boundingDiagonal(pair);
  double worst_path = 0.0;
  for (int k = 0; k <= 20; ++k) {
    const float t = float(k) / 20.0f;
    EXPECT_NEAR(signedVolume(evaluate(plan, t, Evaluation::Projection), pair.triangles), 8.0, 8e-6);
    worst_path = std::max(worst_path, pathError(plan, cube, angle, t, Evaluation::Projection));
  }
  // Central projection runs at angle atan2(t sin θ, 1 − t(1 − cos θ)): at
  // t = 0.25 that is 69.9° instead of 42.5°, a gap of 2 sin(13.7°) ≈ 0.47 of
  // the radius; the corners (radius √2) are off by ≈ 0.67.
  EXPECT_GT(worst_path, 0.1 * diag);
  // …and at t = 0.5 central projection and constant speed agree.
  EXPECT_LE(pathError(plan, cube, angle, 0.5f, Evaluation::Projection), 1e-5 * diag);
}

TEST(Plan, EndpointsAreBitExactForEveryMethod) {
  const Mesh rod = rodMesh(8, 12, 0.3, 4.0);
  const MeshPair pair = pairOf(rod, bent(twisted(rod, 1.2, 4.0), 1.5, 1.0, 4.0));
  const Plan plan = planOf(pair, 12);
  for (Evaluation m : {Evaluation::Projection, Evaluation::Uniform, Evaluation::Linear}) {
    const std::vector<glm::vec3> a = evaluate(plan, 0.0f, m), b = evaluate(plan, 1.0f, m);
    for (size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a[i], pair.from[i]) << toString(m) << " vertex " << i;
      ASSERT_EQ(b[i], pair.to[i]) << toString(m) << " vertex " << i;
      ASSERT_EQ(evaluateVertex(plan, i, 0.0f, m), pair.from[i]);
      ASSERT_EQ(evaluateVertex(plan, i, 1.0f, m), pair.to[i]);
    }
  }
}

TEST(Plan, BitIdenticalForEveryThreadCount) {
  // The candidates are tried on several threads, and the own circles and the
  // packing are split in chunks of 512 vertices; the plan must not depend on
  // how many threads (1, 2, 5 of 12 planes — uneven shares —, 12, 64 → capped,
  // 0 = one per core). The rod has 2,430 vertices: five chunks.
  const Mesh rod = rodMesh(30, 80, 0.3, 4.0);
  ASSERT_GT(rod.positions.size(), 4 * 512u);
  const MeshPair pair = pairOf(rod, bent(twisted(rod, 1.2, 4.0), 1.5, 1.0, 4.0));
  PlanOptions options;
  options.planes = candidatePlanes(12);
  options.threads = 1;
  Plan reference;
  ASSERT_TRUE(buildPlan(pair, options, &reference).ok());
  for (unsigned threads : {2u, 5u, 12u, 64u, 0u}) {
    options.threads = threads;
    Plan plan;
    ASSERT_TRUE(buildPlan(pair, options, &plan).ok());
    ASSERT_EQ(plan.records.size(), reference.records.size());
    EXPECT_EQ(std::memcmp(plan.records.data(), reference.records.data(),
                          plan.records.size() * sizeof(plan.records[0])), 0) << threads << " threads";
    EXPECT_EQ(plan.axes, reference.axes) << threads << " threads";
    EXPECT_EQ(plan.report.chosen, reference.report.chosen) << threads << " threads";
    const KindCounts& a = plan.report.trials[plan.report.chosen].counts;
    const KindCounts& b = reference.report.trials[reference.report.chosen].counts;
    EXPECT_EQ(a.own, b.own);
    EXPECT_EQ(a.plane, b.plane);
    EXPECT_EQ(a.fallback, b.fallback);
    EXPECT_EQ(a.linear, b.linear);
    EXPECT_EQ(a.directory, b.directory);
    EXPECT_EQ(a.unreached, b.unreached);
    for (size_t k = 0; k < plan.report.trials.size(); ++k)
      EXPECT_EQ(plan.report.trials[k].volume_half, reference.report.trials[k].volume_half) << threads << " threads, plane " << k;
  }
}

TEST(Plan, ABendInTheXozPlanePicksXoz) {
  const Mesh rod = capsuleMesh(16, 24, 6, 0.25, 4.0);
  for (double degrees : {30.0, 45.0, 60.0, 90.0}) {
    const MeshPair pair = pairOf(rod, bent(rod, degrees * kPi / 180.0, 1.5, 4.0));
    EXPECT_EQ(planOf(pair, 3).report.chosenTrial().plane.name, "XOZ") << degrees << "°";
  }
  // With more candidates the t = 0.5 volume criterion (eq. 21) can prefer a
  // tilted plane on a strong bend (it measures one number); on a gentle bend
  // the bend's own plane still wins among all 12.
  const MeshPair gentle = pairOf(rod, bent(rod, 30.0 * kPi / 180.0, 1.5, 4.0));
  EXPECT_EQ(planOf(gentle, 12).report.chosenTrial().plane.name, "XOZ");
}

TEST(Plan, ArcsBeatLinearOnABend) {
  const Mesh rod = capsuleMesh(16, 24, 6, 0.25, 4.0);
  const MeshPair pair = pairOf(rod, bent(rod, kPi / 2, 1.5, 4.0));
  const Plan plan = planOf(pair, 3);
  const Boundary none = findBoundary(pair.vertexCount(), pair.triangles);
  ASSERT_TRUE(none.closed());
  const double v0 = plan.report.volume_initial, v1 = plan.report.volume_target;
  double dev_linear = 0.0, dev_uniform = 0.0;
  for (int k = 1; k < 20; ++k) {
    const float t = float(k) / 20.0f;
    const double ref = (1 - t) * v0 + t * v1;
    dev_linear = std::max(dev_linear, std::abs(cappedVolume(evaluate(plan, t, Evaluation::Linear), pair.triangles, none) - ref));
    dev_uniform = std::max(dev_uniform, std::abs(cappedVolume(evaluate(plan, t, Evaluation::Uniform), pair.triangles, none) - ref));
  }
  // Measured: 5.4 % of the volume against linear's 10.2 %.
  EXPECT_LT(dev_uniform, 0.6 * dev_linear);
}

TEST(Plan, TheChosenTrialHasTheSmallestDeviation) {
  const Mesh rod = rodMesh(6, 10, 0.3, 3.0);
  const MeshPair pair = pairOf(rod, twisted(rod, kPi / 2, 3.0));
  const Plan plan = planOf(pair, 12);
  ASSERT_EQ(plan.report.trials.size(), 12u);
  for (const PlaneTrial& trial : plan.report.trials)
    EXPECT_LE(plan.report.chosenTrial().deviation, trial.deviation);
  // The recorded t = 0.5 volume (computed in double before packing) is the
  // volume of the packed plan's own t = 0.5 shape, to float precision.
  const Boundary b = findBoundary(pair.vertexCount(), pair.triangles);
  for (Evaluation m : {Evaluation::Projection, Evaluation::Uniform})
    EXPECT_NEAR(cappedVolume(evaluate(plan, 0.5f, m), pair.triangles, b), plan.report.chosenTrial().volume_half,
                1e-6 * plan.report.volume_initial);
}

TEST(Plan, ScaledAndMovedInputGivesTheSameShapeScaledAndMoved) {
  const Mesh rod = capsuleMesh(12, 16, 4, 0.25, 3.0);
  const Mesh target = bent(twisted(rod, 0.8, 3.0), 1.2, 1.0, 3.0);
  auto transform = [](Mesh m) {
    for (glm::vec3& p : m.positions) p = p * 1000.0f + glm::vec3(5000.0f, -3000.0f, 250.0f);
    return m;
  };
  const MeshPair a = pairOf(rod, target), b = pairOf(transform(rod), transform(target));
  const Plan pa = planOf(a, 12), pb = planOf(b, 12);
  EXPECT_EQ(pa.report.chosen, pb.report.chosen);
  for (float t : {0.2f, 0.5f, 0.8f}) {
    const std::vector<glm::vec3> x = evaluate(pa, t, Evaluation::Uniform), y = evaluate(pb, t, Evaluation::Uniform);
    double worst = 0.0;
    for (size_t i = 0; i < x.size(); ++i) {
      glm::dvec3 mapped = glm::dvec3(x[i]) * 1000.0 + glm::dvec3(5000.0, -3000.0, 250.0);
      worst = std::max(worst, glm::length(mapped - glm::dvec3(y[i])));
    }
    EXPECT_LT(worst, 1e-4 * boundingDiagonal(b)) << "t = " << t;
  }
}

TEST(Plan, CountsAddUp) {
  const Mesh cube = cubeMesh(4);
  const MeshPair pair = pairOf(cube, rotated(cube, {0, 0, 1}, kPi / 2));
  const Plan plan = planOf(pair, 3);
  for (const PlaneTrial& t : plan.report.trials) {
    EXPECT_EQ(t.counts.own + t.counts.plane + t.counts.fallback + t.counts.linear, pair.vertexCount());
  }
  // XOY: the side faces' vertices are directory vertices; the interiors of the
  // top and bottom faces have no paper normal (their faces only turn in their
  // own plane) and take the fallback side rule — except the two face centres,
  // which lie on the axis and do not move.
  const KindCounts& c = plan.report.chosenTrial().counts;
  EXPECT_EQ(c.fallback, 2u * 3u * 3u - 2u);
  EXPECT_EQ(c.linear, 2u);
  EXPECT_EQ(c.own, pair.vertexCount() - 2u * 3u * 3u);
  EXPECT_EQ(plan.report.missing_normals, 2u * 3u * 3u);
}

TEST(Plan, EmptyPlaneListFails) {
  const Mesh cube = cubeMesh(1);
  const MeshPair pair = pairOf(cube, cube);
  PlanOptions options;
  options.planes.clear();
  Plan plan;
  EXPECT_EQ(buildPlan(pair, options, &plan).message, "no candidate planes");
}

TEST(Plan, IdenticalShapesStayPut) {
  const Mesh cube = cubeMesh(2);
  const MeshPair pair = pairOf(cube, cube);
  const Plan plan = planOf(pair, 3);
  for (Evaluation m : {Evaluation::Projection, Evaluation::Uniform, Evaluation::Linear}) {
    const std::vector<glm::vec3> mid = evaluate(plan, 0.5f, m);
    for (size_t i = 0; i < mid.size(); ++i) EXPECT_EQ(mid[i], pair.from[i]);
  }
  EXPECT_EQ(plan.report.chosenTrial().counts.linear, pair.vertexCount());
}

}  // namespace
}  // namespace morph
