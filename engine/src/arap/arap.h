// arap/arap.h — as-rigid-as-possible shape interpolation: the quality
// reference, and the source of the midpoint arcs (arap/midpoint.h).
//
// Alexa, Cohen-Or and Levin 2000, "As-Rigid-As-Possible Shape Interpolation",
// in the surface form (as in Liu, Yan and Martin 2011, and Xu et al.'s
// Poisson interpolation): per triangle f of the initial mesh,
//  1. the affine map A_f from the initial to the target triangle, made
//     invertible by a fourth vertex offset along the normal, as in Sumner and
//     Popović's deformation transfer: with edges e1 = p2 − p1, e2 = p3 − p1
//     and n = e1 × e2, the columns [e1, e2, n/√|n|] map to the target's
//     [e1', e2', n'/√|n'|], A_f = W·V⁻¹ (the normal column scales like a
//     length, so a uniform scaling by s gives A_f = s·I);
//  2. the polar decomposition A_f = R_f·S_f (via the SVD A = UΣVᵀ:
//     R = U·D·Vᵀ, S = V·D·Σ·Vᵀ, D = diag(1, 1, det(UVᵀ)), so R is a proper
//     rotation; S is symmetric positive semi-definite, since det A_f > 0
//     unless the target triangle is degenerate — a mirrored target triangle
//     has its normal column mirrored too and becomes a half-turn flip);
//  3. A_f(t) = R_f(t)·((1 − t)·I + t·S_f), R_f(t) the rotation by t·φ_f about
//     R_f's axis — the slerp of R_f's unit quaternion (taken with w ≥ 0) from
//     the identity, so 0 ≤ φ_f ≤ π, the shorter way round (Eigen's quaternion
//     from a matrix is Shepperd's method, stable near π). Half turns are the
//     exception, below.
//
// Half turns. At φ = π the two senses are the same rotation, and which one the
// quaternion's sign picks is the rounding of that triangle's positions: left
// alone, neighbouring triangles turn opposite ways and the in-between shapes
// tear. So a turn within 10⁻³ rad of π (kArapHalfTurn) takes its sense from
// its connected component instead:
//  - the component's best-fit rotation (axis w_g, angle φ_g; the Kabsch fit
//    below) is the reference. If φ_g is itself a half turn, w_g's sense is set
//    by this rule, in order: (a) w_g points from the plane through the
//    component's centroid perpendicular to w_g towards the component's first
//    vertex (smallest index) at least 10⁻⁴ of the component's radius (its
//    largest vertex distance from the centroid) off that plane; (b) for a
//    component flat in that plane, w_g points to the side its triangles face
//    (the sum of their cross products, if at least 10⁻⁴ of the sum of their
//    lengths); (c) else w_g's largest coordinate is positive. The component
//    then turns by +φ_g about w_g: where the fit's own sense was the other,
//    by 2π − φ_g about −w_g, the same end rotation;
//  - every triangle with φ_f within 10⁻³ rad of π whose axis points away from
//    w_g (axis·w_g < 0) turns by 2π − φ_f about −axis instead: the same R_f,
//    the component's sense. A component with no determined rotation (φ_g
//    below 10⁻⁹ rad) leaves its triangles as the quaternion gives them.
// So a rigid half turn — exactly 180° about any axis, through the centroid or
// not — turns every triangle and the centroid one way: by +π (right-hand rule)
// about the axis directed from the centroid's perpendicular plane towards the
// first vertex off it, and the in-between shapes are the mesh turned by t·π
// that way (tests/engine/arap_test.cpp ArapHalfTurn). Either sense is as short as the
// other; this one is a rule of the input (its positions and vertex order),
// not of rounding: (a) and (b) choose the same for both meshes moved, turned
// or scaled together ((c), for a flat sheet whose faces cancel, is tied to
// the coordinates). Its price: a turn within 10⁻³ rad of 180° (179.943° …
// 180.057°) may go the longer way, by at most 0.115° more than the shorter
// one; 179.9° and below always go the shorter way. (The reverse morph, target
// to initial, applies the rule to its own initial mesh, so it is not
// necessarily this morph played backwards.)
//
// The positions at t minimise Σ_f a_f·‖∇_f x − A_f(t)‖², a_f the initial
// triangle's area and ∇_f x the gradient of the piecewise-linear map of the
// initial triangle onto the new positions (a 3×3 matrix with ∇_f x · n_f = 0,
// so the normal column of A_f(t) adds the same constant to every x and only
// A_f(t) restricted to the triangle's plane matters). The normal equations are
// K·x = b(t) with K the cotangent stiffness matrix of the initial mesh, the
// same for every t: it is factorised once (CHOLMOD's supernodal Cholesky,
// METIS ordering; arap/system.cpp) and each shape costs one right-hand side
// (O(T)) and one pair of triangular solves for the three coordinates; shapes()
// solves several keys' right-hand sides in one pass over the factor.
//
// Translation is not in the energy (Alexa et al.): it is fixed per connected
// component. The component's area-weighted surface centroid (weights: the
// initial areas) follows the screw motion of the component's best-fit rigid
// motion from the initial to the target shape (Kabsch with the same weights:
// rotation R_g by φ_g about w_g; the centroid turns by t·φ_g about the axis
// parallel to w_g that carries it onto its target centroid, plus the linear
// part along w_g; a half turn in the rule's sense above). So a rigid motion
// of a component, a turn about any axis, through the centroid or not, is followed
// exactly at every t. Where no rotation is determined (a collinear
// component) or φ_g < 1e-9 rad the centroid moves on the straight line, which
// is Alexa et al.'s rule. (A straight centroid path everywhere would give a
// rigid turn about an off-centroid axis the right shapes, shifted by chord
// point − arc point of the centroid.) Volumes do not depend on this choice;
// paths and the midpoint arcs do (arap/midpoint.h refits the translation).
//
// Defined behaviour for meshes as they come:
//  - components: triangles sharing a vertex are in one component; each is
//    solved with its own pinned vertex (its smallest index, then moved by the
//    centroid rule) and its own centroid path, so several components are
//    independent;
//  - degenerate triangles (in the initial mesh: sine of the angle between its
//    two edges ≤ 1e-8, or a repeated index) carry no weight and connect
//    nothing; a triangle degenerate only in the target has a singular A_f and
//    is used (its S_f has a zero eigenvalue);
//  - vertices in no non-degenerate triangle (isolated vertices, vertices of
//    degenerate triangles only) move on the straight line (1 − t)·P + t·P';
//  - open meshes need nothing special (the energy has no boundary term).
// t ≤ 0 returns the initial positions and t ≥ 1 the target positions, bit for
// bit. The result is equivariant under moving, turning and uniformly scaling
// both meshes together (it uses only edge vectors, rotations fitted to them,
// and centroids). Cost: create O(T) plus the factorisation; shape O(T) plus
// the solves, whatever t; shapes() for K keys one O(K·T) pass of right-hand
// sides and one pass of solves over the factor. The factorisation dominates
// at scale: the factor of a surface mesh grows like V·log V and its flops
// like V^1.5 (AMD: 8.5e7 entries and 8.4e10 flops at 1M vertices). On the
// project's 2-core VM (docs/measurements.md, "ARAP at character and scan
// scale", shared with other builds) create + shapes() of 3 keys took 0.2 s
// at 10k vertices, 1.2–1.5 s at 100k and 15–18 s at 1M, at a peak of 1.7 KB
// per vertex (the factor about 0.7 KB of it, the triangles 0.4 KB).
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "morph/mesh.h"
#include "morph/plan.h"
#include "morph/status.h"

namespace morph {

/// A turn within this of π (radians) is a half turn, whose sense comes from
/// its component (the header's rule), not from rounding.
constexpr double kArapHalfTurn = 1e-3;

// ArapStats (what the preprocessing found) is in morph/plan.h.


/// The ARAP interpolation of one mesh pair, factorised and ready to give the
/// shape at any t. Holds its own copy of what it needs (the pair may go away).
/// Movable, not copyable; thread-compatible (const calls may run concurrently).
class ArapInterpolation {
 public:
  ArapInterpolation();
  ~ArapInterpolation();
  ArapInterpolation(ArapInterpolation&&) noexcept;
  ArapInterpolation& operator=(ArapInterpolation&&) noexcept;

  /// Computes the per-triangle maps and their polar decompositions and
  /// factorises the system matrix, on `threads` threads (0: one per core;
  /// the triangles' maps and the matrix's columns are split among them, the
  /// factorisation runs on the calling thread). The result, and every shape
  /// from it, is bit-identical for every `threads`. O(T) plus the sparse
  /// Cholesky factorisation. Fails (with a one-line message, "arap: the
  /// system matrix is not positive definite in floating point (…)", naming
  /// the vertex whose pivot is not positive and the thinnest weighted
  /// triangle) only when the factorisation does: every pivot of the Cholesky
  /// factor must be positive and finite (or, with another one-line message,
  /// when CHOLMOD runs out of memory).
  /// In exact arithmetic the matrix always is (every component has a pinned
  /// vertex); in floating point a triangle whose smallest angle has a sine
  /// near the 1e-8 of "degenerate" loses its stiffness to rounding (a pivot
  /// of relative size sine² ≈ 1e-16, the double epsilon) — a triangle just
  /// above the threshold. Writes nothing to *out on failure.
  static Status create(const MeshPair& pair, ArapInterpolation* out, unsigned threads = 0);

  /// The shape at time t, in double precision: writes vertexCount() positions
  /// to `out` (caller-owned). t ≤ 0: the initial positions, t ≥ 1: the target
  /// positions, exactly (converted from float). Must not be called on a
  /// default-constructed object.
  void shape(double t, glm::dvec3* out) const;

  /// The shapes at every time of `ts` at once: (*out)[k] is resized to
  /// vertexCount() positions and receives shape(ts[k]) bit for bit. The
  /// right-hand sides of all the keys are built together (split over the
  /// vertices on create()'s threads) and solved in one multi-column pass over
  /// the factorisation, so K keys cost much less than K calls of shape();
  /// what is left per key (the centroid rule) runs on those threads too.
  /// Memory: about 8·(3 + 2·T/V) bytes per vertex per key besides *out (the
  /// right-hand sides, and a cosine and sine per triangle). The keyed method
  /// calls it with its 2K − 1 interior keys t = j/(2K).
  void shapes(const std::vector<double>& ts, std::vector<std::vector<glm::dvec3>>* out) const;

  /// The same rounded to float, as frames are written (t ≤ 0 and t ≥ 1 copy
  /// the pair's float positions bit for bit).
  void shape(double t, glm::vec3* out) const;

  /// The energy Σ_f a_f·‖∇_f x − A_f(t)·T_f‖² of `positions` (vertexCount()
  /// of them) at time t, with T_f the projector onto triangle f's plane: what
  /// shape() minimises, computed directly from its definition (not from the
  /// factorised system), for tests and diagnostics. Units: length² (area
  /// times a dimensionless squared matrix norm).
  double energy(double t, const glm::dvec3* positions) const;

  size_t vertexCount() const;
  const ArapStats& stats() const;

  /// kLinear: the component of a vertex that moves on a straight line.
  static constexpr uint32_t kLinear = 0xffffffffu;
  /// Per vertex, its connected component in 0 … stats().components − 1, or
  /// kLinear (vertexCount() entries). Components are numbered in the order of
  /// their smallest vertex index.
  const std::vector<uint32_t>& components() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace morph
