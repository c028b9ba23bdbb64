// morph/plan.h — the preprocessing: from a mesh pair to the packed per-vertex plan.
//
// The paper's pipeline (its section 3, as ../shared/paper/NOTES.md reads it):
//  1. vertex normals n1, n2 (morph/normals.h) and every vertex's own circle
//     (morph/circle.h) — these do not depend on the plane, so they are computed
//     once, not once per candidate;
//  2. for each candidate transformation plane (morph/planes.h):
//     - directory vertices: those with a normal n1 at angle α ≤ 1° to the plane
//       (|n1·u| ≤ sin 1°). They keep their own circle (or move linearly if they
//       have none, which means θ_d = 0);
//     - every other vertex steals θ from its nearest directory vertex in edge
//       hops (multi-source BFS; ties go to the nearest in space among the
//       donors of the neighbours one hop nearer, then the smaller index; morph/topology.h)
//       and gets the plane-specific circle (morph/circle.h planeCircle): centre
//       in the plane through P parallel to the transformation plane, the
//       candidate nearer its own centre, or — when it has no own centre — the
//       one that turns the same way about u as its donor;
//     - a vertex that no directory vertex reaches (a part with none) moves
//       linearly, and so does one whose stolen θ is 0;
//     - the shape at t = 0.5 and its volume (morph/volume.h cappedVolume);
//  3. the plane whose t = 0.5 volume is closest to (V_initial + V_final)/2
//     wins (eq. 20–21); ties go to the earlier candidate.
// Cost: O(V + T) per candidate; no neighbour lists beyond one CSR adjacency.
#pragma once

#include <string>
#include <vector>

#include "morph/arap.h"
#include "morph/circle.h"
#include "morph/mesh.h"
#include "morph/normals.h"
#include "morph/plan_layout.h"
#include "morph/planes.h"
#include "morph/regions.h"
#include "morph/status.h"

namespace morph {

/// The per-frame methods. Every method evaluates the same plan.
enum class Method : uint32_t {
  /// The paper as written: central projection of the chord point (eq. 17–19).
  /// Keeps the arcs but not the timing: at large angles it rushes through the
  /// middle of the arc.
  Paper = gpu::MORPH_METHOD_PAPER,
  /// The paper's arcs at constant angular speed. At t = 0.5 it gives the same
  /// shape as Paper (the chord's midpoint projects onto the arc's midpoint), so
  /// the plane choice is the same. The default: it is what Paper means to do.
  Uniform = gpu::MORPH_METHOD_UNIFORM,
  /// Straight lines, (1 − t)·P + t·P' (eq. 14–16): the baseline.
  Linear = gpu::MORPH_METHOD_LINEAR,
};

const char* toString(Method method);

/// Where the circles' centres come from.
enum class Centres {
  /// The paper's pipeline (this header): own circles, directory vertices,
  /// θ stealing, plane-specific centres, the plane chosen by volume.
  Paper,
  /// Beyond the paper: every vertex's own best-fit rotation axis and a screw
  /// motion about it (morph/vertex_axis.h); normals and planes are not used.
  VertexAxis,
  /// Beyond the paper: every vertex on the circle through its ARAP t = 0.5
  /// position, evaluated with Method::Uniform (morph/midpoint.h); normals and
  /// planes are not used.
  ArapMidpoint,
};

/// What buildPlan uses.
struct PlanOptions {
  Centres centres = Centres::Paper;
  NormalWeighting normals = NormalWeighting::Paper;
  /// Candidate planes; buildPlan fails on an empty list.
  std::vector<Plane> planes = candidatePlanes(12);
  /// A vertex is a directory vertex when its normal is within this angle of
  /// the plane (the paper: π/180).
  double directory_angle = 3.14159265358979323846 / 180.0;
  /// Threads for preprocessing; 0: one per core. The candidate planes are
  /// tried in parallel (each thread takes every threads-th plane, at most one
  /// thread per plane), and so are the per-vertex stages (own circles,
  /// packing: chunks of 512 vertices). The plan is bit-identical for every
  /// value: every vertex and every trial is computed independently and the
  /// results are combined in a fixed order.
  unsigned threads = 0;
  /// Beyond the paper (its "future work": planes per region), Centres::Paper
  /// only: every connected part of the mesh (morph/parts.h) gets its own
  /// plane, chosen among the candidates by the paper's criterion applied to
  /// that part alone — the candidate whose t = 0.5 shape gives the part the
  /// capped volume nearest (V_part,initial + V_part,target)/2; ties go to the
  /// earlier candidate. θ stealing never crosses parts (no edge joins them),
  /// so each part's arcs are exactly those of its plane's trial. A mesh of
  /// one part gets the same plan as without this option.
  bool per_part_planes = false;
  /// Beyond the paper (its "future work" in full), Centres::Paper only: every
  /// region of the mesh (morph/regions.h: connected parts, split further where
  /// the vertices' best-fit rotation axes differ) gets its own plane, chosen
  /// among the candidates by the paper's criterion applied to that region
  /// alone — the candidate whose t = 0.5 shape gives the region's triangles
  /// (capped as morph/volume.h cappedVolume caps a mesh) the volume nearest
  /// (V_region,initial + V_region,target)/2; ties go to the earlier candidate.
  /// θ stealing stays inside regions: a vertex steals only from a directory
  /// vertex of its own region, under its region's plane, and a region without
  /// any directory vertex for its plane moves linearly (the unreached rule).
  /// Every trial (Plan::trials) is then taken with stealing kept inside
  /// regions, so `chosen` is the best single plane under that stealing; with
  /// one region per part (a rigid turn, no turn) the trials and the plan are
  /// those without this option, bit for bit. Regions never span parts, so
  /// this refines per_part_planes: the two are exclusive (buildPlan fails when
  /// both are set).
  bool region_planes = false;
  /// The region rule's thresholds (region_planes only).
  RegionOptions regions;
};

/// With PlanOptions::region_planes: the plane one region chose.
struct RegionPlane {
  size_t vertices = 0;      ///< the region's own vertex count
  size_t part = 0;          ///< its connected part (morph/parts.h order)
  size_t trial = 0;         ///< index into Plan::trials
  double deviation = 0.0;   ///< |(V0 + V1)/2 − V(0.5)| of the region with that plane
  glm::dvec3 axis{0.0};     ///< the region's mean axis (morph/regions.h MeshRegion)
  double angle = 0.0;       ///< its mean turn, radians
};

/// With PlanOptions::per_part_planes: the plane one part chose.
struct PartPlane {
  size_t vertices = 0;      ///< the part's vertex count
  size_t trial = 0;         ///< index into Plan::trials
  double deviation = 0.0;   ///< |(V0 + V1)/2 − V(0.5)| of the part with that plane
};

/// Counts of the kinds of vertex for one candidate plane.
struct KindCounts {
  size_t own = 0;       ///< directory vertices with their own circle
  size_t plane = 0;     ///< non-directory, plane circle, nearest own centre
  size_t fallback = 0;  ///< non-directory, plane circle, side by donor's sense
  size_t linear = 0;    ///< straight lines, for any reason
  size_t directory = 0; ///< directory vertices (own circle or θ_d = 0)
  size_t unreached = 0; ///< non-directory vertices no directory vertex reaches
};

/// One candidate plane as tested: its t = 0.5 volume and what it did.
struct PlaneTrial {
  Plane plane;
  double volume_half = 0.0;  ///< capped volume of the t = 0.5 shape
  double deviation = 0.0;    ///< |V_ref − volume_half|
  KindCounts counts;
  /// With PlanOptions::per_part_planes: each part's capped volume at t = 0.5
  /// with this plane (morph/parts.h order); with PlanOptions::region_planes
  /// each region's (morph/regions.h order); empty otherwise.
  std::vector<double> part_volume_half;
};

/// How well a Centres::ArapMidpoint plan meets its ARAP midpoint M
/// (morph/midpoint.h): |M − Q| per vertex, Q the arc's own t = 0.5 point, in
/// the mesh's length unit (double precision, before packing into float).
struct MidpointFit {
  bool used = false;          ///< false for every other kind of plan
  double residual_max = 0.0;
  double residual_mean = 0.0;
  size_t clamped = 0;         ///< sagittas shortened to the largest turn
  ArapStats arap;             ///< what the ARAP preprocessing found
};

/// The plan: everything the per-frame evaluation needs, in the GPU's layout,
/// plus what the preprocessing decided (for reports).
struct Plan {
  /// One record and one axis word per vertex (morph/plan_layout.h).
  std::vector<gpu::MorphArcRecord> records;
  std::vector<uint32_t> axes;
  /// The target positions P', for t = 1 and the linear method.
  std::vector<glm::vec3> targets;
  /// The plane table: every candidate as tested, and which one won.
  std::vector<PlaneTrial> trials;
  size_t chosen = 0;
  double volume_initial = 0.0;  ///< capped volume of the initial shape
  double volume_target = 0.0;   ///< capped volume of the target shape
  size_t missing_normals = 0;   ///< vertices without a normal (morph/normals.h)
  MidpointFit midpoint;         ///< Centres::ArapMidpoint only

  /// With PlanOptions::per_part_planes: one entry per connected part, in the
  /// order of their smallest vertex index (empty otherwise). `chosen` is then
  /// still the best single plane for the whole mesh, for comparison.
  std::vector<PartPlane> part_planes;
  /// With PlanOptions::region_planes: one entry per region, in the order of
  /// their smallest vertex index (empty otherwise); `chosen` as above.
  std::vector<RegionPlane> region_planes;
  /// With PlanOptions::per_part_planes or region_planes: the kinds of vertex
  /// in the packed records (over all parts or regions, each with its plane).
  KindCounts part_counts;

  size_t vertexCount() const { return records.size(); }
  const PlaneTrial& chosenTrial() const { return trials[chosen]; }
};

/// Runs the whole preprocessing. Fails on an empty plane list (Centres::Paper),
/// on per_part_planes and region_planes together, and, for
/// Centres::ArapMidpoint, when the ARAP factorisation fails.
Status buildPlan(const MeshPair& pair, const PlanOptions& options, Plan* out);

/// Packs one vertex's arc into its record and axis word. `p` is the vertex's
/// initial position (copied bit for bit), `p_target` its target. A linear arc,
/// θ rounding to 0 in float, or a radius outside [2^-60, 2^60] (where the
/// float evaluation would leave float's normal range) becomes a line
/// (MORPH_KIND_LINE); θ is clamped below π in float.
void packArc(const Arc& arc, const glm::vec3& p, const glm::vec3& p_target, uint32_t kind,
             gpu::MorphArcRecord* record, uint32_t* axis_word);

struct Boundary;  // morph/volume.h
/// Completes a plan built without candidate planes (Centres::VertexAxis,
/// Centres::ArapMidpoint) whose records, axes and targets are filled: sets its
/// initial and target capped volumes (over `boundary`, found for
/// pair.triangles), `trial`'s t = 0.5 volume (Method::Uniform) and deviation,
/// and makes `trial` its single, chosen trial.
void finishSingleTrial(const MeshPair& pair, const Boundary& boundary, PlaneTrial trial, Plan* plan);

/// The plan for one given plane only, with its single trial filled in
/// (buildPlan runs the same steps per candidate). For tests and tools that
/// study one plane.
Status buildPlanForPlane(const MeshPair& pair, const PlanOptions& options, const Plane& plane,
                         Plan* out);

}  // namespace morph
