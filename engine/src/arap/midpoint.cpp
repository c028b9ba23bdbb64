#include "arap/midpoint.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <glm/geometric.hpp>

#include "stages/pack.h"
#include "stages/volume.h"

namespace morph {

Arc midpointArc(const glm::dvec3& p, const glm::dvec3& p_target, const glm::dvec3& m, double tiny,
                double* residual, bool* clamped) {
  Arc arc;
  const glm::dvec3 mid = 0.5 * (p + p_target), chord = p_target - p;
  const double len = glm::length(chord);
  if (clamped) *clamped = false;
  if (!(len > tiny)) {
    arc.linear = LinearReason::Stationary;
    if (residual) *residual = glm::length(m - mid);
    return arc;
  }
  const glm::dvec3 dir = chord / len, off = m - mid;
  const glm::dvec3 across = off - glm::dot(off, dir) * dir;  // Q − mid
  const double half = 0.5 * len;
  double sag = glm::length(across);
  // The arc through P, Q, P' turns by θ with tan(θ/4) = sagitta / half chord.
  double theta = 4.0 * std::atan2(sag, half);
  if (!(theta >= 1e-9)) {
    arc.linear = LinearReason::ZeroAngle;
    if (residual) *residual = glm::length(off);
    return arc;
  }
  const glm::dvec3 up = across / sag;
  if (theta > kMidpointMaxAngle) {
    if (clamped) *clamped = theta > kMidpointMaxAngle + kMidpointClampSlack;
    theta = kMidpointMaxAngle;
    sag = half * std::tan(0.25 * kMidpointMaxAngle);
  }
  if (residual) *residual = glm::length(m - (mid + sag * up));
  const double radius = (half * half + sag * sag) / (2.0 * sag);
  arc.theta = theta;
  arc.centre = mid + (sag - radius) * up;
  arc.axis = glm::cross(up, dir);  // P → Q → P' turns positively about it
  arc.axial = 0.0;
  return arc;
}

void fitMidpointTranslation(const MeshPair& pair, const ArapInterpolation& arap, std::vector<glm::dvec3>* half) {
  const std::vector<uint32_t>& component = arap.components();
  const size_t count = arap.stats().components;
  std::vector<Eigen::Matrix3d> a(count, Eigen::Matrix3d::Zero());
  std::vector<Eigen::Vector3d> b(count, Eigen::Vector3d::Zero());
  const double tiny = 1e-12 * std::max(boundingDiagonal(pair), 1e-300);
  for (size_t v = 0; v < half->size(); ++v) {
    const uint32_t c = component[v];
    if (c == ArapInterpolation::kLinear) continue;
    const glm::dvec3 p(pair.from[v]), q(pair.to[v]), e = 0.5 * (p + q) - (*half)[v];
    const double len = glm::length(q - p);
    Eigen::Matrix3d proj = Eigen::Matrix3d::Identity();  // P' = P: the residual is the whole offset
    if (len > tiny) {
      const Eigen::Vector3d d((q.x - p.x) / len, (q.y - p.y) / len, (q.z - p.z) / len);
      proj = d * d.transpose();
    }
    a[c] += proj;
    b[c] += proj * Eigen::Vector3d(e.x, e.y, e.z);
  }
  std::vector<glm::dvec3> shift(count);
  for (size_t c = 0; c < count; ++c) {
    // The least-norm solution: directions no chord constrains keep ARAP's
    // placement. "Constrains" within 1e-4 of the best-constrained direction:
    // the chords of a rigid turn are all perpendicular to its axis, up to the
    // float rounding of the positions, which must not be inverted.
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(a[c], Eigen::ComputeFullU | Eigen::ComputeFullV);
    svd.setThreshold(1e-4);
    const Eigen::Vector3d tau = svd.solve(b[c]);
    shift[c] = glm::dvec3(tau.x(), tau.y(), tau.z());
  }
  for (size_t v = 0; v < half->size(); ++v)
    if (component[v] != ArapInterpolation::kLinear) (*half)[v] += shift[component[v]];
}

Status buildMidpointPlan(const MeshPair& pair, Plan* out) {
  ArapInterpolation arap;
  if (Status s = ArapInterpolation::create(pair, &arap); !s) return s;
  return buildMidpointPlan(pair, arap, out);
}

Status buildMidpointPlan(const MeshPair& pair, const ArapInterpolation& arap, Plan* out) {
  const size_t n = pair.vertexCount();
  if (arap.vertexCount() != n) return Status::failure("arap: the interpolation was built for another mesh pair");
  std::vector<glm::dvec3> half(n);
  arap.shape(0.5, half.data());
  fitMidpointTranslation(pair, arap, &half);
  const double tiny = 1e-12 * std::max(boundingDiagonal(pair), 1e-300);
  Plan plan;
  plan.records.resize(n);
  plan.axes.resize(n);
  plan.targets = pair.to;
  plan.report.midpoint.used = true;
  plan.report.midpoint.arap = arap.stats();
  PlaneTrial trial;
  trial.plane = Plane{"ARAP midpoint arcs", glm::dvec3(0.0)};
  double residual_sum = 0.0;
  for (size_t v = 0; v < n; ++v) {
    double residual = 0.0;
    bool clamped = false;
    const Arc arc = midpointArc(glm::dvec3(pair.from[v]), glm::dvec3(pair.to[v]), half[v], tiny, &residual, &clamped);
    packArc(arc, pair.from[v], pair.to[v], gpu::MORPH_KIND_OWN, &plan.records[v], &plan.axes[v]);
    if (gpu::morphKind(plan.axes[v]) == gpu::MORPH_KIND_OWN) ++trial.counts.own;
    else ++trial.counts.linear;
    plan.report.midpoint.residual_max = std::max(plan.report.midpoint.residual_max, residual);
    residual_sum += residual;
    plan.report.midpoint.clamped += clamped ? 1 : 0;
  }
  plan.report.midpoint.residual_mean = n > 0 ? residual_sum / double(n) : 0.0;
  const Boundary boundary = findBoundary(n, pair.triangles);
  finishSingleTrial(pair, boundary, trial, &plan);
  *out = std::move(plan);
  return Status::success();
}

}  // namespace morph
