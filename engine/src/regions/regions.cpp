#include "regions/regions.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "stages/topology.h"
#include "axis/vertex_axis.h"
#include "stages/union_find.h"

namespace morph {
namespace {

constexpr uint32_t kNone = UINT32_MAX;

// Steps 1–3: grown regions of turning vertices; label[v] = kNone for neutral
// ones. Returns each grown region's seed.
std::vector<uint32_t> growRegions(const MeshPair& pair, const Adjacency& adj, const MeshParts& parts,
                                  const std::vector<VertexRotation>& rot, const RegionOptions& options,
                                  std::vector<uint32_t>* label) {
  const size_t n = pair.vertexCount();
  std::vector<double> largest(parts.parts.size(), 0.0);
  for (size_t v = 0; v < n; ++v)
    if (rot[v].turns) largest[parts.part_of[v]] = std::max(largest[parts.part_of[v]], rot[v].angle);
  std::vector<uint8_t> turning(n, 0);
  for (size_t v = 0; v < n; ++v)
    turning[v] = rot[v].turns && rot[v].angle >= options.neutral_fraction * largest[parts.part_of[v]] &&
                 rot[v].angle >= options.min_angle;
  const double cos_limit = std::cos(options.axis_angle);
  label->assign(n, kNone);
  std::vector<uint32_t> seeds, queue;
  queue.reserve(n);
  for (uint32_t s = 0; s < n; ++s) {
    if (!turning[s] || (*label)[s] != kNone) continue;
    const uint32_t id = uint32_t(seeds.size());
    seeds.push_back(s);
    const glm::dvec3 w = rot[s].axis;
    queue.clear();
    queue.push_back(s);
    (*label)[s] = id;
    for (size_t head = 0; head < queue.size(); ++head) {
      const uint32_t u = queue[head];
      for (uint32_t i = adj.offsets[u]; i < adj.offsets[u + 1]; ++i) {
        const uint32_t v = adj.neighbours[i];
        if (!turning[v] || (*label)[v] != kNone || !(std::abs(glm::dot(rot[v].axis, w)) >= cos_limit)) continue;
        (*label)[v] = id;
        queue.push_back(v);
      }
    }
  }
  return seeds;
}

// Step 5: merges regions below their part's minimum, once each by ascending
// size; returns the surviving region of every label.
std::vector<uint32_t> mergeSmall(const Adjacency& adj, const MeshParts& parts, const std::vector<uint32_t>& label,
                                 size_t region_count, double min_fraction) {
  const size_t n = label.size();
  std::vector<uint32_t> size(region_count, 0), part_of(region_count, 0);
  for (size_t v = 0; v < n; ++v) {
    ++size[label[v]];
    part_of[label[v]] = parts.part_of[v];
  }
  // Members of each region (counting sort by label), then the neighbouring
  // regions of each, without repeats.
  std::vector<uint32_t> member_offsets(region_count + 1, 0), members(n);
  for (size_t v = 0; v < n; ++v) ++member_offsets[label[v] + 1];
  for (size_t r = 0; r < region_count; ++r) member_offsets[r + 1] += member_offsets[r];
  {
    std::vector<uint32_t> fill(member_offsets.begin(), member_offsets.end() - 1);
    for (uint32_t v = 0; v < n; ++v) members[fill[label[v]]++] = v;
  }
  std::vector<uint32_t> near_offsets(region_count + 1, 0), near, stamp(region_count, kNone);
  for (uint32_t r = 0; r < region_count; ++r) {
    for (uint32_t m = member_offsets[r]; m < member_offsets[r + 1]; ++m) {
      const uint32_t v = members[m];
      for (uint32_t i = adj.offsets[v]; i < adj.offsets[v + 1]; ++i) {
        const uint32_t o = label[adj.neighbours[i]];
        if (o != r && stamp[o] != r) {
          stamp[o] = r;
          near.push_back(o);
        }
      }
    }
    near_offsets[r + 1] = uint32_t(near.size());
  }
  // Ascending size, ties by label (counting sort: stable).
  std::vector<uint32_t> count(n + 2, 0), order(region_count);
  for (uint32_t r = 0; r < region_count; ++r) ++count[size[r] + 1];
  for (size_t k = 0; k + 1 < count.size(); ++k) count[k + 1] += count[k];
  for (uint32_t r = 0; r < region_count; ++r) order[count[size[r]]++] = r;

  std::vector<uint32_t> parent(region_count);
  for (uint32_t r = 0; r < region_count; ++r) parent[r] = r;
  // Each surviving region's original labels, as a linked list.
  std::vector<uint32_t> next(region_count, kNone), last(region_count);
  for (uint32_t r = 0; r < region_count; ++r) last[r] = r;
  for (const uint32_t r : order) {
    const double minimum = min_fraction * double(parts.parts[part_of[r]].vertices.size());
    if (!(double(size[r]) < minimum)) continue;
    uint32_t best = kNone;
    for (uint32_t m = r; m != kNone; m = next[m]) {
      for (uint32_t i = near_offsets[m]; i < near_offsets[m + 1]; ++i) {
        const uint32_t o = detail::findRoot(parent, near[i]);
        if (o == r) continue;
        if (best == kNone || size[o] > size[best] || (size[o] == size[best] && o < best)) best = o;
      }
    }
    if (best == kNone) continue;  // the whole part
    parent[r] = best;
    size[best] += size[r];
    next[last[best]] = r;
    last[best] = last[r];
  }
  std::vector<uint32_t> root(region_count);
  for (uint32_t r = 0; r < region_count; ++r) root[r] = detail::findRoot(parent, r);
  return root;
}

// Step 4: neutral vertices join their nearest grown vertex's region; a part
// that none reaches becomes one region (seeded by its first vertex, appended
// to `seeds`).
void labelNeutral(const MeshPair& pair, const Adjacency& adjacency, const MeshParts& parts,
                  const std::vector<uint8_t>& was_grown, std::vector<uint32_t>* seeds, std::vector<uint32_t>* label) {
  const size_t n = pair.vertexCount();
  const NearestSource nearest = nearestSources(adjacency, was_grown, &pair.from);
  std::vector<uint32_t> part_region(parts.parts.size(), kNone);
  for (uint32_t v = 0; v < n; ++v) {
    if ((*label)[v] != kNone) continue;
    if (nearest.source[v] != NearestSource::kNoSource) {
      (*label)[v] = (*label)[nearest.source[v]];
      continue;
    }
    uint32_t& r = part_region[parts.part_of[v]];
    if (r == kNone) {
      r = uint32_t(seeds->size());
      seeds->push_back(v);
    }
    (*label)[v] = r;
  }
}

// Numbers the surviving regions (root[label[v]]) by their smallest vertex:
// fills out->regions (part, vertices, the seed's axis for a grown region, the
// first `grown` labels) and out->region_of.
void numberRegions(const std::vector<uint32_t>& label, const std::vector<uint32_t>& root,
                   const std::vector<uint32_t>& seeds, size_t grown, const std::vector<VertexRotation>& rot,
                   MeshRegions* out) {
  const size_t n = label.size();
  std::vector<uint32_t> final_id(seeds.size(), kNone);
  out->region_of.assign(n, 0);
  for (uint32_t v = 0; v < n; ++v) {
    const uint32_t r = root[label[v]];
    if (final_id[r] == kNone) {
      final_id[r] = uint32_t(out->regions.size());
      MeshRegion region;
      region.part = out->parts.part_of[v];
      if (r < grown) region.axis = rot[seeds[r]].axis;  // the sense the mean follows
      out->regions.push_back(std::move(region));
    }
    out->region_of[v] = final_id[r];
    out->regions[final_id[r]].vertices.push_back(v);
  }
}

// Each region's angle-weighted mean axis line (each axis turned to the sense
// of the region's seed) and mean turn over its grown vertices, summed in
// ascending vertex order.
void averageTurns(const std::vector<uint8_t>& was_grown, const std::vector<VertexRotation>& rot, MeshRegions* out) {
  const size_t n = was_grown.size();
  std::vector<glm::dvec3> sum(out->regions.size(), glm::dvec3(0.0));
  std::vector<size_t> turning(out->regions.size(), 0);
  for (uint32_t v = 0; v < n; ++v) {
    if (!was_grown[v]) continue;
    MeshRegion& region = out->regions[out->region_of[v]];
    const glm::dvec3& w = rot[v].axis;
    sum[out->region_of[v]] += rot[v].angle * (glm::dot(w, region.axis) < 0.0 ? -w : w);
    region.angle += rot[v].angle;
    ++turning[out->region_of[v]];
  }
  for (size_t r = 0; r < out->regions.size(); ++r) {
    MeshRegion& region = out->regions[r];
    const double len = glm::length(sum[r]);
    region.axis = len > 0.0 ? sum[r] / len : glm::dvec3(0.0);
    region.angle = turning[r] ? region.angle / double(turning[r]) : 0.0;
  }
}

// Triangles: the region of the majority of their corners, else of the
// smallest-index corner; each region's patch over the corners it uses, in
// ascending order without sorting (the regions owning triangles at each
// vertex, vertex by vertex).
void buildPatches(const MeshPair& pair, MeshRegions* out) {
  const size_t n = pair.vertexCount();
  const size_t regions = out->regions.size();
  std::vector<uint32_t> owner(pair.triangles.size());
  std::vector<uint32_t> at_offsets(n + 1, 0), at(3 * pair.triangles.size());
  std::vector<std::vector<Triangle>> owned(regions);
  for (size_t i = 0; i < pair.triangles.size(); ++i) {
    const Triangle& t = pair.triangles[i];
    const uint32_t a = out->region_of[t[0]], b = out->region_of[t[1]], c = out->region_of[t[2]];
    owner[i] = a == b || a == c ? a : b == c ? b : out->region_of[std::min({t[0], t[1], t[2]})];
    owned[owner[i]].push_back(t);
    for (uint32_t k : t) ++at_offsets[k + 1];
  }
  for (size_t v = 0; v < n; ++v) at_offsets[v + 1] += at_offsets[v];
  {
    std::vector<uint32_t> fill(at_offsets.begin(), at_offsets.end() - 1);
    for (size_t i = 0; i < pair.triangles.size(); ++i)
      for (uint32_t k : pair.triangles[i]) at[fill[k]++] = owner[i];
  }
  std::vector<uint32_t> stamp(regions, kNone);
  for (uint32_t v = 0; v < n; ++v) {
    for (uint32_t i = at_offsets[v]; i < at_offsets[v + 1]; ++i) {
      MeshRegion& region = out->regions[at[i]];
      if (stamp[at[i]] == v || region.vertices.size() == out->parts.parts[region.part].vertices.size()) continue;
      stamp[at[i]] = v;
      region.patch.vertices.push_back(v);
    }
  }
  std::vector<uint32_t> local(n, kNone);
  for (size_t r = 0; r < regions; ++r) {
    MeshPart& patch = out->regions[r].patch;
    const MeshPart& part = out->parts.parts[out->regions[r].part];
    if (out->regions[r].vertices.size() == part.vertices.size()) {
      patch = part;  // the whole part: the same vertices, triangles (in order) and boundary
      continue;
    }
    for (uint32_t i = 0; i < patch.vertices.size(); ++i) local[patch.vertices[i]] = i;
    for (const Triangle& t : owned[r]) patch.triangles.push_back({local[t[0]], local[t[1]], local[t[2]]});
    patch.boundary = findBoundary(buildAdjacency(patch.vertices.size(), patch.triangles), patch.triangles);
  }
}

}  // namespace

MeshRegions findRegions(const MeshPair& pair, const Adjacency& adjacency, const RegionOptions& options,
                        unsigned threads) {
  const size_t n = pair.vertexCount();
  MeshRegions out;
  out.parts = findParts(n, pair.triangles);
  const std::vector<VertexRotation> rot = vertexRotations(pair, adjacency, threads);
  std::vector<uint32_t> label;
  std::vector<uint32_t> seeds = growRegions(pair, adjacency, out.parts, rot, options, &label);
  const size_t grown = seeds.size();
  std::vector<uint8_t> was_grown(n);
  for (size_t v = 0; v < n; ++v) was_grown[v] = label[v] != kNone;
  labelNeutral(pair, adjacency, out.parts, was_grown, &seeds, &label);
  const std::vector<uint32_t> root = mergeSmall(adjacency, out.parts, label, seeds.size(), options.min_fraction);
  numberRegions(label, root, seeds, grown, rot, &out);
  averageTurns(was_grown, rot, &out);
  buildPatches(pair, &out);
  return out;
}

Adjacency adjacencyWithin(const Adjacency& adjacency, const std::vector<uint32_t>& region_of) {
  Adjacency out;
  const size_t n = region_of.size();
  out.offsets.assign(n + 1, 0);
  out.neighbours.reserve(adjacency.neighbours.size());
  for (size_t v = 0; v < n; ++v) {
    for (uint32_t i = adjacency.offsets[v]; i < adjacency.offsets[v + 1]; ++i)
      if (region_of[adjacency.neighbours[i]] == region_of[v]) out.neighbours.push_back(adjacency.neighbours[i]);
    out.offsets[v + 1] = uint32_t(out.neighbours.size());
  }
  return out;
}

}  // namespace morph
