#include "morph/topology.h"

#include <algorithm>

#include <glm/geometric.hpp>

namespace morph {

Adjacency buildAdjacency(size_t vertex_count, const std::vector<Triangle>& triangles) {
  // Count each directed half of every edge, fill, then sort and deduplicate
  // each vertex's short list in place.
  Adjacency adj;
  std::vector<uint32_t> count(vertex_count + 1, 0);
  for (const Triangle& t : triangles) {
    for (int k = 0; k < 3; ++k) {
      uint32_t a = t[k], b = t[(k + 1) % 3];
      if (a == b) continue;
      ++count[a];
      ++count[b];
    }
  }
  std::vector<uint32_t> start(vertex_count + 1, 0);
  for (size_t v = 0; v < vertex_count; ++v) start[v + 1] = start[v] + count[v];
  std::vector<uint32_t> fill(start.begin(), start.end() - 1);
  std::vector<uint32_t> raw(start[vertex_count]);
  for (const Triangle& t : triangles) {
    for (int k = 0; k < 3; ++k) {
      uint32_t a = t[k], b = t[(k + 1) % 3];
      if (a == b) continue;
      raw[fill[a]++] = b;
      raw[fill[b]++] = a;
    }
  }
  adj.offsets.resize(vertex_count + 1);
  adj.offsets[0] = 0;
  adj.neighbours.reserve(raw.size() / 2 + 1);
  for (size_t v = 0; v < vertex_count; ++v) {
    auto begin = raw.begin() + start[v], end = raw.begin() + start[v + 1];
    std::sort(begin, end);
    end = std::unique(begin, end);
    adj.neighbours.insert(adj.neighbours.end(), begin, end);
    adj.offsets[v + 1] = uint32_t(adj.neighbours.size());
  }
  return adj;
}

NearestSource nearestSources(const Adjacency& adjacency, const std::vector<uint8_t>& is_source,
                             const std::vector<glm::vec3>* positions) {
  const size_t n = is_source.size();
  NearestSource out;
  out.source.assign(n, NearestSource::kNoSource);
  out.hops.assign(n, NearestSource::kNoSource);
  std::vector<uint32_t> queue;
  queue.reserve(n);
  for (uint32_t v = 0; v < n; ++v) {
    if (is_source[v]) {
      out.source[v] = v;
      out.hops[v] = 0;
      queue.push_back(v);
    }
  }
  // FIFO order processes the whole of layer d before any of layer d + 1, so a
  // vertex's source is final (the best over its layer-d neighbours) before it
  // is expanded itself.
  auto better = [&](uint32_t v, uint32_t a, uint32_t b) {  // is source a better than b for v?
    if (positions) {
      const glm::dvec3 p((*positions)[v]);
      const double da = glm::length(glm::dvec3((*positions)[a]) - p);
      const double db = glm::length(glm::dvec3((*positions)[b]) - p);
      // Distances within a relative 1e-6 tie, so that rounding (a shape
      // scaled or moved) does not flip the choice on symmetric meshes.
      if (da < db * (1.0 - 1e-6)) return true;
      if (db < da * (1.0 - 1e-6)) return false;
    }
    return a < b;
  };
  for (size_t head = 0; head < queue.size(); ++head) {
    uint32_t u = queue[head];
    uint32_t next = out.hops[u] + 1;
    for (uint32_t i = adjacency.offsets[u]; i < adjacency.offsets[u + 1]; ++i) {
      uint32_t v = adjacency.neighbours[i];
      if (out.hops[v] == NearestSource::kNoSource) {
        out.hops[v] = next;
        out.source[v] = out.source[u];
        queue.push_back(v);
      } else if (out.hops[v] == next && out.source[u] != out.source[v] &&
                 better(v, out.source[u], out.source[v])) {
        out.source[v] = out.source[u];
      }
    }
  }
  return out;
}

}  // namespace morph
