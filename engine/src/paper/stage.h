// paper/stage.h — what every candidate plane of the paper's pipeline shares,
// computed once per plan: normals, own circles, topology, end volumes, and the
// parts or regions that choose planes of their own (PlaneScope).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "morph/mesh.h"
#include "morph/morph.h"
#include "regions/parts.h"
#include "regions/regions.h"
#include "stages/circle.h"
#include "stages/normals.h"
#include "stages/topology.h"
#include "stages/volume.h"

namespace morph::paper {

// What every candidate plane shares: computed once.
struct Stage {
  VertexNormals normals;
  std::vector<Arc> own;
  // The own arc's t = 0.5 point (chord midpoint if none), rounded to float
  // as the trials' t = 0.5 shapes are.
  std::vector<glm::vec3> own_half;
  std::vector<double> own_tan_quarter;   // tan(θ/4) of the own arc, 0 if none
  Adjacency adjacency;
  Boundary boundary;
  double tiny = 0.0;
  double volume_initial = 0.0, volume_target = 0.0;
  glm::dvec3 apex{0.0};  // the initial shape's mean position, for trial volumes
  // PlanOptions::per_part_planes: the parts; region_planes: the regions.
  // Each is a group that chooses its own plane.
  MeshParts parts;
  MeshRegions regions;
  std::vector<double> group_reference;  // (V0 + V1)/2 of each group
  // region_planes with regions inside parts: the adjacency without the edges
  // between regions, for θ stealing (empty: steal over `adjacency`).
  Adjacency within;

  const Adjacency& steal() const { return within.offsets.empty() ? adjacency : within; }
  size_t groupCount() const { return regions.regions.empty() ? parts.parts.size() : regions.regions.size(); }
  const MeshPart& group(size_t g) const {
    return regions.regions.empty() ? parts.parts[g] : regions.regions[g].patch;
  }
  const std::vector<uint32_t>& groupOf() const {
    return regions.regions.empty() ? parts.part_of : regions.region_of;
  }
};

/// Computes the stage for `pair` (per-vertex stages spread over
/// options.threads workers; bit-identical for every count).
Stage makeStage(const MeshPair& pair, const PlanOptions& options);

/// Frees what only the own circles and the trials read, before the plan's
/// arrays are allocated: they then reuse that memory instead of touching fresh
/// pages (a page fault costs as much as many vertices' arithmetic on some
/// machines; morph_bench's page_faults counter).
void releaseTrialData(Stage* s);

}  // namespace morph::paper
