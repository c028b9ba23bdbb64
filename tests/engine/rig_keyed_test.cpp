// Keyed face rigs (morph/rig.h with Evaluation::Keyed): every target its own
// ARAP interpolation and keyed plan, stored sparsely with K records per entry.
// Checked against each target's own Morph (method "keyed"), bit for bit.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <limits>

#include "morph/rig.h"
#include "morph/rig_io.h"
#include "morph/shapes.h"
#include "support/common.h"

namespace morph {
namespace {

bool sameBits(const glm::vec3& a, const glm::vec3& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The cube with the vertices for which `pick` holds turned by `angle` about
// `axis` (the others keep their positions bit for bit).
template <class Pick>
Mesh turnSome(const Mesh& cube, const glm::dvec3& axis, double angle, Pick pick) {
  const Mesh all = rotated(cube, axis, angle);
  Mesh out = cube;
  for (size_t i = 0; i < cube.positions.size(); ++i)
    if (pick(cube.positions[i])) out.positions[i] = all.positions[i];
  return out;
}

PlanOptions keyedOptions(uint32_t segments) {
  PlanOptions o;
  o.centres = Centres::ArapKeys;
  o.segments = segments;
  return o;
}

Rig keyedRig(const Mesh& neutral, const std::vector<NamedMesh>& targets, uint32_t segments) {
  Rig rig;
  Status s = buildRig(neutral, targets, keyedOptions(segments), Evaluation::Keyed, &rig);
  EXPECT_TRUE(s.ok()) << s.message;
  return rig;
}

// The target's own morph, as `morph run --method keyed --segments K` makes it.
Morph keyedMorph(const Mesh& neutral, const Mesh& target, uint32_t segments) {
  MethodSpec keyed;
  EXPECT_TRUE(parseMethod("keyed", &keyed).ok());
  Morph m;
  Status s = Morph::create(test::pairOf(neutral, target), keyed, keyedOptions(segments), &m);
  EXPECT_TRUE(s.ok()) << s.message;
  return m;
}

const float kWeights[] = {1e-6f, 0.1f, 0.25f, 1.0f / 3.0f, 0.5f, 0.6f, 0.75f, 0.9f, 0.99999994f, 1.0f};

TEST(RigKeyed, SingleTargetIsItsMorphsFrameBitForBit) {
  const Mesh cube = cubeMesh(3);
  const Mesh top = turnSome(cube, {0, 0, 1}, 1.2, [](const glm::vec3& p) { return p.z > 0.0f; });
  for (uint32_t k : {1u, 2u, 3u}) {
    const Morph morph = keyedMorph(cube, top, k);
    const Rig rig = keyedRig(cube, {{"top", top}}, k);
    ASSERT_EQ(rig.segments, k);
    ASSERT_EQ(rig.targets[0].records.size(), k * rig.targets[0].vertices.size());
    for (float w : kWeights) {
      // Every vertex, stored or not: the rig's frame is the Morph's.
      const std::vector<glm::vec3> got = evaluateRig(rig, {w}), want = morph.frame(w);
      for (size_t i = 0; i < got.size(); ++i)
        ASSERT_TRUE(sameBits(got[i], want[i])) << "K=" << k << " w=" << w << " vertex " << i;
    }
  }
}

TEST(RigKeyed, VerticesArapMovesOnTheWayAreStored) {
  // ARAP bends the bottom half too while the top turns, and puts it back: a
  // vertex with P' == P may still move in between, so it has an entry; the
  // rig is then bit for bit the Morph there (previous test) instead of P.
  const Mesh cube = cubeMesh(3);
  const Mesh top = turnSome(cube, {1, 0, 0}, 1.0, [](const glm::vec3& p) { return p.z > 0.3f; });
  const Rig rig = keyedRig(cube, {{"top", top}}, 2);
  const Morph morph = keyedMorph(cube, top, 2);
  const std::vector<glm::vec3> half = morph.frame(0.5f);
  size_t moved_back = 0, stored_back = 0;
  std::vector<bool> stored(cube.positions.size(), false);
  for (uint32_t v : rig.targets[0].vertices) stored[v] = true;
  for (size_t i = 0; i < cube.positions.size(); ++i) {
    if (top.positions[i] != cube.positions[i]) {
      EXPECT_TRUE(stored[i]) << "vertex " << i;
      continue;
    }
    moved_back += half[i] != cube.positions[i];
    stored_back += stored[i];
    // Not stored: it stays put in the Morph too.
    if (!stored[i])
      for (float w : kWeights) ASSERT_TRUE(sameBits(morph.frame(w)[i], cube.positions[i])) << i << " w=" << w;
  }
  EXPECT_GT(moved_back, 0u);
  EXPECT_GE(stored_back, moved_back);
}

TEST(RigKeyed, FullZeroNegativeAndNanWeights) {
  const Mesh cube = cubeMesh(3);
  const Mesh a = turnSome(cube, {0, 0, 1}, 0.8, [](const glm::vec3& p) { return p.x > 0.0f; });
  const Mesh b = turnSome(cube, {0, 1, 0}, -2.5, [](const glm::vec3& p) { return p.y > -0.5f; });
  const Rig rig = keyedRig(cube, {{"a", a}, {"b", b}}, 2);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (float off : {0.0f, -0.0f, -1.0f, nan}) {
    ASSERT_EQ(evaluateRig(rig, {1.0f, off}), a.positions);
    ASSERT_EQ(evaluateRig(rig, {off, 3.0f}), b.positions);  // w ≥ 1: the whole target
    const std::vector<glm::vec3> none = evaluateRig(rig, {off, off});
    for (size_t i = 0; i < none.size(); ++i) ASSERT_TRUE(sameBits(none[i], cube.positions[i])) << i;
  }
}

TEST(RigKeyed, SeparatePartsEachGiveTheirOwnMorphsFrame) {
  // Two cubes in one mesh: ARAP solves each connected part on its own, so a
  // target that turns one part leaves the other stationary (no entries).
  const Mesh one = cubeMesh(3);
  Mesh two = one;
  for (glm::vec3& p : two.positions) p.x += 4.0f;
  Mesh both = one;
  for (const glm::vec3& p : two.positions) both.positions.push_back(p);
  for (const Triangle& t : two.triangles)
    both.triangles.push_back({t[0] + uint32_t(one.positions.size()), t[1] + uint32_t(one.positions.size()),
                              t[2] + uint32_t(one.positions.size())});
  const size_t n = one.positions.size();
  auto first = [&](const glm::vec3& p) { return p.x < 2.0f && p.z > 0.0f; };
  auto second = [&](const glm::vec3& p) { return p.x > 2.0f && p.z < 0.0f; };
  const Mesh a = turnSome(both, {0, 0, 1}, 1.1, first), b = turnSome(both, {0, 1, 0}, 0.9, second);
  const Rig rig = keyedRig(both, {{"a", a}, {"b", b}}, 2);
  for (uint32_t v : rig.targets[0].vertices) EXPECT_LT(v, n);
  for (uint32_t v : rig.targets[1].vertices) EXPECT_GE(v, n);
  const Morph ma = keyedMorph(both, a, 2), mb = keyedMorph(both, b, 2);
  for (float wa : {0.3f, 0.7f})
    for (float wb : {0.45f, 0.95f}) {
      const std::vector<glm::vec3> got = evaluateRig(rig, {wa, wb}), ea = ma.frame(wa), eb = mb.frame(wb);
      for (size_t i = 0; i < got.size(); ++i)
        ASSERT_TRUE(sameBits(got[i], i < n ? ea[i] : eb[i])) << "vertex " << i << " w=" << wa << "," << wb;
    }
}

TEST(RigKeyed, VertexMajorLayoutKeepsAnEntrysSegmentsTogether) {
  const Mesh cube = cubeMesh(3);
  const Mesh a = turnSome(cube, {0, 0, 1}, 0.8, [](const glm::vec3& p) { return p.x > 0.0f; });
  const Mesh b = turnSome(cube, {1, 0, 0}, -0.5, [](const glm::vec3& p) { return p.y > -0.5f; });
  const Rig rig = keyedRig(cube, {{"a", a}, {"b", b}}, 3);
  const RigCsr csr = rigVertexMajor(rig);
  ASSERT_EQ(csr.segments, 3u);
  ASSERT_EQ(csr.records.size(), 3 * rig.entryCount());
  ASSERT_EQ(csr.axes.size(), 3 * rig.entryCount());
  std::vector<size_t> seen(2, 0);
  for (size_t v = 0; v < cube.positions.size(); ++v)
    for (uint32_t e = csr.offsets[v]; e < csr.offsets[v + 1]; ++e) {
      const RigTarget& t = rig.targets[csr.entry_targets[e]];
      const size_t m = t.vertices.size(), j = seen[csr.entry_targets[e]]++;
      ASSERT_EQ(t.vertices[j], v);
      for (size_t k = 0; k < 3; ++k) {
        EXPECT_EQ(std::memcmp(&csr.records[e * 3 + k], &t.records[k * m + j], sizeof(gpu::MorphArcRecord)), 0);
        EXPECT_EQ(csr.axes[e * 3 + k], t.axes[k * m + j]);
      }
    }
}

TEST(RigKeyed, KeyedGoesWithArapKeysOnly) {
  const Mesh cube = cubeMesh(2);
  const Mesh a = turnSome(cube, {0, 0, 1}, 0.8, [](const glm::vec3& p) { return p.x > 0.0f; });
  Rig rig;
  Status s = buildRig(cube, {{"a", a}}, PlanOptions{}, Evaluation::Keyed, &rig);
  EXPECT_EQ(s.message, "keyed: a rig's Evaluation::Keyed and Centres::ArapKeys go together");
  s = buildRig(cube, {{"a", a}}, keyedOptions(2), Evaluation::Uniform, &rig);
  EXPECT_FALSE(s.ok());
  s = buildRig(cube, {{"a", a}}, keyedOptions(17), Evaluation::Keyed, &rig);
  EXPECT_EQ(s.message.rfind("a: keyed: 17 segments", 0), 0u) << s.message;
}

TEST(RigKeyed, IctFaceShapesAreTheirMorphsFrames) {
  // Six expressions of the ICT face kit (26,719 vertices; six ARAP
  // factorisations keep the test short): each alone at w is its own keyed
  // Morph's frame bit for bit, at w = 1 its shape; ARAP moves most of the
  // face on the way, so a target stores more than the vertices it moves.
  const std::string dir = test::sharedDataDir() + "/ict-facekit";
  const std::string neutral_path = dir + "/generic_neutral_mesh.obj";
  if (!std::filesystem::exists(neutral_path)) GTEST_SKIP() << "shared data not found (" << neutral_path << ")";
  std::vector<std::string> paths;
  for (const char* name : {"jawOpen", "eyeBlink_L", "mouthSmile_L", "browInnerUp_R", "cheekPuff_L", "mouthFunnel"})
    paths.push_back(dir + "/" + name + ".obj");
  Mesh neutral;
  std::vector<NamedMesh> targets;
  Status s = readRigMeshes(neutral_path, paths, &neutral, &targets);
  ASSERT_TRUE(s.ok()) << s.message;
  const Rig rig = keyedRig(neutral, targets, 2);
  const size_t k_count = targets.size();
  std::vector<float> w(k_count, 0.0f);
  ASSERT_EQ(evaluateRig(rig, w), neutral.positions);
  for (size_t k = 0; k < k_count; ++k) {
    size_t moved = 0;
    for (size_t i = 0; i < neutral.positions.size(); ++i) moved += targets[k].mesh.positions[i] != neutral.positions[i];
    EXPECT_GT(rig.targets[k].vertices.size(), moved) << targets[k].name;
    const Morph morph = keyedMorph(neutral, targets[k].mesh, 2);
    w.assign(k_count, 0.0f);
    for (float x : {0.3f, 0.5f, 0.8f, 1.0f}) {
      w[k] = x;
      ASSERT_EQ(std::memcmp(evaluateRig(rig, w).data(), morph.frame(x).data(), 12 * neutral.positions.size()), 0)
          << targets[k].name << " w=" << x;
    }
    ASSERT_EQ(evaluateRig(rig, w), targets[k].mesh.positions) << targets[k].name;
  }
}

}  // namespace
}  // namespace morph
