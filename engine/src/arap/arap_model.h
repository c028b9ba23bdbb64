// arap/arap_model.h — what ArapInterpolation holds, and the steps that build
// it (private to arap/; the method itself is described in arap/arap.h).
//
// ArapInterpolation::create runs the steps in this order:
//  1. buildFaces (arap/polar.cpp): per triangle its map A_f and the polar
//     decomposition A_f = R_f·S_f;
//  2. numberComponents, measureCentroids (arap/arap.cpp): the connected
//     components, their pinned vertices and rows, their centroids;
//  3. fitComponentTurns, decideHalfTurns, alignTriangleTurns, planCentroidPaths
//     (arap/half_turn.cpp): each component's best-fit turn, the half-turn
//     rule, every triangle's half turn in its component's sense, the screws;
//  4. buildIncidence, assembleStiffness, factorise (arap/system.cpp): each
//     vertex's triangles, K and its supernodal Cholesky factor (CHOLMOD),
//     every pivot checked.
// ArapInterpolation::shape and shapes solve through solveKeys (arap/keys.cpp).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Dense>
#include <glm/vec3.hpp>

#include "arap/arap.h"

// CHOLMOD's factor, seen only by arap/system.cpp.
struct cholmod_factor_struct;

namespace morph::arap_detail {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// A float position as a double vector.
inline Vec3 eig(const glm::vec3& v) { return Vec3(double(v.x), double(v.y), double(v.z)); }


/// One weighted triangle, prepared once (200 bytes: two per vertex are most
/// of create()'s memory besides the factor, so a_f·∇φ_i and S_f·a_f·∇φ_i are
/// computed where they are used rather than stored).
struct Face {
  /// Leaves the members uninitialised (so that a vector of faces is not
  /// zero-filled before buildFaces writes every one).
  Face() {}
  uint32_t v[3];
  double area;
  Vec3 grad[3];      // ∇φ_i of the initial triangle (in its plane)
  Vec3 axis;         // R_f's unit axis (any unit vector when φ = 0)
  double angle;      // φ_f in [0, π + kArapHalfTurn) (beyond π: a half turn in the component's sense)
  Mat3 s;            // S_f

  /// a_f·∇φ_i.
  Vec3 agrad(int i) const { return area * grad[i]; }
  /// S_f·a_f·∇φ_i.
  Vec3 sagrad(int i) const { return s * agrad(i); }
};

/// Rodrigues: v turned about the unit `axis` by the angle with cosine c and sine s.
inline Vec3 turn(const Vec3& axis, double c, double s, const Vec3& v) {
  return c * v + s * axis.cross(v) + ((1.0 - c) * axis.dot(v)) * axis;
}

/// A component's centroid path: the screw of its best-fit rigid motion, or the
/// straight line.
struct Screw {
  bool turns = false;           // false: the straight line from c0 to c1
  Vec3 axis{0.0, 0.0, 1.0};     // unit; the centroid turns by +t·angle about it
  double angle = 0.0;           // in (0, π + kArapHalfTurn)
  Vec3 centre = Vec3::Zero();   // a point of the screw's axis
  double axial = 0.0;           // the distance moved along the axis by t = 1
};

/// The screw that turns c0 by `angle` about a line parallel to the unit `axis`
/// and moves it along the axis, onto c1. The centre is on the bisector of the
/// chord across the axis, cot(angle/2)·half the chord from its midpoint; valid
/// for any angle in (0, 2π), so also for a half turn taken a little beyond π.
/// A chord across the axis of at most `tiny`: the centroid is on the axis and
/// the straight line is its path.
Screw screwOf(const Vec3& c0, const Vec3& c1, const Vec3& axis, double angle, double tiny);

/// The point of the path `s` from c0 to c1 at time t.
Vec3 screwPoint(const Screw& s, const Vec3& c0, const Vec3& c1, double t);

/// The Cholesky factor L·Lᵀ = P·K·Pᵀ of the system matrix (CHOLMOD's
/// supernodal factor, owned; arap/system.cpp), and the triangular solves on
/// it. Empty when there is no system (no free vertex). Movable, not copyable;
/// solve() is const and may run concurrently.
class SparseFactor {
 public:
  SparseFactor() = default;
  ~SparseFactor();
  SparseFactor(SparseFactor&& other) noexcept;
  SparseFactor& operator=(SparseFactor&& other) noexcept;
  SparseFactor(const SparseFactor&) = delete;
  SparseFactor& operator=(const SparseFactor&) = delete;

  /// Factorises the symmetric rows × rows matrix whose upper triangle is the
  /// compressed columns (start, row, value: column j's entries are
  /// start[j] … start[j+1]−1, rows ascending and ≤ j). On failure returns
  /// false, *this stays empty, *status is CHOLMOD's Common->status and *bad
  /// the row (in the matrix's own order) whose pivot is not a positive finite
  /// number, or −1 when the failure is another (out of memory).
  bool factorise(size_t rows, const std::vector<int64_t>& start, const std::vector<int64_t>& row,
                 const std::vector<double>& value, int64_t* bad, int* status);

  /// The system's row count (0 when empty).
  size_t rows() const { return position_.size(); }
  /// Per row of the system, its position in the factor's (fill-reducing) order.
  const std::vector<uint32_t>& position() const { return position_; }

  /// Solves L·Lᵀ·y = b in place: `y` holds rows() × cols values in the
  /// factor's order, row-major (the value of column c at position k is
  /// y[k·cols + c]). Each column is computed by the same operations in the
  /// same order whatever `cols`, so a column's result does not depend on the
  /// others solved with it (bit for bit).
  void solve(double* y, size_t cols) const;

 private:
  void release();
  cholmod_factor_struct* factor_ = nullptr;
  std::vector<uint32_t> position_;
};

/// Everything an ArapInterpolation holds (its Impl).
struct ArapModel {
  std::vector<glm::vec3> from, to;
  std::vector<Face> faces;
  // Per vertex: its unknown's row, or kPinned / kLinear.
  static constexpr uint32_t kPinned = 0xfffffffeu, kLinear = 0xffffffffu;
  std::vector<uint32_t> row;
  std::vector<uint32_t> component;        // per vertex (kLinear for linear ones)
  std::vector<double> component_area;     // Σ a_f per component
  std::vector<Vec3> centroid_from, centroid_to;
  std::vector<Screw> centroid_path;       // per component: the best-fit rigid motion's screw
  // Per vertex its weighted triangles (indices into faces, ascending):
  // incident[incident_start[v]] … incident[incident_start[v + 1] − 1].
  std::vector<uint32_t> incident_start, incident;
  SparseFactor factor;
  unsigned threads = 0;                   // for shapes(); see threadCount
  ArapStats stats;
};

/// The weighted triangle with the smallest angle, named by the failure message.
struct Thinnest {
  size_t triangle = 0;
  double sine = INFINITY;
};

/// Step 1: the weighted (non-degenerate) triangles of the pair with their maps
/// and polar decompositions, into m->faces in triangle order; counts skipped,
/// singular and half-turn triangles in m->stats; finds the thinnest. Runs on
/// m->threads threads; the result does not depend on their number.
void buildFaces(const MeshPair& pair, ArapModel* m, Thinnest* thinnest);

/// Step 2a: the components over m->faces (a component's smallest vertex is
/// pinned, the other used vertices get rows in index order, unused ones are
/// kLinear): fills m->row and m->component and the stats' components,
/// linear_vertices and free_vertices. Returns the number of rows.
uint32_t numberComponents(size_t vertex_count, ArapModel* m);

/// Step 2b: each component's area and its area-weighted centroids, initial and
/// target.
void measureCentroids(const MeshPair& pair, ArapModel* m);

/// Per component its best-fit turn: axis w_g and angle φ_g (zero where none is
/// determined), and whether its half turn's sense is still to be set.
struct ComponentTurns {
  std::vector<Vec3> axis;
  std::vector<double> angle;
  std::vector<uint8_t> undecided;
};

/// Step 3a: the Kabsch fit of every component (the quaternion's sense);
/// counts the half-turn components in m->stats.
ComponentTurns fitComponentTurns(const MeshPair& pair, ArapModel* m);

/// Step 3b: the half-turn rule of arap/arap.h, parts (a) to (c), for every
/// component whose turn is a half turn.
void decideHalfTurns(const MeshPair& pair, const ArapModel& m, ComponentTurns* g);

/// Step 3c: every triangle's half turn in its component's sense; sets the
/// stats' max_angle.
void alignTriangleTurns(const ComponentTurns& g, ArapModel* m);

/// Step 3d: each component's centroid path (m->centroid_path).
void planCentroidPaths(const MeshPair& pair, const ComponentTurns& g, ArapModel* m);

/// Step 4a: m->incident_start and m->incident over m->faces (vertex_count
/// vertices).
void buildIncidence(size_t vertex_count, ArapModel* m);

/// The upper triangle of the system matrix in compressed columns (see
/// SparseFactor::factorise).
struct UpperColumns {
  std::vector<int64_t> start, row;
  std::vector<double> value;
};

/// Step 4b: K_ij = Σ_f a_f ∇φ_i·∇φ_j over the free vertices (rows of them),
/// i ≤ j, each entry summed over its triangles in their order; columns on
/// m.threads threads, the result independent of their number.
UpperColumns assembleStiffness(const ArapModel& m, uint32_t rows);

/// Step 4c: factorises the rows × rows matrix K into m->factor (none when
/// rows is 0); fails with arap/arap.h's message when a pivot is not positive
/// and finite.
Status factorise(const UpperColumns& k, uint32_t rows, const Thinnest& thinnest, ArapModel* m);

/// The shapes at times `ts` (each in (0, 1)), out[k] receiving
/// vertexCount() positions for ts[k]: the right-hand sides of all keys, one
/// multi-column solve, the centroid rule. On `threads` threads (1: the
/// calling thread only); every key's result is the same bit for bit whatever
/// the threads and whatever other keys are solved with it.
void solveKeys(const ArapModel& m, const std::vector<double>& ts, unsigned threads, glm::dvec3* const* out);

}  // namespace morph::arap_detail
