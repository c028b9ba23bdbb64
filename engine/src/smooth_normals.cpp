#include "morph/smooth_normals.h"

#include "morph/plan_layout.h"

namespace morph {

VertexFaces buildVertexFaces(size_t vertex_count, const std::vector<Triangle>& triangles) {
  VertexFaces vf;
  vf.offsets.assign(vertex_count + 1, 0);
  auto corners = [](const Triangle& t, int k) {  // is corner k the first of its value?
    return k == 0 || (k == 1 && t[1] != t[0]) || (k == 2 && t[2] != t[0] && t[2] != t[1]);
  };
  for (const Triangle& t : triangles)
    for (int k = 0; k < 3; ++k)
      if (corners(t, k)) ++vf.offsets[t[k] + 1];
  for (size_t v = 0; v < vertex_count; ++v) vf.offsets[v + 1] += vf.offsets[v];
  vf.faces.resize(vf.offsets[vertex_count]);
  std::vector<uint32_t> fill(vf.offsets.begin(), vf.offsets.end() - 1);
  for (uint32_t f = 0; f < triangles.size(); ++f)
    for (int k = 0; k < 3; ++k)
      if (corners(triangles[f], k)) vf.faces[fill[triangles[f][k]]++] = f;
  return vf;
}

void smoothNormals(const glm::vec3* positions, const std::vector<Triangle>& triangles,
                   const VertexFaces& vf, glm::vec3* out) {
  const size_t n = vf.offsets.size() - 1;
  for (size_t v = 0; v < n; ++v) {
    glm::vec3 sum(0.0f);
    for (uint32_t i = vf.offsets[v]; i < vf.offsets[v + 1]; ++i) {
      const Triangle& t = triangles[vf.faces[i]];
      sum += gpu::morphFaceCross(positions[t[0]], positions[t[1]], positions[t[2]]);
    }
    out[v] = gpu::morphFinishNormal(sum);
  }
}

}  // namespace morph
