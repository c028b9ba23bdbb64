// regions/regions.h — regions of one connected body that turn about different
// axes: what per-region transformation planes need (morph/plan.h,
// PlanOptions::region_planes; the paper's own "future work" of planes per
// region, beyond the connected parts of regions/parts.h).
//
// The rule, on a mesh pair (initial and target positions, one triangle list):
//  1. every vertex's best-fit rotation of its 1- and 2-ring from the initial
//     to the target shape (axis/vertex_axis.h vertexRotations: Kabsch), as
//     an axis line w and an angle θ ∈ [0, π];
//  2. a vertex is *turning* when it has a rotation and θ ≥ neutral_fraction ×
//     the largest θ in its connected part (regions/parts.h) and θ ≥ min_angle;
//     every other vertex is *neutral* (it hardly turns — a part that only
//     moves, with the rounding noise of a file's coordinates, turns its
//     2-rings by far less than min_angle — or its neighbourhood does not
//     determine a rotation);
//  3. growing: seeds are the turning vertices not yet in a region, taken in
//     ascending index; from each seed s a breadth-first search over edges
//     (neighbours in ascending index) adds every turning vertex not yet in a
//     region whose axis line is within axis_angle of the seed's:
//     |w_v · w_s| ≥ cos(axis_angle). Lines, not directions: a plane serves a
//     turn about w and one about −w alike. Comparing with the seed (not with
//     the neighbour it is reached from) keeps a slow drift of the axis along
//     the body from chaining everything into one region: every region's axes
//     lie within axis_angle of its seed's;
//  4. neutral vertices join the region of their nearest grown vertex in edge
//     hops (stages/topology.h nearestSources: ties go to the nearest in space,
//     then the smaller index); a part without any turning vertex is one
//     region;
//  5. merging: regions are taken once each, by ascending size at the end of
//     step 4 (ties: the smaller region, in order of their seeds); a region
//     with fewer vertices than min_fraction × its part's vertex count then
//     (its size including whatever has merged into it) merges into its
//     largest neighbouring region (sharing an edge; ties: the one whose seed
//     came first). A region only merges at its own turn, so every region left
//     has at least that many vertices or is its whole part.
// Regions never span parts: every step moves along edges. A triangle belongs
// to the region of two or three of its corners, or, when all three differ, to
// that of its corner with the smallest vertex index.
//
// What follows: a rigid turn of a part (every 2-ring has the same rotation) is
// one region; a part that does not turn (a translation, a scaling, no motion)
// is one region, all of it neutral; rigid pieces turning about axes more
// than 2·axis_angle apart never share a region (no seed is within
// axis_angle of both), and with joints smaller than min_fraction of the part
// each piece is one region, the joints' vertices split between them (the
// tube of tests/engine/regions_test.cpp). The result depends only on the pair and
// the vertex numbering (seeds in index order), not on threads. Cost:
// O(Σ |2-ring|) for the rotations (a 3 × 3 SVD each), O(V + E) for growing,
// joining and merging (merging scans a region's neighbour lists at its own
// turn) and the regions' triangles and boundaries: ≈ O(V) on meshes of
// bounded degree, dominated by the rotations. (Finding the parts first,
// regions/parts.h, sorts their boundary edges: O(T log T).)
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "morph/mesh.h"
#include "morph/morph.h"
#include "regions/parts.h"

namespace morph {

struct Adjacency;  // stages/topology.h


struct MeshRegion {
  uint32_t part = 0;               ///< its connected part (MeshParts order)
  std::vector<uint32_t> vertices;  ///< its own vertices, global indices, ascending
  /// Its triangles over the corners they use (which may include vertices of
  /// neighbouring regions), with their boundary: what its capped volume needs
  /// (partVolume). Empty for a region that owns no triangle.
  MeshPart patch;
  /// The angle-weighted mean of its turning vertices' axis lines (unit; each
  /// axis taken in the sense of the seed's) and their mean turn in radians:
  /// for reports. (0, 0, 0) and 0 for a part without turning vertices.
  glm::dvec3 axis{0.0};
  double angle = 0.0;
};

struct MeshRegions {
  std::vector<MeshRegion> regions;   ///< ordered by their smallest vertex index
  std::vector<uint32_t> region_of;   ///< region of every vertex
  MeshParts parts;                   ///< the connected parts the regions lie in
};

/// The regions of a mesh pair, `adjacency` built from pair.triangles.
/// `threads` share the rotations of step 1 (as PlanOptions::threads); the
/// result is the same for every value.
MeshRegions findRegions(const MeshPair& pair, const Adjacency& adjacency,
                        const RegionOptions& options = RegionOptions{}, unsigned threads = 1);

/// `adjacency` without the edges that join vertices of different regions
/// (region_of: one entry per vertex): for searches that must stay inside
/// regions (θ stealing with per-region planes).
Adjacency adjacencyWithin(const Adjacency& adjacency, const std::vector<uint32_t>& region_of);

}  // namespace morph
