#include "stages/volume.h"

#include "stages/topology.h"

#include <algorithm>
#include <numeric>

#include <glm/geometric.hpp>
#include "stages/union_find.h"

namespace morph {
namespace {

double tet(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  return glm::dot(a, glm::cross(b, c));
}

using detail::findRoot;

}  // namespace

// Groups boundary edges into components of the boundary-edge graph.
static void groupBoundary(size_t vertex_count, Boundary* boundary) {
  Boundary& out = *boundary;
  // Components of the boundary-edge graph (union–find on vertices).
  std::vector<uint32_t> parent(vertex_count);
  std::iota(parent.begin(), parent.end(), 0u);
  for (const auto& e : out.edges) {
    uint32_t ra = findRoot(parent, e[0]), rb = findRoot(parent, e[1]);
    if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
  }
  std::vector<uint32_t> component_of_root(vertex_count, UINT32_MAX);
  std::vector<uint8_t> seen(vertex_count, 0);
  std::vector<std::vector<uint32_t>> members;
  out.edge_component.resize(out.edges.size());
  for (size_t i = 0; i < out.edges.size(); ++i) {
    uint32_t root = findRoot(parent, out.edges[i][0]);
    if (component_of_root[root] == UINT32_MAX) {
      component_of_root[root] = uint32_t(members.size());
      members.emplace_back();
    }
    uint32_t c = component_of_root[root];
    out.edge_component[i] = c;
    for (uint32_t v : out.edges[i]) {
      if (!seen[v]) {
        seen[v] = 1;
        members[c].push_back(v);
      }
    }
  }
  out.component_offsets.push_back(0);
  for (auto& m : members) {
    std::sort(m.begin(), m.end());
    out.component_vertices.insert(out.component_vertices.end(), m.begin(), m.end());
    out.component_offsets.push_back(uint32_t(out.component_vertices.size()));
  }
}

double signedVolume(const std::vector<glm::vec3>& positions,
                    const std::vector<Triangle>& triangles) {
  double sum = 0.0;
  for (const Triangle& t : triangles)
    sum += tet(glm::dvec3(positions[t[0]]), glm::dvec3(positions[t[1]]),
               glm::dvec3(positions[t[2]]));
  return sum / 6.0;
}

Boundary findBoundary(size_t vertex_count, const std::vector<Triangle>& triangles) {
  // Directed edges as sorted integer keys ((min, max) in the high bits, the
  // direction in bit 0); an edge is boundary when its uses in one direction
  // outnumber those in the other. Plain integer keys sort several times faster
  // than records; vertex counts below 2^31 fit, larger ones take the slow path.
  Boundary out;
  auto emit = [&](uint64_t key, int balance) {
    const uint32_t lo = uint32_t(key >> 32), hi = uint32_t(key);
    for (int k = 0; k < std::abs(balance); ++k) {
      if (balance > 0) out.edges.push_back({lo, hi});
      else out.edges.push_back({hi, lo});
    }
  };
  if (vertex_count < (size_t(1) << 31)) {
    std::vector<uint64_t> keys;
    keys.reserve(triangles.size() * 3);
    for (const Triangle& t : triangles) {
      for (int k = 0; k < 3; ++k) {
        const uint32_t a = t[k], b = t[(k + 1) % 3];
        if (a == b) continue;
        const uint64_t key = (uint64_t(std::min(a, b)) << 32) | std::max(a, b);
        keys.push_back((key << 1) | (a < b ? 1u : 0u));
      }
    }
    std::sort(keys.begin(), keys.end());
    for (size_t i = 0; i < keys.size();) {
      size_t j = i;
      int balance = 0;
      while (j < keys.size() && (keys[j] >> 1) == (keys[i] >> 1)) balance += (keys[j++] & 1u) ? 1 : -1;
      if (balance != 0) emit(keys[i] >> 1, balance);
      i = j;
    }
  } else {  // the same with the direction beside the key
    std::vector<std::pair<uint64_t, int>> keys;
    keys.reserve(triangles.size() * 3);
    for (const Triangle& t : triangles) {
      for (int k = 0; k < 3; ++k) {
        const uint32_t a = t[k], b = t[(k + 1) % 3];
        if (a == b) continue;
        keys.push_back({(uint64_t(std::min(a, b)) << 32) | std::max(a, b), a < b ? 1 : -1});
      }
    }
    std::sort(keys.begin(), keys.end());
    for (size_t i = 0; i < keys.size();) {
      size_t j = i;
      int balance = 0;
      while (j < keys.size() && keys[j].first == keys[i].first) balance += keys[j++].second;
      if (balance != 0) emit(keys[i].first, balance);
      i = j;
    }
  }

  groupBoundary(vertex_count, &out);
  return out;
}

Boundary findBoundary(const Adjacency& adjacency, const std::vector<Triangle>& triangles) {
  // Each undirected edge (lo < hi) has one slot: hi's place in lo's sorted
  // neighbour list. Counting the directed uses there needs no sort, and
  // visiting the slots in order gives the edges in (lo, hi) order, as the
  // sorting version does.
  const size_t n = adjacency.offsets.size() - 1;
  std::vector<int32_t> balance(adjacency.neighbours.size(), 0);
  auto slot = [&](uint32_t lo, uint32_t hi) {
    const uint32_t* begin = adjacency.neighbours.data() + adjacency.offsets[lo];
    const uint32_t* end = adjacency.neighbours.data() + adjacency.offsets[lo + 1];
    return size_t(std::lower_bound(begin, end, hi) - adjacency.neighbours.data());
  };
  for (const Triangle& t : triangles) {
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = t[k], b = t[(k + 1) % 3];
      if (a == b) continue;
      balance[slot(std::min(a, b), std::max(a, b))] += a < b ? 1 : -1;
    }
  }
  Boundary out;
  for (uint32_t lo = 0; lo < n; ++lo) {
    for (uint32_t i = adjacency.offsets[lo]; i < adjacency.offsets[lo + 1]; ++i) {
      const uint32_t hi = adjacency.neighbours[i];
      const int32_t b = balance[i];
      if (hi < lo || b == 0) continue;
      for (int32_t k = 0; k < std::abs(b); ++k) {
        if (b > 0) out.edges.push_back({lo, hi});
        else out.edges.push_back({hi, lo});
      }
    }
  }
  groupBoundary(n, &out);
  return out;
}

double cappedVolume(const std::vector<glm::vec3>& positions,
                    const std::vector<Triangle>& triangles, const Boundary& boundary) {
  // With the caps the surface is closed, so the sum of tetrahedra is the same
  // from any apex; taking them from the shape's mean position instead of the
  // origin keeps the double sum precise for a shape far from the origin.
  glm::dvec3 o(0.0);
  for (const glm::vec3& p : positions) o += glm::dvec3(p);
  if (!positions.empty()) o /= double(positions.size());
  return cappedVolume(positions, triangles, boundary, o);
}

double cappedVolume(const std::vector<glm::vec3>& positions, const std::vector<Triangle>& triangles,
                    const Boundary& boundary, const glm::dvec3& o) {
  double sum = 0.0;
  for (const Triangle& t : triangles)
    sum += tet(glm::dvec3(positions[t[0]]) - o, glm::dvec3(positions[t[1]]) - o,
               glm::dvec3(positions[t[2]]) - o);
  std::vector<glm::dvec3> centroid(boundary.componentCount());
  for (size_t c = 0; c < centroid.size(); ++c) {
    glm::dvec3 acc(0.0);
    uint32_t begin = boundary.component_offsets[c], end = boundary.component_offsets[c + 1];
    for (uint32_t i = begin; i < end; ++i)
      acc += glm::dvec3(positions[boundary.component_vertices[i]]) - o;
    centroid[c] = acc / double(end - begin);
  }
  // The cap triangle (b, a, centroid) closes the boundary edge (a, b).
  for (size_t i = 0; i < boundary.edges.size(); ++i) {
    const glm::dvec3& g = centroid[boundary.edge_component[i]];
    glm::dvec3 a = glm::dvec3(positions[boundary.edges[i][0]]) - o;
    glm::dvec3 b = glm::dvec3(positions[boundary.edges[i][1]]) - o;
    sum += tet(b, a, g);
  }
  return sum / 6.0;
}

}  // namespace morph
