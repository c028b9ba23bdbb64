// paper/trial.h — one candidate plane of the paper's pipeline: its directory
// vertices and donors (θ stealing), each vertex's plane arc, and the trial's
// t = 0.5 volume by which the plane is chosen.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "paper/stage.h"

namespace morph::paper {

/// One plane's donors: directory flags and each vertex's nearest source.
struct Donors {
  std::vector<uint8_t> directory;
  NearestSource nearest;
};

/// The directory vertices of the plane with unit normal u and every vertex's
/// nearest donor over the stage's stealing adjacency.
Donors findDonors(const MeshPair& pair, const PlanOptions& options, const Stage& s, const glm::dvec3& u);

/// Vertex v's arc for the plane with unit normal u, in double precision, and
/// its kind (MORPH_KIND_*); counts the directory and unreached vertices.
Arc planeArc(const MeshPair& pair, const Stage& s, const glm::dvec3& u, const Donors& donors, size_t v,
             KindCounts* counts, uint32_t* kind);

/// Adds `add` into `to`, field by field.
void addCounts(const KindCounts& add, KindCounts* to);
/// Counts one packed vertex of kind `kind` (MORPH_KIND_*).
void countKind(uint32_t kind, KindCounts* counts);

/// One candidate's t = 0.5 volume, deviation and counts (and each group's
/// t = 0.5 volume with PlaneScope::Parts or Regions), straight from the
/// geometry of planeCircle without building arcs.
PlaneTrial tryPlane(const MeshPair& pair, const PlanOptions& options, const Stage& s, const Plane& plane);

}  // namespace morph::paper
