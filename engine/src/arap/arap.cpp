#include "arap/arap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <glm/geometric.hpp>

#include "stages/union_find.h"

namespace morph {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

Vec3 eig(const glm::vec3& v) { return Vec3(double(v.x), double(v.y), double(v.z)); }

constexpr double kPi = 3.14159265358979323846;

// Sine of the angle between a triangle's edges at or below this: degenerate.
constexpr double kDegenerateSine = 1e-8;

// A vertex at least this fraction of its component's radius off the plane
// through the centroid perpendicular to a half turn's axis decides the sense.
constexpr double kOffPlane = 1e-4;

// One weighted triangle, prepared once.
struct Face {
  uint32_t v[3];
  double area;
  Vec3 grad[3];      // ∇φ_i of the initial triangle (in its plane)
  Vec3 agrad[3];     // a_f·∇φ_i
  Vec3 sagrad[3];    // S_f·a_f·∇φ_i
  Vec3 axis;         // R_f's unit axis (any unit vector when φ = 0)
  double angle;      // φ_f in [0, π + kArapHalfTurn) (beyond π: a half turn in the component's sense)
  Mat3 s;            // S_f
};

// Rodrigues: v turned about the unit `axis` by the angle with cosine c and sine s.
Vec3 turn(const Vec3& axis, double c, double s, const Vec3& v) {
  return c * v + s * axis.cross(v) + ((1.0 - c) * axis.dot(v)) * axis;
}

// A component's centroid path: the screw of its best-fit rigid motion, or the
// straight line.
struct Screw {
  bool turns = false;           // false: the straight line from c0 to c1
  Vec3 axis{0.0, 0.0, 1.0};     // unit; the centroid turns by +t·angle about it
  double angle = 0.0;           // in (0, π + kArapHalfTurn)
  Vec3 centre = Vec3::Zero();   // a point of the screw's axis
  double axial = 0.0;           // the distance moved along the axis by t = 1
};

// The screw that turns c0 by `angle` about a line parallel to the unit `axis`
// and moves it along the axis, onto c1. The centre is on the bisector of the
// chord across the axis, cot(angle/2)·half the chord from its midpoint; valid
// for any angle in (0, 2π), so also for a half turn taken a little beyond π.
// A chord across the axis of at most `tiny`: the centroid is on the axis and
// the straight line is its path.
Screw screwOf(const Vec3& c0, const Vec3& c1, const Vec3& axis, double angle, double tiny) {
  Screw s;
  const Vec3 d = c1 - c0;
  const double axial = d.dot(axis);
  const Vec3 across = d - axial * axis;
  const double chord = across.norm();
  if (!(chord > tiny)) return s;
  s.turns = true;
  s.axis = axis;
  s.angle = angle;
  s.axial = axial;
  s.centre = c0 + 0.5 * across + (0.5 / std::tan(0.5 * angle)) * axis.cross(across);
  return s;
}

Vec3 screwPoint(const Screw& s, const Vec3& c0, const Vec3& c1, double t) {
  if (!s.turns) return (1.0 - t) * c0 + t * c1;
  const double a = t * s.angle;
  return s.centre + turn(s.axis, std::cos(a), std::sin(a), c0 - s.centre) + (t * s.axial) * s.axis;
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
  std::vector<Screw> centroid_path;       // per component: the best-fit rigid motion's screw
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
  size_t thinnest = 0;                 // the weighted triangle with the smallest angle, for messages
  double thinnest_sine = INFINITY;
  for (size_t ti = 0; ti < pair.triangles.size(); ++ti) {
    const Triangle& tri = pair.triangles[ti];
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
    // The smallest angle is opposite the shortest edge: its sine is twice the
    // area over the two longer edges.
    const double l[3] = {e1.norm(), e2.norm(), (p2 - p1).norm()};
    const double shortest = std::min({l[0], l[1], l[2]});
    const double sine = nl * shortest / (l[0] * l[1] * l[2]);
    if (sine < thinnest_sine) thinnest_sine = sine, thinnest = ti;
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
    if (f.angle > kPi - kArapHalfTurn) ++st.half_turns;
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
  // Per component its turn (axis w_g, angle φ_g; none where no rotation is
  // determined); a half turn's sense comes from the rule of arap/arap.h.
  std::vector<Vec3> axis_g(st.components, Vec3::Zero());
  std::vector<double> angle_g(st.components, 0.0);
  std::vector<uint8_t> undecided(st.components, 0);  // a half turn whose sense is not set yet
  for (size_t c = 0; c < st.components; ++c) {
    const Eigen::JacobiSVD<Mat3> svd(cov[c], Eigen::ComputeFullU | Eigen::ComputeFullV);
    if (!(svd.singularValues()(1) > 1e-12 * svd.singularValues()(0))) continue;
    Mat3 d = Mat3::Identity();
    if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0) d(2, 2) = -1.0;
    Eigen::Quaterniond q(Mat3(svd.matrixV() * d * svd.matrixU().transpose()));
    if (q.w() < 0.0) q.coeffs() = -q.coeffs();
    const double vn = q.vec().norm(), angle = 2.0 * std::atan2(vn, q.w());
    if (!(angle >= 1e-9)) continue;
    axis_g[c] = q.vec() / vn;
    angle_g[c] = angle;
    if (angle > kPi - kArapHalfTurn) {
      undecided[c] = 1;
      ++st.half_turn_components;
    }
  }
  // The rule, first part: the axis points from the plane through the centroid
  // perpendicular to it towards the component's first vertex (in index order)
  // at least kOffPlane of the component's radius off that plane.
  auto flipComponent = [&](size_t c, bool flip) {
    if (flip) {
      axis_g[c] = -axis_g[c];
      angle_g[c] = 2.0 * kPi - angle_g[c];
    }
    undecided[c] = 0;
  };
  if (st.half_turn_components > 0) {
    std::vector<double> radius(st.components, 0.0);
    for (uint32_t v = 0; v < n; ++v) {
      const uint32_t c = m->component[v];
      if (c != Impl::kLinear) radius[c] = std::max(radius[c], (eig(pair.from[v]) - m->centroid_from[c]).norm());
    }
    for (uint32_t v = 0; v < n; ++v) {
      const uint32_t c = m->component[v];
      if (c == Impl::kLinear || !undecided[c]) continue;
      const double off = axis_g[c].dot(eig(pair.from[v]) - m->centroid_from[c]);
      if (std::abs(off) >= kOffPlane * radius[c]) flipComponent(c, off < 0.0);
    }
    // Second part, for a flat component in that plane: the axis on the side
    // its triangles face (their summed cross products), then, where those
    // cancel too, the axis whose largest coordinate is positive.
    std::vector<Vec3> vector_area(st.components, Vec3::Zero());
    std::vector<double> area_sum(st.components, 0.0);
    for (const Face& f : m->faces) {
      const uint32_t c = m->component[f.v[0]];
      if (!undecided[c]) continue;
      const Vec3 p0 = eig(pair.from[f.v[0]]);
      vector_area[c] += (eig(pair.from[f.v[1]]) - p0).cross(eig(pair.from[f.v[2]]) - p0);
      area_sum[c] += 2.0 * f.area;
    }
    for (size_t c = 0; c < st.components; ++c) {
      if (!undecided[c]) continue;
      const double facing = axis_g[c].dot(vector_area[c]);
      if (std::abs(facing) >= kOffPlane * area_sum[c]) {
        flipComponent(c, facing < 0.0);
      } else {
        Eigen::Index k = 0;
        axis_g[c].cwiseAbs().maxCoeff(&k);
        flipComponent(c, axis_g[c](k) < 0.0);
      }
    }
  }
  // Every triangle's half turn in its component's sense: the same rotation
  // R_f, reached by 2π − φ_f about −axis where the quaternion's sign (its
  // rounding, at φ_f = π) gave the other sense.
  for (Face& f : m->faces) {
    const uint32_t c = m->component[f.v[0]];
    if (f.angle > kPi - kArapHalfTurn && angle_g[c] > 0.0 && f.axis.dot(axis_g[c]) < 0.0) {
      f.axis = -f.axis;
      f.angle = 2.0 * kPi - f.angle;
    }
    st.max_angle = std::max(st.max_angle, f.angle);
  }
  m->centroid_path.assign(st.components, Screw{});
  for (size_t c = 0; c < st.components; ++c)
    if (angle_g[c] > 0.0)
      m->centroid_path[c] = screwOf(m->centroid_from[c], m->centroid_to[c], axis_g[c], angle_g[c],
                                    1e-12 * std::max(size, 1e-300));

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
    // Eigen's LDLT stops only at a pivot of exactly 0 (those after it are
    // not computed); a negative, infinite or NaN one is as fatal to the
    // solve, so every pivot must be positive and finite.
    Eigen::Index bad = -1;
    const Eigen::VectorXd& pivots = m->ldlt.vectorD();
    for (Eigen::Index i = 0; i < pivots.size() && bad < 0; ++i)
      if (!(pivots(i) > 0.0) || !std::isfinite(pivots(i))) bad = i;
    if (bad < 0 && m->ldlt.info() != Eigen::Success) bad = 0;
    if (bad >= 0) {
      // The pivot's row in the original order, and its vertex.
      const Eigen::Index r = m->ldlt.permutationPinv().indices()(bad);
      uint32_t vertex = 0;
      while (vertex < n && m->row[vertex] != uint32_t(r)) ++vertex;
      char why[256];
      std::snprintf(why, sizeof why,
                    "arap: the system matrix is not positive definite in floating point (the pivot of vertex %u is "
                    "not a positive number; the thinnest triangle, %zu, has an angle of sine %.3g)",
                    vertex, thinnest, thinnest_sine);
      return Status::failure(why);
    }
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
    const Vec3 want = screwPoint(m.centroid_path[c], m.centroid_from[c], m.centroid_to[c], t);
    shift[c] = want - shift[c] / m.component_area[c];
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
