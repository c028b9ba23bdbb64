// Contract tests for stages/normals.h: faceFrames, vertexNormals (paper, Gouraud,
// angle, area weighting), parseNormalWeighting.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "stages/normals.h"
#include "morph/shapes.h"
#include "support/common.h"

namespace morph {
namespace {

using test::expectVecNear;
using test::pairOf;

uint32_t findVertex(const Mesh& m, glm::vec3 where) {
  for (size_t i = 0; i < m.positions.size(); ++i)
    if (glm::length(m.positions[i] - where) < 1e-5f) return uint32_t(i);
  ADD_FAILURE() << "no vertex at " << where.x << "," << where.y << "," << where.z;
  return 0;
}

// The test's own face normal and area (not the engine's).
glm::dvec3 crossOf(const std::vector<glm::vec3>& p, const Triangle& t) {
  const glm::dvec3 a(p[t[0]]), b(p[t[1]]), c(p[t[2]]);
  return glm::cross(b - a, c - a);
}

// --- faceFrames -------------------------------------------------------------

TEST(Normals, FaceFramesNormalAndTwiceArea) {
  // (0,0,0), (2,0,0), (0,3,0): (2,0,0)×(0,3,0) = (0,0,6): normal +z, twice the
  // area 6. Reversed: −z. Collinear (0,0,0),(1,1,1),(2,2,2): zero, zero.
  const std::vector<glm::vec3> p = {{0, 0, 0}, {2, 0, 0}, {0, 3, 0}, {1, 1, 1}, {2, 2, 2}};
  const std::vector<Triangle> t = {{0, 1, 2}, {0, 2, 1}, {0, 3, 4}, {1, 1, 2}};
  const FaceFrames f = faceFrames(p, t);
  ASSERT_EQ(f.normals.size(), 4u);
  ASSERT_EQ(f.areas.size(), 4u);
  expectVecNear(f.normals[0], {0, 0, 1}, 1e-12);
  EXPECT_NEAR(f.areas[0], 6.0, 1e-12);
  expectVecNear(f.normals[1], {0, 0, -1}, 1e-12);
  EXPECT_NEAR(f.areas[1], 6.0, 1e-12);
  expectVecNear(f.normals[2], {0, 0, 0}, 0.0);
  EXPECT_EQ(f.areas[2], 0.0);
  expectVecNear(f.normals[3], {0, 0, 0}, 0.0);
  EXPECT_EQ(f.areas[3], 0.0);
}

// --- Gouraud / angle / area on a known fan ------------------------------------

// An octant corner at O = (0,0,0), outward normals −x, −y, −z (the solid is the
// first octant). The z = 0 face is split in two, so the face counts differ:
//   T0 (O,B,D), T1 (O,D,A) on z = 0: B×D = (0,0,−2), D×A = (0,0,−2):
//      normal −z, area 1 each, corner angle at O 45° each (D = (2,2,0) is on
//      the diagonal between A's and B's directions);
//   T2 (O,C,B) on x = 0: C×B = (−1,0,0): normal −x, area 1/2, angle 90°;
//   T3 (O,A,C) on y = 0: A×C = (0,−1,0): normal −y, area 1/2, angle 90°.
Mesh octantFan() {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {2, 2, 0}};
  //               O=0        A=1        B=2        C=3        D=4
  m.triangles = {{0, 2, 4}, {0, 4, 1}, {0, 3, 2}, {0, 1, 3}};
  return m;
}

TEST(Normals, GouraudOnOctantFan) {
  // Plain average of T0..T3: (−z) + (−z) + (−x) + (−y) = −(1,1,2) → /√6.
  const Mesh m = octantFan();
  const VertexNormals n = vertexNormals(pairOf(m, m), NormalWeighting::Gouraud);
  expectVecNear(n.initial[0], -glm::dvec3(1, 1, 2) / std::sqrt(6.0), 1e-7);
  expectVecNear(n.target[0], -glm::dvec3(1, 1, 2) / std::sqrt(6.0), 1e-7);
  // Vertex A is in T1 (−z) and T3 (−y): −(0,1,1)/√2.
  expectVecNear(n.initial[1], -glm::dvec3(0, 1, 1) / std::sqrt(2.0), 1e-7);
  // D only in T0, T1: −z.
  expectVecNear(n.initial[4], {0, 0, -1}, 1e-7);
  EXPECT_EQ(n.missing, 0u);
}

TEST(Normals, AngleOnOctantFan) {
  // Angle weights at O: z face 45° + 45° = 90°, x face 90°, y face 90°: equal
  // per face → −(1,1,1)/√3 whatever the split (a cube corner by symmetry).
  const Mesh m = octantFan();
  const VertexNormals n = vertexNormals(pairOf(m, m), NormalWeighting::Angle);
  expectVecNear(n.initial[0], -glm::dvec3(1, 1, 1) / std::sqrt(3.0), 1e-7);
  // At A = (1,0,0): T1 (O,D,A) has corner angle between O−A = (−1,0,0) and
  // D−A = (1,2,0): cos = −1/√5 → α1 = acos(−1/√5); T3 (O,A,C) has angle
  // between (−1,0,0) and (−1,0,1): 45°. n = normalise(α1·(−z) + (π/4)·(−y)).
  const double a1 = std::acos(-1.0 / std::sqrt(5.0));
  expectVecNear(n.initial[1], glm::normalize(glm::dvec3(0, -kPi / 4, -a1)), 1e-7);
}

TEST(Normals, AreaOnOctantFan) {
  // Area weights at O: z face 1 + 1, x face 1/2, y face 1/2:
  // (−1/2, −1/2, −2) → −(1,1,4)/√18.
  const Mesh m = octantFan();
  const VertexNormals n = vertexNormals(pairOf(m, m), NormalWeighting::Area);
  expectVecNear(n.initial[0], -glm::dvec3(1, 1, 4) / std::sqrt(18.0), 1e-7);
  expectVecNear(n.target[0], -glm::dvec3(1, 1, 4) / std::sqrt(18.0), 1e-7);
  // At A: T1 area 1 (−z), T3 area 1/2 (−y): (0, −1/2, −1) normalised.
  expectVecNear(n.initial[1], glm::normalize(glm::dvec3(0, -0.5, -1)), 1e-7);
}

TEST(Normals, DegenerateFacesContributeNothing) {
  // The octant fan plus a repeated-index face (O,O,A) and a zero-area face
  // (O,A,E) with E = (3,0,0) on the line OA: every weighting gives O the same
  // normal as without them (mesh.h: degenerate triangles contribute nothing).
  const Mesh base = octantFan();
  Mesh m = base;
  m.positions.push_back({3, 0, 0});  // E = 5
  m.triangles.push_back({0, 0, 1});
  m.triangles.push_back({0, 1, 5});
  for (NormalWeighting w :
       {NormalWeighting::Gouraud, NormalWeighting::Area, NormalWeighting::Angle}) {
    const glm::dvec3 want = vertexNormals(pairOf(base, base), w).initial[0];
    expectVecNear(vertexNormals(pairOf(m, m), w).initial[0], want, 1e-12, toString(w));
  }
}

TEST(Normals, CubeCornerWeightings) {
  // cubeMesh(1), corner (1,1,1). Its three faces x=1, y=1, z=1 each give it one
  // or two triangles, depending on which diagonal splits that face's quad.
  // Angle: each face contributes a right angle at the corner (one 90° or two
  // 45°) → (1,1,1)/√3 by symmetry. Gouraud: count_f per face → normalise
  // (count_x, count_y, count_z). Area (n = 1: every triangle has area 2):
  // 2·count_f per face → the same direction as Gouraud.
  const Mesh cube = cubeMesh(1);
  const uint32_t v = findVertex(cube, {1, 1, 1});
  glm::dvec3 counts(0.0);
  for (const Triangle& t : cube.triangles) {
    if (t[0] != v && t[1] != v && t[2] != v) continue;
    const glm::dvec3 n = glm::normalize(crossOf(cube.positions, t));
    // The face's outward normal is one of +x, +y, +z: count it there.
    counts += glm::dvec3(n.x > 0.5, n.y > 0.5, n.z > 0.5);
  }
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(counts[k] == 1 || counts[k] == 2);
  const MeshPair pair = pairOf(cube, cube);
  expectVecNear(vertexNormals(pair, NormalWeighting::Angle).initial[v],
                glm::dvec3(1, 1, 1) / std::sqrt(3.0), 1e-7, "angle");
  expectVecNear(vertexNormals(pair, NormalWeighting::Gouraud).initial[v],
                glm::normalize(counts), 1e-7, "gouraud");
  expectVecNear(vertexNormals(pair, NormalWeighting::Area).initial[v],
                glm::normalize(counts), 1e-7, "area");
}

// --- the paper's weighting --------------------------------------------------

TEST(Normals, PaperUnchangedMeshHasNoNormals) {
  // Identical shapes: no face turns, every weight arccos(1)/π = 0, so every
  // vertex has no paper normal.
  const Mesh cube = cubeMesh(2);
  const VertexNormals n = vertexNormals(pairOf(cube, cube), NormalWeighting::AreaTurn);
  EXPECT_EQ(n.missing, cube.positions.size());
  for (size_t i = 0; i < n.initial.size(); ++i) {
    EXPECT_EQ(glm::length(n.initial[i]), 0.0);
    EXPECT_EQ(glm::length(n.target[i]), 0.0);
  }
  // A pure translation turns no face either.
  Mesh moved = cube;
  for (auto& p : moved.positions) p += glm::vec3(3, -2, 1);
  EXPECT_EQ(vertexNormals(pairOf(cube, moved), NormalWeighting::AreaTurn).missing,
            cube.positions.size());
}

// The paper's Fig. 1 on a box [-sx,sx]×[-1,1]×[-1,1] turned 90° about z. For
// the corner (sx,1,1): the top face's triangles keep their normal +z (weight
// (A/Amax)·0 = 0), the side faces x = sx and y = 1 turn by 90° (weight
// (A/Amax)·(π/2)/π = (A/Amax)/2). Expected n1 = normalise(Σ_side w_i n_i) on
// the initial shape and n2 the same on the target shape, computed here from the
// incident triangles with the test's own cross products; A_max is the largest
// incident area on that mesh, top face included.
void checkFigure1(float sx) {
  Mesh box = cubeMesh(1);
  for (auto& p : box.positions) p.x *= sx;
  const Mesh turned = rotated(box, {0, 0, 1}, kPi / 2);
  const uint32_t v = findVertex(box, {sx, 1, 1});
  const MeshPair pair = pairOf(box, turned);
  const VertexNormals n = vertexNormals(pair, NormalWeighting::AreaTurn);

  for (int shape = 0; shape < 2; ++shape) {
    const std::vector<glm::vec3>& pos = shape == 0 ? box.positions : turned.positions;
    double amax = 0.0;
    for (const Triangle& t : box.triangles)
      if (t[0] == v || t[1] == v || t[2] == v)
        amax = std::max(amax, glm::length(crossOf(pos, t)) / 2);
    glm::dvec3 sum(0.0);
    for (const Triangle& t : box.triangles) {
      if (t[0] != v && t[1] != v && t[2] != v) continue;
      const glm::dvec3 before = glm::normalize(crossOf(box.positions, t));
      const glm::dvec3 on = glm::normalize(crossOf(pos, t));
      const bool top = before.z > 0.5;  // the face z = 1: does not turn
      const double turn = top ? 0.0 : 0.5;  // arccos(n·n')/π: 0 or (π/2)/π
      const double area = glm::length(crossOf(pos, t)) / 2;
      sum += (area / amax) * turn * on;
    }
    const glm::dvec3 want = glm::normalize(sum);
    const glm::dvec3 got = shape == 0 ? n.initial[v] : n.target[v];
    expectVecNear(got, want, 1e-6, shape == 0 ? "initial" : "target");
    EXPECT_NEAR(got.z, 0.0, 1e-6);  // the top face does not count
  }
  // The corner's initial normal lies in the quadrant between +x and +y.
  EXPECT_GT(n.initial[v].x, 0.1);
  EXPECT_GT(n.initial[v].y, 0.1);
  // The target normal is the initial one turned by 90° about z: (x,y) → (−y,x).
  expectVecNear(n.target[v], {-n.initial[v].y, n.initial[v].x, 0.0}, 1e-6, "turned");
  // Every cube vertex is on some side face, and side faces turn: none missing.
  EXPECT_EQ(n.missing, 0u);
}

TEST(Normals, PaperFigure1Cube) { checkFigure1(1.0f); }
TEST(Normals, PaperFigure1StretchedBox) { checkFigure1(2.0f); }

TEST(Normals, PaperFaceCentresOfTopAndBottomHaveNoNormal) {
  // cubeMesh(n) turned 90° about z: the interior vertices of the top and bottom
  // faces, (n−1)² on each, touch only faces that keep their normal ±z → no
  // paper normal, 2(n−1)² missing. All other vertices touch a side face.
  for (int n : {2, 3}) {
    const Mesh cube = cubeMesh(n);
    const Mesh turned = rotated(cube, {0, 0, 1}, kPi / 2);
    const VertexNormals vn = vertexNormals(pairOf(cube, turned), NormalWeighting::AreaTurn);
    EXPECT_EQ(vn.missing, size_t(2 * (n - 1) * (n - 1))) << "n=" << n;
    if (n == 2) {
      const uint32_t top = findVertex(cube, {0, 0, 1});
      EXPECT_EQ(glm::length(vn.initial[top]), 0.0);
      EXPECT_EQ(glm::length(vn.target[top]), 0.0);
    }
    // A side-face centre is on one face only, which turns: its normal is that
    // face's normal, +x → +y.
    if (n == 2) {
      const uint32_t side = findVertex(cube, {1, 0, 0});
      expectVecNear(vn.initial[side], {1, 0, 0}, 1e-6);
      expectVecNear(vn.target[side], {0, 1, 0}, 1e-6);
    }
  }
}

TEST(Normals, PaperWeightsByAreaRatioAndTurnAngle) {
  // Two triangles at O in z = 0: T1 (O,A,B), T2 (O,B,C), A = (1,0,0),
  // B = (0,1,0), C = (−1,0,0); both normal +z, area 1/2.
  // Target: A → (1,0,1), C → (−1,0,√3).
  //   T1' normal (A'×B) = (1,0,1)×(0,1,0) = (−1,0,1): unit (−1,0,1)/√2, turned
  //     45°, area √2/2;
  //   T2' normal (B×C') = (0,1,0)×(−1,0,√3) = (√3,0,1): unit (√3/2,0,1/2),
  //     turned 60°, area 1.
  // Target weights at O (A_max = 1): T1' (√2/2)·(1/4), T2' 1·(1/3).
  // Initial weights (A_max = 1/2): 1/4 and 1/3; both normals +z → n1 = +z.
  Mesh a;
  a.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}};
  a.triangles = {{0, 1, 2}, {0, 2, 3}};
  Mesh b = a;
  b.positions[1] = {1, 0, 1};
  b.positions[3] = {-1, 0, float(std::sqrt(3.0))};
  const VertexNormals n = vertexNormals(pairOf(a, b), NormalWeighting::AreaTurn);
  expectVecNear(n.initial[0], {0, 0, 1}, 1e-7);
  const glm::dvec3 want = glm::normalize(
      (std::sqrt(2.0) / 2 / 4) * glm::dvec3(-1, 0, 1) / std::sqrt(2.0) +
      (1.0 / 3.0) * glm::dvec3(std::sqrt(3.0) / 2, 0, 0.5));
  expectVecNear(n.target[0], want, 1e-6);
  // A single-face vertex gets that face's normal: A → T1 only.
  expectVecNear(n.initial[1], {0, 0, 1}, 1e-7);
  expectVecNear(n.target[1], glm::dvec3(-1, 0, 1) / std::sqrt(2.0), 1e-6);
  EXPECT_EQ(n.missing, 0u);
}

TEST(Normals, PaperRigidTurnEqualsAreaWeighting) {
  // A turn by φ about k turns a face with normal n by the angle γ with
  // cos γ = cos φ + (1 − cos φ)(n·k)²: by exactly φ when n ⊥ k. An open tube
  // (a rod without its end caps) turned about its own axis z has every face
  // normal ⊥ z, so every paper weight is (A_i/A_max)·φ/π — proportional to
  // A_i with a per-vertex factor — and after normalising the paper normal is
  // the area-weighted one, on both shapes.
  const Mesh rod = rodMesh(6, 5, 1.0, 4.0);
  Mesh tube;
  tube.positions = rod.positions;
  for (const Triangle& t : rod.triangles)
    if (std::abs(glm::normalize(crossOf(rod.positions, t)).z) < 1e-6) tube.triangles.push_back(t);
  ASSERT_EQ(tube.triangles.size(), size_t(2 * 6 * 4));  // 2·sides·(rings − 1)
  const Mesh turned = rotated(tube, {0, 0, 1}, 0.7);
  const MeshPair pair = pairOf(tube, turned);
  const VertexNormals paper = vertexNormals(pair, NormalWeighting::AreaTurn);
  const VertexNormals area = vertexNormals(pair, NormalWeighting::Area);
  EXPECT_EQ(paper.missing, 0u);
  for (size_t i = 0; i < tube.positions.size(); ++i) {
    expectVecNear(paper.initial[i], area.initial[i], 1e-5, "initial " + std::to_string(i));
    expectVecNear(paper.target[i], area.target[i], 1e-5, "target " + std::to_string(i));
  }
}

TEST(Normals, PaperWeightsFromTheFormulaOnATurnedRod) {
  // The closed rod turned by 0.7 about an oblique axis: faces turn by different
  // angles γ_i (see above). Expected n1 = normalise(Σ (A_i/A_max)·(γ_i/π)·n_i)
  // over the vertex's faces, with γ_i = arccos(n_i·n'_i) from the test's own
  // face normals on both shapes.
  const Mesh rod = rodMesh(6, 5, 1.0, 4.0);
  const Mesh turned = rotated(rod, {1, 2, 3}, 0.7, {0.5, 0, 1});
  const VertexNormals n = vertexNormals(pairOf(rod, turned), NormalWeighting::AreaTurn);
  EXPECT_EQ(n.missing, 0u);
  for (uint32_t v = 0; v < rod.positions.size(); ++v) {
    double amax = 0.0;
    for (const Triangle& t : rod.triangles)
      if (t[0] == v || t[1] == v || t[2] == v)
        amax = std::max(amax, glm::length(crossOf(rod.positions, t)));
    glm::dvec3 sum1(0.0), sum2(0.0);
    for (const Triangle& t : rod.triangles) {
      if (t[0] != v && t[1] != v && t[2] != v) continue;
      const glm::dvec3 a = crossOf(rod.positions, t), b = crossOf(turned.positions, t);
      const double gamma = std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
      const double w = glm::length(a) / amax * gamma / kPi;  // same area on both shapes
      sum1 += w * glm::normalize(a);
      sum2 += w * glm::normalize(b);
    }
    expectVecNear(n.initial[v], glm::normalize(sum1), 1e-5, "initial " + std::to_string(v));
    expectVecNear(n.target[v], glm::normalize(sum2), 1e-5, "target " + std::to_string(v));
  }
}

TEST(Normals, UnitOrZero) {
  const Mesh rod = rodMesh(5, 4, 1.0, 3.0);
  const Mesh twist = twisted(rod, 1.0, 3.0);
  const MeshPair pair = pairOf(rod, twist);
  for (NormalWeighting w : {NormalWeighting::AreaTurn, NormalWeighting::Gouraud,
                            NormalWeighting::Angle, NormalWeighting::Area}) {
    const VertexNormals n = vertexNormals(pair, w);
    ASSERT_EQ(n.initial.size(), rod.positions.size());
    ASSERT_EQ(n.target.size(), rod.positions.size());
    size_t zero = 0;
    for (size_t i = 0; i < n.initial.size(); ++i) {
      for (const glm::dvec3& v : {n.initial[i], n.target[i]}) {
        const double len = glm::length(v);
        EXPECT_TRUE(len == 0.0 || std::abs(len - 1.0) < 1e-9) << len;
      }
      zero += glm::length(n.initial[i]) == 0.0 || glm::length(n.target[i]) == 0.0;
    }
    EXPECT_EQ(n.missing, zero) << toString(w);
  }
}

TEST(Normals, IsolatedAndDegenerateVerticesAreMissing) {
  // Vertex 3 is isolated; vertex 4..6 form a zero-area triangle. With Gouraud
  // neither has a normal.
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}};
  m.triangles = {{0, 1, 2}, {4, 5, 6}};
  const VertexNormals n = vertexNormals(pairOf(m, m), NormalWeighting::Gouraud);
  expectVecNear(n.initial[0], {0, 0, 1}, 1e-12);
  for (int v : {3, 4, 5, 6}) EXPECT_EQ(glm::length(n.initial[v]), 0.0) << v;
  EXPECT_EQ(n.missing, 4u);
}

TEST(Normals, CancellingFacesGiveNoNormal) {
  // Two copies of one triangle with opposite windings: normals +z and −z
  // cancel at every vertex → zero, missing (Gouraud, Area, Angle alike).
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 1}};
  for (NormalWeighting w :
       {NormalWeighting::Gouraud, NormalWeighting::Area, NormalWeighting::Angle}) {
    const VertexNormals n = vertexNormals(pairOf(m, m), w);
    EXPECT_EQ(n.missing, 3u) << toString(w);
    for (const auto& v : n.initial) EXPECT_EQ(glm::length(v), 0.0) << toString(w);
  }
}

// --- parsing ----------------------------------------------------------------

TEST(Normals, ParseNormalWeighting) {
  NormalWeighting w = NormalWeighting::Gouraud;
  ASSERT_TRUE(parseNormalWeighting("paper", &w));
  EXPECT_EQ(w, NormalWeighting::AreaTurn);
  ASSERT_TRUE(parseNormalWeighting("gouraud", &w));
  EXPECT_EQ(w, NormalWeighting::Gouraud);
  ASSERT_TRUE(parseNormalWeighting("angle", &w));
  EXPECT_EQ(w, NormalWeighting::Angle);
  ASSERT_TRUE(parseNormalWeighting("area", &w));
  EXPECT_EQ(w, NormalWeighting::Area);
  for (const char* bad : {"", "foo", "areas", "paper ", " angle", "gouraud2"})
    EXPECT_FALSE(parseNormalWeighting(bad, &w)) << "'" << bad << "'";
  // Round trip through toString.
  for (NormalWeighting x : {NormalWeighting::AreaTurn, NormalWeighting::Gouraud,
                            NormalWeighting::Angle, NormalWeighting::Area}) {
    NormalWeighting y;
    ASSERT_TRUE(parseNormalWeighting(toString(x), &y)) << toString(x);
    EXPECT_EQ(x, y);
  }
}

}  // namespace
}  // namespace morph
