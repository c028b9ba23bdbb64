#include "regions/parts.h"

#include <numeric>

#include "stages/union_find.h"

namespace morph {

using detail::findRoot;

MeshParts findParts(size_t vertex_count, const std::vector<Triangle>& triangles) {
  std::vector<uint32_t> parent(vertex_count);
  std::iota(parent.begin(), parent.end(), 0u);
  for (const Triangle& t : triangles) {
    for (int k = 1; k < 3; ++k) {
      const uint32_t a = findRoot(parent, t[0]), b = findRoot(parent, t[k]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);  // the smallest index is the root
    }
  }
  MeshParts out;
  out.part_of.assign(vertex_count, 0);
  std::vector<uint32_t> part_of_root(vertex_count, UINT32_MAX), local(vertex_count, 0);
  for (uint32_t v = 0; v < vertex_count; ++v) {
    const uint32_t r = findRoot(parent, v);
    if (part_of_root[r] == UINT32_MAX) {
      part_of_root[r] = uint32_t(out.parts.size());
      out.parts.emplace_back();
    }
    MeshPart& p = out.parts[part_of_root[r]];
    out.part_of[v] = part_of_root[r];
    local[v] = uint32_t(p.vertices.size());
    p.vertices.push_back(v);
  }
  for (const Triangle& t : triangles)
    out.parts[out.part_of[t[0]]].triangles.push_back({local[t[0]], local[t[1]], local[t[2]]});
  for (MeshPart& p : out.parts) p.boundary = findBoundary(p.vertices.size(), p.triangles);
  return out;
}

double partVolume(const MeshPart& part, const std::vector<glm::vec3>& positions) {
  if (part.triangles.empty()) return 0.0;
  std::vector<glm::vec3> local(part.vertices.size());
  for (size_t i = 0; i < part.vertices.size(); ++i) local[i] = positions[part.vertices[i]];
  return cappedVolume(local, part.triangles, part.boundary);
}

}  // namespace morph
