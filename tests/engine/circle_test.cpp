// Contract tests for stages/circle.h: ownCircle (eq. 7–13), planeCircle (end of
// 3.3) and arcPointUniform. Every expected centre, angle and axis is derived by
// hand in the comments.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "stages/circle.h"
#include "support/common.h"

namespace morph {
namespace {

using test::expectVecNear;
constexpr double kTiny = 1e-12;
const double kR2 = std::sqrt(2.0);

using V = glm::dvec3;

// Rodrigues: v turned by angle a about the unit axis k.
V turn(const V& v, const V& k, double a) {
  return v * std::cos(a) + glm::cross(k, v) * std::sin(a) + k * glm::dot(k, v) * (1 - std::cos(a));
}

// The arc's own description (circle.h): end = C + R(w, θ)(P − C) + h·w.
V arcEnd(const Arc& arc, const V& p) {
  return arc.centre + turn(p - arc.centre, arc.axis, arc.theta) + arc.axial * arc.axis;
}

// atan2 form: accurate near 0 and π, unlike acos of the dot product.
double angleBetween(const V& a, const V& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// --- ownCircle: the paper's Fig. 2 ------------------------------------------

// (a) P = (1,−1,0), n1 = (1,−1,0)/√2, P' = (1,1,0), n2 = (1,1,0)/√2.
// The chord PP' = (0,2,0); n1 × PP' ∥ z and n2 has no z: n2' = n2. Both lines
// pass through the origin: I = (0,0,0). θ = arccos(n1·n2) = arccos(0) = π/2.
// IP = (1,−1,0) has n1's sense, IP' = (1,1,0) has n2's: C on I's side.
// M = (1,0,0), |MP| = 1, r = 1/sin(π/4) = √2, |CM| = 1/tan(π/4) = 1 towards I
// (−x): C = (0,0,0). P at −45° turns to P' at +45° about +z: axis = +z.
TEST(Circle, Fig2aNormalsOutward) {
  const V p(1, -1, 0), q(1, 1, 0);
  const Arc arc = ownCircle(p, q, V(1, -1, 0) / kR2, V(1, 1, 0) / kR2, kTiny);
  ASSERT_TRUE(arc.isArc());
  EXPECT_EQ(arc.linear, LinearReason::None);
  EXPECT_NEAR(arc.theta, kPi / 2, 1e-12);
  expectVecNear(arc.centre, V(0, 0, 0), 1e-12);
  expectVecNear(arc.axis, V(0, 0, 1), 1e-12);
  EXPECT_NEAR(arc.axial, 0.0, 1e-12);
  EXPECT_NEAR(arc.radius(p), kR2, 1e-12);
  expectVecNear(arcEnd(arc, p), q, 1e-12);
}

// (b) Normals inward: n1 = (−1,1,0)/√2, n2 = (−1,−1,0)/√2. The lines are the
// same: I = (0,0,0), θ = arccos(n1·n2) = arccos(0) = π/2. But IP = (1,−1,0)
// is against n1: C is the other candidate, M + 1·(+x) = (2,0,0), r = √2.
// About (2,0,0): P − C = (−1,−1,0) at 225°, P' − C = (−1,1,0) at 135°: a turn
// by −90° about z, i.e. +90° about −z: axis = −z.
TEST(Circle, Fig2bNormalsInward) {
  const V p(1, -1, 0), q(1, 1, 0);
  const Arc arc = ownCircle(p, q, V(-1, 1, 0) / kR2, V(-1, -1, 0) / kR2, kTiny);
  ASSERT_TRUE(arc.isArc());
  EXPECT_NEAR(arc.theta, kPi / 2, 1e-12);
  expectVecNear(arc.centre, V(2, 0, 0), 1e-12);
  expectVecNear(arc.axis, V(0, 0, -1), 1e-12);
  EXPECT_NEAR(arc.radius(p), kR2, 1e-12);
  expectVecNear(arcEnd(arc, p), q, 1e-12);
}

// Mixed: n1 = (1,−1,0)/√2 outward, n2 = (−1,−1,0)/√2 inward. I = (0,0,0)
// (n2's line through (1,1,0) along (1,1,0) still passes the origin),
// θ = arccos((−1 + 1)/2) = π/2. IP agrees with n1 but IP' = (1,1,0) opposes
// n2: not both → the other side, C = (2,0,0), axis −z as in (b).
TEST(Circle, Fig2MixedSensesTakeTheOtherSide) {
  const V p(1, -1, 0), q(1, 1, 0);
  const Arc arc = ownCircle(p, q, V(1, -1, 0) / kR2, V(-1, -1, 0) / kR2, kTiny);
  ASSERT_TRUE(arc.isArc());
  EXPECT_NEAR(arc.theta, kPi / 2, 1e-12);
  expectVecNear(arc.centre, V(2, 0, 0), 1e-12);
  expectVecNear(arc.axis, V(0, 0, -1), 1e-12);
  // And the other mix: n1 inward, n2 outward.
  const Arc other = ownCircle(p, q, V(-1, 1, 0) / kR2, V(1, 1, 0) / kR2, kTiny);
  ASSERT_TRUE(other.isArc());
  expectVecNear(other.centre, V(2, 0, 0), 1e-12);
}

// I not the centre: P = (1,−1,0), n1 = (1,−1,0)/√2, P' = (1,1,0),
// n2 = (1,2,0)/√5. Lines (1+a, −1−a) and (1+s, 1+2s) meet where a = s and
// 1 + 2s = −1 − s → s = −2/3: I = (1/3, −1/3, 0). IP = (2/3)(1,−1) has n1's
// sense, IP' = (2/3)(1,2) has n2's: I's side (−x from M = (1,0,0)).
// θ = arccos(n1·n2) = arccos(−1/√10) ≈ 108.43°; |CM| = 1/tan(θ/2) → C =
// (1 − 1/tan(θ/2), 0, 0), r = 1/sin(θ/2); C left of the upward chord → +z.
TEST(Circle, CentreFromEq12And13) {
  const V p(1, -1, 0), q(1, 1, 0);
  const Arc arc = ownCircle(p, q, V(1, -1, 0) / kR2, V(1, 2, 0) / std::sqrt(5.0), kTiny);
  ASSERT_TRUE(arc.isArc());
  const double theta = std::acos(-1.0 / std::sqrt(10.0));
  EXPECT_NEAR(arc.theta, theta, 1e-12);
  expectVecNear(arc.centre, V(1 - 1 / std::tan(theta / 2), 0, 0), 1e-12);
  EXPECT_NEAR(arc.radius(p), 1 / std::sin(theta / 2), 1e-12);
  expectVecNear(arc.axis, V(0, 0, 1), 1e-12);
  expectVecNear(arcEnd(arc, p), q, 1e-12);
  // The centre is equidistant from P and P' and sees the chord under θ.
  EXPECT_NEAR(glm::length(p - arc.centre), glm::length(q - arc.centre), 1e-12);
  EXPECT_NEAR(angleBetween(p - arc.centre, q - arc.centre), theta, 1e-12);
}

// A circle in an oblique plane: centre C0, radius ρ, orthonormal e1, e2;
// P = C0 + ρ e1, P' = C0 + ρ(cos φ e1 + sin φ e2), radial normals n1 = e1,
// n2 = cos φ e1 + sin φ e2. Both lines pass C0 = I, θ = φ, senses agree →
// C = C0, axis = e1 × e2. With both normals reversed (inward) θ is the same
// but C = 2M − C0 (the other candidate, reflected through M), axis −e1×e2.
TEST(Circle, ObliquePlaneBothSides) {
  const V c0(0.3, -1.2, 2.5);
  const V e1 = glm::normalize(V(1, 2, 2));
  const V e2 = glm::normalize(glm::cross(V(0, 0, 1), e1));
  const V w = glm::cross(e1, e2);
  const double rho = 1.7;
  for (double phi : {0.2, 1.0, 2.0, 3.0}) {
    const V p = c0 + rho * e1;
    const V n2 = std::cos(phi) * e1 + std::sin(phi) * e2;
    const V q = c0 + rho * n2;
    const Arc out = ownCircle(p, q, e1, n2, kTiny);
    ASSERT_TRUE(out.isArc()) << phi;
    EXPECT_NEAR(out.theta, phi, 1e-9) << phi;
    expectVecNear(out.centre, c0, 1e-9, "outward");
    expectVecNear(out.axis, w, 1e-9, "outward");
    EXPECT_NEAR(out.radius(p), rho, 1e-9);
    expectVecNear(arcEnd(out, p), q, 1e-9, "outward end");

    const Arc in = ownCircle(p, q, -e1, -n2, kTiny);
    ASSERT_TRUE(in.isArc()) << phi;
    EXPECT_NEAR(in.theta, phi, 1e-9) << phi;
    const V m = (p + q) / 2.0;
    expectVecNear(in.centre, 2.0 * m - c0, 1e-9, "inward");
    expectVecNear(in.axis, -w, 1e-9, "inward");
    expectVecNear(arcEnd(in, p), q, 1e-9, "inward end");
  }
}

// n2 with a component along n1 × PP' is projected: in (a), n1 × PP' ∥ z, so
// n2 = normalise((1,1,0)/√2 + (0,0,0.6)) projects back onto (1,1,0)/√2's
// direction: the same arc as (a).
TEST(Circle, OutOfPlaneNormalIsProjected) {
  const V p(1, -1, 0), q(1, 1, 0);
  const V n2 = glm::normalize(V(1, 1, 0) / kR2 + V(0, 0, 0.6));
  const Arc arc = ownCircle(p, q, V(1, -1, 0) / kR2, n2, kTiny);
  ASSERT_TRUE(arc.isArc());
  EXPECT_NEAR(arc.theta, kPi / 2, 1e-12);
  expectVecNear(arc.centre, V(0, 0, 0), 1e-12);
  expectVecNear(arc.axis, V(0, 0, 1), 1e-12);
}

// The same where θ ≠ π/2, so that the projected n2' must be renormalised
// before θ = arccos(n1·n2'): unit circle about the origin, P = (1,0,0),
// P' = (cos 60°, sin 60°, 0), n1 = P, n2 = normalise(P' + (0,0,1)). n2' ∥ P'
// → θ = 60°, C = (0,0,0), r = 1. (Without renormalising, n1·n2' = 0.5/√2
// would give 69.3° and a circle that misses P'.)
TEST(Circle, ProjectedNormalIsRenormalised) {
  const V p(1, 0, 0), q(0.5, std::sqrt(3.0) / 2, 0);
  const Arc arc = ownCircle(p, q, p, glm::normalize(q + V(0, 0, 1)), kTiny);
  ASSERT_TRUE(arc.isArc());
  EXPECT_NEAR(arc.theta, kPi / 3, 1e-12);
  expectVecNear(arc.centre, V(0, 0, 0), 1e-12);
  EXPECT_NEAR(arc.radius(p), 1.0, 1e-12);
}

// θ near π: unit circle about the origin, P = (1,0,0), P' at 179°, radial
// normals. C = (0,0,0) exactly (finite), and |CM| = cos(89.5°) ≈ 0.0087:
// the centre is close to the chord's midpoint M.
TEST(Circle, NearHalfTurnHasFiniteCentreNearM) {
  const double a = 179.0 * kPi / 180.0;
  const V p(1, 0, 0), q(std::cos(a), std::sin(a), 0);
  const Arc arc = ownCircle(p, q, p, q, kTiny);
  ASSERT_TRUE(arc.isArc());
  EXPECT_NEAR(arc.theta, a, 1e-9);
  EXPECT_TRUE(std::isfinite(arc.centre.x) && std::isfinite(arc.centre.y) &&
              std::isfinite(arc.centre.z));
  expectVecNear(arc.centre, V(0, 0, 0), 1e-9);
  const V m = (p + q) / 2.0;
  EXPECT_NEAR(glm::length(arc.centre - m), std::cos(a / 2), 1e-9);
  EXPECT_LT(glm::length(arc.centre - m), 0.01);
  expectVecNear(arcEnd(arc, p), q, 1e-9);
}

// --- ownCircle: the linear cases ---------------------------------------------

TEST(Circle, ParallelNormalsAreLinear) {
  // n1 = n2 = +x, chord along y: n2' = n2, n1 × n2' = 0 → the lines never meet.
  const V p(0, 0, 0), q(0, 1, 0);
  EXPECT_EQ(ownCircle(p, q, V(1, 0, 0), V(1, 0, 0), kTiny).linear,
            LinearReason::ParallelNormals);
  // Antiparallel likewise.
  EXPECT_EQ(ownCircle(p, q, V(1, 0, 0), V(-1, 0, 0), kTiny).linear,
            LinearReason::ParallelNormals);
  // Parallel after projection: n2 = normalise(x + z) projects (n1 × PP' ∥ z)
  // onto x.
  EXPECT_EQ(ownCircle(p, q, V(1, 0, 0), glm::normalize(V(1, 0, 1)), kTiny).linear,
            LinearReason::ParallelNormals);
}

TEST(Circle, NormalAlongChordIsLinear) {
  const V p(0, 0, 0), q(0, 1, 0);
  EXPECT_EQ(ownCircle(p, q, V(0, 1, 0), V(1, 0, 0), kTiny).linear,
            LinearReason::NormalAlongChord);
  EXPECT_EQ(ownCircle(p, q, V(0, -1, 0), V(1, 0, 0), kTiny).linear,
            LinearReason::NormalAlongChord);
}

TEST(Circle, StationaryIsLinear) {
  const V p(1, -1, 0);
  EXPECT_EQ(ownCircle(p, p, V(1, -1, 0) / kR2, V(1, 1, 0) / kR2, kTiny).linear,
            LinearReason::Stationary);
  // Closer than `tiny`: still stationary.
  EXPECT_EQ(ownCircle(p, p + V(0, 1e-13, 0), V(1, -1, 0) / kR2, V(1, 1, 0) / kR2, kTiny).linear,
            LinearReason::Stationary);
}

TEST(Circle, MissingNormalIsLinear) {
  const V p(1, -1, 0), q(1, 1, 0);
  EXPECT_EQ(ownCircle(p, q, V(0.0), V(1, 1, 0) / kR2, kTiny).linear, LinearReason::NoNormal);
  EXPECT_EQ(ownCircle(p, q, V(1, -1, 0) / kR2, V(0.0), kTiny).linear, LinearReason::NoNormal);
  EXPECT_EQ(ownCircle(p, q, V(0.0), V(0.0), kTiny).linear, LinearReason::NoNormal);
}

TEST(Circle, NormalEntirelyOutOfPlaneIsLinear) {
  // n2 = z = the direction of n1 × PP' in (a): n2' = 0 → linear (the
  // contract does not say which reason; only that there is no circle).
  const V p(1, -1, 0), q(1, 1, 0);
  EXPECT_FALSE(ownCircle(p, q, V(1, -1, 0) / kR2, V(0, 0, 1), kTiny).isArc());
}

TEST(Circle, TargetNormalAlongChordIsLinear) {
  // n2 ∥ PP': the line (P', n2') is the chord's line, so I = P and
  // p = PP' × (PI × PP') = 0 — eq. 9 gives no direction. The contract only
  // names n1 ∥ PP'; all it can promise here is "no circle".
  const V p(0, 0, 0), q(0, 1, 0);
  EXPECT_FALSE(ownCircle(p, q, V(1, 0, 0), V(0, 1, 0), kTiny).isArc());
}

TEST(Circle, ScaleInvariance) {
  // Case (a) scaled by s: θ the same, centre (0,0,0), radius √2·s — also for
  // chords far below 1 but above `tiny`.
  for (double s : {1e-6, 1e-3, 1e3}) {
    const V p = s * V(1, -1, 0), q = s * V(1, 1, 0);
    const Arc arc = ownCircle(p, q, V(1, -1, 0) / kR2, V(1, 1, 0) / kR2, kTiny);
    ASSERT_TRUE(arc.isArc()) << s;
    EXPECT_NEAR(arc.theta, kPi / 2, 1e-9) << s;
    expectVecNear(arc.centre, V(0, 0, 0), 1e-9 * s);
    EXPECT_NEAR(arc.radius(p), kR2 * s, 1e-9 * s);
  }
}

// --- arcPointUniform ------------------------------------------------------------

TEST(Circle, ArcPointUniformOnFig2a) {
  // Case (a): C = 0, axis +z, θ = π/2, P at −45°. At t the point is at angle
  // −45° + t·90° on the circle of radius √2: t = 0.5 → (√2, 0, 0), the
  // middle of the arc; t = 0.25 → √2(cos 22.5°, −sin 22.5°, 0).
  const V p(1, -1, 0), q(1, 1, 0);
  const Arc arc = ownCircle(p, q, V(1, -1, 0) / kR2, V(1, 1, 0) / kR2, kTiny);
  ASSERT_TRUE(arc.isArc());
  expectVecNear(arcPointUniform(arc, p, q, 0.0), p, 1e-12, "t=0");
  expectVecNear(arcPointUniform(arc, p, q, 1.0), q, 1e-12, "t=1");
  expectVecNear(arcPointUniform(arc, p, q, 0.5), V(kR2, 0, 0), 1e-12, "t=0.5");
  const double a = kPi / 8;
  expectVecNear(arcPointUniform(arc, p, q, 0.25), kR2 * V(std::cos(a), -std::sin(a), 0), 1e-12,
                "t=0.25");
  // Constant angular speed: equal angles for equal steps of t, radius constant.
  for (int k = 0; k <= 10; ++k) {
    const V x = arcPointUniform(arc, p, q, k / 10.0);
    EXPECT_NEAR(glm::length(x), kR2, 1e-12);
    EXPECT_NEAR(angleBetween(p, x), (kPi / 2) * k / 10.0, 1e-9);
  }
}

TEST(Circle, ArcPointUniformOnFig2b) {
  // Case (b): C = (2,0,0), P − C at 225° turning by −90°: the middle is at
  // 180°, C + √2(−1,0,0) = (2 − √2, 0, 0).
  const V p(1, -1, 0), q(1, 1, 0);
  const Arc arc = ownCircle(p, q, V(-1, 1, 0) / kR2, V(-1, -1, 0) / kR2, kTiny);
  ASSERT_TRUE(arc.isArc());
  expectVecNear(arcPointUniform(arc, p, q, 0.0), p, 1e-12);
  expectVecNear(arcPointUniform(arc, p, q, 0.5), V(2 - kR2, 0, 0), 1e-12);
  expectVecNear(arcPointUniform(arc, p, q, 1.0), q, 1e-12);
}

TEST(Circle, ArcPointUniformLinearArcsInterpolate) {
  // A vertex without a circle moves on the straight line P + t(P' − P).
  const V p(0, 0, 0), q(0, 1, 0);
  const Arc arc = ownCircle(p, q, V(1, 0, 0), V(1, 0, 0), kTiny);
  ASSERT_FALSE(arc.isArc());
  for (double t : {0.0, 0.3, 0.5, 1.0}) expectVecNear(arcPointUniform(arc, p, q, t), t * q, 1e-12);
}

// --- planeCircle ---------------------------------------------------------------

// XOY (u = z): P = (1,0,0), P' = (0,1,3) → P'' = P' − ((P'−P)·u)u = (0,1,0),
// axial motion 3 along z. With θ = π/2 the chord P→P'' = (−1,1,0), |chord|/2 =
// √2/2, M = (½,½,0), |CM| = (√2/2)/tan(π/4) = √2/2 along ±(1,1,0)/√2: the
// candidates are (0,0,0) and (1,1,0).
//   C = (0,0,0): P at 0° → P'' at 90°: counter-clockwise about +z → axis = +z,
//     axial = (P'−P)·axis = +3;
//   C = (1,1,0): P − C = (0,−1,0) at −90° → P'' − C = (−1,0,0) at 180°: a turn
//     by −90° about z → axis = −z, axial = −3.
const V kP(1, 0, 0), kQ(0, 1, 3), kU(0, 0, 1);

void expectXoyCandidate(const Arc& arc, bool origin) {
  ASSERT_TRUE(arc.isArc());
  EXPECT_NEAR(arc.theta, kPi / 2, 1e-12);
  expectVecNear(arc.centre, origin ? V(0, 0, 0) : V(1, 1, 0), 1e-12, "centre");
  expectVecNear(arc.axis, origin ? kU : -kU, 1e-12, "axis");
  EXPECT_NEAR(arc.axial, origin ? 3.0 : -3.0, 1e-12);
  EXPECT_NEAR(arc.radius(kP), 1.0, 1e-12);
  expectVecNear(arcEnd(arc, kP), kQ, 1e-12, "end");
  expectVecNear(arcPointUniform(arc, kP, kQ, 1.0), kQ, 1e-12, "t=1");
  // Halfway: half the turn in the plane and half the axial motion.
  const V mid = arcPointUniform(arc, kP, kQ, 0.5);
  EXPECT_NEAR(mid.z, 1.5, 1e-12);
  const V c = arc.centre;
  EXPECT_NEAR(glm::length(V(mid.x, mid.y, 0) - c), 1.0, 1e-12);
}

TEST(Circle, PlaneCircleNearestToOwnCentre) {
  const V near_origin(0.1, -0.2, 5.0);  // |·−(0,0,0)| < |·−(1,1,0)|
  expectXoyCandidate(planeCircle(kP, kQ, kU, kPi / 2, &near_origin, -1.0, kTiny), true);
  const V near_other(1.2, 0.9, -4.0);
  expectXoyCandidate(planeCircle(kP, kQ, kU, kPi / 2, &near_other, +1.0, kTiny), false);
}

TEST(Circle, PlaneCircleSenseFallback) {
  // No own centre: +1 → the candidate turning counter-clockwise about u
  // (axis = u), −1 → clockwise (axis = −u).
  expectXoyCandidate(planeCircle(kP, kQ, kU, kPi / 2, nullptr, +1.0, kTiny), true);
  expectXoyCandidate(planeCircle(kP, kQ, kU, kPi / 2, nullptr, -1.0, kTiny), false);
  // With u = −z the senses swap: +1 is counter-clockwise about −z → (1,1,0).
  const Arc flip = planeCircle(kP, kQ, -kU, kPi / 2, nullptr, +1.0, kTiny);
  ASSERT_TRUE(flip.isArc());
  expectVecNear(flip.centre, V(1, 1, 0), 1e-12);
  expectVecNear(flip.axis, -kU, 1e-12);
}

TEST(Circle, PlaneCircleZeroAngleAndOnAxis) {
  EXPECT_EQ(planeCircle(kP, kQ, kU, 0.0, nullptr, 1.0, kTiny).linear, LinearReason::ZeroAngle);
  EXPECT_EQ(planeCircle(kP, kQ, kU, -0.5, nullptr, 1.0, kTiny).linear, LinearReason::ZeroAngle);
  // P' straight above P: P'' = P → only the axial part moves.
  const V q = kP + V(0, 0, 2);
  const Arc arc = planeCircle(kP, q, kU, kPi / 2, nullptr, 1.0, kTiny);
  EXPECT_EQ(arc.linear, LinearReason::OnAxis);
  expectVecNear(arcPointUniform(arc, kP, q, 0.5), kP + V(0, 0, 1), 1e-12);
  expectVecNear(arcPointUniform(arc, kP, q, 1.0), q, 1e-12);
}

TEST(Circle, PlaneCircleObliqueGeometry) {
  // Any plane, any stolen θ: C lies in the plane through P with normal u,
  // |CP| = |CP''| and angle PCP'' = θ; the axis is ±u and the axial part is
  // (P' − P)·axis; the nearer candidate to own_centre wins (the other one is
  // its mirror 2M − C through the chord's midpoint M).
  const V u = glm::normalize(V(1, 1, 0));
  const V p(0.5, -0.25, 1.0), q(-0.7, 1.9, 0.4);
  const V pp = q - glm::dot(q - p, u) * u;
  const V m = (p + pp) / 2.0;
  const V own(2.0, -1.0, 0.0);
  for (double theta : {0.3, 1.2, 2.5, 3.0}) {
    const Arc arc = planeCircle(p, q, u, theta, &own, 1.0, kTiny);
    ASSERT_TRUE(arc.isArc()) << theta;
    EXPECT_NEAR(arc.theta, theta, 1e-12);
    EXPECT_NEAR(glm::dot(arc.centre - p, u), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(arc.centre - p), glm::length(arc.centre - pp), 1e-12);
    EXPECT_NEAR(angleBetween(p - arc.centre, pp - arc.centre), theta, 1e-9);
    EXPECT_NEAR(std::abs(glm::dot(arc.axis, u)), 1.0, 1e-12);
    EXPECT_NEAR(arc.axial, glm::dot(q - p, arc.axis), 1e-12);
    const V other = 2.0 * m - arc.centre;
    EXPECT_LE(glm::length(arc.centre - own), glm::length(other - own) + 1e-12);
    expectVecNear(arcEnd(arc, p), q, 1e-9, "end");
    expectVecNear(arcPointUniform(arc, p, q, 1.0), q, 1e-11, "t=1");
    expectVecNear(arcPointUniform(arc, p, q, 0.0), p, 1e-12, "t=0");
  }
}

}  // namespace
}  // namespace morph
