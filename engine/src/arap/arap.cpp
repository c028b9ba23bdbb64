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
Status ArapInterpolation::create(const MeshPair& pair, ArapInterpolation* out) {
  auto m = std::make_unique<Impl>();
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
  if (Status s = factorise(assembleStiffness(*m), rows, thinnest, m.get()); !s) return s;
  out->impl_ = std::move(m);
  return Status::success();
}

void ArapInterpolation::shape(double t, glm::dvec3* out) const {
  const Impl& m = *impl_;
  const size_t n = m.from.size();
  if (t <= 0.0 || t >= 1.0) {
    const std::vector<glm::vec3>& src = t <= 0.0 ? m.from : m.to;
    for (size_t v = 0; v < n; ++v) out[v] = glm::dvec3(src[v]);
    return;
  }
  const size_t rows = m.stats.free_vertices;
  Eigen::MatrixX3d b = Eigen::MatrixX3d::Zero(Eigen::Index(rows), 3);
  for (const Face& f : m.faces) {
    const double phi = t * f.angle, c = std::cos(phi), s = std::sin(phi);
    for (int i = 0; i < 3; ++i) {
      const uint32_t r = m.row[f.v[i]];
      if (r == ArapModel::kPinned) continue;
      // A_f(t)·a∇φ_i = R(tφ)·((1 − t)·a∇φ_i + t·S·a∇φ_i)
      b.row(r) += turn(f.axis, c, s, (1.0 - t) * f.agrad[i] + t * f.sagrad[i]).transpose();
    }
  }
  Eigen::MatrixX3d x;
  if (rows > 0) x = m.ldlt.solve(b);
  std::vector<Vec3> shift(m.stats.components, Vec3::Zero());
  auto position = [&](uint32_t v) -> Vec3 {
    const uint32_t r = m.row[v];
    return r == ArapModel::kPinned ? Vec3::Zero() : Vec3(x.row(r).transpose());
  };
  for (const Face& f : m.faces) {
    const uint32_t c = m.component[f.v[0]];
    for (int i = 0; i < 3; ++i) shift[c] += (f.area / 3.0) * position(f.v[i]);
  }
  for (size_t c = 0; c < shift.size(); ++c) {
    const Vec3 want = screwPoint(m.centroid_path[c], m.centroid_from[c], m.centroid_to[c], t);
    shift[c] = want - shift[c] / m.component_area[c];
  }
  for (uint32_t v = 0; v < n; ++v) {
    if (m.row[v] == ArapModel::kLinear) {
      out[v] = (1.0 - t) * glm::dvec3(m.from[v]) + t * glm::dvec3(m.to[v]);
    } else {
      const Vec3 p = position(v) + shift[m.component[v]];
      out[v] = glm::dvec3(p.x(), p.y(), p.z());
    }
  }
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
