#include "morph/mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include <glm/geometric.hpp>

namespace morph {
namespace {

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool degenerate(const std::vector<glm::vec3>& p, const Triangle& t) {
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
  const glm::dvec3 a(p[t[0]]), b(p[t[1]]), c(p[t[2]]);
  return glm::length(glm::cross(b - a, c - a)) == 0.0;
}

}  // namespace

Status validateMesh(const Mesh& mesh) {
  if (mesh.positions.empty()) return Status::failure("the mesh has no vertices");
  if (mesh.triangles.empty()) return Status::failure("the mesh has no triangles");
  if (mesh.positions.size() > std::numeric_limits<uint32_t>::max())
    return Status::failure("the mesh has more than 2^32 − 1 vertices");
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    if (!finite(mesh.positions[i]))
      return Status::failure("vertex " + std::to_string(i) + " has a non-finite coordinate");
  }
  const size_t n = mesh.positions.size();
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    for (uint32_t v : mesh.triangles[i]) {
      if (v >= n)
        return Status::failure("triangle " + std::to_string(i) + " has vertex index " +
                               std::to_string(v) + " out of range (" + std::to_string(n) +
                               " vertices)");
    }
  }
  return Status::success();
}

namespace {

// Duplicate triangles (sorted index triples seen before) and edges of more
// than two triangles, by sorting packed keys: O(T log T), no hash tables.
void countRepeats(const std::vector<Triangle>& triangles, PairDiagnostics* d) {
  struct Key {
    uint32_t a, b, c;
    bool operator<(const Key& o) const { return a != o.a ? a < o.a : b != o.b ? b < o.b : c < o.c; }
    bool operator==(const Key& o) const { return a == o.a && b == o.b && c == o.c; }
  };
  std::vector<Key> keys(triangles.size());
  std::vector<uint64_t> edges;
  edges.reserve(3 * triangles.size());
  for (size_t i = 0; i < triangles.size(); ++i) {
    std::array<uint32_t, 3> v = triangles[i];
    std::sort(v.begin(), v.end());
    keys[i] = {v[0], v[1], v[2]};
    if (v[0] == v[1] || v[1] == v[2]) continue;
    edges.push_back(uint64_t(v[0]) << 32 | v[1]);
    edges.push_back(uint64_t(v[1]) << 32 | v[2]);
    edges.push_back(uint64_t(v[0]) << 32 | v[2]);
  }
  std::sort(keys.begin(), keys.end());
  for (size_t i = 1; i < keys.size(); ++i) d->duplicate_triangles += keys[i] == keys[i - 1];
  std::sort(edges.begin(), edges.end());
  for (size_t i = 0; i < edges.size();) {
    size_t j = i + 1;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    d->non_manifold_edges += j - i > 2;
    i = j;
  }
}

}  // namespace

Status validatePair(const Mesh& from, const Mesh& to, MeshPair* out) {
  if (Status s = validateMesh(from); !s) return Status::failure("initial mesh: " + s.message);
  if (Status s = validateMesh(to); !s) return Status::failure("target mesh: " + s.message);
  if (from.positions.size() != to.positions.size())
    return Status::failure("the meshes have different vertex counts (" +
                           std::to_string(from.positions.size()) + " and " +
                           std::to_string(to.positions.size()) + ")");
  if (from.triangles.size() != to.triangles.size())
    return Status::failure("the meshes have different triangle counts (" +
                           std::to_string(from.triangles.size()) + " and " +
                           std::to_string(to.triangles.size()) + ")");
  for (size_t i = 0; i < from.triangles.size(); ++i) {
    if (from.triangles[i] != to.triangles[i])
      return Status::failure("the meshes have different triangles: triangle " +
                             std::to_string(i) + " is (" +
                             std::to_string(from.triangles[i][0]) + ", " +
                             std::to_string(from.triangles[i][1]) + ", " +
                             std::to_string(from.triangles[i][2]) + ") in one and (" +
                             std::to_string(to.triangles[i][0]) + ", " +
                             std::to_string(to.triangles[i][1]) + ", " +
                             std::to_string(to.triangles[i][2]) + ") in the other");
  }
  out->from = from.positions;
  out->to = to.positions;
  out->triangles = from.triangles;
  PairDiagnostics d;
  std::vector<uint8_t> used(from.positions.size(), 0);
  for (const Triangle& t : from.triangles) {
    if (degenerate(from.positions, t) || degenerate(to.positions, t)) ++d.degenerate_triangles;
    used[t[0]] = used[t[1]] = used[t[2]] = 1;
  }
  d.isolated_vertices = size_t(std::count(used.begin(), used.end(), uint8_t(0)));
  countRepeats(from.triangles, &d);
  out->diagnostics = d;
  return Status::success();
}

double boundingDiagonal(const MeshPair& pair) {
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
  for (const auto* list : {&pair.from, &pair.to}) {
    for (const glm::vec3& p : *list) {
      lo = glm::min(lo, glm::dvec3(p));
      hi = glm::max(hi, glm::dvec3(p));
    }
  }
  return pair.from.empty() ? 0.0 : glm::length(hi - lo);
}

}  // namespace morph
