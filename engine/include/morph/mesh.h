// morph/mesh.h — triangle meshes and the mesh pair a morph runs between.
//
// Data flow: files (morph/io.h) → Mesh, Mesh → validatePair → MeshPair →
// buildPlan (morph/plan.h) → evaluate (morph/evaluate.h).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "morph/status.h"

namespace morph {

/// π in double precision: the one definition of the project.
inline constexpr double kPi = 3.14159265358979323846;

/// Three vertex indices, counter-clockwise seen from outside for a closed mesh.
using Triangle = std::array<uint32_t, 3>;

/// An indexed triangle mesh. Positions are float, as in files and on the GPU.
struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<Triangle> triangles;
};

/// What validation found that is allowed but worth reporting.
struct PairDiagnostics {
  /// Triangles with a repeated index or zero area in the initial or the
  /// target mesh. They are kept: they contribute nothing to normals or volume.
  size_t degenerate_triangles = 0;
  /// Vertices used by no triangle. They are kept and move linearly.
  size_t isolated_vertices = 0;
  /// Triangles with the same three vertices as an earlier one (in any order
  /// or orientation). They are kept and count as often as they appear in
  /// normals and volume: the file says the surface is there twice.
  size_t duplicate_triangles = 0;
  /// Edges shared by more than two triangles (counted once each; triangles
  /// with a repeated index have no edges here). Allowed: the method needs no
  /// manifold; the capped volume of such a mesh is the sum over its
  /// triangles as given, and the boundary (edges used once) is as for any mesh.
  size_t non_manifold_edges = 0;
};

/// Two meshes with one connectivity: the initial shape (`from`) and the
/// target shape (`to`), vertex i of one corresponding to vertex i of the other.
/// Only validatePair makes one, so every MeshPair satisfies its checks.
struct MeshPair {
  std::vector<glm::vec3> from;
  std::vector<glm::vec3> to;
  std::vector<Triangle> triangles;
  PairDiagnostics diagnostics;

  size_t vertexCount() const { return from.size(); }
};

/// Checks one mesh on its own: at least one vertex and one triangle, every
/// index < vertex count, every coordinate finite. The message names the first
/// offending vertex or triangle.
Status validateMesh(const Mesh& mesh);

/// Checks both meshes (validateMesh) and that they share connectivity: the same
/// vertex count and the same triangles in the same order. On success fills
/// `out` (copying positions and triangles) and counts degenerate triangles and
/// isolated vertices. The messages say "initial mesh: …" / "target mesh: …"
/// where the problem is in one of them.
Status validatePair(const Mesh& from, const Mesh& to, MeshPair* out);

/// Length of the diagonal of the box bounding both shapes of the pair.
double boundingDiagonal(const MeshPair& pair);

}  // namespace morph
