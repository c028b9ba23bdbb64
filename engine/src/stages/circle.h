// stages/circle.h — one vertex's circle arc from P to P' (the paper's eq. 7–13
// and the plane-specific centres at the end of its section 3.3).
//
// All in double precision. Every arc is described the same way, as the rotation
// that carries P onto its end point about a centre C and a unit axis w:
//   end = C + R(w, θ)(P − C)      (+ h·w for the linear part along the axis)
// which is what the packed plan (morph/plan_layout.h) stores.
#pragma once

#include <glm/vec3.hpp>

namespace morph {

/// Why a vertex has no circle and moves on a straight line instead.
enum class LinearReason : uint8_t {
  None = 0,          ///< it has a circle
  Stationary,        ///< P' = P (to within 1e-12 of the pair's size)
  NoNormal,          ///< n1 or n2 is missing (stages/normals.h)
  NormalAlongChord,  ///< n1 ∥ PP' (the plane holding n1 and the chord is undefined) or
                     ///< n2' ∥ PP' (I lies on the chord's line: no side to put C on)
  ParallelNormals,   ///< n1 × n2' = 0 after projection: the lines do not meet (eq. 7)
  ZeroAngle,         ///< θ = 0 (own, or stolen from a linear directory vertex)
  OnAxis,            ///< P lies on the rotation axis: only the axial part moves
};

/// A circle arc, or the reason there is none.
struct Arc {
  LinearReason linear = LinearReason::None;
  double theta = 0.0;     ///< turning angle in radians, in (0, π)
  glm::dvec3 centre{0.0};
  glm::dvec3 axis{0.0};   ///< unit: P rotates by +θ about it (right-hand rule)
  double axial = 0.0;     ///< signed distance moved along the axis by t = 1

  bool isArc() const { return linear == LinearReason::None; }
  double radius(const glm::dvec3& p) const;
};

/// The vertex's own circle (eq. 7–13), as NOTES.md reads the paper:
/// - n2' = n2 with its component along n1 × PP' removed, so that the lines
///   (P, n1) and (P', n2') are coplanar; n1 ∥ PP' or n2' = 0 → linear;
/// - n1 × n2' = 0 (parallel or antiparallel) → linear; else I = the lines'
///   intersection and θ = arccos(n1 · n2') (eq. 8);
/// - r = |PP'|/2 / sin(θ/2) (eq. 12), |CM| = |PP'|/2 / tan(θ/2) (eq. 13 with
///   its sign slip fixed), C = M ± |CM|·p̂ with p = PP' × (PI × PP') (eq. 9);
/// - side rule: if IP has the sense of n1 and IP' that of n2', C is the
///   candidate on I's side; otherwise the other one.
/// `n1` and `n2` are unit vectors or zero (missing). `tiny` is a length below
/// which P' is taken as equal to P (use 1e-12 × the pair's bounding diagonal).
/// The arc's axial part is 0: P' lies on the circle.
Arc ownCircle(const glm::dvec3& p, const glm::dvec3& p_target, const glm::dvec3& n1,
              const glm::dvec3& n2, double tiny);

/// The plane-specific circle of a non-directory vertex (end of section 3.3):
/// P'' = P' − ((P' − P)·u) u is P' projected onto the plane through P with unit
/// normal u; the centre C lies in that plane with angle PCP'' = θ (the stolen
/// angle); the motion along u is linear (axial = (P' − P)·axis).
/// Of the two candidate centres the one nearer `own_centre` is taken when
/// `own_centre` is given (the paper's rule). When the vertex has no own circle
/// (`own_centre` null) the candidate is chosen by `sense`: the one whose
/// rotation about u has the sign of `sense` (+1 counter-clockwise about u,
/// −1 clockwise) — the plan passes the sense of the directory vertex θ was
/// stolen from, so the vertex turns the way its nearest directory vertex does.
/// θ ≤ 0 gives a ZeroAngle linear arc; P'' = P gives OnAxis.
Arc planeCircle(const glm::dvec3& p, const glm::dvec3& p_target, const glm::dvec3& u,
                double theta, const glm::dvec3* own_centre, double sense, double tiny);

/// Where the arc puts the vertex at time t, moving at constant angular speed
/// (double precision; the CPU and GPU evaluators use the packed float form).
glm::dvec3 arcPointUniform(const Arc& arc, const glm::dvec3& p, const glm::dvec3& p_target,
                           double t);

}  // namespace morph
