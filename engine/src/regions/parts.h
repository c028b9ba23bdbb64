// regions/parts.h — the connected parts of a mesh, each with its own capped
// volume: what per-part transformation planes need (morph/plan.h,
// PlanOptions::per_part_planes; the paper's own "future work" of planes per
// region).
//
// A part is a set of vertices joined by the edges of triangles; a vertex in
// no triangle is a part of its own (with no triangles, hence volume 0). Each
// part keeps its triangles re-indexed to its own vertices and its boundary
// (stages/volume.h), so that its capped volume costs O(its size).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "morph/mesh.h"
#include "stages/volume.h"

namespace morph {

struct MeshPart {
  std::vector<uint32_t> vertices;    ///< global indices, ascending
  std::vector<Triangle> triangles;   ///< indices into `vertices`
  Boundary boundary;                 ///< of `triangles`
};

struct MeshParts {
  std::vector<MeshPart> parts;       ///< ordered by their smallest vertex index
  std::vector<uint32_t> part_of;     ///< part of every vertex
};

/// The parts of a mesh of `vertex_count` vertices. O(V + T α(V)).
MeshParts findParts(size_t vertex_count, const std::vector<Triangle>& triangles);

/// The capped volume (stages/volume.h cappedVolume) of one part with the
/// global `positions`.
double partVolume(const MeshPart& part, const std::vector<glm::vec3>& positions);

}  // namespace morph
