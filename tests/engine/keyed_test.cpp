// The keyed arcs along the ARAP path (keyed/keyed_plan.h) and their
// evaluation (morph/plan_layout.h "Keyed plans", morph/evaluate.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>

#include "arap/arap.h"
#include "keyed/keyed_plan.h"
#include "morph/evaluate.h"
#include "morph/morph.h"
#include "morph/quality.h"
#include "morph/shapes.h"
#include "stages/circle.h"
#include "stages/pack.h"
#include "support/rigid_turn.h"

namespace morph {
namespace {

using test::expectVecNear;
using test::pairOf;

bool sameBits(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::vec3)) == 0;
}

// Three points of a known circle (radius 2 about (1, 2, 3), in a plane turned
// about x) at 0°, 30° and 100°: the arc must be that circle, turning by 100°,
// with the timing 30/100.
TEST(KeyedArc, RecoversTheCircleAndTheTiming) {
  const glm::dvec3 c(1, 2, 3), ex(1, 0, 0), ey(0, std::cos(0.4), std::sin(0.4));
  auto on = [&](double deg) { return c + 2.0 * (std::cos(deg * kPi / 180) * ex + std::sin(deg * kPi / 180) * ey); };
  double timing = 0.0;
  const Arc arc = keyedArc(on(0), on(30), on(100), 1e-12, &timing);
  ASSERT_TRUE(arc.isArc());
  EXPECT_NEAR(arc.theta, 100 * kPi / 180, 1e-12);
  EXPECT_NEAR(timing, 0.3, 1e-12);
  expectVecNear(arc.centre, c, 1e-12);
  expectVecNear(arc.axis, glm::cross(ex, ey), 1e-12);
  EXPECT_EQ(arc.axial, 0.0);
}

TEST(KeyedArc, CollinearStationaryAndDoublingBack) {
  double timing = 0.0;
  // On a line, B a quarter of the way: a line timed 0.25.
  Arc arc = keyedArc({0, 0, 0}, {1, 0, 0}, {4, 0, 0}, 1e-12, &timing);
  EXPECT_EQ(arc.linear, LinearReason::ZeroAngle);
  EXPECT_NEAR(timing, 0.25, 1e-15);
  // B behind A on the line: the timing is clamped to its domain, not negative.
  arc = keyedArc({0, 0, 0}, {-1, 0, 0}, {4, 0, 0}, 1e-12, &timing);
  EXPECT_EQ(arc.linear, LinearReason::ZeroAngle);
  EXPECT_EQ(timing, kKeyedTimingMin);
  // All three keys equal: stationary.
  arc = keyedArc({1, 1, 1}, {1, 1, 1}, {1, 1, 1}, 1e-12, &timing);
  EXPECT_EQ(arc.linear, LinearReason::Stationary);
  // Out to B and back to A: the full circle on the diameter AB, B halfway.
  arc = keyedArc({1, 1, 1}, {3, 1, 1}, {1, 1, 1}, 1e-12, &timing);
  ASSERT_TRUE(arc.isArc());
  EXPECT_EQ(arc.theta, 2 * kPi);
  expectVecNear(arc.centre, {2, 1, 1}, 1e-15);
  EXPECT_NEAR(glm::dot(arc.axis, glm::dvec3(1, 0, 0)), 0.0, 1e-15);
  EXPECT_EQ(timing, 0.5);
  // B on the far side of the circle (A → B → C turns by 270°, B at 200°):
  // the long way round, as the keys ask.
  auto on = [&](double deg) { return glm::dvec3(std::cos(deg * kPi / 180), std::sin(deg * kPi / 180), 0); };
  arc = keyedArc(on(0), on(200), on(270), 1e-12, &timing);
  ASSERT_TRUE(arc.isArc());
  EXPECT_NEAR(arc.theta, 1.5 * kPi, 1e-12);
  EXPECT_NEAR(timing, 200.0 / 270.0, 1e-12);
  expectVecNear(arc.axis, {0, 0, 1}, 1e-12);
}

// B just beyond C, all three nearly in a line: the circle through them (radius
// |AB|·|BC|·|AC| / (4·area) ≈ 12, against keys at most 1.2 apart) would loop
// round far from them; the segment is the chord AC instead, timed to B's
// nearest point on it (C: f at its largest), and every point of it lies in
// the keys' bounding box, as a side of their triangle does.
TEST(KeyedArc, ALoopFarBeyondItsKeysIsTheChord) {
  const glm::dvec3 a(0, 0, 0), b(1.2, 0.01, 0), c(1, 0, 0);
  const double area = 0.5 * glm::length(glm::cross(b - a, c - a));
  EXPECT_GT(glm::length(b - a) * glm::length(c - b) * glm::length(c - a) / (4 * area), 10.0 * glm::length(b - a));
  double timing = 0.0;
  bool chord = false;
  const Arc arc = keyedArc(a, b, c, 1e-12, &timing, &chord);
  EXPECT_TRUE(chord);
  EXPECT_EQ(arc.linear, LinearReason::ZeroAngle);
  EXPECT_EQ(timing, 1.0 - kKeyedTimingMin);
  gpu::MorphArcRecord record;
  uint32_t word = 0;
  packArc(arc, glm::vec3(a), glm::vec3(c), gpu::MORPH_KIND_OWN, &record, &word);
  record.radius_axial.w = float(timing);
  for (int i = 0; i <= 16; ++i) {
    const glm::dvec3 x(gpu::morphArcKeyed(record, word, float(i) / 16.0f));
    EXPECT_GE(x.x, -1e-6);
    EXPECT_LE(x.x, 1.2 + 1e-6);
    EXPECT_GE(x.y, -1e-6);
    EXPECT_LE(x.y, 0.01 + 1e-6);
    EXPECT_EQ(x.z, 0.0);
  }
  // Keys spread round their circle keep the loop: B at 200° of 270° (above).
  const auto on = [](double deg) { return glm::dvec3(std::cos(deg * kPi / 180), std::sin(deg * kPi / 180), 0); };
  EXPECT_TRUE(keyedArc(on(0), on(200), on(270), 1e-12, &timing, &chord).isArc());
  EXPECT_FALSE(chord);
}

// A record turning by more than π evaluates on its circle: the keyed
// kernel's quarter-angle formulas hold up to 2π (the other kernels stop at π).
TEST(KeyedArc, LongArcsEvaluateOnTheirCircle) {
  auto on = [&](double deg) { return glm::dvec3(std::cos(deg * kPi / 180), std::sin(deg * kPi / 180), 0); };
  for (double deg : {200.0, 300.0, 355.0}) {
    double timing = 0.0;
    const Arc arc = keyedArc(on(0), on(0.5 * deg), on(deg), 1e-12, &timing);
    ASSERT_TRUE(arc.isArc());
    gpu::MorphArcRecord record;
    uint32_t word = 0;
    Arc packed = arc;
    packed.theta = std::min(arc.theta, kPi);
    packArc(packed, glm::vec3(on(0)), glm::vec3(on(deg)), gpu::MORPH_KIND_OWN, &record, &word);
    record.origin_angle.w = float(arc.theta);
    record.radius_axial.w = float(timing);
    for (float s : {0.25f, 0.5f, 0.75f, 1.0f})
      expectVecNear(glm::dvec3(gpu::morphArcKeyed(record, word, s)), on(deg * double(s)), 2e-6);
  }
}

// The timing g(s) of plan_layout.h: g(0) = 0 and g(1) = 1 exactly, g(1/2) = f,
// increasing; f = 1/2 is the identity to rounding.
TEST(KeyedTiming, EndsExactMiddleAtFIncreasing) {
  for (float f : {0x1p-20f, 0.1f, 0.3f, 0.5f, 0.8f, 1.0f - 0x1p-20f}) {
    EXPECT_EQ(gpu::morphKeyedTiming(0.0f, f), 0.0f) << f;
    EXPECT_EQ(gpu::morphKeyedTiming(1.0f, f), 1.0f) << f;
    EXPECT_NEAR(gpu::morphKeyedTiming(0.5f, f), f, 2e-7f) << f;
    float last = 0.0f;
    for (int k = 1; k <= 64; ++k) {
      const float g = gpu::morphKeyedTiming(float(k) / 64.0f, f);
      EXPECT_GE(g, last) << f << " " << k;
      last = g;
    }
  }
  EXPECT_NEAR(gpu::morphKeyedTiming(0.3f, 0.5f), 0.3f, 1e-7f);
}

// Segment choice: floor(t·K), the last segment for t·K rounding up to K.
TEST(KeyedTiming, SegmentAndLocalTime) {
  EXPECT_EQ(gpu::morphKeyedSegment(0.25f, 2), 0u);
  EXPECT_EQ(gpu::morphKeyedLocal(0.25f, 2, 0), 0.5f);
  EXPECT_EQ(gpu::morphKeyedSegment(0.5f, 2), 1u);
  EXPECT_EQ(gpu::morphKeyedLocal(0.5f, 2, 1), 0.0f);
  const float below_one = std::nextafter(1.0f, 0.0f);
  EXPECT_EQ(gpu::morphKeyedSegment(below_one, 3), 2u);
  EXPECT_LE(gpu::morphKeyedLocal(below_one, 3, 2), 1.0f);
  EXPECT_EQ(gpu::morphKeyedSegment(0.3f, 1), 0u);
  EXPECT_EQ(gpu::morphKeyedLocal(0.3f, 1, 0), 0.3f);
}

struct BentCapsule {
  MeshPair pair;
  ArapInterpolation arap;
};

const BentCapsule& bentCapsule() {
  static const BentCapsule* c = [] {
    auto* b = new BentCapsule;
    const Mesh rod = capsuleMesh(12, 24, 4, 0.3, 3.0);
    b->pair = pairOf(rod, bent(rod, kPi / 2, 0.5, 3.0));
    EXPECT_TRUE(ArapInterpolation::create(b->pair, &b->arap).ok());
    return b;
  }();
  return *c;
}

// The ARAP shapes at t = j/(2K), j = 0 … 2K, in double precision (the
// pair's own positions at the ends): the keys a keyed plan is built on.
std::vector<std::vector<glm::dvec3>> keysOf(const BentCapsule& c, uint32_t segments) {
  std::vector<std::vector<glm::dvec3>> keys(2 * segments + 1, std::vector<glm::dvec3>(c.pair.vertexCount()));
  for (uint32_t j = 0; j <= 2 * segments; ++j) c.arap.shape(double(j) / double(2 * segments), keys[j].data());
  keys.front().assign(c.pair.from.begin(), c.pair.from.end());
  keys.back().assign(c.pair.to.begin(), c.pair.to.end());
  return keys;
}

// Every key is met: the ARAP shapes at t = j/(2K) within the float rounding
// of the records (1e-6 of the diagonal), the ends bit for bit; but the middle
// key of a chord (keyed_plan.h step 3: a line record), missed by at most
// min(|AB|, |BC|) (its distance to the chord AC is no more than to A or C);
// the plan's report says how close, and the segments are laid out
// segment-major.
TEST(KeyedPlan, MeetsEveryKeyAndTheEndsExactly) {
  const BentCapsule& c = bentCapsule();
  const size_t n = c.pair.vertexCount();
  const double diagonal = boundingDiagonal(c.pair), rounding = 2e-6 * diagonal;
  for (uint32_t segments : {1u, 2u, 3u, 4u, 6u, 8u}) {
    Plan plan;
    ASSERT_TRUE(buildKeyedPlan(c.pair, c.arap, segments, 0, &plan).ok());
    ASSERT_EQ(plan.segments, segments);
    ASSERT_EQ(plan.records.size(), segments * n);
    ASSERT_EQ(plan.vertexCount(), n);
    const KeyedFit& fit = plan.report.keyed;
    EXPECT_TRUE(fit.used);
    EXPECT_LE(fit.key_error_max, 1e-6 * diagonal);
    EXPECT_TRUE(sameBits(evaluate(plan, 0.0f, Evaluation::Keyed), c.pair.from));
    EXPECT_TRUE(sameBits(evaluate(plan, 1.0f, Evaluation::Keyed), c.pair.to));
    const std::vector<std::vector<glm::dvec3>> keys = keysOf(c, segments);
    size_t misses = 0;
    double worst_miss = 0.0;
    for (uint32_t j = 1; j < 2 * segments; ++j) {
      const float t = float(double(j) / double(2 * segments));
      const std::vector<glm::vec3> got = evaluate(plan, t, Evaluation::Keyed);
      const uint32_t k = (j - 1) / 2;
      for (size_t v = 0; v < n; ++v) {
        const double error = glm::length(glm::dvec3(got[v]) - keys[j][v]);
        if (error <= rounding) continue;
        ASSERT_EQ(j % 2, 1u) << segments << " segments: end key " << j << ", vertex " << v;
        ASSERT_EQ(gpu::morphKind(plan.axes[k * n + v]), gpu::MORPH_KIND_LINE) << segments << " segments, vertex " << v;
        const glm::dvec3 &a = keys[j - 1][v], &b = keys[j][v], &cc = keys[j + 1][v];
        EXPECT_LE(error, std::min(glm::length(b - a), glm::length(cc - b)) + rounding) << segments << " " << v;
        ++misses;
        worst_miss = std::max(worst_miss, error);
      }
    }
    EXPECT_LE(misses, fit.chords) << segments;
    EXPECT_LE(worst_miss, fit.chord_miss_max + rounding) << segments;
  }
}

double toSegment(const glm::dvec3& x, const glm::dvec3& p, const glm::dvec3& q) {
  const glm::dvec3 d = q - p;
  const double s = glm::dot(d, d) > 0.0 ? std::clamp(glm::dot(x - p, d) / glm::dot(d, d), 0.0, 1.0) : 0.0;
  return glm::length(x - (p + s * d));
}

// Between its keys A, B, C a segment stays within 1.2 × their spread s (the
// largest distance between two of them) of the polyline A → B → C. Why: an
// arc of θ ≤ π is within its sagitta (|AC|/2·tan(θ/4) ≤ |AC|/2) of the chord
// AC, whose points are within |AC|/2 of A or C: within |AC| ≤ s; a chord
// within |AC|/2; a loop (θ > π) is kept only if its 31 sampled points stray
// by at most s (keyed_plan.h step 3), and it holds two antipodal points
// within s + 0.1·r of polyline points (the distance moves by at most r·π/32
// between samples), points at most s apart, so 2r ≤ 3s + 0.2r, r ≤ 1.67·s,
// and between samples it strays by at most s + 0.1·r ≤ 1.17·s. A loop
// through nearly collinear keys, the circle's radius far beyond s, fails this.
TEST(KeyedPlan, StaysNearItsKeysBetweenThem) {
  const BentCapsule& c = bentCapsule();
  const size_t n = c.pair.vertexCount();
  const double rounding = 2e-6 * boundingDiagonal(c.pair);
  for (uint32_t segments : {1u, 2u, 3u, 4u, 6u, 8u}) {
    Plan plan;
    ASSERT_TRUE(buildKeyedPlan(c.pair, c.arap, segments, 0, &plan).ok());
    const std::vector<std::vector<glm::dvec3>> keys = keysOf(c, segments);
    double worst = 0.0;  // the largest stray over the spread
    for (uint32_t k = 0; k < segments; ++k)
      for (int i = 1; i < 32; ++i) {
        const float t = float((double(k) + double(i) / 32.0) / double(segments));
        const std::vector<glm::vec3> got = evaluate(plan, t, Evaluation::Keyed);
        for (size_t v = 0; v < n; ++v) {
          const glm::dvec3 &a = keys[2 * k][v], &b = keys[2 * k + 1][v], &cc = keys[2 * k + 2][v];
          const double spread = std::max({glm::length(b - a), glm::length(cc - a), glm::length(cc - b)});
          const glm::dvec3 x(got[v]);
          const double stray = std::min(toSegment(x, a, b), toSegment(x, b, cc));
          ASSERT_LE(stray, 1.2 * spread + rounding) << segments << " segments, segment " << k << ", vertex " << v;
          if (spread > 1e3 * rounding) worst = std::max(worst, stray / spread);
        }
      }
    EXPECT_GT(worst, 0.0) << segments;
  }
}

// Between the keys the segments stay near ARAP's path, nearer with more
// segments (the issue's targets from 2 on: mean ≤ 0.1 %, largest vertex ≤ 2 %
// of the diagonal), and keep the edge lengths nearly as ARAP does.
TEST(KeyedPlan, FollowsTheArapPathBetweenTheKeys) {
  const BentCapsule& c = bentCapsule();
  const size_t n = c.pair.vertexCount();
  const double diagonal = boundingDiagonal(c.pair);
  double previous = 1.0;
  for (uint32_t segments : {1u, 2u, 4u}) {
    Plan plan;
    ASSERT_TRUE(buildKeyedPlan(c.pair, c.arap, segments, 0, &plan).ok());
    QualityMeter keyed(c.pair), arap(c.pair), linear(c.pair);
    double worst_mean = 0.0;
    for (int k = 0; k <= 40; ++k) {
      const float t = float(k) / 40.0f;
      std::vector<glm::vec3> path(n);
      c.arap.shape(double(t), path.data());
      const std::vector<glm::vec3> got = evaluate(plan, t, Evaluation::Keyed);
      keyed.add(t, got, &path);
      arap.add(t, path);
      linear.add(t, evaluate(plan, t, Evaluation::Linear));
      worst_mean = std::max(worst_mean, keyed.result().path_mean.back());
    }
    EXPECT_EQ(worst_mean, keyed.result().max_path_mean);
    EXPECT_LT(keyed.result().max_path_mean, previous) << segments;
    previous = keyed.result().max_path_mean;
    // Edge lengths: between the keys the circles stretch a little more than
    // ARAP (on this bend 4 segments give 0.017 % against ARAP's 0.013 %, 2
    // segments 0.060 %), far below linear's 6.7 %.
    EXPECT_LE(keyed.result().max_edge_distortion, (segments == 1 ? 0.2 : 0.02) * linear.result().max_edge_distortion)
        << segments;
    if (segments >= 2) {
      EXPECT_LE(keyed.result().max_path_mean, 1e-3) << segments;  // 0.1 % of the diagonal
      EXPECT_LE(keyed.result().max_path_vertex, 2e-2) << segments;
    }
  }
  EXPECT_GT(diagonal, 0.0);
}

// Issue 12's targets with the default settings, on the demo's limb (a capsule
// folded by 150°, the smooth bend where the circles between keys stretched
// edges most: 3.7× ARAP's at K = 4): at every frame of `morph quality -n 41`
// (t = k/40) and of a finer run (t = k/96), the mean distance to ARAP's
// frame ≤ 0.1 % and the largest ≤ 2 % of the diagonal, the edge-length
// distortion ≤ 1.1 × ARAP's and no more collapsed triangles than ARAP's.
TEST(KeyedPlan, DefaultMeetsTheIssuesTargetsOnAFoldedLimb) {
  const Mesh limb = capsuleMesh(16, 48, 6, 0.25, 4.0);
  const MeshPair pair = pairOf(limb, bent(limb, 150.0 * kPi / 180.0, 1.4, 4.0));
  ArapInterpolation arap;
  ASSERT_TRUE(ArapInterpolation::create(pair, &arap).ok());
  Morph keyed;
  ASSERT_TRUE(Morph::create(pair, defaultMethod(), PlanOptions{}, &keyed).ok());
  for (int last : {40, 96}) {
    QualityMeter ours(pair), theirs(pair);
    std::vector<glm::vec3> path(pair.vertexCount());
    for (int k = 0; k <= last; ++k) {
      const float t = float(k) / float(last);
      arap.shape(double(t), path.data());
      ours.add(t, keyed.frame(t), &path);
      theirs.add(t, path);
    }
    const QualityMeasures &q = ours.result(), &a = theirs.result();
    EXPECT_LE(q.max_path_mean, 1e-3) << last;
    EXPECT_LE(q.max_path_vertex, 2e-2) << last;
    EXPECT_LE(q.max_edge_distortion, 1.1 * a.max_edge_distortion) << last;
    EXPECT_LE(q.max_collapsed, a.max_collapsed) << last;
  }
}

// The batch evaluator gives the scalar reference's bits for keyed plans too.
TEST(KeyedPlan, BatchIsBitIdenticalToTheReference) {
  const BentCapsule& c = bentCapsule();
  Plan plan;
  ASSERT_TRUE(buildKeyedPlan(c.pair, c.arap, 3, 0, &plan).ok());
  for (float t : {0.05f, 0.2f, 1.0f / 3.0f, 0.5f, 0.61f, 0.999f}) {
    const std::vector<glm::vec3> batch = evaluate(plan, t, Evaluation::Keyed);
    std::vector<glm::vec3> one(batch.size());
    for (size_t v = 0; v < one.size(); ++v) one[v] = evaluateVertex(plan, v, t, Evaluation::Keyed);
    EXPECT_TRUE(sameBits(batch, one)) << t;
  }
}

// The plan does not depend on the thread count.
TEST(KeyedPlan, SameForAnyThreadCount) {
  const BentCapsule& c = bentCapsule();
  Plan one, two;
  ASSERT_TRUE(buildKeyedPlan(c.pair, c.arap, 2, 1, &one).ok());
  ASSERT_TRUE(buildKeyedPlan(c.pair, c.arap, 2, 3, &two).ok());
  ASSERT_EQ(one.records.size(), two.records.size());
  EXPECT_EQ(std::memcmp(one.records.data(), two.records.data(), one.records.size() * sizeof(gpu::MorphArcRecord)), 0);
  EXPECT_EQ(one.axes, two.axes);
}

// A rigid turn: every key is the turned mesh, so every segment is the turn's
// own circle and the frames are the turned mesh at every t.
TEST(KeyedPlan, FollowsARigidTurn) {
  const Mesh rod = capsuleMesh(8, 6, 2, 0.3, 2.0);
  const MeshPair pair = pairOf(rod, rotated(rod, {0.3, 1, 0.2}, 2.0, {0.5, 0, 1}));
  Plan plan;
  ASSERT_TRUE(buildKeyedPlan(pair, 2, 0, &plan).ok());
  const double diagonal = boundingDiagonal(pair);
  for (float t : {0.1f, 0.35f, 0.5f, 0.8f}) {
    const Mesh want = rotated(rod, {0.3, 1, 0.2}, 2.0 * double(t), {0.5, 0, 1});
    const std::vector<glm::vec3> got = evaluate(plan, t, Evaluation::Keyed);
    for (size_t v = 0; v < got.size(); ++v)
      ASSERT_LE(glm::length(glm::dvec3(got[v]) - glm::dvec3(want.positions[v])), 1e-5 * diagonal) << t << " " << v;
  }
}

// Through the Morph API: the default method is keyed, and a bad segment count
// is a one-line error.
TEST(KeyedPlan, DefaultMethodAndSegmentRange) {
  EXPECT_STREQ(defaultMethod().name(), "keyed");
  EXPECT_EQ(defaultMethod().evaluation(), Evaluation::Keyed);
  const BentCapsule& c = bentCapsule();
  PlanOptions options;
  options.segments = 17;
  Morph m;
  const Status s = Morph::create(c.pair, defaultMethod(), options, &m);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message, "keyed: 17 segments is not 1 … 16");
  options.segments = 2;
  ASSERT_TRUE(Morph::create(c.pair, defaultMethod(), options, &m).ok());
  EXPECT_EQ(m.plan().segments, 2u);
  EXPECT_TRUE(sameBits(m.frame(0.0f), c.pair.from));
  EXPECT_TRUE(sameBits(m.frame(1.0f), c.pair.to));
}

}  // namespace
}  // namespace morph
