// stages/volume.h — the signed volume of a triangle mesh (the paper's eq. 1).
#pragma once

#include <array>
#include <vector>

#include <glm/vec3.hpp>

#include "morph/mesh.h"

namespace morph {

/// Σ a·(b×c)/6 over the triangles (eq. 1), summed in double. Exact volume for a
/// closed, consistently oriented mesh (positive when the triangles wind
/// counter-clockwise seen from outside); for an open mesh it depends on where
/// the origin is. Degenerate triangles contribute zero.
double signedVolume(const std::vector<glm::vec3>& positions,
                    const std::vector<Triangle>& triangles);

/// The boundary of a mesh, prepared once so that capped volumes of many shapes
/// with the same connectivity cost one pass each.
///
/// A boundary edge is a directed edge (a→b) of a triangle whose reverse (b→a)
/// belongs to no triangle, counted with multiplicity (an edge used twice in the
/// same direction and never reversed is two boundary edges). Boundary edges are
/// grouped into components: edges that share a vertex are in one component.
struct Boundary {
  /// Boundary edges (a, b) as they appear in their triangle.
  std::vector<std::array<uint32_t, 2>> edges;
  /// edge_component[i]: component of edges[i], in 0 … component_count−1.
  std::vector<uint32_t> edge_component;
  /// Distinct vertices of each component, concatenated; component k owns
  /// component_vertices[component_offsets[k] … component_offsets[k+1]).
  std::vector<uint32_t> component_vertices;
  std::vector<uint32_t> component_offsets;

  size_t componentCount() const {
    return component_offsets.empty() ? 0 : component_offsets.size() - 1;
  }
  bool closed() const { return edges.empty(); }
};

/// Finds the boundary of a mesh in O(V + T log T).
Boundary findBoundary(size_t vertex_count, const std::vector<Triangle>& triangles);

struct Adjacency;  // stages/topology.h
/// The same from the mesh's adjacency (built from the same triangles), in
/// O(V + T log d) without sorting: the result is identical.
Boundary findBoundary(const Adjacency& adjacency, const std::vector<Triangle>& triangles);

/// The volume of the mesh with every boundary component capped by a fan from
/// each boundary edge (b, a, centroid) to the centroid of that component's
/// vertices, taken at `positions`. For a closed mesh this equals signedVolume.
/// This is what "volume" means for open meshes (faces open at the neck, eyes
/// and mouth) everywhere in the project: the caps move with the shape, so the
/// value is independent of where the origin is.
double cappedVolume(const std::vector<glm::vec3>& positions,
                    const std::vector<Triangle>& triangles, const Boundary& boundary);

/// The same with the tetrahedra taken from `apex` (any point gives the same
/// value in exact arithmetic; one near the shape keeps the double sum
/// precise): for callers that measure many shapes of one pair.
double cappedVolume(const std::vector<glm::vec3>& positions, const std::vector<Triangle>& triangles,
                    const Boundary& boundary, const glm::dvec3& apex);

}  // namespace morph
