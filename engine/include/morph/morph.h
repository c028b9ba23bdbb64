// morph/morph.h — the one entry point: a mesh pair and a method → a Morph that
// gives the shape at any t on the CPU, and the plan the GPU evaluates.
//
//   morph::MeshPair pair;                       // morph/mesh.h validatePair
//   morph::MethodSpec method;                   // keyed (the default) unless parsed
//   if (morph::Status s = morph::parseMethod("axis", &method); !s) …
//   morph::Morph m;
//   if (morph::Status s = morph::Morph::create(pair, method, {}, &m); !s) …
//   std::vector<glm::vec3> half = m.frame(0.5f);   // the CPU reference
//   const morph::Plan& plan = m.plan();             // for morph/vk/embed.h
//
// Every command of the `morph` executable, the pictures and the benchmarks
// go through this header: the method names are decoded here and nowhere else.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "morph/mesh.h"
#include "morph/plan.h"
#include "morph/status.h"

namespace morph {

/// Where the circles' centres come from.
enum class Centres {
  /// The paper's pipeline (engine/src/paper/paper_plan.h): own circles,
  /// directory vertices, θ stealing, plane-specific centres in the
  /// transformation plane chosen by volume.
  Planes,
  /// Beyond the paper: every vertex's own best-fit rotation axis and a screw
  /// motion about it (axis/vertex_axis.h); normals and planes are not used.
  VertexAxis,
  /// Beyond the paper: every vertex on the circle through its ARAP t = 0.5
  /// position, evaluated with Evaluation::Uniform (arap/midpoint.h); normals and
  /// planes are not used.
  ArapMidpoint,
  /// Beyond the paper: every vertex on PlanOptions::segments circle segments
  /// through its ARAP shapes at t = j/(2K), evaluated with Evaluation::Keyed
  /// (keyed/keyed_plan.h); normals and planes are not used.
  ArapKeys,
};

/// How face normals are weighted into a vertex normal.
enum class NormalWeighting {
  /// The paper's eq. 5/6: face i weighs (A_i / A_max) · arccos(n_i·n'_i) / π,
  /// where A_max is the largest area among the vertex's faces on the same mesh
  /// and n_i, n'_i are the face's normals on the initial and the target mesh:
  /// 0 for a face that does not turn, 1 for one that turns by π. Named
  /// "paper" on the command line.
  AreaTurn,
  Gouraud,  ///< eq. 3: plain average of the incident face normals.
  Angle,    ///< eq. 4: weighted by the face's corner angle at the vertex.
  Area,     ///< eq. 4: weighted by the face's area.
};

/// Parses "paper", "gouraud", "angle" or "area"; false for anything else.
bool parseNormalWeighting(const std::string& name, NormalWeighting* out);
const char* toString(NormalWeighting weighting);

/// The nested candidate sets of the paper's pipeline (3 ⊂ 9 ⊂ 12, described
/// in engine/src/paper/planes.h); count must be 3, 9 or 12 (else empty).
std::vector<Plane> candidatePlanes(int count);

/// A plane from a user-given normal "X,Y,Z" (normalised). Fails on a zero,
/// non-finite or malformed vector.
bool parsePlane(const std::string& text, Plane* out, std::string* error);

/// The thresholds of the region rule (PlaneScope::Regions; the rule is
/// described in engine/src/regions/regions.h).
struct RegionOptions {
  /// Axis lines within this angle of the seed's join its region (30°).
  double axis_angle = 30.0 * kPi / 180.0;
  /// A vertex turning by less than this fraction of its part's largest turn
  /// is neutral.
  double neutral_fraction = 0.1;
  /// …and so is one turning by less than this, in radians (1e-3: 0.057°).
  double min_angle = 1e-3;
  /// Regions below this fraction of their part's vertices are merged.
  double min_fraction = 0.1;
};

/// Which parts of the mesh choose a transformation plane of their own
/// (Centres::Planes only). Each chooses among the candidates by the paper's
/// criterion applied to it alone: the candidate whose t = 0.5 shape gives its
/// triangles (capped as the whole mesh's volume is capped) the volume nearest
/// (V_initial + V_target)/2 of its own; ties go to the earlier candidate.
enum class PlaneScope {
  /// The paper: one plane for the whole mesh.
  Mesh,
  /// Beyond the paper (its "future work": planes per region): every connected
  /// part. θ stealing never crosses parts (no edge joins them), so each part's
  /// arcs are exactly those of its plane's trial. A mesh of one part gets the
  /// same plan as with Mesh.
  Parts,
  /// Beyond the paper (its "future work" in full): every region — connected
  /// parts, split further where the vertices' best-fit rotation axes differ
  /// (RegionOptions). θ stealing stays inside regions: a vertex steals only
  /// from a directory vertex of its own region, under its region's plane, and
  /// a region without any directory vertex for its plane moves linearly (the
  /// unreached rule). Every trial (PlanReport::trials) is then taken with
  /// stealing kept inside regions, so `chosen` is the best single plane under
  /// that stealing; with one region per part (a rigid turn, no turn) the
  /// trials and the plan are those of Mesh, bit for bit. Regions never span
  /// parts, so this refines Parts.
  Regions,
};

/// What buildPlan uses.
struct PlanOptions {
  Centres centres = Centres::Planes;
  NormalWeighting normals = NormalWeighting::AreaTurn;
  /// Candidate planes; buildPlan fails on an empty list.
  std::vector<Plane> planes = candidatePlanes(12);
  /// A vertex is a directory vertex when its normal is within this angle of
  /// the plane (the paper: π/180).
  double directory_angle = kPi / 180.0;
  /// Threads for preprocessing; 0: one per core. The candidate planes are
  /// tried in parallel (each thread takes every threads-th plane, at most one
  /// thread per plane), and so are the per-vertex stages (own circles,
  /// packing: chunks of 512 vertices). The plan is bit-identical for every
  /// value: every vertex and every trial is computed independently and the
  /// results are combined in a fixed order.
  unsigned threads = 0;
  /// Beyond the paper: which parts of the mesh choose a plane of their own
  /// (Centres::Planes only; see PlaneScope).
  PlaneScope scope = PlaneScope::Mesh;
  /// The region rule's thresholds (PlaneScope::Regions only).
  RegionOptions regions;
  /// Centres::ArapKeys only: the number K of arc segments per vertex, 1 …
  /// kMaxKeyedSegments (16, morph/plan.h)
  /// (buildPlan fails outside). The plan holds K records per vertex; a frame
  /// reads one segment's. Default 12, the fewest that keep the edge lengths
  /// within 1.1× ARAP's distortion on smooth bends (docs/measurements.md,
  /// "Keyed arcs against the ARAP path").
  uint32_t segments = 12;
};

/// The plan of `options.centres` for `pair`: the paper's pipeline (Planes), the
/// per-vertex axes (VertexAxis), the ARAP midpoint arcs (ArapMidpoint) or
/// the keyed ARAP arcs (ArapKeys). Fails with one line: an empty plane list
/// (Planes), an ARAP factorisation that fails ("arap: …", ArapMidpoint and
/// ArapKeys), a segment count outside 1 … kMaxKeyedSegments ("keyed: …").
Status buildPlan(const MeshPair& pair, const PlanOptions& options, Plan* out);

/// The paper's pipeline for one given plane only, with its single trial
/// filled in (buildPlan runs the same steps per candidate). For tests and
/// tools that study one plane.
Status buildPlanForPlane(const MeshPair& pair, const PlanOptions& options, const Plane& plane, Plan* out);

/// The methods, in the order `morph` lists them.
enum class MethodId : uint32_t {
  Linear,    ///< straight lines (1 − t)·P + t·P' (the paper's eq. 14–16): the baseline
  Paper,     ///< the paper as written: its arcs, central projection of the chord point (eq. 17–19)
  Uniform,   ///< the paper's arcs at constant angular speed (same plane choice as paper)
  Axis,      ///< beyond the paper: each vertex's best-fit rotation axis, a screw motion
  Midpoint,  ///< beyond the paper: arcs through the as-rigid-as-possible t = 0.5 shape
  Keyed,     ///< beyond the paper: K arc segments per vertex along the as-rigid-as-possible path (default)
  Arap,      ///< as-rigid-as-possible interpolation, a sparse solve per frame, CPU only
};

/// A method as the user names it, and what it means to the engine: which plan
/// it builds (Centres), how that plan's records are evaluated (Evaluation: the
/// kernel of the CPU reference and the GPU), and whether frames come from ARAP
/// solves instead of the plan.
struct MethodSpec {
  MethodId id = MethodId::Keyed;

  /// "linear", "paper", "uniform", "axis", "midpoint", "keyed" or "arap".
  const char* name() const;
  /// How the plan's records are evaluated: Projection for paper, Linear for
  /// linear, Keyed for keyed, Uniform for every other method.
  Evaluation evaluation() const;
  /// Where the plan's circle centres come from.
  Centres centres() const;
  /// True for linear, paper and uniform: the paper's pipeline, which chooses
  /// transformation planes (PlanOptions::planes, scope) by volume.
  bool usesPlanes() const;
  /// False for arap alone: its frames are ARAP solves, not a plan's arcs, so
  /// there is nothing for the GPU kernel to evaluate.
  bool hasGpuPlan() const;
  /// True for midpoint, keyed and arap, whose preprocessing factorises the ARAP
  /// system (and can fail where that factorisation does).
  bool solvesArap() const;

  bool operator==(const MethodSpec& other) const { return id == other.id; }
  bool operator!=(const MethodSpec& other) const { return id != other.id; }
};

/// Every method, in MethodId order.
const std::vector<MethodSpec>& allMethods();
/// "linear, paper, uniform, axis, midpoint, keyed or arap", for messages and --help.
std::string methodNames();
/// The method used when none is named.
MethodSpec defaultMethod();
/// A method from its name; fails with "'NAME' is not linear, paper, …".
Status parseMethod(const std::string& name, MethodSpec* out);
/// A comma-separated list such as "linear,paper,uniform" (no spaces, no
/// repeats, at least one); errors name the bad entry and the list.
Status parseMethodList(const std::string& list, std::vector<MethodSpec>* out);

/// One morph of one mesh pair by one method: its preprocessing, done once by
/// create(), and the shape at any t. Holds its own copy of what it needs (the
/// pair may go away). Movable, not copyable; const calls may run concurrently.
class Morph {
 public:
  Morph();
  ~Morph();
  Morph(Morph&&) noexcept;
  Morph& operator=(Morph&&) noexcept;

  /// Runs the method's preprocessing on `pair` with `options` (their
  /// `centres` is set by the method): the paper's plane choice (linear,
  /// paper, uniform), the per-vertex axes (axis), one ARAP solve for the
  /// midpoint arcs (midpoint), or the ARAP factorisation and, from it, the
  /// midpoint plan (arap). Fails with one line (an empty plane list, an ARAP
  /// factorisation that fails: "arap: …"); writes nothing to *out then.
  static Status create(const MeshPair& pair, const MethodSpec& method, const PlanOptions& options, Morph* out);

  /// The Morphs of `methods`, in their order, each as create() would make it,
  /// but preprocessing each plan once: methods that build the same plan (the
  /// same centres, both with a GPU plan — linear, paper and uniform evaluate
  /// one plan of the paper's pipeline) share it. Fails as create() does, on
  /// the first method that fails; writes nothing to *out then.
  static Status createAll(const MeshPair& pair, const std::vector<MethodSpec>& methods, const PlanOptions& options,
                          std::vector<Morph>* out);

  const MethodSpec& method() const;
  /// The options it was created with, `centres` as the method set it.
  const PlanOptions& options() const;
  size_t vertexCount() const;

  /// The shape at t on the CPU: writes vertexCount() positions to `out`
  /// (caller-owned). t ≤ 0 gives the initial positions and t ≥ 1 the target
  /// positions, bit for bit. For every method but arap this is
  /// morph/evaluate.h evaluate(plan(), t, evaluation()), the reference the GPU is
  /// checked against; for arap, an ARAP solve rounded to float.
  void frame(float t, glm::vec3* out) const;
  std::vector<glm::vec3> frame(float t) const;

  /// The plan (records the GPU kernel evaluates with evaluation(), and the
  /// preprocessing's report). For arap, the midpoint plan built from the same
  /// factorisation: its arcs are the GPU's nearest to ARAP's path, but arap's
  /// frames do not come from it (hasGpuPlan() is false).
  const Plan& plan() const;
  Evaluation evaluation() const { return method().evaluation(); }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace morph
