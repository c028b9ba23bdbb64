// arap/arap.cpp — ArapInterpolation: create (the steps of arap/arap_model.h,
// of which the components and centroids are here), shape and energy.
#include "arap/arap.h"

#include <algorithm>
#include <numeric>

#include "arap/arap_model.h"
#include "stages/union_find.h"

namespace morph {

using namespace arap_detail;
using detail::findRoot;

struct ArapInterpolation::Impl : ArapModel {};

namespace arap_detail {

uint32_t numberComponents(size_t vertex_count, ArapModel* m) {
  const size_t n = vertex_count;
  ArapStats& st = m->stats;
  std::vector<uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  std::vector<uint8_t> used(n, 0);
  auto unite = [&](uint32_t a, uint32_t b) {
    a = findRoot(parent, a);
    b = findRoot(parent, b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);  // a root is its set's smallest index
  };
  for (const Face& f : m->faces) {
    for (int i = 0; i < 3; ++i) used[f.v[i]] = 1;
    unite(f.v[0], f.v[1]);
    unite(f.v[0], f.v[2]);
  }
  m->row.assign(n, ArapModel::kLinear);
  m->component.assign(n, ArapModel::kLinear);
  std::vector<uint32_t> component_of_root(n, ArapModel::kLinear);
  uint32_t rows = 0;
  for (uint32_t v = 0; v < n; ++v) {
    if (!used[v]) {
      ++st.linear_vertices;
      continue;
    }
    const uint32_t root = findRoot(parent, v);
    if (component_of_root[root] == ArapModel::kLinear) {
      // The first vertex of a component (in index order) is its root: pinned.
      component_of_root[root] = uint32_t(st.components++);
      m->row[v] = ArapModel::kPinned;
    } else {
      m->row[v] = rows++;
    }
    m->component[v] = component_of_root[root];
  }
  st.free_vertices = rows;
  return rows;
}

void measureCentroids(const MeshPair& pair, ArapModel* m) {
  const size_t components = m->stats.components;
  m->component_area.assign(components, 0.0);
  m->centroid_from.assign(components, Vec3::Zero());
  m->centroid_to.assign(components, Vec3::Zero());
  for (const Face& f : m->faces) {
    const uint32_t c = m->component[f.v[0]];
    m->component_area[c] += f.area;
    for (int i = 0; i < 3; ++i) {
      m->centroid_from[c] += (f.area / 3.0) * eig(pair.from[f.v[i]]);
      m->centroid_to[c] += (f.area / 3.0) * eig(pair.to[f.v[i]]);
    }
  }
  for (size_t c = 0; c < components; ++c) {
    m->centroid_from[c] /= m->component_area[c];
    m->centroid_to[c] /= m->component_area[c];
  }
}

}  // namespace arap_detail

ArapInterpolation::ArapInterpolation() = default;
ArapInterpolation::~ArapInterpolation() = default;
ArapInterpolation::ArapInterpolation(ArapInterpolation&&) noexcept = default;
ArapInterpolation& ArapInterpolation::operator=(ArapInterpolation&&) noexcept = default;

size_t ArapInterpolation::vertexCount() const { return impl_->from.size(); }
const ArapStats& ArapInterpolation::stats() const { return impl_->stats; }
const std::vector<uint32_t>& ArapInterpolation::components() const { return impl_->component; }

// The steps are those of arap/arap_model.h, in its order.
Status ArapInterpolation::create(const MeshPair& pair, ArapInterpolation* out, unsigned threads) {
  auto m = std::make_unique<Impl>();
  m->threads = threads;
  m->from = pair.from;
  m->to = pair.to;
  Thinnest thinnest;  // the weighted triangle with the smallest angle, for messages
  buildFaces(pair, m.get(), &thinnest);
  const uint32_t rows = numberComponents(pair.vertexCount(), m.get());
  measureCentroids(pair, m.get());
  ComponentTurns turns = fitComponentTurns(pair, m.get());
  decideHalfTurns(pair, *m, &turns);
  alignTriangleTurns(turns, m.get());
  planCentroidPaths(pair, turns, m.get());
  buildIncidence(pair.vertexCount(), m.get());
  UpperColumns k = assembleStiffness(*m, rows);
  if (Status s = factorise(k, rows, thinnest, m.get()); !s) return s;
  out->impl_ = std::move(m);
  return Status::success();
}

void ArapInterpolation::shape(double t, glm::dvec3* out) const {
  const Impl& m = *impl_;
  if (t <= 0.0 || t >= 1.0) {
    const std::vector<glm::vec3>& src = t <= 0.0 ? m.from : m.to;
    for (size_t v = 0; v < src.size(); ++v) out[v] = glm::dvec3(src[v]);
    return;
  }
  solveKeys(m, {t}, 1, &out);
}

void ArapInterpolation::shapes(const std::vector<double>& ts, std::vector<std::vector<glm::dvec3>>* out) const {
  const Impl& m = *impl_;
  out->resize(ts.size());
  std::vector<double> inner;
  std::vector<glm::dvec3*> inner_out;
  for (size_t k = 0; k < ts.size(); ++k) {
    (*out)[k].resize(m.from.size());
    if (ts[k] <= 0.0 || ts[k] >= 1.0) {
      shape(ts[k], (*out)[k].data());
    } else {
      inner.push_back(ts[k]);
      inner_out.push_back((*out)[k].data());
    }
  }
  solveKeys(m, inner, m.threads, inner_out.data());
}

void ArapInterpolation::shape(double t, glm::vec3* out) const {
  const Impl& m = *impl_;
  const size_t n = m.from.size();
  if (t <= 0.0 || t >= 1.0) {
    std::copy(t <= 0.0 ? m.from.begin() : m.to.begin(), t <= 0.0 ? m.from.end() : m.to.end(), out);
    return;
  }
  std::vector<glm::dvec3> x(n);
  shape(t, x.data());
  for (size_t v = 0; v < n; ++v) out[v] = glm::vec3(x[v]);
}

double ArapInterpolation::energy(double t, const glm::dvec3* positions) const {
  const Impl& m = *impl_;
  const double tc = std::clamp(t, 0.0, 1.0);
  double sum = 0.0;
  for (const Face& f : m.faces) {
    // ∇_f x = Σ_i x_i ∇φ_iᵀ; A_f(t)·T_f = Σ_i (A_f(t) p_i) ∇φ_iᵀ.
    const Mat3 rt = Eigen::AngleAxisd(tc * f.angle, f.axis).toRotationMatrix();
    const Mat3 at = rt * ((1.0 - tc) * Mat3::Identity() + tc * f.s);
    Mat3 diff = Mat3::Zero();
    for (int i = 0; i < 3; ++i) {
      const glm::dvec3& x = positions[f.v[i]];
      diff += (Vec3(x.x, x.y, x.z) - at * eig(m.from[f.v[i]])) * f.grad[i].transpose();
    }
    sum += f.area * diff.squaredNorm();
  }
  return sum;
}

}  // namespace morph
