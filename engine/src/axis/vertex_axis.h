// axis/vertex_axis.h — beyond the paper: centres that follow any turn.
//
// The paper's centres come from one global transformation plane, so a turn
// about an oblique axis, or different turns in different parts, defeat them
// (../shared/paper/NOTES.md, last section). This builder gives every vertex
// its own rotation axis instead:
//  1. the best-fit rotation R of the vertex's neighbourhood — the vertex and
//     its 1- and 2-ring in edge hops — from the initial to the target shape
//     (Kabsch: the rotation minimising Σ |R(a_j − ā) − (b_j − b̄)|² over the
//     neighbourhood's points, a and b their initial and target positions, ā
//     and b̄ their centroids; via the SVD of the 3×3 covariance, with the
//     reflection case excluded);
//  2. R's axis w and angle θ (0 ≤ θ ≤ π);
//  3. a screw motion: the circle about the axis parallel to w that turns P by
//     θ onto P'' = P' − ((P' − P)·w) w, plus the linear motion along w
//     (stages/circle.h planeCircle with u = w, turning counter-clockwise about
//     w, as R does).
// The result is an ordinary plan (morph/plan.h): the same record, the same
// CPU and GPU evaluators (at constant angular speed, Evaluation::Uniform). A rigid
// motion of the whole mesh — a screw about any axis — is followed exactly at
// every t. It is invariant under moving, turning and scaling the input: it
// uses only differences of positions and a rotation fit.
// Half turns: where a vertex's rotation is π to rounding (VertexRotation::
// half_turn), its axis's sign comes from rounding, so neighbours of a rigid
// 180° turn would go opposite ways round and the shapes between would tear.
// Within each connected part (regions/parts.h) all such vertices take one
// sense, by arap/arap.h's rule (a): the axis points from the plane through
// the part's area-weighted surface centroid perpendicular to it towards the
// part's first vertex (in index order) at least 1e-4 of the part's radius off
// that plane; a part flat in that plane takes the axis whose largest
// coordinate is positive (ARAP's rule (c); its rule (b), the side the
// triangles face, is not used). So a rigid half turn goes by +π about the
// axis ARAP and the midpoint arcs take, every vertex the same way.
// Vertices whose neighbourhood does not determine a rotation (fewer than two
// non-parallel edge directions), or whose turn is below 1e-9 rad, move on a
// straight line. Cost: O(Σ |2-ring|) ≈ O(V) on meshes of bounded degree.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "morph/mesh.h"
#include "morph/plan.h"
#include "morph/status.h"

namespace morph {

struct Adjacency;  // stages/topology.h

/// One vertex's best-fit rotation (step 1–2 above).
struct VertexRotation {
  /// False when the neighbourhood does not determine a rotation (fewer than
  /// three points, or fewer than two non-parallel edge directions) or the
  /// turn is below 1e-9 rad: the vertex moves on a straight line.
  bool turns = false;
  glm::dvec3 axis{0.0};  ///< unit axis, counter-clockwise by `angle` (turns only)
  double angle = 0.0;    ///< in (0, π] (turns only)
  /// The turn is π to the precision of float input (2 sin θ < 1e-4, within
  /// 5·10⁻⁵ rad of π): the two senses are the same rotation to that precision
  /// and `axis`'s sign is arbitrary (buildVertexAxisPlan orients it).
  bool half_turn = false;
};

/// Every vertex's best-fit rotation of its 1- and 2-ring from pair.from to
/// pair.to (steps 1–2 above), `adjacency` built from pair.triangles. What
/// buildVertexAxisPlan turns into screws and regions/regions.h clusters.
/// O(Σ |2-ring|). Each vertex is independent of the others: `threads` (as
/// PlanOptions::threads; 0: one per core) take chunks of 512 vertices, and the
/// result is the same for every value.
std::vector<VertexRotation> vertexRotations(const MeshPair& pair, const Adjacency& adjacency,
                                            unsigned threads = 1);

/// Builds the per-vertex-axis plan. Its single trial is named
/// "per-vertex axes" (normal (0, 0, 0)); arcs count as own circles.
Status buildVertexAxisPlan(const MeshPair& pair, Plan* out);

}  // namespace morph
