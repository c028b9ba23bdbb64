// morph/quality.h — how good a morph is, measured on its frames.
//
// For frames x(t_k) of a mesh pair (any method: the plan's evaluators, ARAP,
// …), the measures compare each frame with what a faithful in-between keeps:
//  - volume: the capped volume V(t) (VolumeMeter) against the straight
//    line lerp(V0, V1, t); deviation |V(t) − lerp| / mean(|V0|, |V1|);
//  - area: the surface area A(t) against lerp(A0, A1, t); deviation
//    |A(t) − lerp| / mean(A0, A1);
//  - edge-length distortion: for every edge e of the triangles (each once),
//    d_e(t) = |ℓ_e(t) − lerp(ℓ_e(0), ℓ_e(1), t)| / lerp(…); the frame's
//    distortion is the mean of d_e over the edges (edges of zero length at
//    both ends are skipped). A rigid turn has 0; linear interpolation of a
//    turn shortens every edge across the turn;
//  - distance to a reference shape (optional, e.g. a sculpted or simulated
//    t = 0.5 pose with the same vertices): at the frame nearest t = 0.5, the
//    root-mean-square and the largest |x_v − ref_v| over the vertices,
//    relative to the bounding diagonal of both input shapes;
//  - distance to a reference path (optional, e.g. ARAP's frames at the same
//    t): per frame the mean and the largest |x_v − path_v| over the vertices,
//    relative to the bounding diagonal; the maxima over the frames;
//  - collapsed triangles: a triangle whose area falls below 1 % of the
//    straight line between its end areas (kCollapsedArea), counted per frame;
//    the largest count over the frames (triangles of zero area at both ends
//    are skipped).
// The maxima are over the frames given. Everything in double precision.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "morph/mesh.h"

namespace morph {

/// The curves and their maxima (see the file comment).
struct QualityMeasures {
  std::vector<double> t, volume, area, edge_distortion;
  double max_volume_deviation = 0.0;
  double max_area_deviation = 0.0;
  double max_edge_distortion = 0.0;
  /// At the frame nearest t = 0.5; NaN without a reference (or without frames).
  double reference_rms = std::numeric_limits<double>::quiet_NaN();
  double reference_max = std::numeric_limits<double>::quiet_NaN();
  double reference_t = std::numeric_limits<double>::quiet_NaN();  ///< the frame's t
  /// With a path (QualityMeter::add's `path`): per frame the mean distance to
  /// it over the vertices, relative to the bounding diagonal (empty without).
  std::vector<double> path_mean;
  /// Their largest, and the largest single vertex's, over the frames; NaN
  /// without a path.
  double max_path_mean = std::numeric_limits<double>::quiet_NaN();
  double max_path_vertex = std::numeric_limits<double>::quiet_NaN();
  /// The largest number of collapsed triangles in one frame.
  size_t max_collapsed = 0;
};

/// A triangle whose area falls below this fraction of the straight line
/// between its end areas is collapsed (QualityMeasures::max_collapsed).
constexpr double kCollapsedArea = 0.01;

struct Boundary;  // the boundary components a capped volume caps (engine-internal)

/// The capped volume of a pair's frames: every boundary component capped by a
/// fan to its centroid, so that open meshes (a face, open at the neck) have a
/// volume independent of the origin; for a closed mesh the signed volume. The
/// boundary is found once, from the pair's triangles. Copyable (the boundary
/// is shared); const calls may run concurrently.
class VolumeMeter {
 public:
  explicit VolumeMeter(const MeshPair& pair);
  /// The capped volume at `positions` (the pair's vertex count).
  double volume(const std::vector<glm::vec3>& positions) const;
  double initial() const { return v0_; }  ///< of pair.from
  double target() const { return v1_; }   ///< of pair.to
  /// |V − lerp(V0, V1, t)| / max(mean(|V0|, |V1|), 1e-300): how far a frame's
  /// volume is from the straight line between the end volumes.
  double deviation(double t, double volume) const;
  bool closed() const;                ///< no boundary edge
  size_t boundaryComponents() const;  ///< 0 for a closed mesh

 private:
  const MeshPair* pair_;
  std::shared_ptr<const Boundary> boundary_;
  double v0_ = 0.0, v1_ = 0.0;
};

/// Surface area Σ |(b − a) × (c − a)| / 2 of the triangles.
double surfaceArea(const std::vector<glm::vec3>& positions, const std::vector<Triangle>& triangles);

/// Every edge of the triangles once, as (smaller, larger) index pairs, sorted;
/// edges of triangles with a repeated index are left out.
std::vector<std::array<uint32_t, 2>> uniqueEdges(const std::vector<Triangle>& triangles);

/// Accumulates the measures frame by frame (frames need not be stored).
class QualityMeter {
 public:
  /// `reference`, when given, has the pair's vertex count (the caller checks).
  explicit QualityMeter(const MeshPair& pair, const std::vector<glm::vec3>* reference = nullptr);
  /// Adds the frame at t (positions: the pair's vertex count), and, when
  /// `path` is given (the same count), its distance to that frame of a
  /// reference path; give a path for every frame or for none.
  void add(double t, const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>* path = nullptr);
  const QualityMeasures& result() const { return m_; }

 private:
  const MeshPair& pair_;
  const std::vector<glm::vec3>* reference_;
  VolumeMeter volume_;
  std::vector<std::array<uint32_t, 2>> edges_;
  std::vector<double> length0_, length1_, area0_, area1_;
  double a0_ = 0.0, a1_ = 0.0, diagonal_ = 0.0;
  QualityMeasures m_;
};

}  // namespace morph
