// arap/midpoint.h — beyond the paper: arcs through an ARAP midpoint.
//
// The per-vertex arcs of the paper (and of axis/vertex_axis.h) are chosen
// vertex by vertex; a bend is not one turn per vertex (../shared/paper/NOTES.md,
// last section). Here the shape at t = 0.5 comes from a global method instead:
//  1. M = the t = 0.5 shape of the as-rigid-as-possible interpolation
//     (arap/arap.h), computed once in preprocessing (one factorisation, one
//     solve), moved per connected component by the translation that
//     minimises the sum of the squared residuals below (ARAP's energy leaves
//     translation free; fitMidpointTranslation). A rigid motion has zero
//     residual either way; on the demo's bent capsule this halves the volume
//     deviation of the arcs, since the bend's fixed base then stays where its
//     vertices are, instead of where the centroid rule of arap/arap.h puts it;
//  2. per vertex, the circle through P, Q and P', where Q is M projected onto
//     the plane bisecting the chord PP' perpendicularly; Q is then the arc's
//     own midpoint, which the uniform evaluation (constant angular speed,
//     Evaluation::Uniform, plan_layout.h morphArcUniform) passes at t = 0.5.
// Why the projection: at t = 0.5 the uniform evaluation of any record — any
// circle, any screw (circle plus axial motion) — is equidistant from P and P'
// (the half screw carries P to it and it to P'), so it lies on that bisecting
// plane. Q, the point of the plane nearest M, is therefore the best any plan
// of this format can do at t = 0.5 with uniform timing; the residual |M − Q| is
// M's offset along the chord, reported in Plan::midpoint.
// Limits of the format: a record turns by θ ≤ π (stored as the float below
// π, morph/plan.h packArc), so the midpoint's distance from the chord's
// midpoint (the sagitta) is at most the half chord c (θ = π: a half circle
// about the chord's midpoint, which is what a rigid half turn needs); a
// sagitta beyond c is shortened to c (the residual grows by the difference;
// counted as `clamped` when the arc through M would have needed θ > π + 10⁻⁴,
// beyond the rounding of a half turn's points). ARAP's midpoint of a rigid
// half turn turns every vertex the same way (arap/arap.h, half turns), and
// so do these arcs. P' = P (to within
// 1e-12 of the pair's bounding diagonal) or a sagitta giving θ < 1e-9 rad
// gives a straight line (its midpoint is the chord's). The motion is plain
// circles, no axial part (h = 0).
// The plan is an ordinary plan (morph/plan.h): the same record and the same
// CPU and GPU evaluators; every arc counts as an own circle. Its single trial
// is named "ARAP midpoint arcs" (normal (0, 0, 0)).
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "arap/arap.h"
#include "stages/circle.h"
#include "morph/mesh.h"
#include "morph/plan.h"
#include "morph/status.h"

namespace morph {

/// The largest turn a midpoint arc is given: π, a half circle.
constexpr double kMidpointMaxAngle = kPi;

/// How far beyond kMidpointMaxAngle the arc through M must turn before its
/// shortened sagitta counts as clamped (radians): less is the rounding of a
/// half turn's points.
constexpr double kMidpointClampSlack = 1e-4;

/// The circle from P to P' whose arc midpoint is M projected onto the plane
/// bisecting PP' (the header's construction), in double precision.
/// `tiny` is the length below which P' = P (1e-12 × the bounding diagonal).
/// Writes |M − Q| to `residual` and to `clamped` whether the sagitta was
/// shortened to θ = kMidpointMaxAngle from one needing more than
/// kMidpointMaxAngle + kMidpointClampSlack (both optional). A line has
/// LinearReason::Stationary (P' = P) or ZeroAngle (M on the chord's line).
Arc midpointArc(const glm::dvec3& p, const glm::dvec3& p_target, const glm::dvec3& m, double tiny,
                double* residual, bool* clamped);

/// Moves `half` (the ARAP shape at t = 0.5 of `pair`, vertexCount() points),
/// per component of `arap`, by the translation τ minimising
/// Σ_v |Π_v (M_v + τ − (P_v + P'_v)/2)|², Π_v the projector onto the chord
/// direction (the identity where P' = P): the sum of the squared residuals
/// |M − Q| of the projection (before any sagitta is clamped). Directions the chords constrain less than 1e-4 times the best
/// (all chords of a rigid turn are perpendicular to its axis; of a pure
/// translation, parallel) keep ARAP's placement (the least-norm solution). Vertices that
/// ARAP moves linearly are left alone.
void fitMidpointTranslation(const MeshPair& pair, const ArapInterpolation& arap, std::vector<glm::dvec3>* half);

/// Builds the midpoint-arc plan with its own ARAP interpolation of `pair`.
/// Fails only when the ARAP factorisation does (arap/arap.h).
Status buildMidpointPlan(const MeshPair& pair, Plan* out);

/// The same from an ARAP interpolation already built for this pair (so that a
/// caller that also needs ARAP shapes factorises once).
Status buildMidpointPlan(const MeshPair& pair, const ArapInterpolation& arap, Plan* out);

}  // namespace morph
