// morph/smooth_normals.h — smooth (area-weighted) vertex normals of a morphed
// shape, every frame: the CPU reference of the GPU normals pass.
//
// n(v) = normalize(Σ over v's triangles of (b − a) × (c − a)), the cross
// product being twice the area times the unit face normal; a vertex whose sum
// is zero (no triangles, or all degenerate or cancelling) gets (0, 0, 0).
// The triangles of each vertex are summed in the order of a CSR vertex → face
// list, the same order the shader uses, so no float atomics are needed and
// the result does not depend on scheduling.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "morph/mesh.h"

namespace morph {

/// Vertex → incident triangles: faces[offsets[v] … offsets[v+1]), ascending.
/// A triangle with a repeated index is listed once per distinct corner.
struct VertexFaces {
  std::vector<uint32_t> offsets;
  std::vector<uint32_t> faces;
};

VertexFaces buildVertexFaces(size_t vertex_count, const std::vector<Triangle>& triangles);

/// Writes one normal per vertex to `out` (caller-owned, vertex_count of them)
/// for the shape at `positions`.
void smoothNormals(const glm::vec3* positions, const std::vector<Triangle>& triangles,
                   const VertexFaces& vertex_faces, glm::vec3* out);

}  // namespace morph
