// Choosing how many morph targets a glTF export needs (morph/gltf_export.h
// chooseGltfTargetCount): the sagitta bound of equal steps, the error a
// viewer's linear blend shows against the engine, and the sampled shapes.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "morph/gltf_export.h"
#include "gltf_targets.h"

namespace morph {
namespace {

// The needed K is searched up to here (beyond any max_targets).
constexpr int kNeededLimit = 1 << 24;

double diagonalOf(const Plan& plan) {
  if (plan.records.empty()) return 0.0;
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
  for (size_t i = 0; i < plan.vertexCount(); ++i) {
    const glm::dvec3 p(plan.records[i].origin_angle), q(plan.targets[i]);
    lo = glm::min(lo, glm::min(p, q));
    hi = glm::max(hi, glm::max(p, q));
  }
  return glm::length(hi - lo);
}

// Sagitta of one of K equal steps of a constant-speed arc: r(1 − cos(θ/2K)),
// written as 2r·sin²(θ/4K), which keeps its precision for small angles.
double sagitta(double r, double theta, int k) {
  const double s = std::sin(theta / (4.0 * k));
  return 2.0 * r * s * s;
}

// max over the arcs of the sagitta at K steps (lines contribute 0).
double boundAt(const Plan& plan, int k) {
  double worst = 0.0;
  for (const gpu::MorphArcRecord& rec : plan.records) {
    const double theta = rec.origin_angle.w;
    if (!(theta > 0.0)) continue;
    worst = std::max(worst, sagitta(glm::length(glm::dvec3(rec.radius_axial)), theta, k));
  }
  return worst;
}

// The smallest K in [1, kNeededLimit] with boundAt(K) ≤ eps (boundAt decreases
// with K), or kNeededLimit when none is.
int neededForBound(const Plan& plan, double eps) {
  if (boundAt(plan, 1) <= eps) return 1;
  if (boundAt(plan, kNeededLimit) > eps) return kNeededLimit;
  int lo = 1, hi = kNeededLimit;  // bound(lo) > eps, bound(hi) ≤ eps
  while (hi - lo > 1) {
    const int mid = lo + (hi - lo) / 2;
    (boundAt(plan, mid) <= eps ? hi : lo) = mid;
  }
  return hi;
}

float sampleTime(int k, int count) { return float(k) / float(count); }

}  // namespace

void io_detail::gltfTargetDeltas(const Plan& plan, int k, int count, Evaluation method, std::vector<glm::vec3>* delta) {
  const size_t n = plan.vertexCount();
  delta->resize(n);
  evaluate(plan, sampleTime(k, count), method, delta->data());
  for (size_t i = 0; i < n; ++i) (*delta)[i] -= glm::vec3(plan.records[i].origin_angle);
}

namespace {

// What a viewer shows against the engine: max |base + (1 − s)·D_{k−1} + s·D_k −
// evaluate(t_{k−1} + s/K)| over the step's sample points.
double measuredError(const Plan& plan, int count, Evaluation method) {
  const size_t n = plan.vertexCount();
  const std::vector<float> fractions =
      method == Evaluation::Projection || method == Evaluation::Keyed ? std::vector<float>{0.25f, 0.5f, 0.75f} : std::vector<float>{0.5f};
  std::vector<glm::vec3> previous(n, glm::vec3(0.0f)), current, exact(n);
  double worst = 0.0;
  for (int k = 1; k <= count; ++k) {
    io_detail::gltfTargetDeltas(plan, k, count, method, &current);
    for (float s : fractions) {
      const float t = float((double(k - 1) + double(s)) / double(count));
      evaluate(plan, t, method, exact.data());
      for (size_t i = 0; i < n; ++i) {
        const glm::vec3 blend =
            glm::vec3(plan.records[i].origin_angle) + (1.0f - s) * previous[i] + s * current[i];
        worst = std::max(worst, glm::length(glm::dvec3(blend) - glm::dvec3(exact[i])));
      }
    }
    previous.swap(current);
  }
  return worst;
}

Status checkOptions(const GltfExportOptions& o) {
  if (!(o.tolerance > 0.0) || !std::isfinite(o.tolerance))
    return Status::failure("the glTF tolerance must be a positive number (got " + std::to_string(o.tolerance) + ")");
  if (o.max_targets < 1 || o.max_targets > kGltfMaxTargets)
    return Status::failure("the glTF target count must be 1 to " + std::to_string(kGltfMaxTargets) + " (got " +
                           std::to_string(o.max_targets) + ")");
  if (!(o.seconds > 0.0f) || !std::isfinite(o.seconds))
    return Status::failure("the glTF animation length must be positive (got " + std::to_string(o.seconds) + ")");
  return Status::success();
}

}  // namespace

Status chooseGltfTargetCount(const Plan& plan, const GltfExportOptions& options, GltfExportReport* report) {
  if (Status s = checkOptions(options); !s) return s;
  GltfExportReport r;
  r.diagonal = diagonalOf(plan);
  r.tolerance_abs = options.tolerance * r.diagonal;
  const double eps = r.tolerance_abs;
  if (options.method == Evaluation::Linear) {
    r.targets_needed = 1;  // straight lines: the blend is exact
  } else {
    // A keyed plan's segments each last 1/segments of the time: each needs
    // the steps of its own arcs.
    const int segments = int(std::max<uint32_t>(plan.segments, 1));
    r.targets_needed = int(std::min<int64_t>(int64_t(segments) * neededForBound(plan, eps), kNeededLimit));
  }
  r.targets = std::min(r.targets_needed, options.max_targets);
  if (options.method == Evaluation::Projection || options.method == Evaluation::Keyed) {
    // The sagitta of equal steps is only where the search starts: the paper's
    // and the keyed timing are not uniform, so raise K until the measured
    // error meets eps.
    r.measured_error = measuredError(plan, r.targets, options.method);
    for (int tries = 0; tries < 16 && r.measured_error > eps && r.targets < kNeededLimit; ++tries) {
      // The blend's error falls roughly as 1/K².
      const double grow = std::sqrt(r.measured_error / std::max(eps, 1e-300)) * 1.05;
      const double next = std::ceil(std::min(double(r.targets) * grow, double(kNeededLimit)));
      r.targets_needed = std::max(r.targets + 1, int(next));
      if (r.targets >= options.max_targets) break;
      r.targets = std::min(r.targets_needed, options.max_targets);
      r.measured_error = measuredError(plan, r.targets, options.method);
    }
    if (r.measured_error <= eps) r.targets_needed = r.targets;
    r.bound_error = r.measured_error;
  } else {
    r.bound_error = options.method == Evaluation::Linear ? 0.0 : boundAt(plan, r.targets);
    r.measured_error = measuredError(plan, r.targets, options.method);
  }
  r.capped = r.targets_needed > r.targets;
  *report = r;
  return Status::success();
}

}  // namespace morph
