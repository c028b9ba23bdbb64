// straight_paths.cpp — morph/straight_paths.h: counting a plan's straight
// paths and naming why there are many.
#include "morph/straight_paths.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "morph/plan_layout.h"
#include "stages/volume.h"

namespace morph {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Arcs are packed and evaluated in float: lengths are squared, so a size
// outside about 1e±17 overflows or flushes (measured on a capsule: all of
// it goes straight at 1e19 and 1e-19, half at 1e18 and 1e-18, none at 1e±17).
constexpr double kLargestSize = 1e17, kSmallestSize = 1e-17;
// Float keeps 2^-24 of a coordinate: at 10^4 times the size from the origin,
// positions keep about 1/1700 of the mesh's size.
constexpr double kFarFromOrigin = 1e4;
// The whole pair turning by at least this much is "half a turn".
constexpr double kHalfTurnDegrees = 175.0;

// The best-fit rotation from `from` to `to` about their centroids (Kabsch), in degrees.
double turnDegrees(const MeshPair& pair) {
  const size_t n = pair.vertexCount();
  Eigen::Vector3d ca = Eigen::Vector3d::Zero(), cb = Eigen::Vector3d::Zero();
  for (size_t v = 0; v < n; ++v) {
    ca += Eigen::Vector3d(pair.from[v].x, pair.from[v].y, pair.from[v].z);
    cb += Eigen::Vector3d(pair.to[v].x, pair.to[v].y, pair.to[v].z);
  }
  ca /= double(n);
  cb /= double(n);
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (size_t v = 0; v < n; ++v)
    h += (Eigen::Vector3d(pair.from[v].x, pair.from[v].y, pair.from[v].z) - ca) *
         (Eigen::Vector3d(pair.to[v].x, pair.to[v].y, pair.to[v].z) - cb).transpose();
  if (!h.allFinite() || h.isZero(0.0)) return 0.0;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  const Eigen::Matrix3d r = svd.matrixV() * d * svd.matrixU().transpose();
  return std::acos(std::clamp(0.5 * (r.trace() - 1.0), -1.0, 1.0)) * 180.0 / kPi;
}

// How many moving vertices have nothing but straight segments.
void countStraight(const MeshPair& pair, const Plan& plan, double tiny, StraightPaths* out) {
  const size_t n = pair.vertexCount();
  const uint32_t segments = std::max(plan.segments, 1u);
  for (size_t v = 0; v < n; ++v) {
    if (!(glm::length(glm::dvec3(pair.to[v]) - glm::dvec3(pair.from[v])) > tiny)) continue;
    ++out->moving;
    bool straight = true;
    for (uint32_t k = 0; k < segments && straight; ++k)
      straight = gpu::morphKind(plan.axes[k * n + v]) == gpu::MORPH_KIND_LINE;
    if (straight) ++out->straight;
    if (gpu::morphKind(plan.axes[v]) == gpu::MORPH_KIND_FALLBACK) ++out->fallback;
  }
}

}  // namespace

const char* toString(StraightCause cause) {
  switch (cause) {
    case StraightCause::None: return "none";
    case StraightCause::Scale: return "scale";
    case StraightCause::FarFromOrigin: return "far_from_origin";
    case StraightCause::InsideOut: return "inside_out";
    case StraightCause::HalfTurn: return "half_turn";
    case StraightCause::Other: return "other";
  }
  return "other";
}

StraightPaths straightPaths(const MeshPair& pair, const Morph& morph) {
  StraightPaths r;
  const MethodId id = morph.method().id;
  const Plan& plan = morph.plan();
  if (id == MethodId::Linear || id == MethodId::Arap || plan.axes.size() < pair.vertexCount()) return r;
  const double size = boundingDiagonal(pair);
  countStraight(pair, plan, 1e-12 * size, &r);
  r.turn_degrees = turnDegrees(pair);
  if (r.moving == 0 || double(r.straight + r.fallback) <= kStraightPathsShare * double(r.moving)) return r;

  double far = 0.0;
  for (const auto* list : {&pair.from, &pair.to})
    for (const glm::vec3& p : *list) far = std::max({far, std::fabs(double(p.x)), std::fabs(double(p.y)), std::fabs(double(p.z))});
  const std::string name = morph.method().name();
  const bool keyed = id == MethodId::Keyed;
  char cause[200];
  if (size > kLargestSize || size < kSmallestSize) {
    r.cause = StraightCause::Scale;
    std::snprintf(cause, sizeof cause, "the meshes' size (%.3g) is outside the range float arcs hold (about 1e-17 to "
                  "1e17); scale them to about 1, or use --method arap", size);
  } else if (far > kFarFromOrigin * size) {
    r.cause = StraightCause::FarFromOrigin;
    std::snprintf(cause, sizeof cause, "the meshes lie %.3g from the origin, %.3g times their size, so float positions "
                  "lose their detail; move them near the origin", far, far / size);
  } else if (findBoundary(pair.vertexCount(), pair.triangles).closed() && plan.report.volume_initial < 0.0) {
    r.cause = StraightCause::InsideOut;
    std::snprintf(cause, sizeof cause, "the mesh is wound inside out (its volume is negative); reverse its faces' "
                  "order%s", keyed ? "" : ", or try --method keyed");
  } else if (r.turn_degrees >= kHalfTurnDegrees) {
    r.cause = StraightCause::HalfTurn;
    std::snprintf(cause, sizeof cause, "the pair turns by %.0f degrees as a whole, where %s's circles are undefined; "
                  "try --method %s", r.turn_degrees, name.c_str(), keyed ? "arap" : "keyed");
  } else {
    r.cause = StraightCause::Other;
    std::snprintf(cause, sizeof cause, "%s finds no circle for them; try %s", name.c_str(),
                  keyed ? "--segments 8 or --method arap" : "--method keyed");
  }
  const size_t count = r.straight + r.fallback;
  char line[400];
  std::snprintf(line, sizeof line, "%s sends %zu of %zu moving vertices (%.0f %%) along straight lines%s: %s",
                name.c_str(), count, r.moving, 100.0 * double(count) / double(r.moving),
                r.fallback > 0 ? " or fallback circles" : "", cause);
  r.message = line;
  return r;
}

}  // namespace morph
