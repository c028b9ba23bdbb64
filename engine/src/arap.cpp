#include "morph/arap.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <glm/geometric.hpp>

#include "morph/circle.h"
#include "union_find.h"

namespace morph {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

Vec3 eig(const glm::vec3& v) { return Vec3(double(v.x), double(v.y), double(v.z)); }

// Sine of the angle between a triangle's edges at or below this: degenerate.
constexpr double kDegenerateSine = 1e-8;

// One weighted triangle, prepared once.
struct Face {
  uint32_t v[3];
  double area;
  Vec3 grad[3];      // ∇φ_i of the initial triangle (in its plane)
  Vec3 agrad[3];     // a_f·∇φ_i
  Vec3 sagrad[3];    // S_f·a_f·∇φ_i
  Vec3 axis;         // R_f's unit axis (any unit vector when φ = 0)
  double angle;      // φ_f in [0, π]
  Mat3 s;            // S_f
};

// Rodrigues: v turned about the unit `axis` by the angle with cosine c and sine s.
Vec3 turn(const Vec3& axis, double c, double s, const Vec3& v) {
  return c * v + s * axis.cross(v) + ((1.0 - c) * axis.dot(v)) * axis;
}

using detail::findRoot;

}  // namespace

struct ArapInterpolation::Impl {
  std::vector<glm::vec3> from, to;
  std::vector<Face> faces;
  // Per vertex: its unknown's row, or kPinned / kLinear.
  static constexpr uint32_t kPinned = 0xfffffffeu, kLinear = 0xffffffffu;
  std::vector<uint32_t> row;
  std::vector<uint32_t> component;        // per vertex (kLinear for linear ones)
  std::vector<double> component_area;     // Σ a_f per component
  std::vector<Vec3> centroid_from, centroid_to;
  std::vector<Arc> centroid_path;         // per component: the best-fit rigid motion's screw
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  ArapStats stats;
};

ArapInterpolation::ArapInterpolation() = default;
ArapInterpolation::~ArapInterpolation() = default;
ArapInterpolation::ArapInterpolation(ArapInterpolation&&) noexcept = default;
ArapInterpolation& ArapInterpolation::operator=(ArapInterpolation&&) noexcept = default;

size_t ArapInterpolation::vertexCount() const { return impl_->from.size(); }
const ArapStats& ArapInterpolation::stats() const { return impl_->stats; }
const std::vector<uint32_t>& ArapInterpolation::components() const { return impl_->component; }

Status ArapInterpolation::create(const MeshPair& pair, ArapInterpolation* out) {
  auto m = std::make_unique<Impl>();
  const size_t n = pair.vertexCount();
  m->from = pair.from;
  m->to = pair.to;
  ArapStats& st = m->stats;

  // 1–2. Per-triangle maps and their polar decompositions.
  m->faces.reserve(pair.triangles.size());
  for (const Triangle& tri : pair.triangles) {
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
      ++st.skipped_triangles;
      continue;
    }
    const Vec3 p0 = eig(pair.from[tri[0]]), p1 = eig(pair.from[tri[1]]), p2 = eig(pair.from[tri[2]]);
    const Vec3 e1 = p1 - p0, e2 = p2 - p0, nrm = e1.cross(e2);
    const double nl = nrm.norm();
    if (!(nl > kDegenerateSine * e1.norm() * e2.norm())) {
      ++st.skipped_triangles;
      continue;
    }
    Face f;
    std::copy(tri.begin(), tri.end(), f.v);
    f.area = 0.5 * nl;
    // Gradients of the hat functions: ∇φ_i = n × (opposite edge) / |n|², the
    // opposite edge taken counter-clockwise.
    const Vec3 nn = nrm / (nl * nl);
    f.grad[0] = nn.cross(p2 - p1);
    f.grad[1] = nn.cross(p0 - p2);
    f.grad[2] = nn.cross(p1 - p0);

    const Vec3 q0 = eig(pair.to[tri[0]]), q1 = eig(pair.to[tri[1]]), q2 = eig(pair.to[tri[2]]);
    const Vec3 g1 = q1 - q0, g2 = q2 - q0, nrm_t = g1.cross(g2);
    const double nlt = nrm_t.norm();
    Mat3 v, w;
    v << e1, e2, nrm / std::sqrt(nl);
    w << g1, g2, (nlt > 0.0 ? Vec3(nrm_t / std::sqrt(nlt)) : Vec3::Zero());
    const Mat3 a = w * v.inverse();

    const Eigen::JacobiSVD<Mat3> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Mat3 d = Mat3::Identity();
    const double det_uv = (svd.matrixU() * svd.matrixV().transpose()).determinant();
    if (det_uv < 0.0) d(2, 2) = -1.0;
    if (!(a.determinant() > 0.0)) ++st.singular_triangles;
    const Mat3 r = svd.matrixU() * d * svd.matrixV().transpose();
    f.s = svd.matrixV() * d * svd.singularValues().asDiagonal() * svd.matrixV().transpose();
    f.s = 0.5 * (f.s + f.s.transpose());
    Eigen::Quaterniond q(r);
    q.normalize();
    if (q.w() < 0.0) q.coeffs() = -q.coeffs();
    const double vn = q.vec().norm();
    f.angle = 2.0 * std::atan2(vn, q.w());
    f.axis = vn > 0.0 ? Vec3(q.vec() / vn) : Vec3(0.0, 0.0, 1.0);
    st.max_angle = std::max(st.max_angle, f.angle);
    if (f.angle > 3.14159265358979323846 - 1e-3) ++st.half_turns;
    for (int i = 0; i < 3; ++i) {
      f.agrad[i] = f.area * f.grad[i];
      f.sagrad[i] = f.s * f.agrad[i];
    }
    m->faces.push_back(f);
  }

  // Components over the weighted triangles.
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
  m->row.assign(n, Impl::kLinear);
  m->component.assign(n, Impl::kLinear);
  std::vector<uint32_t> component_of_root(n, Impl::kLinear);
  uint32_t rows = 0;
  for (uint32_t v = 0; v < n; ++v) {
    if (!used[v]) {
      ++st.linear_vertices;
      continue;
    }
    const uint32_t root = findRoot(parent, v);
    if (component_of_root[root] == Impl::kLinear) {
      // The first vertex of a component (in index order) is its root: pinned.
      component_of_root[root] = uint32_t(st.components++);
      m->row[v] = Impl::kPinned;
    } else {
      m->row[v] = rows++;
    }
    m->component[v] = component_of_root[root];
  }
  st.free_vertices = rows;

  // Area-weighted centroids of every component, initial and target.
  m->component_area.assign(st.components, 0.0);
  m->centroid_from.assign(st.components, Vec3::Zero());
  m->centroid_to.assign(st.components, Vec3::Zero());
  for (const Face& f : m->faces) {
    const uint32_t c = m->component[f.v[0]];
    m->component_area[c] += f.area;
    for (int i = 0; i < 3; ++i) {
      m->centroid_from[c] += (f.area / 3.0) * eig(pair.from[f.v[i]]);
      m->centroid_to[c] += (f.area / 3.0) * eig(pair.to[f.v[i]]);
    }
  }
  for (size_t c = 0; c < st.components; ++c) {
    m->centroid_from[c] /= m->component_area[c];
    m->centroid_to[c] /= m->component_area[c];
  }
  // The centroid's path: the screw of each component's best-fit rigid motion
  // (Kabsch with the same weights), so that a rigid motion is followed
  // exactly whatever its axis; a straight line where no rotation is
  // determined (a collinear component) or the turn is below 1e-9 rad.
  std::vector<Mat3> cov(st.components, Mat3::Zero());
  for (const Face& f : m->faces) {
    const uint32_t c = m->component[f.v[0]];
    for (int i = 0; i < 3; ++i)
      cov[c] += (f.area / 3.0) * (eig(pair.from[f.v[i]]) - m->centroid_from[c]) *
                (eig(pair.to[f.v[i]]) - m->centroid_to[c]).transpose();
  }
  double size = 0.0;  // the largest |position|: the scale of "P' = P" for the centroid
  for (size_t v = 0; v < n; ++v)
    size = std::max({size, double(glm::length(pair.from[v])), double(glm::length(pair.to[v]))});
  m->centroid_path.assign(st.components, Arc{});
  for (size_t c = 0; c < st.components; ++c) {
    Arc& path = m->centroid_path[c];
    path.linear = LinearReason::ZeroAngle;
    const Eigen::JacobiSVD<Mat3> svd(cov[c], Eigen::ComputeFullU | Eigen::ComputeFullV);
    if (!(svd.singularValues()(1) > 1e-12 * svd.singularValues()(0))) continue;
    Mat3 d = Mat3::Identity();
    if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0) d(2, 2) = -1.0;
    Eigen::Quaterniond q(Mat3(svd.matrixV() * d * svd.matrixU().transpose()));
    if (q.w() < 0.0) q.coeffs() = -q.coeffs();
    const double vn = q.vec().norm(), angle = 2.0 * std::atan2(vn, q.w());
    if (!(angle >= 1e-9)) continue;
    const Vec3 a = q.vec() / vn, c0 = m->centroid_from[c], c1 = m->centroid_to[c];
    path = planeCircle(glm::dvec3(c0.x(), c0.y(), c0.z()), glm::dvec3(c1.x(), c1.y(), c1.z()),
                       glm::dvec3(a.x(), a.y(), a.z()), angle, nullptr, 1.0, 1e-12 * std::max(size, 1e-300));
  }

  // K_ij = Σ_f a_f ∇φ_i·∇φ_j over the free vertices (pinned ones are 0).
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(9 * m->faces.size());
  for (const Face& f : m->faces) {
    for (int i = 0; i < 3; ++i) {
      const uint32_t ri = m->row[f.v[i]];
      if (ri == Impl::kPinned) continue;
      for (int j = 0; j < 3; ++j) {
        const uint32_t rj = m->row[f.v[j]];
        if (rj == Impl::kPinned) continue;
        entries.emplace_back(int(ri), int(rj), f.agrad[i].dot(f.grad[j]));
      }
    }
  }
  if (rows > 0) {
    Eigen::SparseMatrix<double> k(rows, rows);
    k.setFromTriplets(entries.begin(), entries.end());
    m->ldlt.compute(k);
    if (m->ldlt.info() != Eigen::Success)
      return Status::failure("arap: the system matrix is not positive definite in floating point");
  }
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
      if (r == Impl::kPinned) continue;
      // A_f(t)·a∇φ_i = R(tφ)·((1 − t)·a∇φ_i + t·S·a∇φ_i)
      b.row(r) += turn(f.axis, c, s, (1.0 - t) * f.agrad[i] + t * f.sagrad[i]).transpose();
    }
  }
  Eigen::MatrixX3d x;
  if (rows > 0) x = m.ldlt.solve(b);
  std::vector<Vec3> shift(m.stats.components, Vec3::Zero());
  auto position = [&](uint32_t v) -> Vec3 {
    const uint32_t r = m.row[v];
    return r == Impl::kPinned ? Vec3::Zero() : Vec3(x.row(r).transpose());
  };
  for (const Face& f : m.faces) {
    const uint32_t c = m.component[f.v[0]];
    for (int i = 0; i < 3; ++i) shift[c] += (f.area / 3.0) * position(f.v[i]);
  }
  for (size_t c = 0; c < shift.size(); ++c) {
    const Vec3& c0 = m.centroid_from[c];
    const Vec3& c1 = m.centroid_to[c];
    const glm::dvec3 want = arcPointUniform(m.centroid_path[c], glm::dvec3(c0.x(), c0.y(), c0.z()),
                                            glm::dvec3(c1.x(), c1.y(), c1.z()), t);
    shift[c] = Vec3(want.x, want.y, want.z) - shift[c] / m.component_area[c];
  }
  for (uint32_t v = 0; v < n; ++v) {
    if (m.row[v] == Impl::kLinear) {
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
