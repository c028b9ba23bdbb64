// The CPU evaluator: its batch path (evaluate) against the scalar reference
// (evaluateVertex, the shared functions of morph/plan_layout.h) bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include <glm/geometric.hpp>

#include "morph/evaluate.h"
#include "morph/morph.h"
#include "morph/plan.h"
#include "stages/pack.h"
#include "morph/shapes.h"
#include "support/common.h"

namespace morph {
namespace {


// The t the batch path is checked at: just above 0, small, ordinary, the
// paper's q = 0 point (0.5) and its neighbours, just below 1.
const float kTimes[] = {std::numeric_limits<float>::denorm_min(), 1e-30f, 1e-7f, 0.37f,
                        std::nextafter(0.5f, 0.0f), 0.5f, std::nextafter(0.5f, 1.0f), 0.75f,
                        std::nextafter(1.0f, 0.0f)};

// The kinds of record the generator makes (see randomPlan).
enum Case {
  kOrdinary, kLine, kStill, kNearPi, kZeroRadius, kTinyNearPi, kHuge, kTiny, kTinyAngle,
  kHugeRadius, kAxisAligned, kCases
};

// Random arcs packed by packArc as buildPlan packs them, `count` records, the
// cases in turn (kCases and the batch width are coprime: every lane sees each).
Plan randomPlan(size_t count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
  auto vec = [&] { return glm::dvec3(u(rng), u(rng), u(rng)); };
  auto logUniform = [&](double lo, double hi) {
    return std::exp(std::log(lo) + unit(rng) * (std::log(hi) - std::log(lo)));
  };
  Plan plan;
  plan.records.resize(count);
  plan.axes.resize(count);
  plan.targets.resize(count);
  for (size_t i = 0; i < count; ++i) {
    const Case c = Case(i % kCases);
    double scale = 10.0, radius = logUniform(1e-3, 1e3);
    Arc arc;
    arc.theta = unit(rng) * kPi;
    switch (c) {
      case kOrdinary: break;
      case kLine: arc.linear = LinearReason::ZeroAngle; break;
      case kStill: arc.linear = LinearReason::Stationary; break;
      case kNearPi: arc.theta = unit(rng) < 0.5 ? kPi : kPi - 3e-7; break;
      case kZeroRadius: radius = 0.0; break;
      case kTinyNearPi: arc.theta = kPi; scale = 1e-20; radius = logUniform(0x1p-60, 1e-15); break;
      case kHuge: scale = logUniform(1e20, 1e30); radius = logUniform(1.0, 1e18); break;
      case kTiny: scale = 1e-20; radius = logUniform(0x1p-60, 1e-10); break;
      case kTinyAngle: arc.theta = logUniform(1e-44, 1e-6); break;
      case kHugeRadius: radius = logUniform(1e15, 0x1p60); break;
      case kAxisAligned: break;
      case kCases: break;
    }
    arc.axial = unit(rng) < 0.5 ? 0.0 : u(rng) * radius;  // half of them move along the axis
    const glm::vec3 p = glm::vec3(scale * vec());
    glm::dvec3 e1 = vec();
    if (c == kAxisAligned) {  // e1 along a coordinate axis, either sense, other parts ±0
      const int k = int(rng() % 3);
      e1 = glm::dvec3(rng() % 2 ? 0.0 : -0.0, rng() % 2 ? 0.0 : -0.0, rng() % 2 ? 0.0 : -0.0);
      e1[k] = rng() % 2 ? 1.0 : -1.0;
    }
    e1 = glm::normalize(e1) * radius;
    if (radius == 0.0) e1 = glm::dvec3(0.0);
    arc.centre = glm::dvec3(p) - e1;
    // The axis: perpendicular to e1 (as every circle's is).
    glm::dvec3 axis = glm::cross(radius > 0.0 ? e1 : vec(), vec());
    arc.axis = glm::normalize(axis);
    if (radius == 0.0) arc.linear = LinearReason::OnAxis;
    const glm::vec3 target = c == kStill ? p : glm::vec3(glm::dvec3(p) + scale * vec());
    plan.targets[i] = target;
    packArc(arc, p, target, gpu::MORPH_KIND_OWN, &plan.records[i], &plan.axes[i]);
  }
  return plan;
}

// Whether the reference takes morphArcPaper's q = 0 return (the arc's
// midpoint) for this vertex at t: its q computed as morphArcPaper computes it.
bool chordPointAtCentre(const Plan& plan, size_t i, float t) {
  const gpu::MorphArcRecord& rec = plan.records[i];
  if (rec.origin_angle.w == 0.0f) return false;
  const glm::vec3 e1(rec.radius_axial);
  const gpu::MorphFrame f = gpu::morphFrame(e1, plan.axes[i]);
  const glm::vec2 sc = gpu::morphSinCos(0.5f * rec.origin_angle.w);
  const glm::vec3 q = (sc.y * sc.y + (1.0f - 2.0f * t) * sc.x * sc.x) * e1 + (2.0f * t * sc.x * sc.y) * f.e2;
  return !(std::sqrt(glm::dot(q, q)) > 0.0f);
}

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// evaluate(plan, t, method) into `out` equals evaluateVertex for every vertex, bit for bit.
void expectBitIdentical(const Plan& plan, float t, Evaluation method, const glm::vec3* out,
                        const char* what) {
  size_t mismatches = 0;
  for (size_t i = 0; i < plan.vertexCount(); ++i) {
    const glm::vec3 want = evaluateVertex(plan, i, t, method);
    if (std::memcmp(&want, &out[i], sizeof want) == 0) continue;
    if (++mismatches <= 5)
      ADD_FAILURE() << what << ": " << toString(method) << " t = " << t << " vertex " << i << " of "
                    << plan.vertexCount() << ": (" << out[i].x << ", " << out[i].y << ", "
                    << out[i].z << ") against the reference (" << want.x << ", " << want.y
                    << ", " << want.z << ")";
  }
  EXPECT_EQ(mismatches, 0u) << what << ": " << toString(method) << " t = " << t;
}

TEST(Evaluate, BatchIsBitIdenticalToTheReference) {
  const Plan plan = randomPlan(110003, 11);  // not a multiple of the batch width
  size_t lines = 0, centres = 0, nonfinite = 0;
  for (size_t i = 0; i < plan.vertexCount(); ++i) lines += plan.records[i].origin_angle.w == 0.0f;
  for (Evaluation method : {Evaluation::Projection, Evaluation::Uniform, Evaluation::Linear}) {
    for (float t : kTimes) {
      const std::vector<glm::vec3> got = evaluate(plan, t, method);
      expectBitIdentical(plan, t, method, got.data(), "random records");
      for (size_t i = 0; i < got.size(); ++i) {
        nonfinite += !finite(got[i]);
        if (method == Evaluation::Projection) centres += chordPointAtCentre(plan, i, t);
      }
    }
  }
  // The records are valid (nothing overflows) and the edge cases are there:
  // lines, and chord points at the centre (the tiny near-π arcs at t = 0.5).
  EXPECT_EQ(nonfinite, 0u);
  EXPECT_GT(lines, plan.vertexCount() / 8);
  EXPECT_LT(lines, plan.vertexCount() / 2);
  EXPECT_GT(centres, 100u);
}

TEST(Evaluate, EndpointsAreTheStoredPositions) {
  const Plan plan = randomPlan(1000, 12);
  for (Evaluation method : {Evaluation::Projection, Evaluation::Uniform, Evaluation::Linear}) {
    const std::vector<glm::vec3> a = evaluate(plan, 0.0f, method), b = evaluate(plan, 1.0f, method);
    for (size_t i = 0; i < plan.vertexCount(); ++i) {
      ASSERT_EQ(std::memcmp(&a[i], &plan.records[i].origin_angle, sizeof a[i]), 0) << i;
      ASSERT_EQ(std::memcmp(&b[i], &plan.targets[i], sizeof b[i]), 0) << i;
    }
  }
}

TEST(Evaluate, EveryCountAndOutputAlignment) {
  // Counts around the batch width (0, 1, below, at and above multiples of 8,
  // and one odd large count), every 4-byte offset of the output within 16
  // bytes, and sentinel words after it that must stay.
  const Plan all = randomPlan(1003, 13);
  constexpr float kSentinel = -12345.0f;
  for (size_t n : {0, 1, 2, 3, 7, 8, 9, 15, 16, 17, 23, 24, 25, 31, 33, 64, 1003}) {
    Plan plan;
    // A different start each time, so that records meet different lanes.
    const size_t first = (n * 37) % (all.vertexCount() - n + 1);
    plan.records.assign(all.records.begin() + first, all.records.begin() + first + n);
    plan.axes.assign(all.axes.begin() + first, all.axes.begin() + first + n);
    plan.targets.assign(all.targets.begin() + first, all.targets.begin() + first + n);
    for (size_t offset = 0; offset < 4; ++offset) {
      std::vector<float> buffer(3 * n + offset + 8, kSentinel);
      glm::vec3* out = reinterpret_cast<glm::vec3*>(buffer.data() + offset);
      for (Evaluation method : {Evaluation::Projection, Evaluation::Uniform}) {
        for (float t : {0.37f, 0.5f}) {
          // An exact-size output too, where AddressSanitizer sees any overrun.
          expectBitIdentical(plan, t, method, evaluate(plan, t, method).data(), "exact size");
          std::fill(buffer.begin(), buffer.end(), kSentinel);
          evaluate(plan, t, method, out);
          expectBitIdentical(plan, t, method, out, "slice");
          for (size_t k = 0; k < offset; ++k) ASSERT_EQ(buffer[k], kSentinel) << "before, n = " << n;
          for (size_t k = offset + 3 * n; k < buffer.size(); ++k)
            ASSERT_EQ(buffer[k], kSentinel) << "after, n = " << n << " offset " << offset;
        }
      }
    }
  }
}

TEST(Evaluate, RealPlansAndPerturbedOnes) {
  // A real plan (a capsule bent by 90°, twisted) and the same records with
  // their angles and axial parts changed: angles up to just below π and 0.
  const Mesh from = capsuleMesh(24, 40, 8, 0.3, 4.0);
  MeshPair pair;
  ASSERT_TRUE(validatePair(from, bent(twisted(from, 1.0, 4.0), kPi / 2, 1.0, 4.0), &pair).ok());
  PlanOptions options;
  options.planes = candidatePlanes(3);
  Plan plan;
  ASSERT_TRUE(buildPlan(pair, options, &plan).ok());
  ASSERT_GT(plan.vertexCount(), 1000u);
  for (Evaluation method : {Evaluation::Projection, Evaluation::Uniform})
    for (float t : kTimes) expectBitIdentical(plan, t, method, evaluate(plan, t, method).data(), "real plan");

  std::mt19937 rng(14);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  size_t arcs = 0;
  for (gpu::MorphArcRecord& rec : plan.records) {
    if (rec.origin_angle.w == 0.0f) continue;  // a line's e1 is its displacement, maybe 0
    ++arcs;
    const float pick = unit(rng);
    rec.origin_angle.w = pick < 0.2f ? 3.14159250f : pick < 0.3f ? 0.0f : unit(rng) * 3.14159250f;
    rec.radius_axial.w = (unit(rng) - 0.5f) * 4.0f;
  }
  ASSERT_GT(arcs, 100u);
  for (Evaluation method : {Evaluation::Projection, Evaluation::Uniform})
    for (float t : kTimes)
      expectBitIdentical(plan, t, method, evaluate(plan, t, method).data(), "perturbed plan");
}

}  // namespace
}  // namespace morph
