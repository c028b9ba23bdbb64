// Contract tests for stages/volume.h: signedVolume, findBoundary, cappedVolume.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

#include "morph/shapes.h"
#include "stages/volume.h"
#include "stages/topology.h"
#include "morph/shapes.h"

namespace morph {
namespace {

std::vector<glm::vec3> transformed(const std::vector<glm::vec3>& p, float scale,
                                   glm::vec3 shift) {
  std::vector<glm::vec3> out;
  for (const glm::vec3& v : p) out.push_back(v * scale + shift);
  return out;
}

std::vector<Triangle> flipped(std::vector<Triangle> t) {
  for (Triangle& tri : t) std::swap(tri[1], tri[2]);
  return t;
}

glm::vec3 centroid(const Mesh& m, const Triangle& t) {
  return (m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]]) / 3.0f;
}

// The cube's triangles without those whose centroid satisfies `drop`.
template <class Pred>
Mesh without(const Mesh& cube, Pred drop) {
  Mesh m;
  m.positions = cube.positions;
  for (const Triangle& t : cube.triangles)
    if (!drop(centroid(cube, t))) m.triangles.push_back(t);
  return m;
}

bool onTop(glm::vec3 c) { return c.z > 1.0f - 1e-5f; }
bool onBottom(glm::vec3 c) { return c.z < -1.0f + 1e-5f; }
bool onFront(glm::vec3 c) { return c.y < -1.0f + 1e-5f; }

// --- signedVolume -----------------------------------------------------------

TEST(Volume, CubeVolume) {
  // cubeMesh spans [-1,1]^3: edge 2, volume 2^3 = 8, positive (CCW outside).
  for (int n : {1, 2, 3}) {
    const Mesh cube = cubeMesh(n);
    EXPECT_NEAR(signedVolume(cube.positions, cube.triangles), 8.0, 1e-5) << "n=" << n;
  }
  // Scaled by 1/2: [-½,½]^3, the unit cube, volume 1.
  const Mesh cube = cubeMesh(1);
  EXPECT_NEAR(signedVolume(transformed(cube.positions, 0.5f, {}), cube.triangles), 1.0, 1e-6);
  // Scaled by 3: volume scales by 3^3 → 216.
  EXPECT_NEAR(signedVolume(transformed(cube.positions, 3.0f, {}), cube.triangles), 216.0,
              1e-4);
}

TEST(Volume, OrientationFlipNegates) {
  const Mesh cube = cubeMesh(2);
  EXPECT_NEAR(signedVolume(cube.positions, flipped(cube.triangles)), -8.0, 1e-5);
}

TEST(Volume, ClosedMeshIsTranslationInvariant) {
  // For a closed mesh Σ a·(b×c)/6 is the enclosed volume wherever the origin is.
  const Mesh cube = cubeMesh(2);
  const auto moved = transformed(cube.positions, 1.0f, {10.0f, -5.0f, 3.0f});
  EXPECT_NEAR(signedVolume(moved, cube.triangles), 8.0, 1e-4);
}

TEST(Volume, DegenerateTrianglesContributeZero) {
  Mesh cube = cubeMesh(1);
  cube.triangles.push_back({0, 0, 1});  // repeated index
  cube.triangles.push_back({2, 3, 3});
  EXPECT_NEAR(signedVolume(cube.positions, cube.triangles), 8.0, 1e-6);
}

TEST(Volume, SingleTetrahedron) {
  // Tetrahedron (0, e1, e2, e3): volume 1/6. Faces CCW seen from outside:
  // (0,2,1) bottom z=0 (normal −z), (0,1,3) y=0 (normal −y), (0,3,2) x=0
  // (normal −x), (1,2,3) slanted (normal (1,1,1)).
  const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const std::vector<Triangle> t = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  EXPECT_NEAR(signedVolume(p, t), 1.0 / 6.0, 1e-12);
  EXPECT_TRUE(findBoundary(4, t).closed());
}

TEST(Volume, OpenCubeSignedVolumeDependsOnOrigin) {
  // Cube without its top face. Σ a·(b×c)/6 over the remaining faces equals the
  // closed cube's 8 minus the top face's contribution, which is the signed
  // cone from the origin over it: (1/3)·area·(n·a) = (1/3)·4·z_top.
  // With the origin at the centre z_top = 1 → 8 − 4/3 = 20/3; moved by
  // (10, −5, 3), z_top = 4 → 8 − 16/3 = 8/3.
  const Mesh open = without(cubeMesh(2), onTop);
  EXPECT_NEAR(signedVolume(open.positions, open.triangles), 20.0 / 3.0, 1e-5);
  const auto moved = transformed(open.positions, 1.0f, {10.0f, -5.0f, 3.0f});
  EXPECT_NEAR(signedVolume(moved, open.triangles), 8.0 / 3.0, 1e-4);
}

// --- findBoundary -----------------------------------------------------------

TEST(Volume, ClosedMeshHasNoBoundary) {
  for (int n : {1, 3}) {
    const Mesh cube = cubeMesh(n);
    const Boundary b = findBoundary(cube.positions.size(), cube.triangles);
    EXPECT_TRUE(b.closed());
    EXPECT_EQ(b.edges.size(), 0u);
    EXPECT_EQ(b.componentCount(), 0u);
  }
}

TEST(Volume, OneSquareHole) {
  // Removing a face made of n×n quads leaves a square loop of n segments per
  // side: 4n boundary edges through 4n distinct vertices, all at z = 1.
  for (int n : {1, 2, 3}) {
    const Mesh open = without(cubeMesh(n), onTop);
    const Boundary b = findBoundary(open.positions.size(), open.triangles);
    EXPECT_FALSE(b.closed());
    EXPECT_EQ(b.edges.size(), size_t(4 * n)) << "n=" << n;
    ASSERT_EQ(b.componentCount(), 1u);
    ASSERT_EQ(b.edge_component.size(), b.edges.size());
    for (uint32_t c : b.edge_component) EXPECT_EQ(c, 0u);
    ASSERT_EQ(b.component_offsets.size(), 2u);
    EXPECT_EQ(b.component_offsets[0], 0u);
    EXPECT_EQ(b.component_offsets[1], uint32_t(4 * n));
    std::set<uint32_t> distinct(b.component_vertices.begin(), b.component_vertices.end());
    EXPECT_EQ(distinct.size(), b.component_vertices.size());
    for (uint32_t v : b.component_vertices) EXPECT_FLOAT_EQ(open.positions[v].z, 1.0f);
    // Every boundary edge is a directed edge of some remaining triangle whose
    // reverse is in none.
    for (const auto& e : b.edges) {
      bool forward = false, reverse = false;
      for (const Triangle& t : open.triangles)
        for (int k = 0; k < 3; ++k) {
          if (t[k] == e[0] && t[(k + 1) % 3] == e[1]) forward = true;
          if (t[k] == e[1] && t[(k + 1) % 3] == e[0]) reverse = true;
        }
      EXPECT_TRUE(forward);
      EXPECT_FALSE(reverse);
    }
  }
}

TEST(Volume, TwoSeparateHolesAreTwoComponents) {
  const int n = 2;
  const Mesh open = without(cubeMesh(n), [](glm::vec3 c) { return onTop(c) || onBottom(c); });
  const Boundary b = findBoundary(open.positions.size(), open.triangles);
  EXPECT_EQ(b.edges.size(), size_t(8 * n));
  ASSERT_EQ(b.componentCount(), 2u);
  // Each component: 4n edges, 4n vertices, all on one of the planes z = ±1.
  size_t per[2] = {0, 0};
  for (uint32_t c : b.edge_component) {
    ASSERT_LT(c, 2u);
    ++per[c];
  }
  EXPECT_EQ(per[0], size_t(4 * n));
  EXPECT_EQ(per[1], size_t(4 * n));
  for (size_t k = 0; k < 2; ++k) {
    const uint32_t lo = b.component_offsets[k], hi = b.component_offsets[k + 1];
    EXPECT_EQ(hi - lo, uint32_t(4 * n));
    const float z = open.positions[b.component_vertices[lo]].z;
    EXPECT_FLOAT_EQ(std::abs(z), 1.0f);
    for (uint32_t i = lo; i < hi; ++i)
      EXPECT_FLOAT_EQ(open.positions[b.component_vertices[i]].z, z);
  }
  // Edge components agree with the vertex sets.
  for (size_t i = 0; i < b.edges.size(); ++i) {
    const uint32_t k = b.edge_component[i];
    const auto first = b.component_vertices.begin() + b.component_offsets[k];
    const auto last = b.component_vertices.begin() + b.component_offsets[k + 1];
    EXPECT_NE(std::find(first, last, b.edges[i][0]), last);
    EXPECT_NE(std::find(first, last, b.edges[i][1]), last);
  }
}

TEST(Volume, AdjacentHolesMerge) {
  // Top and front faces removed: one hole. Of the 4n + 4n loop edges the n
  // segments of the shared cube edge lose both triangles and are no boundary
  // at all: 8n − 2n = 6n boundary edges, one component, 6n vertices.
  const int n = 2;
  const Mesh open = without(cubeMesh(n), [](glm::vec3 c) { return onTop(c) || onFront(c); });
  const Boundary b = findBoundary(open.positions.size(), open.triangles);
  EXPECT_EQ(b.edges.size(), size_t(6 * n));
  EXPECT_EQ(b.componentCount(), 1u);
  EXPECT_EQ(b.component_vertices.size(), size_t(6 * n));
}

TEST(Volume, HolesSharingOnlyAVertexAreOneComponent) {
  // cubeMesh(2): remove the top quads [0,1]² and [-1,0]²; they touch only at
  // the top centre (0,0,1). 4 + 4 edges; they share a vertex → one component
  // with 4 + 4 − 1 = 7 distinct vertices.
  const Mesh open = without(cubeMesh(2), [](glm::vec3 c) {
    return onTop(c) && ((c.x > 0 && c.y > 0) || (c.x < 0 && c.y < 0));
  });
  const Boundary b = findBoundary(open.positions.size(), open.triangles);
  EXPECT_EQ(b.edges.size(), 8u);
  EXPECT_EQ(b.componentCount(), 1u);
  EXPECT_EQ(b.component_vertices.size(), 7u);
  // Capped volume: the 7 vertices lie in z = 1, so their centroid does too and
  // the fan over each closed loop is planar with the loop's own signed area:
  // the caps fill exactly the two squares → 8.
  EXPECT_NEAR(cappedVolume(open.positions, open.triangles, b), 8.0, 1e-5);
}

TEST(Volume, EdgeUsedTwiceInOneDirectionCountsTwice) {
  // Triangles (0,1,2) and (0,1,3) both hold 0→1 and nothing holds 1→0: with
  // multiplicity all 6 directed edges are boundary edges, in one component
  // (they all chain through vertices 0 and 1) with 4 vertices.
  const std::vector<Triangle> t = {{0, 1, 2}, {0, 1, 3}};
  const Boundary b = findBoundary(4, t);
  EXPECT_EQ(b.edges.size(), 6u);
  size_t zero_one = 0;
  for (const auto& e : b.edges) zero_one += (e[0] == 0 && e[1] == 1);
  EXPECT_EQ(zero_one, 2u);
  EXPECT_EQ(b.componentCount(), 1u);
  EXPECT_EQ(b.component_vertices.size(), 4u);
}

// --- cappedVolume -----------------------------------------------------------

TEST(Volume, CappedEqualsSignedForClosed) {
  const Mesh cube = cubeMesh(3);
  const Boundary b = findBoundary(cube.positions.size(), cube.triangles);
  const auto moved = transformed(cube.positions, 1.5f, {2.0f, 1.0f, -7.0f});
  EXPECT_NEAR(cappedVolume(moved, cube.triangles, b), signedVolume(moved, cube.triangles),
              1e-9);
  EXPECT_NEAR(cappedVolume(moved, cube.triangles, b), 8.0 * 1.5 * 1.5 * 1.5, 1e-4);
}

TEST(Volume, CappedOpenCubeIsTheClosedCube) {
  // The hole is the square z = 1, |x|,|y| ≤ 1; its boundary vertices'
  // centroid is (0,0,1) (the loop is symmetric), in the hole's plane. The fan
  // (b, a, centroid) over the loop is planar and covers the square exactly
  // once with outward orientation (opposite to the side triangles' edges a→b),
  // so it restores the removed face: capped volume = 8 — and, since the cap
  // moves with the mesh, the same after any translation (unlike signedVolume,
  // which is 20/3 and 8/3 for these two placements: see above).
  for (int n : {1, 2, 3}) {
    const Mesh open = without(cubeMesh(n), onTop);
    const Boundary b = findBoundary(open.positions.size(), open.triangles);
    EXPECT_NEAR(cappedVolume(open.positions, open.triangles, b), 8.0, 1e-5) << "n=" << n;
    const auto moved = transformed(open.positions, 1.0f, {10.0f, -5.0f, 3.0f});
    EXPECT_NEAR(cappedVolume(moved, open.triangles, b), 8.0, 1e-4) << "n=" << n;
    // Scaling by s scales the capped volume by s³.
    const auto scaled = transformed(open.positions, 2.0f, {0.5f, 0.25f, -1.0f});
    EXPECT_NEAR(cappedVolume(scaled, open.triangles, b), 64.0, 1e-4) << "n=" << n;
  }
}

TEST(Volume, CappedBoxWithTwoHoles) {
  // A tube: top and bottom removed; each planar square hole is capped by its
  // own fan (two components, each with its own centroid (0,0,±1)) → 8.
  const Mesh open =
      without(cubeMesh(2), [](glm::vec3 c) { return onTop(c) || onBottom(c); });
  const Boundary b = findBoundary(open.positions.size(), open.triangles);
  EXPECT_NEAR(cappedVolume(open.positions, open.triangles, b), 8.0, 1e-5);
  const auto moved = transformed(open.positions, 1.0f, {-3.0f, 4.0f, 9.0f});
  EXPECT_NEAR(cappedVolume(moved, open.triangles, b), 8.0, 1e-4);
  // Had both holes been one component, the shared centroid (0,0,0) would cap
  // with two pyramids of volume (1/3)·4·1 each pointing inwards: 8 − 8/3.
  // The per-component caps must not give that.
  EXPECT_GT(std::abs(cappedVolume(open.positions, open.triangles, b) - 16.0 / 3.0), 1.0);
}

TEST(Volume, CappedOpenPyramidWithSkewHole) {
  // Four triangles (a_k, a_{k+1}, apex) with apex (0,0,H) and the loop
  // a = (1,0,0), (0,1,h), (−1,0,0), (0,−1,h): a skew (non-planar) hole for
  // h ≠ 0. Its centroid is c = (0,0,h/2). The capped solid is the union of the
  // four tetrahedra (c, a_k, a_{k+1}, apex); with A = a_k − c, B = a_{k+1} − c
  // and apex − c = (0,0,k), k = H − h/2, each has volume
  // det[A; B; (0,0,k)]/6 = k·(A_x B_y − A_y B_x)/6 = k·1/6 (e.g. A = (1,0,−h/2),
  // B = (0,1,h/2)); total 4k/6 = 2(H − h/2)/3. For h = 0 that is the pyramid
  // (1/3)·base·H with the base a diamond of area 2. Winding: (a0, a1, apex) has
  // normal (H, H, 1) for h = 0, outward → positive.
  for (double h : {0.0, 0.5, -0.3}) {
    const double H = 2.0;
    const std::vector<glm::vec3> p = {{1, 0, 0}, {0, 1, float(h)}, {-1, 0, 0},
                                      {0, -1, float(h)}, {0, 0, float(H)}};
    const std::vector<Triangle> t = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
    const Boundary b = findBoundary(5, t);
    ASSERT_EQ(b.edges.size(), 4u);
    ASSERT_EQ(b.componentCount(), 1u);
    const double want = 2.0 * (H - h / 2.0) / 3.0;
    EXPECT_NEAR(cappedVolume(p, t, b), want, 1e-6) << "h=" << h;
    const auto moved = transformed(p, 1.0f, {5.0f, 6.0f, -2.0f});
    EXPECT_NEAR(cappedVolume(moved, t, b), want, 1e-5) << "h=" << h;
    // Reversed winding: negated.
    EXPECT_NEAR(cappedVolume(p, flipped(t), findBoundary(5, flipped(t))), -want, 1e-6);
  }
}

TEST(Volume, CappedSingleTriangleIsFlat) {
  // One triangle: its cap is the same triangle reversed (a fan to its
  // centroid, in its plane) — a flat closed surface, volume 0, wherever it is;
  // while signedVolume of the lone triangle is a·(b×c)/6 = 1/6 here.
  const std::vector<glm::vec3> p = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const std::vector<Triangle> t = {{0, 1, 2}};
  EXPECT_NEAR(signedVolume(p, t), 1.0 / 6.0, 1e-7);
  const Boundary b = findBoundary(3, t);
  EXPECT_EQ(b.edges.size(), 3u);
  EXPECT_EQ(b.componentCount(), 1u);
  EXPECT_NEAR(cappedVolume(p, t, b), 0.0, 1e-7);
}

}  // namespace
}  // namespace morph

namespace morph {
namespace {

// The adjacency-based boundary finder gives exactly what the sorting one does,
// on closed, open, multi-hole and non-manifold inputs.
TEST(Volume, BoundaryFromAdjacencyEqualsSorted) {
  std::vector<Mesh> meshes = {cubeMesh(3), capsuleMesh(8, 6, 3, 0.5, 2.0)};
  Mesh open = cubeMesh(4);
  open.triangles.erase(open.triangles.begin() + 10, open.triangles.begin() + 40);
  meshes.push_back(open);
  Mesh doubled = cubeMesh(1);
  doubled.triangles.push_back(doubled.triangles[0]);  // an edge used twice one way
  meshes.push_back(doubled);
  for (const Mesh& m : meshes) {
    const Boundary a = findBoundary(m.positions.size(), m.triangles);
    const Boundary b = findBoundary(buildAdjacency(m.positions.size(), m.triangles), m.triangles);
    EXPECT_EQ(a.edges, b.edges);
    EXPECT_EQ(a.edge_component, b.edge_component);
    EXPECT_EQ(a.component_vertices, b.component_vertices);
    EXPECT_EQ(a.component_offsets, b.component_offsets);
  }
}

}  // namespace
}  // namespace morph
