// keyed/keyed_plan.h — beyond the paper: arcs that follow the
// as-rigid-as-possible path, K segments per vertex.
//
// The midpoint arcs (arap/midpoint.h) meet ARAP's path at one point and only
// on the plane bisecting PP'; on articulated meshes that is still far from
// ARAP between the ends. Here the path is keyed instead:
//  1. the ARAP interpolation (arap/arap.h) gives the shapes X_j at
//     t = j/(2K), j = 0 … 2K (X_0 = the initial and X_2K = the target mesh,
//     exactly; 2K − 1 right-hand sides of the one factorisation, solved
//     together by ArapInterpolation::shapes);
//  2. segment k (t in [k/K, (k+1)/K]) of vertex v is the circle through its
//     keys A = X_2k, B = X_2k+1 and C = X_2k+2 (in that order along the arc),
//     with the timing f = (angle A→B)/(angle A→C) in the record
//     (morph/plan_layout.h "Keyed plans"), so that the segment passes through
//     A at its start, B at its middle and C at its end: every key is met to
//     float rounding (but the middle key of a chord, step 3), t = 0 and t = 1
//     bit for bit;
//  3. the arc may turn by up to 2π (θ stored below 2π): a path that goes out
//     and comes back within one segment (ARAP moves a fixed part of a bend
//     and puts it back) is the circle through its keys the long way round;
//     A = C with B apart is the circle on the diameter AB (in a plane chosen
//     from AB alone), f = 1/2. But a loop (θ > π) through keys that are
//     nearly in a line is a circle far larger than the keys' spread: the
//     vertex would swing round it between the keys (on the bent tongue at
//     K = 6, 0.6 % of the diagonal from ARAP's path, edges stretched by a
//     quarter). Where the loop strays from the polyline A → B → C (its
//     largest distance from it at kKeyedLoopSamples − 1 points evenly spaced
//     in angle) farther than the largest distance between two of the keys,
//     the segment is the chord AC instead, f the fraction of AC at B's
//     nearest point on it: B is then missed by its distance to the chord,
//     at most min(|AB|, |BC|), less than the loop strayed
//     (KeyedFit::chords, chord_miss_max). A loop whose keys are spread
//     round it, as the diameter circle (it strays by its radius, |AB|/2),
//     stays a loop. Collinear keys (the circle's turn below 1e-9 rad) give a
//     line with f the fraction of AC covered at B, projected (clamped to
//     [2^-20, 1 − 2^-20], the timing's domain), as the chord does; all three
//     keys within `tiny` of each other, a stationary vertex.
// The per-frame cost is that of the uniform arcs: one segment's records
// (36 bytes per vertex), one division more. Memory: K records per vertex.
// Why three keys per segment and not two: a circle needs three points, and
// sharing end keys between segments keeps the path continuous (segment k ends
// at X_2k+2, where segment k + 1 starts), to float rounding of the circle.
#pragma once

#include <cstdint>

#include <glm/vec3.hpp>

#include "arap/arap.h"
#include "morph/mesh.h"
#include "morph/plan.h"
#include "morph/status.h"
#include "stages/circle.h"

namespace morph {

/// The smallest timing value (and 1 minus the largest): keeps g(s) defined.
constexpr double kKeyedTimingMin = 0x1p-20;

/// A loop's (a segment's arc beyond a half turn) stray from the keys'
/// polyline is measured at its kKeyedLoopSamples − 1 points at the angles
/// θ·i/kKeyedLoopSamples, 0 < i < kKeyedLoopSamples (the header's step 3).
constexpr int kKeyedLoopSamples = 32;

/// One segment's arc through a, b, c (the header's step 2 and 3), in double
/// precision, and its timing f in (0, 1) (written to `timing`). `tiny` is the
/// length below which two points are the same (1e-12 × the pair's bounding
/// diagonal). Arc::theta is in (0, 2π] here (2π: the diameter circle), not
/// below π as for the other builders: the packing stores it below 2π.
/// `chord` (optional) is set where a loop gave way to the chord AC (step 3).
Arc keyedArc(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, double tiny, double* timing,
             bool* chord = nullptr);

/// Builds the keyed plan of `segments` (1 … kMaxKeyedSegments) segments from
/// an ARAP interpolation of `pair`, with `threads` threads for the packing (0: one per core; the plan is the same for every value).
/// Fails on a segment count out of range or an interpolation of another pair.
Status buildKeyedPlan(const MeshPair& pair, const ArapInterpolation& arap, uint32_t segments, unsigned threads,
                      Plan* out);

/// The same with its own ARAP interpolation; fails also where its
/// factorisation does ("arap: …").
Status buildKeyedPlan(const MeshPair& pair, uint32_t segments, unsigned threads, Plan* out);

}  // namespace morph
