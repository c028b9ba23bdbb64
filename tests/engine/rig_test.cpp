// Face rigs (morph/rig.h): the CPU reference against each target's own plan,
// against classic blend shapes computed here in double, and against exact
// rotations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include <glm/geometric.hpp>

#include "morph/evaluate.h"
#include "morph/rig.h"
#include "morph/shapes.h"
#include "support/common.h"

namespace morph {
namespace {


bool sameBits(const glm::vec3& a, const glm::vec3& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The cube with only the vertices for which `pick` holds turned by `angle`
// about z (the others keep their positions bit for bit).
template <class Pick>
Mesh turnSome(const Mesh& cube, double angle, Pick pick) {
  const Mesh all = rotated(cube, {0, 0, 1}, angle);
  Mesh out = cube;
  for (size_t i = 0; i < cube.positions.size(); ++i)
    if (pick(cube.positions[i])) out.positions[i] = all.positions[i];
  return out;
}

Plan planOf(const Mesh& a, const Mesh& b, const PlanOptions& options = PlanOptions{}) {
  const MeshPair pair = test::pairOf(a, b);
  Plan plan;
  EXPECT_TRUE(buildPlan(pair, options, &plan).ok());
  return plan;
}

Rig rigOf(const Mesh& neutral, const std::vector<NamedMesh>& targets, Evaluation method,
          const PlanOptions& options = PlanOptions{}) {
  Rig rig;
  Status s = buildRig(neutral, targets, options, method, &rig);
  EXPECT_TRUE(s.ok()) << s.message;
  return rig;
}

const Evaluation kMethods[] = {Evaluation::Projection, Evaluation::Uniform, Evaluation::Linear};

TEST(Rig, OnlyMovedVerticesAreStored) {
  const Mesh cube = cubeMesh(3);
  const Mesh top = turnSome(cube, 0.7, [](const glm::vec3& p) { return p.z > 0.5f; });
  size_t moved = 0;
  for (size_t i = 0; i < cube.positions.size(); ++i) moved += top.positions[i] != cube.positions[i];
  // Vertices on the z axis would not move; there are none above z = 0.5 except
  // the top face's centre (0, 0, 1), which a turn about z keeps.
  ASSERT_GT(moved, 0u);
  ASSERT_LT(moved, cube.positions.size());
  const Rig rig = rigOf(cube, {{"top", top}}, Evaluation::Uniform);
  ASSERT_EQ(rig.targets.size(), 1u);
  const RigTarget& t = rig.targets[0];
  EXPECT_EQ(t.vertices.size(), moved);
  EXPECT_EQ(rig.entryCount(), moved);
  for (size_t e = 0; e < t.vertices.size(); ++e) {
    EXPECT_NE(top.positions[t.vertices[e]], cube.positions[t.vertices[e]]);
    EXPECT_TRUE(sameBits(t.targets[e], top.positions[t.vertices[e]]));
    if (e) EXPECT_LT(t.vertices[e - 1], t.vertices[e]);
  }
}

TEST(Rig, SingleTargetIsItsPlansEvaluation) {
  const Mesh cube = cubeMesh(3);
  const Mesh top = turnSome(cube, 1.2, [](const glm::vec3& p) { return p.z > 0.0f; });
  for (Evaluation m : kMethods) {
    const Plan plan = planOf(cube, top);
    const Rig rig = rigOf(cube, {{"top", top}}, m);
    for (float w : {0.25f, 0.5f, 0.9f, 1.0f}) {
      const std::vector<glm::vec3> got = evaluateRig(rig, {w}), want = evaluate(plan, w, m);
      for (size_t i = 0; i < got.size(); ++i) {
        // A vertex the target does not move stays at the neutral position
        // exactly; a moved one gets the plan's result bit for bit.
        const glm::vec3 expect = top.positions[i] == cube.positions[i] ? cube.positions[i] : want[i];
        ASSERT_TRUE(sameBits(got[i], expect)) << toString(m) << " w=" << w << " vertex " << i;
      }
    }
  }
}

TEST(Rig, OneFullWeightGivesThatTargetExactly) {
  const Mesh cube = cubeMesh(3);
  const Mesh a = turnSome(cube, 0.8, [](const glm::vec3& p) { return p.x > 0.0f; });
  const Mesh b = turnSome(cube, -0.5, [](const glm::vec3& p) { return p.y > -0.5f; });
  const Mesh c = turnSome(cube, 2.0, [](const glm::vec3& p) { return p.z < 0.2f; });
  for (Evaluation m : kMethods) {
    const Rig rig = rigOf(cube, {{"a", a}, {"b", b}, {"c", c}}, m);
    const Mesh* shapes[] = {&a, &b, &c};
    for (size_t k = 0; k < 3; ++k) {
      std::vector<float> w(3, 0.0f);
      w[k] = 1.0f;
      const std::vector<glm::vec3> got = evaluateRig(rig, w);
      ASSERT_EQ(got, shapes[k]->positions) << toString(m) << " target " << k;
      w[k] = 7.5f;  // clamped: the same as 1
      ASSERT_EQ(evaluateRig(rig, w), shapes[k]->positions) << toString(m) << " target " << k;
    }
  }
}

TEST(Rig, ZeroNegativeAndNanWeightsGiveTheNeutralMeshBitForBit) {
  const Mesh cube = cubeMesh(2);
  const Mesh a = turnSome(cube, 0.8, [](const glm::vec3& p) { return p.x > 0.0f; });
  const Mesh b = turnSome(cube, 1.5, [](const glm::vec3&) { return true; });
  const Rig rig = rigOf(cube, {{"a", a}, {"b", b}}, Evaluation::Uniform);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (const std::vector<float>& w : {std::vector<float>{0.0f, 0.0f}, {-0.0f, -1.0f}, {nan, -3.0f}}) {
    std::vector<glm::vec3> got = evaluateRig(rig, w), lin(cube.positions.size());
    evaluateRigLinear(rig, w.data(), lin.data());
    for (size_t i = 0; i < got.size(); ++i) {
      ASSERT_TRUE(sameBits(got[i], cube.positions[i])) << "vertex " << i;
      ASSERT_TRUE(sameBits(lin[i], cube.positions[i])) << "vertex " << i;
    }
  }
}

TEST(Rig, DisjointTargetsEachGiveTheirOwnPlansResult) {
  const Mesh cube = cubeMesh(4);
  auto upper = [](const glm::vec3& p) { return p.z > 0.3f; };
  auto lower = [](const glm::vec3& p) { return p.z < -0.3f; };
  const Mesh a = turnSome(cube, 1.0, upper), b = turnSome(cube, -2.2, lower);
  for (Evaluation m : kMethods) {
    const Plan pa = planOf(cube, a), pb = planOf(cube, b);
    const Rig rig = rigOf(cube, {{"a", a}, {"b", b}}, m);
    const float wa = 0.35f, wb = 0.8f;
    const std::vector<glm::vec3> got = evaluateRig(rig, {wa, wb});
    const std::vector<glm::vec3> ea = evaluate(pa, wa, m), eb = evaluate(pb, wb, m);
    for (size_t i = 0; i < got.size(); ++i) {
      const glm::vec3& p = cube.positions[i];
      const glm::vec3 expect = a.positions[i] != p ? ea[i] : b.positions[i] != p ? eb[i] : p;
      ASSERT_TRUE(sameBits(got[i], expect)) << toString(m) << " vertex " << i;
    }
  }
}

TEST(Rig, OverlappingTurnsAddTheirDisplacements) {
  // Two targets turning the whole cube about z by α and β. With the uniform
  // method each target's arc at w is the exact rotation by w·angle (to float
  // rounding), so the frame must be R(wa·α)P + R(wb·β)P − P, computed here in
  // double. Each arc is within 1e-5 of the diagonal of the exact rotation (the
  // bound tests/engine/plan_test.cpp holds uniform to): 2e-5 for the two.
  const Mesh cube = cubeMesh(3);
  const double alpha = 0.9, beta = -0.6;
  const Mesh a = rotated(cube, {0, 0, 1}, alpha), b = rotated(cube, {0, 0, 1}, beta);
  PlanOptions options;
  options.planes = candidatePlanes(3);
  const Rig rig = rigOf(cube, {{"a", a}, {"b", b}}, Evaluation::Uniform, options);
  const float wa = 0.4f, wb = 0.7f;
  const std::vector<glm::vec3> got = evaluateRig(rig, {wa, wb});
  const double diag = 2.0 * std::sqrt(3.0);
  for (size_t i = 0; i < got.size(); ++i) {
    const glm::dvec3 p(cube.positions[i]);
    auto turn = [&](double angle) {
      return glm::dvec3(p.x * std::cos(angle) - p.y * std::sin(angle), p.x * std::sin(angle) + p.y * std::cos(angle),
                        p.z);
    };
    const glm::dvec3 want = turn(double(wa) * alpha) + turn(double(wb) * beta) - p;
    ASSERT_LE(glm::length(glm::dvec3(got[i]) - want), 2e-5 * diag) << "vertex " << i;
  }
}

TEST(Rig, LinearRigIsClassicBlendShapes) {
  // P + Σ clamp(w_k)·(P'_k − P) in double against the float kernel. Each target
  // adds two roundings per component (a difference and a fusable
  // multiply-add): at most K·2·2^-24 of the running sum's magnitude, which is
  // below |P| + Σ|P'_k − P|.
  const Mesh cube = cubeMesh(3);
  const Mesh a = turnSome(cube, 0.8, [](const glm::vec3& p) { return p.x > 0.0f; });
  const Mesh b = rotated(cube, {1, 2, 3}, 0.5);
  const Mesh c = turnSome(cube, 2.0, [](const glm::vec3& p) { return p.z < 0.2f; });
  const Mesh* shapes[] = {&a, &b, &c};
  const Rig rig = rigOf(cube, {{"a", a}, {"b", b}, {"c", c}}, Evaluation::Uniform);
  const std::vector<float> w = {0.3f, 1.4f, 0.55f};  // 1.4 counts as 1
  const double clamped[] = {double(w[0]), 1.0, double(w[2])};
  std::vector<glm::vec3> got(cube.positions.size());
  evaluateRigLinear(rig, w.data(), got.data());
  for (size_t i = 0; i < got.size(); ++i) {
    const glm::dvec3 p(cube.positions[i]);
    glm::dvec3 want = p;
    double magnitude = std::abs(p.x) + std::abs(p.y) + std::abs(p.z);
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 d = glm::dvec3(shapes[k]->positions[i]) - p;
      want += clamped[k] * d;
      magnitude += std::abs(d.x) + std::abs(d.y) + std::abs(d.z);
    }
    const double bound = 3 * 2 * std::ldexp(magnitude, -24) * std::sqrt(3.0);
    ASSERT_LE(glm::length(glm::dvec3(got[i]) - want), bound) << "vertex " << i;
  }
  // And it is not the arc rig: a target turned by 2 rad is far from its chord.
  const std::vector<glm::vec3> arc = evaluateRig(rig, w);
  double apart = 0.0;
  for (size_t i = 0; i < got.size(); ++i) apart = std::max(apart, double(glm::length(arc[i] - got[i])));
  EXPECT_GT(apart, 0.05);
}

TEST(Rig, VertexMajorLayoutHoldsTheSameEntries) {
  const Mesh cube = cubeMesh(3);
  const Mesh a = turnSome(cube, 0.8, [](const glm::vec3& p) { return p.x > 0.0f; });
  const Mesh b = turnSome(cube, -0.5, [](const glm::vec3& p) { return p.y > -0.5f; });
  const Rig rig = rigOf(cube, {{"a", a}, {"b", b}}, Evaluation::Uniform);
  const RigCsr csr = rigVertexMajor(rig);
  const size_t n = cube.positions.size();
  ASSERT_EQ(csr.offsets.size(), n + 1);
  EXPECT_EQ(csr.offsets[0], 0u);
  EXPECT_EQ(csr.offsets[n], rig.entryCount());
  for (size_t v = 0; v < n; ++v) {
    // The entries of v: exactly the targets that move v, ascending.
    std::vector<uint32_t> want;
    if (a.positions[v] != cube.positions[v]) want.push_back(0);
    if (b.positions[v] != cube.positions[v]) want.push_back(1);
    const std::vector<uint32_t> got(csr.entry_targets.begin() + csr.offsets[v],
                                    csr.entry_targets.begin() + csr.offsets[v + 1]);
    ASSERT_EQ(got, want) << "vertex " << v;
    for (uint32_t e = csr.offsets[v]; e < csr.offsets[v + 1]; ++e) {
      const Mesh& shape = csr.entry_targets[e] == 0 ? a : b;
      EXPECT_TRUE(sameBits(csr.targets[e], shape.positions[v]));
      EXPECT_TRUE(sameBits(glm::vec3(csr.records[e].origin_angle), cube.positions[v]));
    }
  }
}

TEST(Rig, BadTargetsAreNamed) {
  const Mesh cube = cubeMesh(2);
  const Mesh a = turnSome(cube, 0.8, [](const glm::vec3& p) { return p.x > 0.0f; });
  Mesh fewer = a;
  fewer.positions.pop_back();
  Rig rig;
  Status s = buildRig(cube, {{"a", a}, {"smaller", fewer}}, PlanOptions{}, Evaluation::Uniform, &rig);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message.rfind("smaller: ", 0), 0u) << s.message;
  s = buildRig(cube, {{"a", a}, {"a", a}}, PlanOptions{}, Evaluation::Uniform, &rig);
  EXPECT_EQ(s.message, "a: duplicate target name");
  Mesh nan_neutral = cube;
  nan_neutral.positions[3].y = std::numeric_limits<float>::quiet_NaN();
  s = buildRig(nan_neutral, {{"a", a}}, PlanOptions{}, Evaluation::Uniform, &rig);
  EXPECT_EQ(s.message.rfind("neutral mesh: ", 0), 0u) << s.message;
  // No targets: every frame is the neutral mesh.
  ASSERT_TRUE(buildRig(cube, {}, PlanOptions{}, Evaluation::Uniform, &rig).ok());
  EXPECT_EQ(evaluateRig(rig, {}), cube.positions);
}

}  // namespace
}  // namespace morph
