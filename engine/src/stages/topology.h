// stages/topology.h — vertex adjacency over edges, for θ stealing (morph/plan.h).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "morph/mesh.h"

namespace morph {

/// Vertex → neighbour lists in compressed (CSR) form: neighbours of v are
/// neighbours[offsets[v] … offsets[v+1]), sorted, without duplicates or v
/// itself. Built in O(V + T log d) with d the largest vertex degree.
struct Adjacency {
  std::vector<uint32_t> offsets;
  std::vector<uint32_t> neighbours;
};

Adjacency buildAdjacency(size_t vertex_count, const std::vector<Triangle>& triangles);

/// Multi-source breadth-first search over edges. For every vertex, a nearest
/// source vertex in edge hops. Where several are equally near in hops, the
/// vertex chooses among the sources already chosen by its neighbours one hop
/// nearer (so choices are inherited along the search, which keeps it linear
/// time): the one nearest to it in space (Euclidean distance at `positions`,
/// when given; distances within a relative 1e-6 count as equal), then the one
/// with the smallest index. The result does not depend on traversal order.
/// Vertices that no source reaches get kNoSource.
struct NearestSource {
  static constexpr uint32_t kNoSource = 0xffffffffu;
  std::vector<uint32_t> source;  ///< per vertex: index of the nearest source
  std::vector<uint32_t> hops;    ///< per vertex: distance in edges (kNoSource if none)
};

NearestSource nearestSources(const Adjacency& adjacency, const std::vector<uint8_t>& is_source,
                             const std::vector<glm::vec3>* positions = nullptr);

}  // namespace morph
