// The per-vertex-axis plan (beyond the paper): rigid motions about any axis.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "morph/evaluate.h"
#include "morph/morph.h"
#include "morph/shapes.h"
#include "axis/vertex_axis.h"
#include "stages/volume.h"
#include "support/rigid_turn.h"

namespace morph {
namespace {

using test::pairOf;

using test::Turn;

class VertexAxisRigid : public ::testing::TestWithParam<Turn> {};

// The target: rigid turns about any axis up to 175° followed to
// ≤ 1e-4 of the bounding-box diagonal. The axis passes through a point off
// the origin, so the motion is not a turn about the origin.
TEST_P(VertexAxisRigid, FollowsTheExactTurn) {
  const Turn turn = GetParam();
  const glm::dvec3 origin(0.3, -0.7, 1.1);
  for (const Mesh& mesh : {cubeMesh(3), capsuleMesh(12, 10, 4, 0.4, 2.0)}) {
    const MeshPair pair = pairOf(mesh, rotated(mesh, turn.axis, turn.degrees * kPi / 180.0, origin));
    Plan plan;
    ASSERT_TRUE(buildVertexAxisPlan(pair, &plan).ok());
    EXPECT_LE(test::planPathError(mesh, turn.axis, turn.degrees * kPi / 180.0, origin, plan, pair), 1e-4);
    EXPECT_EQ(plan.report.chosenTrial().counts.own, pair.vertexCount());
  }
}

INSTANTIATE_TEST_SUITE_P(Axes, VertexAxisRigid,
                         ::testing::Values(Turn{{0, 0, 1}, 90}, Turn{{1, 1, 0}, 90}, Turn{{1, 2, 3}, 30},
                                           Turn{{1, 2, 3}, 120}, Turn{{-2, 1, 0.5}, 175}, Turn{{0, 1, 0}, 170}));

// Rigid turns of 180° (and 179.9°) about oblique and coordinate axes through
// off-centre points: every vertex turns the same way, in the sense of the
// half-turn rule (test::halfTurnSense, computed from the rule's words), so
// the plan follows the turn at every t; 179.9° goes the short way.
class VertexAxisHalfTurn : public ::testing::TestWithParam<test::RigidTurn> {};

TEST_P(VertexAxisHalfTurn, FollowsTheTurnOneWay) {
  const test::RigidTurn turn = GetParam();
  const glm::dvec3 axis = glm::normalize(turn.axis);
  const double angle = turn.degrees * kPi / 180.0;
  for (const Mesh& mesh : {cubeMesh(3), capsuleMesh(12, 10, 4, 0.4, 2.0)}) {
    const MeshPair pair = pairOf(mesh, rotated(mesh, axis, angle, turn.origin));
    Plan plan;
    ASSERT_TRUE(buildVertexAxisPlan(pair, &plan).ok());
    const double sense = turn.degrees == 180.0 ? test::halfTurnSense(mesh, axis) : 1.0;
    EXPECT_LE(test::planPathError(mesh, sense * axis, angle, turn.origin, plan, pair), 1e-4) << "sense " << sense;
    const Boundary boundary = findBoundary(pair.vertexCount(), pair.triangles);
    const double v0 = cappedVolume(pair.from, pair.triangles, boundary);
    const double v_half = cappedVolume(evaluate(plan, 0.5f, Evaluation::Uniform), pair.triangles, boundary);
    EXPECT_LE(std::abs(v_half - v0) / std::abs(v0), 1e-5);
  }
}

INSTANTIATE_TEST_SUITE_P(Turns, VertexAxisHalfTurn, ::testing::ValuesIn(test::halfTurnCases()));

TEST(VertexAxis, ObliqueTurnDefeatsThePaperButNotTheAxes) {
  // A cube turned 90° about (1, 2, 3): no candidate plane is perpendicular
  // to that axis (the 12 include (1, 1, 0)/√2, which the paper's method then
  // follows exactly), so the paper's method loses volume; the axes do not.
  const Mesh cube = cubeMesh(3);
  const MeshPair pair = pairOf(cube, rotated(cube, {1, 2, 3}, kPi / 2));
  PlanOptions paper;
  Plan a, b;
  ASSERT_TRUE(buildPlan(pair, paper, &a).ok());
  PlanOptions axes;
  axes.centres = Centres::VertexAxis;
  ASSERT_TRUE(buildPlan(pair, axes, &b).ok());
  const Boundary none = findBoundary(pair.vertexCount(), pair.triangles);
  double worst_paper = 0.0, worst_axes = 0.0;
  for (float t : {0.25f, 0.5f, 0.75f}) {
    worst_paper = std::max(worst_paper, std::abs(cappedVolume(evaluate(a, t, Evaluation::Uniform), pair.triangles, none) - 8.0));
    worst_axes = std::max(worst_axes, std::abs(cappedVolume(evaluate(b, t, Evaluation::Uniform), pair.triangles, none) - 8.0));
  }
  EXPECT_GT(worst_paper, 0.08);  // more than 1 % of the volume
  EXPECT_LT(worst_axes, 8e-5);
}

TEST(VertexAxis, ScaledTurnedAndMovedInputGivesTheSameShapeTransformed) {
  const Mesh rod = capsuleMesh(12, 16, 4, 0.25, 3.0);
  const Mesh target = bent(twisted(rod, 0.8, 3.0), 1.2, 1.0, 3.0);
  const glm::dvec3 axis = glm::normalize(glm::dvec3(1, -2, 0.5));
  auto transform = [&](const Mesh& m) {
    Mesh out = rotated(m, axis, 0.7);
    for (glm::vec3& p : out.positions) p = p * 250.0f + glm::vec3(-400.0f, 90.0f, 1000.0f);
    return out;
  };
  const MeshPair a = pairOf(rod, target), b = pairOf(transform(rod), transform(target));
  Plan pa, pb;
  ASSERT_TRUE(buildVertexAxisPlan(a, &pa).ok());
  ASSERT_TRUE(buildVertexAxisPlan(b, &pb).ok());
  for (float t : {0.2f, 0.5f, 0.8f}) {
    Mesh shape;
    shape.positions = evaluate(pa, t, Evaluation::Uniform);
    const Mesh mapped = transform(shape);
    const std::vector<glm::vec3> y = evaluate(pb, t, Evaluation::Uniform);
    double worst = 0.0;
    for (size_t i = 0; i < y.size(); ++i)
      worst = std::max(worst, glm::length(glm::dvec3(mapped.positions[i]) - glm::dvec3(y[i])));
    EXPECT_LT(worst, 1e-5 * boundingDiagonal(b)) << "t = " << t;
  }
}

TEST(VertexAxis, EndpointsAreExactAndAStillMeshStaysStill) {
  const Mesh rod = capsuleMesh(8, 6, 3, 0.3, 1.5);
  const MeshPair moved = pairOf(rod, bent(rod, 1.0, 0.5, 1.5));
  Plan plan;
  ASSERT_TRUE(buildVertexAxisPlan(moved, &plan).ok());
  EXPECT_EQ(evaluate(plan, 0.0f, Evaluation::Uniform), moved.from);
  EXPECT_EQ(evaluate(plan, 1.0f, Evaluation::Uniform), moved.to);
  const MeshPair still = pairOf(rod, rod);
  ASSERT_TRUE(buildVertexAxisPlan(still, &plan).ok());
  EXPECT_EQ(plan.report.chosenTrial().counts.linear, still.vertexCount());
  EXPECT_EQ(evaluate(plan, 0.5f, Evaluation::Uniform), still.from);
}

}  // namespace
}  // namespace morph
