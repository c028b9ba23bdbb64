// tests/support/rigid_turn.h — rigid turns as exact references for the tests
// of the methods that must follow them (vertex axes, ARAP, midpoint arcs).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "morph/evaluate.h"
#include "morph/shapes.h"
#include "support/common.h"

namespace morph::test {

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

/// The sense (+1 or −1) in which ARAP turns a one-component closed mesh by
/// an exact half turn about `axis` (arap/arap.h, half turns, rule (a)):
/// +1 when the mesh's first vertex at least 1e-4 of its radius off the plane
/// through its surface centroid perpendicular to `axis` lies on the side
/// `axis` points to. Computed here from the rule's words, not by the engine.
inline double halfTurnSense(const Mesh& mesh, const glm::dvec3& axis) {
  const glm::dvec3 c = surfaceCentroid(mesh), w = glm::normalize(axis);
  double radius = 0.0;
  for (const glm::vec3& p : mesh.positions) radius = std::max(radius, glm::length(glm::dvec3(p) - c));
  for (const glm::vec3& p : mesh.positions) {
    const double off = glm::dot(w, glm::dvec3(p) - c);
    if (std::abs(off) >= 1e-4 * radius) return off > 0.0 ? 1.0 : -1.0;
  }
  ADD_FAILURE() << "no vertex off the plane: rule (a) does not apply";
  return 1.0;
}

/// A rigid turn as a test case: by `degrees` about `axis` through `origin`.
struct RigidTurn {
  glm::dvec3 axis;
  double degrees;
  glm::dvec3 origin;
};

/// Rigid turns of exactly 180° and of 179.9° (just outside ARAP's half-turn
/// tolerance) about oblique and coordinate axes, through off-centre points
/// and the origin (the turn about z through the origin is exact in float:
/// (x, y, z) → (−x, −y, z); (−1, −2, −3) makes the same target as (1, 2, 3),
/// and must be taken the same way).
inline std::vector<RigidTurn> halfTurnCases() {
  return {{{1, 2, 3}, 180, {2.0, -1.0, 0.5}},   {{-1, -2, -3}, 180, {2.0, -1.0, 0.5}},
          {{1, 2, 3}, 179.9, {2.0, -1.0, 0.5}}, {{-2, 1, 0.5}, 179.9, {0.0, 0.0, 0.0}},
          {{0, 0, 1}, 180, {0.0, 0.0, 0.0}},    {{0, 1, 0}, 180, {1.5, 0.0, -0.5}},
          {{1, 0, 0}, 179.9, {0.0, 3.0, 0.0}}};
}

/// Largest distance of the plan's uniform evaluation from the exact rigid
/// path (the mesh turned by t·angle about the axis through `origin`), over
/// t = 0, 0.05, …, 1, relative to the pair's bounding diagonal.
inline double planPathError(const Mesh& mesh, const glm::dvec3& axis, double angle, const glm::dvec3& origin,
                            const Plan& plan, const MeshPair& pair) {
  double worst = 0.0;
  for (int k = 0; k <= 20; ++k) {
    const float t = float(k) / 20.0f;
    const std::vector<glm::vec3> got = evaluate(plan, t, Evaluation::Uniform);
    const Mesh want = rotated(mesh, axis, double(t) * angle, origin);
    for (size_t i = 0; i < got.size(); ++i)
      worst = std::max(worst, glm::length(glm::dvec3(got[i]) - glm::dvec3(want.positions[i])));
  }
  return worst / boundingDiagonal(pair);
}

}  // namespace morph::test
