// tests/rigid_turn.h — rigid turns as exact references for the tests of the
// methods that must follow them (vertex axes, ARAP, midpoint arcs).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "morph/evaluate.h"
#include "morph/shapes.h"

namespace morph::test {

constexpr double kPi = 3.14159265358979323846;

/// The validated pair (a failure is a test failure).
inline MeshPair pairOf(const Mesh& a, const Mesh& b) {
  MeshPair pair;
  EXPECT_TRUE(validatePair(a, b, &pair).ok());
  return pair;
}

/// A turn by `degrees` about `axis` (any length), as a test parameter.
struct Turn {
  glm::dvec3 axis;
  double degrees;
};

/// The area-weighted centroid of a mesh's surface, computed on its own.
inline glm::dvec3 surfaceCentroid(const Mesh& mesh) {
  glm::dvec3 sum(0.0);
  double area = 0.0;
  for (const Triangle& t : mesh.triangles) {
    const glm::dvec3 a(mesh.positions[t[0]]), b(mesh.positions[t[1]]), c(mesh.positions[t[2]]);
    const double w = 0.5 * glm::length(glm::cross(b - a, c - a));
    sum += w * (a + b + c) / 3.0;
    area += w;
  }
  return sum / area;
}

/// Largest distance of the plan's uniform evaluation from the exact rigid
/// path (the mesh turned by t·angle about the axis through `origin`), over
/// t = 0, 0.05, …, 1, relative to the pair's bounding diagonal.
inline double planPathError(const Mesh& mesh, const glm::dvec3& axis, double angle, const glm::dvec3& origin,
                            const Plan& plan, const MeshPair& pair) {
  double worst = 0.0;
  for (int k = 0; k <= 20; ++k) {
    const float t = float(k) / 20.0f;
    const std::vector<glm::vec3> got = evaluate(plan, t, Method::Uniform);
    const Mesh want = rotated(mesh, axis, double(t) * angle, origin);
    for (size_t i = 0; i < got.size(); ++i)
      worst = std::max(worst, glm::length(glm::dvec3(got[i]) - glm::dvec3(want.positions[i])));
  }
  return worst / boundingDiagonal(pair);
}

}  // namespace morph::test
