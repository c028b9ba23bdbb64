// Arcs through the ARAP midpoint (arap/midpoint.h).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>

#include "morph/evaluate.h"
#include "morph/morph.h"
#include "arap/midpoint.h"
#include "morph/shapes.h"
#include "stages/volume.h"
#include "support/rigid_turn.h"

namespace morph {
namespace {

using test::pairOf;
using test::expectVecNear;

// A known circle: the unit circle about (1, 2, 3) in a plane turned about x,
// P at angle 0, P' at 100°, M at 50° (the arc's midpoint) moved by 0.1 along
// the chord. The construction must give that circle and a residual of 0.1.
TEST(MidpointArc, RecoversTheCircleAndTheResidual) {
  const glm::dvec3 c(1, 2, 3), ex(1, 0, 0), ey(0, std::cos(0.4), std::sin(0.4));
  auto on = [&](double deg) { return c + std::cos(deg * kPi / 180) * ex + std::sin(deg * kPi / 180) * ey; };
  const glm::dvec3 p = on(0), q = on(100);
  const glm::dvec3 m = on(50) + 0.1 * glm::normalize(q - p);
  double residual = -1.0;
  bool clamped = true;
  const Arc arc = midpointArc(p, q, m, 1e-12, &residual, &clamped);
  ASSERT_TRUE(arc.isArc());
  EXPECT_FALSE(clamped);
  EXPECT_NEAR(residual, 0.1, 1e-12);
  EXPECT_NEAR(arc.theta, 100 * kPi / 180, 1e-12);
  expectVecNear(arc.centre, c, 1e-12);
  expectVecNear(arc.axis, glm::cross(ex, ey), 1e-12);
  EXPECT_EQ(arc.axial, 0.0);
  expectVecNear(arcPointUniform(arc, p, q, 0.5), on(50), 1e-12);
  expectVecNear(arcPointUniform(arc, p, q, 0.25), on(25), 1e-12);
  expectVecNear(arcPointUniform(arc, p, q, 1.0), q, 1e-12);
}

TEST(MidpointArc, DegenerateCasesAreLines) {
  double residual = 0.0;
  bool clamped = false;
  // P' = P: stationary; the residual is M's distance from P.
  Arc arc = midpointArc({1, 1, 1}, {1, 1, 1}, {1, 1, 4}, 1e-12, &residual, &clamped);
  EXPECT_EQ(arc.linear, LinearReason::Stationary);
  EXPECT_NEAR(residual, 3.0, 1e-15);
  // M on the chord's line: no circle; the residual is M's distance from the chord's midpoint.
  arc = midpointArc({0, 0, 0}, {2, 0, 0}, {1.5, 0, 0}, 1e-12, &residual, &clamped);
  EXPECT_EQ(arc.linear, LinearReason::ZeroAngle);
  EXPECT_NEAR(residual, 0.5, 1e-15);
}

// A midpoint farther from the chord than the half chord would need θ ≥ π:
// the sagitta is shortened to the largest turn the record holds.
TEST(MidpointArc, SagittaBeyondTheHalfTurnIsClamped) {
  double residual = 0.0;
  bool clamped = false;
  const Arc arc = midpointArc({-1, 0, 0}, {1, 0, 0}, {0, 3, 0}, 1e-12, &residual, &clamped);
  ASSERT_TRUE(arc.isArc());
  EXPECT_TRUE(clamped);
  EXPECT_EQ(arc.theta, kMidpointMaxAngle);
  const double sag = std::tan(0.25 * kMidpointMaxAngle);  // 1, the half chord (to rounding)
  EXPECT_NEAR(residual, 3.0 - sag, 1e-12);
  expectVecNear(arcPointUniform(arc, {-1, 0, 0}, {1, 0, 0}, 0.5), {0, sag, 0}, 1e-12);
}

// A sagitta just beyond the half chord is the rounding of a half turn: the
// arc is the half circle (θ = π) and not counted as clamped; one needing
// θ = π + 2e-4, beyond kMidpointClampSlack, is counted.
TEST(MidpointArc, HalfTurnRoundingIsNotClamped) {
  for (const double extra : {5e-5, 2e-4}) {
    const double sag = std::tan(0.25 * (kPi + extra));  // the arc through M turns by π + extra
    double residual = 0.0;
    bool clamped = false;
    const Arc arc = midpointArc({-1, 0, 0}, {1, 0, 0}, {0, sag, 0}, 1e-12, &residual, &clamped);
    ASSERT_TRUE(arc.isArc());
    EXPECT_EQ(arc.theta, kPi);
    EXPECT_EQ(clamped, extra > kMidpointClampSlack) << "extra " << extra;
    EXPECT_NEAR(residual, sag - 1.0, 1e-12);
    expectVecNear(arc.centre, {0, 0, 0}, 1e-12);
    expectVecNear(arcPointUniform(arc, {-1, 0, 0}, {1, 0, 0}, 0.5), {0, 1, 0}, 1e-12);
  }
}

using test::Turn;

class MidpointRigid : public ::testing::TestWithParam<Turn> {};

// A rigid turn through the centroid: ARAP's midpoint is the half turn, which
// lies on every vertex's circle of the turn, so the arcs are the turn's own
// circles and the uniform evaluation follows it at every t (float records:
// ≤ 1e-4 of the diagonal, the project's target for rigid turns).
TEST_P(MidpointRigid, FollowsTheTurn) {
  const Turn turn = GetParam();
  const double angle = turn.degrees * kPi / 180.0;
  for (const Mesh& mesh : {cubeMesh(3), capsuleMesh(12, 10, 4, 0.4, 2.0)}) {
    const glm::dvec3 c = test::surfaceCentroid(mesh);
    const MeshPair pair = pairOf(mesh, rotated(mesh, turn.axis, angle, c));
    Plan plan;
    ASSERT_TRUE(buildMidpointPlan(pair, &plan).ok());
    const double diagonal = boundingDiagonal(pair);
    EXPECT_TRUE(plan.report.midpoint.used);
    EXPECT_LE(plan.report.midpoint.residual_max, 1e-5 * diagonal);
    EXPECT_EQ(plan.report.midpoint.clamped, 0u);
    EXPECT_LE(test::planPathError(mesh, turn.axis, angle, c, plan, pair), 1e-4);
  }
}

INSTANTIATE_TEST_SUITE_P(Axes, MidpointRigid,
                         ::testing::Values(Turn{{0, 0, 1}, 30}, Turn{{1, 2, 3}, 30}, Turn{{1, 2, 3}, 120},
                                           Turn{{-2, 1, 0.5}, 175}, Turn{{0, 1, 0}, 175}));

// Rigid turns of 180° (and 179.9°) about any axis through any point: ARAP's
// midpoint is the mesh turned by 90° in the sense of arap/arap.h's half-turn
// rule (halfTurnSense), so every arc is its vertex's half circle of the turn,
// in that one sense, and the uniform evaluation follows the turn at every t
// (float records: ≤ 1e-4 of the diagonal) with the volume of the mesh. At
// 180° each sagitta equals its half chord (θ = π, not clamped).
using test::RigidTurn;

class MidpointHalfTurn : public ::testing::TestWithParam<RigidTurn> {};

TEST_P(MidpointHalfTurn, FollowsTheTurnOneWay) {
  const RigidTurn turn = GetParam();
  const glm::dvec3 axis = glm::normalize(turn.axis);
  const double angle = turn.degrees * kPi / 180.0;
  for (const Mesh& mesh : {cubeMesh(3), capsuleMesh(12, 10, 4, 0.4, 2.0)}) {
    const MeshPair pair = pairOf(mesh, rotated(mesh, axis, angle, turn.origin));
    Plan plan;
    ASSERT_TRUE(buildMidpointPlan(pair, &plan).ok());
    const double diagonal = boundingDiagonal(pair);
    EXPECT_LE(plan.report.midpoint.residual_max, 1e-5 * diagonal);
    EXPECT_EQ(plan.report.midpoint.clamped, 0u);
    const double sense = turn.degrees == 180.0 ? test::halfTurnSense(mesh, axis) : 1.0;
    const Boundary boundary = findBoundary(pair.vertexCount(), pair.triangles);
    const double v0 = cappedVolume(pair.from, pair.triangles, boundary);
    for (float t : {0.25f, 0.5f, 0.75f}) {
      const std::vector<glm::vec3> got = evaluate(plan, t, Evaluation::Uniform);
      const Mesh want = rotated(mesh, axis, sense * double(t) * angle, turn.origin);
      double worst = 0.0;
      for (size_t i = 0; i < got.size(); ++i)
        worst = std::max(worst, glm::length(glm::dvec3(got[i]) - glm::dvec3(want.positions[i])));
      EXPECT_LE(worst / diagonal, 1e-4) << "t = " << t << ", sense " << sense;
      EXPECT_LE(std::abs(cappedVolume(got, pair.triangles, boundary) - v0) / std::abs(v0), 1e-6) << "t = " << t;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Turns, MidpointHalfTurn, ::testing::ValuesIn(test::halfTurnCases()));

double maxVolumeDeviation(const MeshPair& pair, const Plan& plan, Evaluation method) {
  const Boundary boundary = findBoundary(pair.vertexCount(), pair.triangles);
  const double v0 = cappedVolume(pair.from, pair.triangles, boundary), v1 = cappedVolume(pair.to, pair.triangles, boundary);
  double worst = 0.0;
  for (int k = 1; k < 20; ++k) {
    const float t = float(k) / 20.0f;
    worst = std::max(worst, std::abs(cappedVolume(evaluate(plan, t, method), pair.triangles, boundary) -
                                     ((1 - double(t)) * v0 + double(t) * v1)));
  }
  return worst / (0.5 * (std::abs(v0) + std::abs(v1)));
}

// The bent rod: the arcs through ARAP's midpoint keep the volume better than
// straight lines, and the plan passes the midpoint at t = 0.5 to within the
// reported residual (plus float rounding of the records).
TEST(MidpointPlan, BentRodBeatsLinearAndMeetsTheMidpoint) {
  const Mesh rod = capsuleMesh(12, 24, 4, 0.3, 3.0);
  const MeshPair pair = pairOf(rod, bent(rod, kPi / 2, 0.5, 3.0));
  ArapInterpolation arap;
  ASSERT_TRUE(ArapInterpolation::create(pair, &arap).ok());
  Plan plan;
  ASSERT_TRUE(buildMidpointPlan(pair, arap, &plan).ok());
  const double linear = maxVolumeDeviation(pair, plan, Evaluation::Linear);
  const double arcs = maxVolumeDeviation(pair, plan, Evaluation::Uniform);
  EXPECT_GT(linear, 0.05);
  EXPECT_LT(arcs, 0.5 * linear);

  std::vector<glm::dvec3> m(pair.vertexCount());
  arap.shape(0.5, m.data());
  fitMidpointTranslation(pair, arap, &m);
  const std::vector<glm::vec3> half = evaluate(plan, 0.5f, Evaluation::Uniform);
  const double diagonal = boundingDiagonal(pair);
  double worst_excess = 0.0, sum = 0.0;
  for (size_t i = 0; i < m.size(); ++i) {
    const double d = glm::length(glm::dvec3(half[i]) - m[i]);
    worst_excess = std::max(worst_excess, d - plan.report.midpoint.residual_max);
    sum += d;
  }
  EXPECT_LE(worst_excess, 1e-5 * diagonal);
  EXPECT_GT(plan.report.midpoint.residual_max, 0.0);  // a bend is not a turn per vertex
  EXPECT_LE(plan.report.midpoint.residual_mean, plan.report.midpoint.residual_max);
  EXPECT_NEAR(sum / double(m.size()), plan.report.midpoint.residual_mean, 1e-5 * diagonal);
}

// The translation fit on a rigid turn's exact half turn moved by a known
// offset: every chord is perpendicular to the axis, so the fit takes the
// offset back across the axis and keeps its part along the axis.
TEST(MidpointPlan, TranslationFitUndoesAnOffsetAcrossTheAxis) {
  const Mesh mesh = capsuleMesh(12, 10, 4, 0.4, 2.0);
  const glm::dvec3 axis = glm::normalize(glm::dvec3(1, 2, 3)), c = test::surfaceCentroid(mesh);
  const double angle = 2.0;
  const MeshPair pair = pairOf(mesh, rotated(mesh, axis, angle, c));
  ArapInterpolation arap;
  ASSERT_TRUE(ArapInterpolation::create(pair, &arap).ok());
  const Mesh exact = rotated(mesh, axis, 0.5 * angle, c);
  const glm::dvec3 offset(0.3, -0.2, 0.1);
  std::vector<glm::dvec3> half(pair.vertexCount());
  for (size_t i = 0; i < half.size(); ++i) half[i] = glm::dvec3(exact.positions[i]) + offset;
  fitMidpointTranslation(pair, arap, &half);
  const glm::dvec3 kept = glm::dot(offset, axis) * axis;
  double worst = 0.0;
  for (size_t i = 0; i < half.size(); ++i)
    worst = std::max(worst, glm::length(half[i] - (glm::dvec3(exact.positions[i]) + kept)));
  EXPECT_LE(worst, 1e-5);
}

// On the bent rod the fit lowers the summed squared residual below ARAP's own
// placement (which it minimises over).
TEST(MidpointPlan, TranslationFitLowersTheResidual) {
  const Mesh rod = capsuleMesh(12, 24, 4, 0.3, 3.0);
  const MeshPair pair = pairOf(rod, bent(rod, kPi / 2, 0.5, 3.0));
  ArapInterpolation arap;
  ASSERT_TRUE(ArapInterpolation::create(pair, &arap).ok());
  std::vector<glm::dvec3> raw(pair.vertexCount());
  arap.shape(0.5, raw.data());
  std::vector<glm::dvec3> fitted = raw;
  fitMidpointTranslation(pair, arap, &fitted);
  auto squares = [&](const std::vector<glm::dvec3>& m) {
    double sum = 0.0;
    for (size_t i = 0; i < m.size(); ++i) {
      double r = 0.0;
      midpointArc(glm::dvec3(pair.from[i]), glm::dvec3(pair.to[i]), m[i], 1e-12, &r, nullptr);
      sum += r * r;
    }
    return sum;
  };
  EXPECT_LT(squares(fitted), 0.5 * squares(raw));
}

// Moving, turning and scaling the pair moves, turns and scales the frames.
TEST(MidpointPlan, EquivariantUnderSimilarity) {
  const Mesh rod = capsuleMesh(10, 12, 3, 0.3, 3.0);
  const Mesh bend = bent(rod, kPi / 2, 0.5, 3.0);
  const glm::dvec3 axis = glm::normalize(glm::dvec3(0.3, 1, -0.4)), shift(7.0, -3.0, 11.0);
  const double scale = 3.7;
  auto moved = [&](const Mesh& m) { return rotated(m, axis, 1.1); };
  auto similar = [&](const glm::dvec3& p) {
    const double c = std::cos(1.1), s = std::sin(1.1);
    return shift + scale * (c * p + s * glm::cross(axis, p) + (1 - c) * glm::dot(axis, p) * axis);
  };
  Mesh a = moved(rod), b = moved(bend);
  for (Mesh* m : {&a, &b})
    for (glm::vec3& p : m->positions) p = glm::vec3(shift + scale * glm::dvec3(p));
  const MeshPair pair = pairOf(rod, bend), pair2 = pairOf(a, b);
  Plan plan, plan2;
  ASSERT_TRUE(buildMidpointPlan(pair, &plan).ok());
  ASSERT_TRUE(buildMidpointPlan(pair2, &plan2).ok());
  for (float t : {0.3f, 0.5f}) {
    const std::vector<glm::vec3> x = evaluate(plan, t, Evaluation::Uniform), y = evaluate(plan2, t, Evaluation::Uniform);
    double worst = 0.0;
    for (size_t i = 0; i < x.size(); ++i) worst = std::max(worst, glm::length(glm::dvec3(y[i]) - similar(glm::dvec3(x[i]))));
    EXPECT_LE(worst / boundingDiagonal(pair2), 1e-5) << "t = " << t;
  }
}

TEST(MidpointPlan, BuildPlanDispatchesAndEndpointsAreExact) {
  const Mesh rod = capsuleMesh(8, 10, 3, 0.3, 3.0);
  const MeshPair pair = pairOf(rod, twisted(rod, kPi / 2, 3.0));
  PlanOptions options;
  options.centres = Centres::ArapMidpoint;
  Plan a, b;
  ASSERT_TRUE(buildPlan(pair, options, &a).ok());
  ASSERT_TRUE(buildMidpointPlan(pair, &b).ok());
  ASSERT_EQ(a.records.size(), b.records.size());
  EXPECT_EQ(0, std::memcmp(a.records.data(), b.records.data(), a.records.size() * sizeof(a.records[0])));
  EXPECT_EQ(a.axes, b.axes);
  EXPECT_EQ(a.report.chosenTrial().plane.name, "ARAP midpoint arcs");
  EXPECT_EQ(a.report.chosenTrial().counts.own + a.report.chosenTrial().counts.linear, pair.vertexCount());
  const std::vector<glm::vec3> start = evaluate(a, 0.0f, Evaluation::Uniform), end = evaluate(a, 1.0f, Evaluation::Uniform);
  EXPECT_EQ(0, std::memcmp(start.data(), pair.from.data(), start.size() * sizeof(glm::vec3)));
  EXPECT_EQ(0, std::memcmp(end.data(), pair.to.data(), end.size() * sizeof(glm::vec3)));
}

}  // namespace
}  // namespace morph
