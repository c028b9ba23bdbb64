// Smooth vertex normals: the CPU reference of the GPU normals pass.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "morph/shapes.h"
#include "morph/smooth_normals.h"

namespace morph {
namespace {

TEST(SmoothNormals, VertexFacesListsEachIncidentTriangleOnceInOrder) {
  // Two triangles sharing the edge 1–2, and a degenerate one (3, 3, 0).
  const std::vector<Triangle> t = {{0, 1, 2}, {2, 1, 3}, {3, 3, 0}};
  const VertexFaces vf = buildVertexFaces(5, t);
  EXPECT_EQ(vf.offsets, (std::vector<uint32_t>{0, 2, 4, 6, 8, 8}));
  EXPECT_EQ(vf.faces, (std::vector<uint32_t>{0, 2, 0, 1, 0, 1, 1, 2}));
}

TEST(SmoothNormals, CubeNormalsAreUnitAndFaceOutward) {
  // On cubeMesh(2) every face's centre vertex sees four coplanar triangles:
  // its normal is the face's. A corner sees its three faces with equal total
  // area per face only if their triangles split evenly — they do not in
  // general, so check only that a corner's normal is in the octant and unit.
  const Mesh cube = cubeMesh(2);
  const VertexFaces vf = buildVertexFaces(cube.positions.size(), cube.triangles);
  std::vector<glm::vec3> n(cube.positions.size());
  smoothNormals(cube.positions.data(), cube.triangles, vf, n.data());
  for (size_t v = 0; v < n.size(); ++v) {
    const glm::vec3 p = cube.positions[v];
    EXPECT_NEAR(glm::length(n[v]), 1.0f, 1e-6f);
    const int zeros = (p.x == 0.0f) + (p.y == 0.0f) + (p.z == 0.0f);
    if (zeros == 2) EXPECT_LT(glm::length(n[v] - p), 1e-6f) << "face centre " << v;  // p is the unit face normal
    for (int k = 0; k < 3; ++k)
      if (p[k] != 0.0f) EXPECT_GT(n[v][k] * p[k], 0.0f) << "vertex " << v << " axis " << k;
  }
}

TEST(SmoothNormals, CapsuleNormalsAreRadial) {
  // On the cylinder part of a capsule the surface normal is radial; the
  // area-weighted average of the flat facets around a ring vertex is radial
  // too by the ring's symmetry (to float precision).
  const Mesh capsule = capsuleMesh(32, 10, 4, 0.5, 3.0);
  const VertexFaces vf = buildVertexFaces(capsule.positions.size(), capsule.triangles);
  std::vector<glm::vec3> n(capsule.positions.size());
  smoothNormals(capsule.positions.data(), capsule.triangles, vf, n.data());
  size_t checked = 0;
  for (size_t v = 0; v < n.size(); ++v) {
    const glm::vec3 p = capsule.positions[v];
    if (p.z < 0.5f || p.z > 2.5f) continue;  // rings strictly inside the cylinder
    const glm::vec3 radial = glm::normalize(glm::vec3(p.x, p.y, 0.0f));
    EXPECT_LT(glm::length(n[v] - radial), 1e-5f) << "vertex " << v;
    ++checked;
  }
  EXPECT_GT(checked, 100u);
}

TEST(SmoothNormals, IsolatedAndDegenerateVerticesGetZero) {
  const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {5, 5, 5}};
  const std::vector<Triangle> t = {{0, 1, 2}};  // collinear: zero area
  const VertexFaces vf = buildVertexFaces(p.size(), t);
  std::vector<glm::vec3> n(p.size(), glm::vec3(9.0f));
  smoothNormals(p.data(), t, vf, n.data());
  for (const glm::vec3& x : n) EXPECT_EQ(x, glm::vec3(0.0f));
}

}  // namespace
}  // namespace morph
