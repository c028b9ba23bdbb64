// Contract tests for stages/topology.h: buildAdjacency and nearestSources.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "stages/topology.h"

namespace morph {
namespace {

constexpr uint32_t kNone = NearestSource::kNoSource;

std::vector<uint32_t> neighboursOf(const Adjacency& a, uint32_t v) {
  return std::vector<uint32_t>(a.neighbours.begin() + a.offsets[v],
                               a.neighbours.begin() + a.offsets[v + 1]);
}

// CSR from an undirected edge list, written out by the test (not by
// buildAdjacency), for graphs that are not triangle meshes.
Adjacency fromEdges(size_t n, const std::vector<std::pair<uint32_t, uint32_t>>& edges) {
  std::vector<std::vector<uint32_t>> lists(n);
  for (auto [a, b] : edges) {
    lists[a].push_back(b);
    lists[b].push_back(a);
  }
  Adjacency adj;
  adj.offsets.push_back(0);
  for (auto& l : lists) {
    std::sort(l.begin(), l.end());
    adj.neighbours.insert(adj.neighbours.end(), l.begin(), l.end());
    adj.offsets.push_back(uint32_t(adj.neighbours.size()));
  }
  return adj;
}

Adjacency path(size_t n) {
  std::vector<std::pair<uint32_t, uint32_t>> e;
  for (uint32_t i = 0; i + 1 < n; ++i) e.push_back({i, i + 1});
  return fromEdges(n, e);
}

// --- buildAdjacency -----------------------------------------------------------

TEST(Topology, AdjacencyTetrahedron) {
  // Every pair of the 4 vertices shares an edge: each has the other three.
  const std::vector<Triangle> t = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const Adjacency a = buildAdjacency(4, t);
  ASSERT_EQ(a.offsets.size(), 5u);
  EXPECT_EQ(a.offsets[0], 0u);
  EXPECT_EQ(a.neighbours.size(), 12u);
  EXPECT_EQ(neighboursOf(a, 0), (std::vector<uint32_t>{1, 2, 3}));
  EXPECT_EQ(neighboursOf(a, 1), (std::vector<uint32_t>{0, 2, 3}));
  EXPECT_EQ(neighboursOf(a, 2), (std::vector<uint32_t>{0, 1, 3}));
  EXPECT_EQ(neighboursOf(a, 3), (std::vector<uint32_t>{0, 1, 2}));
}

TEST(Topology, AdjacencyStrip) {
  // A strip 0-1 / 2-3 / 4-5 (pairs across):
  //   0 ─ 1
  //   │ ╱ │      triangles (0,1,2), (1,3,2), (2,3,4), (3,5,4)
  //   2 ─ 3
  //   │ ╱ │
  //   4 ─ 5
  // plus a duplicate of (1,3,2) wound the other way (duplicates must not
  // repeat neighbours), a degenerate (5,5,4) (no self-neighbour) and an isolated
  // vertex 6 (no neighbours).
  const std::vector<Triangle> t = {{0, 1, 2}, {1, 3, 2}, {2, 3, 4}, {3, 5, 4},
                                   {1, 2, 3}, {5, 5, 4}};
  const Adjacency a = buildAdjacency(7, t);
  ASSERT_EQ(a.offsets.size(), 8u);
  EXPECT_EQ(neighboursOf(a, 0), (std::vector<uint32_t>{1, 2}));
  EXPECT_EQ(neighboursOf(a, 1), (std::vector<uint32_t>{0, 2, 3}));
  EXPECT_EQ(neighboursOf(a, 2), (std::vector<uint32_t>{0, 1, 3, 4}));
  EXPECT_EQ(neighboursOf(a, 3), (std::vector<uint32_t>{1, 2, 4, 5}));
  EXPECT_EQ(neighboursOf(a, 4), (std::vector<uint32_t>{2, 3, 5}));
  EXPECT_EQ(neighboursOf(a, 5), (std::vector<uint32_t>{3, 4}));
  EXPECT_TRUE(neighboursOf(a, 6).empty());
  // 2 + 3 + 4 + 4 + 3 + 2 = 18 entries = 2 × 9 edges.
  EXPECT_EQ(a.neighbours.size(), 18u);
}

// --- nearestSources -------------------------------------------------------------

TEST(Topology, NearestSourcesPath) {
  // Path 0 – 1 – … – 6, sources 0 and 6: hops 0,1,2,3,2,1,0; vertex 3 is 3 hops
  // from both; without positions the smaller index wins → 0.
  const Adjacency a = path(7);
  std::vector<uint8_t> src(7, 0);
  src[0] = src[6] = 1;
  const NearestSource ns = nearestSources(a, src);
  EXPECT_EQ(ns.hops, (std::vector<uint32_t>{0, 1, 2, 3, 2, 1, 0}));
  EXPECT_EQ(ns.source, (std::vector<uint32_t>{0, 0, 0, 0, 6, 6, 6}));
}

TEST(Topology, NearestSourcesUnreached) {
  // Two components: 0–1–2 with source 1 and 3–4 without a source.
  const Adjacency a = fromEdges(5, {{0, 1}, {1, 2}, {3, 4}});
  const std::vector<uint8_t> src = {0, 1, 0, 0, 0};
  const NearestSource ns = nearestSources(a, src);
  EXPECT_EQ(ns.source, (std::vector<uint32_t>{1, 1, 1, kNone, kNone}));
  EXPECT_EQ(ns.hops, (std::vector<uint32_t>{1, 0, 1, kNone, kNone}));
  // No sources at all: nothing reached.
  const NearestSource none = nearestSources(a, std::vector<uint8_t>(5, 0));
  for (uint32_t s : none.source) EXPECT_EQ(s, kNone);
  for (uint32_t h : none.hops) EXPECT_EQ(h, kNone);
}

TEST(Topology, NearestSourcesTieBrokenBySpace) {
  // The path again; vertex 3 is 3 hops from 0 and from 6.
  const Adjacency a = path(7);
  std::vector<uint8_t> src(7, 0);
  src[0] = src[6] = 1;
  // Positions on the x axis with vertex 3 at 0: source 0 at −1, source 6 at
  // +0.999: 6 is nearer in space → 6.
  std::vector<glm::vec3> pos = {{-1, 0, 0},    {-0.7f, 0, 0}, {-0.3f, 0, 0}, {0, 0, 0},
                                {0.3f, 0, 0}, {0.6f, 0, 0},  {0.999f, 0, 0}};
  EXPECT_EQ(nearestSources(a, src, &pos).source[3], 6u);
  // Source 0 nearer (6 at 1.5) → 0.
  pos[6].x = 1.5f;
  EXPECT_EQ(nearestSources(a, src, &pos).source[3], 0u);
  // Hop counts never depend on positions; a strictly hop-nearer source wins
  // even when a farther one is nearer in space.
  pos[6].x = 0.01f;  // vertex 2 (at −0.3) is nearer 6 in space, but 2 vs 4 hops
  const NearestSource ns = nearestSources(a, src, &pos);
  EXPECT_EQ(ns.source[2], 0u);
  EXPECT_EQ(ns.hops[2], 2u);
  EXPECT_EQ(ns.source[3], 6u);
}

TEST(Topology, NearestSourcesNearlyEqualDistancesFallBackToIndex) {
  // Vertex 3 at 0, source 0 at −1, source 6 at 1 − 2^-22 (≈ 1 − 2.4e-7,
  // exactly representable): relative difference 2.4e-7 < 1e-6 → equal → the
  // smaller index, 0, although 6 is (slightly) nearer.
  const Adjacency a = path(7);
  std::vector<uint8_t> src(7, 0);
  src[0] = src[6] = 1;
  std::vector<glm::vec3> pos(7, glm::vec3(0));
  for (int i = 0; i < 7; ++i) pos[i].x = float(i - 3) / 3.0f;
  pos[0].x = -1.0f;
  pos[3].x = 0.0f;
  pos[6].x = 1.0f - std::ldexp(1.0f, -22);
  EXPECT_EQ(nearestSources(a, src, &pos).source[3], 0u);
  // Exactly equal: index.
  pos[6].x = 1.0f;
  EXPECT_EQ(nearestSources(a, src, &pos).source[3], 0u);
  // Source 6 at 1 − 2^-16 (relative difference 1.5e-5 > 1e-6): not equal any
  // more, the nearer source 6 wins.
  pos[6].x = 1.0f - std::ldexp(1.0f, -16);
  EXPECT_EQ(nearestSources(a, src, &pos).source[3], 6u);
}

// CONTRACT MISMATCH (known failing): source 6 at 1 − 2^-20, i.e. distances 1
// and 1 − 9.5e-7 from vertex 3: relative difference 9.5e-7 < 1e-6, equal by
// the contract → the smaller index 0. The engine applies the relative 1e-6 to
// *squared* distances (1 vs 1 − 1.9e-6), so it calls them unequal and picks 6:
// it only ties distances within about 5e-7.
TEST(Topology, NearestSourcesRelativeToleranceIsOnDistances) {
  const Adjacency a = path(7);
  std::vector<uint8_t> src(7, 0);
  src[0] = src[6] = 1;
  std::vector<glm::vec3> pos(7, glm::vec3(0));
  pos[0].x = -1.0f;
  pos[6].x = 1.0f - std::ldexp(1.0f, -20);
  EXPECT_EQ(nearestSources(a, src, &pos).source[3], 0u)
      << "distances within a relative 1e-6 must count as equal";
}

// A 5 × 5 grid with 4-neighbour edges, vertex (i, j) = 5j + i; sources at
// (0,0) = 0 and (4,4) = 24. Hops = min(i + j, 8 − i − j); on the anti-diagonal
// i + j = 4 both are 4 hops away.
Adjacency grid5() {
  std::vector<std::pair<uint32_t, uint32_t>> e;
  for (uint32_t j = 0; j < 5; ++j)
    for (uint32_t i = 0; i < 5; ++i) {
      if (i + 1 < 5) e.push_back({5 * j + i, 5 * j + i + 1});
      if (j + 1 < 5) e.push_back({5 * j + i, 5 * (j + 1) + i});
    }
  return fromEdges(25, e);
}

TEST(Topology, NearestSourcesGrid) {
  const Adjacency a = grid5();
  std::vector<uint8_t> src(25, 0);
  src[0] = src[24] = 1;
  const NearestSource plain = nearestSources(a, src);
  // Positions (2i, j): distance² to (0,0) is 4i² + j², to (8,4) is
  // 4(4−i)² + (4−j)²; on i + j = 4 the latter is 4j² + i². So there source 24
  // is nearer when i > j, source 0 when i < j, and (2,2) ties → 0.
  std::vector<glm::vec3> pos(25);
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i) pos[5 * j + i] = glm::vec3(2 * i, j, 0);
  const NearestSource spatial = nearestSources(a, src, &pos);
  for (uint32_t j = 0; j < 5; ++j)
    for (uint32_t i = 0; i < 5; ++i) {
      const uint32_t v = 5 * j + i;
      const uint32_t d0 = i + j, d24 = 8 - i - j;
      EXPECT_EQ(plain.hops[v], std::min(d0, d24)) << i << "," << j;
      EXPECT_EQ(spatial.hops[v], std::min(d0, d24)) << i << "," << j;
      const uint32_t by_hops = d0 < d24 ? 0u : d24 < d0 ? 24u : kNone;
      if (by_hops != kNone) {
        EXPECT_EQ(plain.source[v], by_hops) << i << "," << j;
        EXPECT_EQ(spatial.source[v], by_hops) << i << "," << j;
      } else {
        EXPECT_EQ(plain.source[v], 0u) << i << "," << j;  // smaller index
        EXPECT_EQ(spatial.source[v], i > j ? 24u : 0u) << i << "," << j;
      }
    }
}

// ENGINE BUG (contract mismatch, known failing): the contract picks, among
// the sources equally near v in hops, the one nearest v in space. The engine's
// BFS only compares the sources its hop-predecessor neighbours already chose
// (each by its own distances), so v inherits a's choice s1 (|v − s1| = 4)
// instead of s2 (|v − s2| = 1.5). Either the engine or the contract's wording
// ("nearest in space" / "linear time") has to change.
TEST(Topology, NearestSourcesTieIsInheritedThroughNeighbours) {
  // s1 = 0 and s2 = 1 both touch a = 2; v = 3 hangs off a. Positions: a at 0,
  // s1 at −1 (nearer a), s2 at 1.5, v at 3. a takes s1 (distance 1 < 1.5). v is
  // 2 hops from both sources, but the contract (linear time) only chooses
  // among the sources of v's neighbours one hop nearer — here a alone, which
  // chose s1 — so v takes s1 = 0, although s2 is nearer to v in space.
  const Adjacency adj = fromEdges(4, {{0, 2}, {1, 2}, {2, 3}});
  const std::vector<uint8_t> src = {1, 1, 0, 0};
  const std::vector<glm::vec3> pos = {{-1, 0, 0}, {1.5f, 0, 0}, {0, 0, 0}, {3, 0, 0}};
  const NearestSource ns = nearestSources(adj, src, &pos);
  EXPECT_EQ(ns.hops, (std::vector<uint32_t>{0, 0, 1, 2}));
  EXPECT_EQ(ns.source[2], 0u);
  EXPECT_EQ(ns.source[3], 0u);
}

TEST(Topology, NearestSourcesOnMeshAdjacency) {
  // The strip of AdjacencyStrip with source 5: hops 0:3 (0–2–4–5 or 0–1–3–5),
  // 1:2, 2:2, 3:1, 4:1, 5:0.
  const std::vector<Triangle> t = {{0, 1, 2}, {1, 3, 2}, {2, 3, 4}, {3, 5, 4}};
  const Adjacency a = buildAdjacency(6, t);
  std::vector<uint8_t> src(6, 0);
  src[5] = 1;
  const NearestSource ns = nearestSources(a, src);
  EXPECT_EQ(ns.hops, (std::vector<uint32_t>{3, 2, 2, 1, 1, 0}));
  for (uint32_t s : ns.source) EXPECT_EQ(s, 5u);
}

}  // namespace
}  // namespace morph
