// morph/plan.h — the plan: what preprocessing hands to the per-frame
// evaluation (the packed per-vertex records, morph/plan_layout.h) and its
// report. Data only: morph/morph.h builds plans (buildPlan, Morph),
// morph/evaluate.h evaluates them on the CPU, morph/vk/embed.h on the GPU.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "morph/plan_layout.h"

namespace morph {

/// How a plan's records are evaluated at t, by the CPU reference
/// (morph/evaluate.h) and the GPU kernel (shaders/arc.comp) alike. A method
/// (morph/morph.h MethodSpec) is a plan plus one of these.
enum class Evaluation : uint32_t {
  /// The paper as written: central projection of the chord point (eq. 17–19).
  /// Keeps the arcs but not the timing: at large angles it rushes through the
  /// middle of the arc. What `--method paper` evaluates.
  Projection = gpu::MORPH_METHOD_PAPER,
  /// The paper's arcs at constant angular speed. At t = 0.5 it gives the same
  /// shape as Projection (the chord's midpoint projects onto the arc's
  /// midpoint), so the plane choice is the same.
  Uniform = gpu::MORPH_METHOD_UNIFORM,
  /// Straight lines, (1 − t)·P + t·P' (eq. 14–16): the baseline.
  Linear = gpu::MORPH_METHOD_LINEAR,
  /// A keyed plan's segments (Plan::segments of them), each with its own
  /// timing (morph/plan_layout.h "Keyed plans"): the segment of t, then its
  /// arc at the local time. What `--method keyed` evaluates; only for plans
  /// built with Centres::ArapKeys.
  Keyed = gpu::MORPH_METHOD_KEYED,
};

/// The evaluation's name as methods and frame files give it: "paper"
/// (Projection), "uniform", "linear", "keyed".
const char* toString(Evaluation evaluation);

/// One candidate transformation plane: a name for reports and its unit
/// normal (only its direction matters: u and −u are the same plane).
struct Plane {
  std::string name;
  glm::dvec3 normal{0.0};
};

/// What the ARAP preprocessing found (midpoint and arap).
struct ArapStats {
  size_t components = 0;           ///< connected components (non-degenerate triangles)
  size_t free_vertices = 0;        ///< unknowns of the factorised system
  size_t linear_vertices = 0;      ///< vertices in no non-degenerate triangle
  size_t skipped_triangles = 0;    ///< degenerate in the initial mesh: no weight
  /// det A_f ≤ 0: the target triangle is degenerate. (A mirrored triangle is
  /// not: its normal column comes from its own edges, so it becomes a flip, a
  /// half turn about an in-plane axis.)
  size_t singular_triangles = 0;
  /// φ_f within kArapHalfTurn of π: the sense is the component's (the header's rule).
  size_t half_turns = 0;
  /// Components whose best-fit turn φ_g is within kArapHalfTurn of π: their
  /// sense is set by the header's rule.
  size_t half_turn_components = 0;
  /// The largest per-triangle turn φ_f, radians: at most π, or below
  /// π + kArapHalfTurn for a half turn taken in its component's sense.
  double max_angle = 0.0;
};

/// With PlaneScope::Regions: the plane one region chose.
struct RegionPlane {
  size_t vertices = 0;      ///< the region's own vertex count
  size_t part = 0;          ///< its connected part (in the order of their smallest vertex)
  size_t trial = 0;         ///< index into Plan::trials
  double deviation = 0.0;   ///< |(V0 + V1)/2 − V(0.5)| of the region with that plane
  glm::dvec3 axis{0.0};     ///< the region's mean axis of turn (unit)
  double angle = 0.0;       ///< its mean turn, radians
};

/// With PlaneScope::Parts: the plane one part chose.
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
  /// With PlaneScope::Parts: each part's capped volume at t = 0.5 with this
  /// plane (parts in the order of their smallest vertex); with
  /// PlaneScope::Regions each region's (same order); empty otherwise.
  std::vector<double> part_volume_half;
};

/// How well a Centres::ArapMidpoint plan meets its ARAP midpoint M
/// (arap/midpoint.h): |M − Q| per vertex, Q the arc's own t = 0.5 point, in
/// the mesh's length unit (double precision, before packing into float).
struct MidpointFit {
  bool used = false;          ///< false for every other kind of plan
  double residual_max = 0.0;
  double residual_mean = 0.0;
  size_t clamped = 0;         ///< sagittas shortened to the largest turn
  ArapStats arap;             ///< what the ARAP preprocessing found
};

/// How a Centres::ArapKeys plan meets its keys (keyed/keyed_plan.h): the
/// as-rigid-as-possible shapes at t = j/(2K), j = 0 … 2K, that its K segments
/// pass through.
struct KeyedFit {
  bool used = false;          ///< false for every other kind of plan
  uint32_t segments = 0;      ///< K
  /// The largest |evaluated − key| over the segments' middle and end keys,
  /// evaluated in float as the evaluators do (the start keys are exact: the
  /// records hold them), in the mesh's length unit; but the chords' middle keys.
  double key_error_max = 0.0;
  /// Segments whose circle through the keys would have looped far beyond
  /// them, now the chord from their start to their end key (keyed_plan.h,
  /// step 3), and the largest |evaluated − middle key| among them.
  size_t chords = 0;
  double chord_miss_max = 0.0;
  ArapStats arap;             ///< what the ARAP preprocessing found
};

/// What the preprocessing decided and found, for reports and tests; the GPU
/// never reads it.
struct PlanReport {
  /// The plane table: every candidate as tested, and which one won. Methods
  /// that test no plane (axis, midpoint) have one trial, named for the method.
  std::vector<PlaneTrial> trials;
  size_t chosen = 0;
  double volume_initial = 0.0;  ///< capped volume of the initial shape
  double volume_target = 0.0;   ///< capped volume of the target shape
  size_t missing_normals = 0;   ///< vertices without a normal (the paper's pipeline)
  MidpointFit midpoint;         ///< Centres::ArapMidpoint only
  KeyedFit keyed;               ///< Centres::ArapKeys only

  /// With PlaneScope::Parts: one entry per connected part, in the order of
  /// their smallest vertex index (empty otherwise). `chosen` is then still
  /// the best single plane for the whole mesh, for comparison.
  std::vector<PartPlane> part_planes;
  /// With PlaneScope::Regions: one entry per region, in the order of their
  /// smallest vertex index (empty otherwise); `chosen` as above.
  std::vector<RegionPlane> region_planes;
  /// With PlaneScope::Parts or Regions: the kinds of vertex in the packed
  /// records (over all parts or regions, each with its plane).
  KindCounts part_counts;

  const PlaneTrial& chosenTrial() const { return trials[chosen]; }
};

/// The most segments a keyed plan may have (PlanOptions::segments, 1 … this).
constexpr uint32_t kMaxKeyedSegments = 16;

/// The plan: the per-vertex payload the per-frame evaluation reads, in the
/// GPU's layout (morph/plan_layout.h), and beside it the report.
struct Plan {
  /// One record and one axis word per vertex and segment, segment-major
  /// (morph/plan_layout.h): segments × vertexCount() of each.
  std::vector<gpu::MorphArcRecord> records;
  std::vector<uint32_t> axes;
  /// 1, or K for a keyed plan (Evaluation::Keyed).
  uint32_t segments = 1;
  /// The target positions P', for t = 1 and the linear method.
  std::vector<glm::vec3> targets;
  /// Diagnostics only: not uploaded, not needed to evaluate.
  PlanReport report;

  size_t vertexCount() const { return segments > 1 ? records.size() / segments : records.size(); }
};

}  // namespace morph
