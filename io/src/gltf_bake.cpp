// Baking any Morph into glTF morph targets (io/src/gltf_bake.h): the plan
// methods as chooseGltfTargetCount chooses, ARAP by measuring its own frames.
#include "gltf_bake.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "morph/gltf_asset.h"
#include "detail.h"
#include "gltf_builder.h"

namespace morph::io_detail {
namespace {

tinygltf::Value number(double x) { return tinygltf::Value(x); }

// The shapes Morph::frame gives at t_k = k/count, k = 1 … count.
std::vector<std::vector<glm::vec3>> sampleShapes(const Morph& morph, size_t n, int count) {
  std::vector<std::vector<glm::vec3>> shapes(static_cast<size_t>(count));
  for (int k = 1; k <= count; ++k) {
    shapes[size_t(k - 1)].resize(n);
    morph.frame(float(k) / float(count), shapes[size_t(k - 1)].data());
  }
  return shapes;
}

// What a viewer shows against the Morph: max |base + (1 − s)·D_{k−1} + s·D_k −
// frame(t_{k−1} + s/K)| over s = 1/4, 1/2, 3/4 of every step, D the float deltas.
double sampledError(const Morph& morph, const MeshPair& pair, const std::vector<std::vector<glm::vec3>>& shapes) {
  const size_t n = pair.vertexCount();
  const int count = int(shapes.size());
  std::vector<glm::vec3> exact(n);
  double worst = 0.0;
  for (int k = 1; k <= count; ++k) {
    const std::vector<glm::vec3>* previous = k == 1 ? nullptr : &shapes[size_t(k - 2)];
    const std::vector<glm::vec3>& current = shapes[size_t(k - 1)];
    for (float s : {0.25f, 0.5f, 0.75f}) {
      morph.frame(float((double(k - 1) + double(s)) / double(count)), exact.data());
      for (size_t i = 0; i < n; ++i) {
        const glm::vec3 base = pair.from[i];
        const glm::vec3 d0 = previous ? (*previous)[i] - base : glm::vec3(0.0f), d1 = current[i] - base;
        const glm::vec3 blend = base + (1.0f - s) * d0 + s * d1;
        worst = std::max(worst, glm::length(glm::dvec3(blend) - glm::dvec3(exact[i])));
      }
    }
  }
  return worst;
}

// --method arap: K from the midpoint plan, raised until ARAP's own frames are
// met (the blend's error falls roughly as 1/K²).
Status bakeSampled(const Morph& morph, const MeshPair& pair, const GltfExportOptions& options, MorphBake* out) {
  GltfExportOptions start = options;
  start.method = morph.evaluation();
  GltfExportReport& r = out->report;
  if (Status s = chooseGltfTargetCount(morph.plan(), start, &r); !s) return s;
  r.diagonal = boundingDiagonal(pair);
  r.tolerance_abs = options.tolerance * r.diagonal;
  const double eps = r.tolerance_abs;
  r.targets = std::min(std::max(r.targets, 1), options.max_targets);
  out->shapes = sampleShapes(morph, pair.vertexCount(), r.targets);
  r.measured_error = sampledError(morph, pair, out->shapes);
  r.targets_needed = r.targets;
  for (int tries = 0; tries < 16 && r.measured_error > eps; ++tries) {
    const double grow = std::sqrt(r.measured_error / std::max(eps, 1e-300)) * 1.05;
    r.targets_needed = std::max(r.targets + 1, int(std::ceil(std::min(double(r.targets) * grow, 1e7))));
    if (r.targets >= options.max_targets) break;
    r.targets = std::min(r.targets_needed, options.max_targets);
    out->shapes = sampleShapes(morph, pair.vertexCount(), r.targets);
    r.measured_error = sampledError(morph, pair, out->shapes);
  }
  if (r.measured_error <= eps) r.targets_needed = r.targets;
  r.bound_error = r.measured_error;
  r.capped = r.targets_needed > r.targets;
  return Status::success();
}

}  // namespace

Status bakeMorph(const Morph& morph, const MeshPair& pair, const GltfExportOptions& options, MorphBake* out) {
  MorphBake bake;
  if (!morph.method().hasGpuPlan()) {
    if (Status s = bakeSampled(morph, pair, options, &bake); !s) return s;
  } else {
    GltfExportOptions o = options;
    o.method = morph.evaluation();
    if (Status s = chooseGltfTargetCount(morph.plan(), o, &bake.report); !s) return s;
    bake.shapes = sampleShapes(morph, pair.vertexCount(), bake.report.targets);
  }
  *out = std::move(bake);
  return Status::success();
}

tinygltf::Value::Object bakeInfo(const Morph& morph, const GltfExportOptions& options, const GltfExportReport& r) {
  const Plan& plan = morph.plan();
  tinygltf::Value::Object info;
  info["method"] = tinygltf::Value(std::string(morph.method().name()));
  info["targets"] = tinygltf::Value(r.targets);
  info["tolerance"] = number(options.tolerance);
  info["chord_error_bound"] = number(r.bound_error);
  info["measured_error"] = number(r.measured_error);
  info["volume_initial"] = number(plan.report.volume_initial);
  info["volume_target"] = number(plan.report.volume_target);
  if (morph.method().usesPlanes() && !plan.report.trials.empty() && plan.report.chosen < plan.report.trials.size()) {
    const Plane& plane = plan.report.chosenTrial().plane;
    info["plane"] = tinygltf::Value(plane.name);
    info["plane_normal"] = tinygltf::Value(
        tinygltf::Value::Array{number(plane.normal.x), number(plane.normal.y), number(plane.normal.z)});
  }
  return info;
}

Status checkFinite(const std::vector<glm::vec3>& delta, int k, int count, const std::string& path) {
  for (size_t i = 0; i < delta.size(); ++i) {
    const glm::vec3& d = delta[i];
    if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z))
      return Status::failure(path + ": vertex " + std::to_string(i) + " has a non-finite position at " +
                             bakedTargetName(k, count));
  }
  return Status::success();
}

}  // namespace morph::io_detail

namespace morph {

Status exportMorphGltf(const Morph& morph, const MeshPair& pair, const GltfExportOptions& options,
                       const std::string& path, GltfExportReport* report) {
  if (morph.method().hasGpuPlan()) {
    GltfExportOptions o = options;
    o.method = morph.evaluation();
    return exportGltf(morph.plan(), pair.triangles, o, path, report);
  }
  const std::string extension = io_detail::lowerExtension(path);
  if (extension != ".gltf" && extension != ".glb")
    return Status::failure(path + ": unknown glTF extension '" + extension + "' (expected .gltf or .glb)");
  if (options.plan_attributes)
    return Status::failure(path + ": --method " + morph.method().name() +
                           " has no plan of its frames to store (bake it without the plan attributes)");
  io_detail::MorphBake bake;
  if (Status s = io_detail::bakeMorph(morph, pair, options, &bake); !s) return Status::failure(path + ": " + s.message);
  const io_detail::BakedDeltas deltas = [&](int k, std::vector<glm::vec3>* delta) {
    const std::vector<glm::vec3>& shape = bake.shapes[size_t(k - 1)];
    delta->resize(shape.size());
    for (size_t i = 0; i < shape.size(); ++i) (*delta)[i] = shape[i] - pair.from[i];
  };
  if (Status s = io_detail::writeMinimalGltf(pair.from, pair.triangles, deltas,
                                             io_detail::bakeInfo(morph, options, bake.report), nullptr, options, path,
                                             &bake.report);
      !s)
    return s;
  if (report != nullptr) *report = bake.report;
  return Status::success();
}

}  // namespace morph
