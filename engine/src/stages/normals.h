// stages/normals.h — face and vertex normals (the paper's eq. 2–6).
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "morph/mesh.h"
#include "morph/morph.h"

namespace morph {



/// Unit face normals (T2−T1)×(T3−T1)/|…| (eq. 2) and twice the face areas.
/// A degenerate face gets normal (0,0,0) and area 0.
struct FaceFrames {
  std::vector<glm::dvec3> normals;
  std::vector<double> areas;
};
FaceFrames faceFrames(const std::vector<glm::vec3>& positions,
                      const std::vector<Triangle>& triangles);

/// Vertex normals of both shapes of a pair.
struct VertexNormals {
  std::vector<glm::dvec3> initial;  ///< n1 per vertex (unit, or zero)
  std::vector<glm::dvec3> target;   ///< n2 per vertex (unit, or zero)
  /// Vertices whose normal is zero on either shape: with Paper weighting those
  /// none of whose faces turn (every weight is 0), with any weighting those
  /// whose faces are all degenerate or cancel out. Such a vertex has no normal;
  /// the plan gives it no circle of its own (see morph/plan.h).
  size_t missing = 0;
};

/// Computes n1 (on the initial shape) and n2 (on the target shape) for every
/// vertex with the chosen weighting, in O(V + T). A vertex whose weighted sum
/// is zero (or below 1e-12 of its weight total) gets the zero vector.
VertexNormals vertexNormals(const MeshPair& pair, NormalWeighting weighting);

}  // namespace morph
