// KHR_mesh_quantization of the minimal asset (io/src/gltf_quantize.h).
#include "gltf_quantize.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace morph::io_detail {
namespace {

constexpr int kBits = 16;
constexpr double kSteps = 32767.0;  // meshopt_quantizeSnorm(1, 16)

// A SHORT normalized VEC3 vertex attribute, 8 bytes per element, with the
// min/max of its integers.
int shortVectors(const std::vector<int16_t>& q, size_t n, GltfBuilder* b) {
  std::vector<int16_t> padded(4 * n, 0);
  std::vector<double> lo(3, std::numeric_limits<double>::infinity()), hi(3, -lo[0]);
  for (size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      padded[4 * i + size_t(c)] = q[3 * i + size_t(c)];
      lo[c] = std::min(lo[c], double(q[3 * i + size_t(c)]));
      hi[c] = std::max(hi[c], double(q[3 * i + size_t(c)]));
    }
  const int view = b->view(padded.data(), padded.size() * 2, TINYGLTF_TARGET_ARRAY_BUFFER);
  b->model.bufferViews[size_t(view)].byteStride = 8;
  const int a = b->accessor(view, TINYGLTF_COMPONENT_TYPE_SHORT, n, TINYGLTF_TYPE_VEC3, lo, hi);
  b->model.accessors[size_t(a)].normalized = true;
  return a;
}

}  // namespace

Status writeQuantizedTargets(const std::vector<glm::vec3>& base, int count, const BakedDeltas& deltas,
                             const std::string& path, GltfBuilder* b, tinygltf::Primitive* primitive,
                             tinygltf::Value::Array* names, std::vector<double>* translation,
                             std::vector<double>* scale, double* error) {
  const size_t n = base.size();
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
  const auto grow = [&](const glm::vec3& p) {
    lo = glm::min(lo, glm::dvec3(p));
    hi = glm::max(hi, glm::dvec3(p));
  };
  for (const glm::vec3& p : base) grow(p);
  std::vector<glm::vec3> delta;
  for (int k = 1; k <= count; ++k) {
    deltas(k, &delta);
    if (Status s = checkFinite(delta, k, count, path); !s) return s;
    for (size_t i = 0; i < n; ++i) grow(base[i] + delta[i]);
  }
  const glm::dvec3 centre = (lo + hi) * 0.5;
  const double side = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  const double extent = side > 0.0 ? side * 1.0001 : 1.0;
  const auto quantize = [&](const glm::vec3& p, int16_t* out) {
    for (int c = 0; c < 3; ++c) out[c] = int16_t(meshopt_quantizeSnorm(float((double(p[c]) - centre[c]) / extent), kBits));
  };
  std::vector<int16_t> q_base(3 * n), q_shape(3 * n), q_delta(3 * n);
  for (size_t i = 0; i < n; ++i) quantize(base[i], &q_base[3 * i]);
  primitive->attributes["POSITION"] = shortVectors(q_base, n, b);
  for (int k = 1; k <= count; ++k) {
    deltas(k, &delta);
    for (size_t i = 0; i < n; ++i) quantize(base[i] + delta[i], &q_shape[3 * i]);
    for (size_t j = 0; j < 3 * n; ++j) q_delta[j] = int16_t(q_shape[j] - q_base[j]);
    primitive->targets.push_back({{"POSITION", shortVectors(q_delta, n, b)}});
    names->push_back(tinygltf::Value(bakedTargetName(k, count)));
  }
  *translation = {centre.x, centre.y, centre.z};
  *scale = {extent, extent, extent};
  *error = std::sqrt(3.0) * 0.5 * extent / kSteps;
  return Status::success();
}

}  // namespace morph::io_detail
