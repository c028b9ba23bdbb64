// Contract tests for morph/mesh.h: validateMesh, validatePair, boundingDiagonal.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "morph/mesh.h"

namespace morph {
namespace {

// A unit right triangle plus a fourth vertex, in the plane z = 0.
Mesh quad() {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// A mesh with many vertices so that "vertex 17" in a message cannot be a
// prefix match of some other number we might have meant.
Mesh fan(int n) {
  Mesh m;
  m.positions.push_back({0, 0, 0});
  for (int i = 0; i < n; ++i) {
    const float a = float(i) * 0.1f;
    m.positions.push_back({std::cos(a), std::sin(a), 0});
  }
  for (int i = 1; i < n; ++i) m.triangles.push_back({0u, uint32_t(i), uint32_t(i + 1)});
  return m;
}

TEST(MeshValidation, GoodMeshPasses) {
  EXPECT_TRUE(validateMesh(quad()).ok());
  EXPECT_TRUE(validateMesh(fan(30)).ok());
}

TEST(MeshValidation, NoVertices) {
  Mesh m;
  m.triangles = {{0, 1, 2}};
  Status s = validateMesh(m);
  EXPECT_FALSE(s.ok());
  EXPECT_TRUE(contains(s.message, "no vertices")) << s.message;
}

TEST(MeshValidation, NoTriangles) {
  Mesh m = quad();
  m.triangles.clear();
  Status s = validateMesh(m);
  EXPECT_FALSE(s.ok());
  EXPECT_TRUE(contains(s.message, "no triangles")) << s.message;
}

TEST(MeshValidation, NaNCoordinateNamesTheVertex) {
  Mesh m = fan(30);
  m.positions[17].y = std::numeric_limits<float>::quiet_NaN();
  Status s = validateMesh(m);
  EXPECT_FALSE(s.ok());
  EXPECT_TRUE(contains(s.message, "vertex 17")) << s.message;
}

TEST(MeshValidation, InfCoordinateNamesTheVertex) {
  Mesh m = fan(30);
  m.positions[23].z = -std::numeric_limits<float>::infinity();
  Status s = validateMesh(m);
  EXPECT_FALSE(s.ok());
  EXPECT_TRUE(contains(s.message, "vertex 23")) << s.message;
}

TEST(MeshValidation, FirstOffendingVertexIsNamed) {
  // Two bad vertices: the message names the first (index 5), not the second.
  Mesh m = fan(30);
  m.positions[5].x = std::numeric_limits<float>::infinity();
  m.positions[19].x = std::numeric_limits<float>::quiet_NaN();
  Status s = validateMesh(m);
  EXPECT_FALSE(s.ok());
  EXPECT_TRUE(contains(s.message, "vertex 5")) << s.message;
  EXPECT_FALSE(contains(s.message, "19")) << s.message;
}

TEST(MeshValidation, IndexOutOfRangeNamesTheTriangle) {
  Mesh m = fan(30);  // 31 vertices, 29 triangles
  m.triangles[12][2] = 31;  // == vertex count: one past the end
  Status s = validateMesh(m);
  EXPECT_FALSE(s.ok());
  EXPECT_TRUE(contains(s.message, "triangle 12")) << s.message;
  // The largest valid index passes.
  m.triangles[12][2] = 30;
  EXPECT_TRUE(validateMesh(m).ok());
}

TEST(MeshValidation, PairMessagesSayWhichMesh) {
  Mesh good = quad();
  Mesh bad = quad();
  bad.positions[2].x = std::numeric_limits<float>::quiet_NaN();
  MeshPair out;

  Status s = validatePair(bad, good, &out);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.message.rfind("initial mesh: ", 0), 0u) << s.message;
  EXPECT_TRUE(contains(s.message, "vertex 2")) << s.message;

  s = validatePair(good, bad, &out);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.message.rfind("target mesh: ", 0), 0u) << s.message;
  EXPECT_TRUE(contains(s.message, "vertex 2")) << s.message;

  Mesh empty;
  s = validatePair(good, empty, &out);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.message.rfind("target mesh: ", 0), 0u) << s.message;
  EXPECT_TRUE(contains(s.message, "no vertices")) << s.message;

  Mesh out_of_range = quad();
  out_of_range.triangles[1][0] = 4;
  s = validatePair(out_of_range, good, &out);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.message.rfind("initial mesh: ", 0), 0u) << s.message;
  EXPECT_TRUE(contains(s.message, "triangle 1")) << s.message;
}

TEST(MeshValidation, PairDifferentVertexCounts) {
  Mesh a = quad();
  Mesh b = quad();
  b.positions.push_back({5, 5, 5});  // isolated but valid on its own
  MeshPair out;
  Status s = validatePair(a, b, &out);
  EXPECT_FALSE(s.ok());
  EXPECT_TRUE(contains(s.message, "vertex count")) << s.message;
}

TEST(MeshValidation, PairDifferentTriangleCounts) {
  Mesh a = quad();
  Mesh b = quad();
  b.triangles.push_back({1, 2, 3});
  MeshPair out;
  Status s = validatePair(a, b, &out);
  EXPECT_FALSE(s.ok());
  EXPECT_TRUE(contains(s.message, "triangle count")) << s.message;
}

TEST(MeshValidation, PairDifferentTrianglesNamesTheTriangle) {
  Mesh a = fan(30);
  Mesh b = fan(30);
  // Same vertices, same count, but triangle 14 has its winding rotated: as
  // an index triple it differs ("the same triangles in the same order").
  b.triangles[14] = {b.triangles[14][1], b.triangles[14][2], b.triangles[14][0]};
  MeshPair out;
  Status s = validatePair(a, b, &out);
  EXPECT_FALSE(s.ok());
  EXPECT_TRUE(contains(s.message, "triangle 14")) << s.message;
}

TEST(MeshValidation, PairCopiesPositionsAndTriangles) {
  Mesh a = quad();
  Mesh b = quad();
  for (auto& p : b.positions) p += glm::vec3(0, 0, 2);
  MeshPair out;
  ASSERT_TRUE(validatePair(a, b, &out).ok());
  ASSERT_EQ(out.vertexCount(), 4u);
  EXPECT_EQ(out.from, a.positions);
  EXPECT_EQ(out.to, b.positions);
  EXPECT_EQ(out.triangles, a.triangles);
  EXPECT_EQ(out.diagnostics.degenerate_triangles, 0u);
  EXPECT_EQ(out.diagnostics.isolated_vertices, 0u);
}

TEST(MeshValidation, DegenerateTrianglesAreCountedAndKept) {
  Mesh a = quad();
  a.positions.push_back({2, 0, 0});  // vertex 4, collinear with 0 and 1
  a.triangles.push_back({0, 0, 1});  // repeated index
  a.triangles.push_back({0, 1, 4});  // (0,0,0),(1,0,0),(2,0,0): zero area
  Mesh b = a;
  MeshPair out;
  Status s = validatePair(a, b, &out);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(out.triangles.size(), 4u);
  EXPECT_EQ(out.diagnostics.degenerate_triangles, 2u);
  EXPECT_EQ(out.diagnostics.isolated_vertices, 0u);
}

TEST(MeshValidation, DegenerateInTargetOnlyIsCounted) {
  // Triangle 1 of the quad, (0, 2, 3), collapses in the target: vertex 3 moves
  // onto the line through vertices 0 and 2 (the diagonal x = y).
  Mesh a = quad();
  Mesh b = quad();
  b.positions[3] = {0.5f, 0.5f, 0};
  MeshPair out;
  ASSERT_TRUE(validatePair(a, b, &out).ok());
  EXPECT_EQ(out.diagnostics.degenerate_triangles, 1u);
}

TEST(MeshValidation, IsolatedVerticesAreCountedAndKept) {
  Mesh a = quad();
  a.positions.push_back({7, 7, 7});
  a.positions.push_back({-3, 0, 1});
  Mesh b = a;
  MeshPair out;
  ASSERT_TRUE(validatePair(a, b, &out).ok());
  EXPECT_EQ(out.vertexCount(), 6u);
  EXPECT_EQ(out.diagnostics.isolated_vertices, 2u);
  EXPECT_EQ(out.diagnostics.degenerate_triangles, 0u);
}

TEST(MeshValidation, DuplicateTrianglesAndNonManifoldEdgesAreCountedAndKept) {
  // The quad (0,1,2), (0,2,3) plus: (2,0,1) and (1,0,2) — the first triangle
  // again, rotated and flipped: 2 duplicates; edges 0-1, 1-2 and 0-2 now have
  // 3, 3 and 4 triangles: 3 non-manifold edges. A fin (0,2,4) off the
  // diagonal adds a 5th triangle to 0-2, which stays one edge.
  Mesh a = quad();
  a.positions.push_back({0.5f, 0.5f, 1});
  a.triangles.push_back({2, 0, 1});
  a.triangles.push_back({1, 0, 2});
  a.triangles.push_back({0, 2, 4});
  Mesh b = a;
  MeshPair out;
  ASSERT_TRUE(validatePair(a, b, &out).ok());
  EXPECT_EQ(out.triangles.size(), 5u);
  EXPECT_EQ(out.diagnostics.duplicate_triangles, 2u);
  EXPECT_EQ(out.diagnostics.non_manifold_edges, 3u);
  // Removing the duplicates leaves only the diagonal 0-2 with 3 triangles.
  a.triangles.erase(a.triangles.begin() + 2, a.triangles.begin() + 4);
  b = a;
  ASSERT_TRUE(validatePair(a, b, &out).ok());
  EXPECT_EQ(out.diagnostics.duplicate_triangles, 0u);
  EXPECT_EQ(out.diagnostics.non_manifold_edges, 1u);
}

TEST(MeshValidation, BoundingDiagonalCoversBothShapes) {
  // from spans [0,1]x[0,1]x{0}; to is the same square moved to z = 2 and
  // x + 3. Box of both: [0,4]x[0,1]x[0,2] → diagonal √(16 + 1 + 4) = √21.
  Mesh a = quad();
  Mesh b = quad();
  for (auto& p : b.positions) p += glm::vec3(3, 0, 2);
  MeshPair out;
  ASSERT_TRUE(validatePair(a, b, &out).ok());
  EXPECT_NEAR(boundingDiagonal(out), std::sqrt(21.0), 1e-12);

  // Same shapes: the unit square's diagonal √2.
  ASSERT_TRUE(validatePair(a, a, &out).ok());
  EXPECT_NEAR(boundingDiagonal(out), std::sqrt(2.0), 1e-12);
}

TEST(MeshValidation, BoundingDiagonalIncludesIsolatedVertices) {
  // An isolated vertex at (0,0,-4) stretches the box to [0,1]x[0,1]x[-4,0]:
  // √(1 + 1 + 16) = √18.
  Mesh a = quad();
  a.positions.push_back({0, 0, -4});
  MeshPair out;
  ASSERT_TRUE(validatePair(a, a, &out).ok());
  EXPECT_NEAR(boundingDiagonal(out), std::sqrt(18.0), 1e-12);
}

}  // namespace
}  // namespace morph
