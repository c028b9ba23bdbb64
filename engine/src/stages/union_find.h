// engine/src/stages/union_find.h — the root of v in a union–find forest (private;
// shared by the boundary grouping, the mesh parts and ARAP's components).
#pragma once

#include <cstdint>
#include <vector>

namespace morph::detail {

/// Follows parent links to the root, halving the path on the way.
inline uint32_t findRoot(std::vector<uint32_t>& parent, uint32_t v) {
  while (parent[v] != v) {
    parent[v] = parent[parent[v]];
    v = parent[v];
  }
  return v;
}

}  // namespace morph::detail
