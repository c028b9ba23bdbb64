#include "stages/topology.h"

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
  // is expanded itself. With positions, a vertex's squared distance to its
  // current source is computed when a tie first needs it (−1: not yet), in
  // float; squared distances within a relative 2e-6 (distances within 1e-6,
  // well above float's rounding) tie, so that rounding (a shape scaled or
  // moved) does not flip the choice on symmetric meshes.
  std::vector<float> best;
  if (positions) best.assign(n, -1.0f);
  auto dist2 = [&](uint32_t v, uint32_t src) {
    const glm::vec3 d = (*positions)[src] - (*positions)[v];
    return glm::dot(d, d);
  };
  const float keep = 1.0f - 2e-6f;
  for (size_t head = 0; head < queue.size(); ++head) {
    const uint32_t u = queue[head];
    const uint32_t next = out.hops[u] + 1;
    const uint32_t candidate = out.source[u];
    for (uint32_t i = adjacency.offsets[u]; i < adjacency.offsets[u + 1]; ++i) {
      const uint32_t v = adjacency.neighbours[i];
      if (out.hops[v] == NearestSource::kNoSource) {
        out.hops[v] = next;
        out.source[v] = candidate;
        queue.push_back(v);
      } else if (out.hops[v] == next && out.source[v] != candidate) {
        bool take = candidate < out.source[v];
        if (positions) {
          if (best[v] < 0.0f) best[v] = dist2(v, out.source[v]);
          const float d = dist2(v, candidate);
          if (d < best[v] * keep) take = true;
          else if (best[v] < d * keep) take = false;
          if (take) best[v] = d;
        }
        if (take) out.source[v] = candidate;
      }
    }
  }
  return out;
}

}  // namespace morph
