// arap/component_turns.cpp — ARAP's step 3: each component's best-fit rigid
// turn (the Kabsch fit), the half-turn rule that sets the sense of a turn at
// π, every triangle's half turn in its component's sense, and the screws the
// component centroids follow (arap/arap.h, "Half turns" and "Translation").
#include <algorithm>

#include <glm/geometric.hpp>

#include "arap/arap_model.h"

namespace morph::arap_detail {
namespace {

// A vertex at least this fraction of its component's radius off the plane
// through the centroid perpendicular to a half turn's axis decides the sense.
constexpr double kOffPlane = 1e-4;

// Sets component c's half turn as decided: turned to −w_g by 2π − φ_g where
// `flip`.
void settle(size_t c, bool flip, ComponentTurns* g) {
  if (flip) {
    g->axis[c] = -g->axis[c];
    g->angle[c] = 2.0 * kPi - g->angle[c];
  }
  g->undecided[c] = 0;
}

// The rule, first part: the axis points from the plane through the centroid
// perpendicular to it towards the component's first vertex (in index order)
// at least kOffPlane of the component's radius off that plane.
void decideByFirstVertex(const MeshPair& pair, const ArapModel& m, ComponentTurns* g) {
  const size_t n = pair.vertexCount();
  std::vector<double> radius(m.stats.components, 0.0);
  for (uint32_t v = 0; v < n; ++v) {
    const uint32_t c = m.component[v];
    if (c != ArapModel::kLinear) radius[c] = std::max(radius[c], (eig(pair.from[v]) - m.centroid_from[c]).norm());
  }
  for (uint32_t v = 0; v < n; ++v) {
    const uint32_t c = m.component[v];
    if (c == ArapModel::kLinear || !g->undecided[c]) continue;
    const double off = g->axis[c].dot(eig(pair.from[v]) - m.centroid_from[c]);
    if (std::abs(off) >= kOffPlane * radius[c]) settle(c, off < 0.0, g);
  }
}

// Second part, for a flat component in that plane: the axis on the side its
// triangles face (their summed cross products), then, where those cancel too,
// the axis whose largest coordinate is positive.
void decideByFacing(const MeshPair& pair, const ArapModel& m, ComponentTurns* g) {
  std::vector<Vec3> vector_area(m.stats.components, Vec3::Zero());
  std::vector<double> area_sum(m.stats.components, 0.0);
  for (const Face& f : m.faces) {
    const uint32_t c = m.component[f.v[0]];
    if (!g->undecided[c]) continue;
    const Vec3 p0 = eig(pair.from[f.v[0]]);
    vector_area[c] += (eig(pair.from[f.v[1]]) - p0).cross(eig(pair.from[f.v[2]]) - p0);
    area_sum[c] += 2.0 * f.area;
  }
  for (size_t c = 0; c < m.stats.components; ++c) {
    if (!g->undecided[c]) continue;
    const double facing = g->axis[c].dot(vector_area[c]);
    if (std::abs(facing) >= kOffPlane * area_sum[c]) {
      settle(c, facing < 0.0, g);
    } else {
      Eigen::Index k = 0;
      g->axis[c].cwiseAbs().maxCoeff(&k);
      settle(c, g->axis[c](k) < 0.0, g);
    }
  }
}

}  // namespace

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

ComponentTurns fitComponentTurns(const MeshPair& pair, ArapModel* m) {
  ArapStats& st = m->stats;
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
  // Per component its turn (axis w_g, angle φ_g; none where no rotation is
  // determined); a half turn's sense comes from the rule of arap/arap.h.
  ComponentTurns g;
  g.axis.assign(st.components, Vec3::Zero());
  g.angle.assign(st.components, 0.0);
  g.undecided.assign(st.components, 0);  // a half turn whose sense is not set yet
  for (size_t c = 0; c < st.components; ++c) {
    const Eigen::JacobiSVD<Mat3> svd(cov[c], Eigen::ComputeFullU | Eigen::ComputeFullV);
    if (!(svd.singularValues()(1) > 1e-12 * svd.singularValues()(0))) continue;
    Mat3 d = Mat3::Identity();
    if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0) d(2, 2) = -1.0;
    Eigen::Quaterniond q(Mat3(svd.matrixV() * d * svd.matrixU().transpose()));
    if (q.w() < 0.0) q.coeffs() = -q.coeffs();
    const double vn = q.vec().norm(), angle = 2.0 * std::atan2(vn, q.w());
    if (!(angle >= 1e-9)) continue;
    g.axis[c] = q.vec() / vn;
    g.angle[c] = angle;
    if (angle > kPi - kArapHalfTurn) {
      g.undecided[c] = 1;
      ++st.half_turn_components;
    }
  }
  return g;
}

void decideHalfTurns(const MeshPair& pair, const ArapModel& m, ComponentTurns* g) {
  if (m.stats.half_turn_components == 0) return;
  decideByFirstVertex(pair, m, g);
  decideByFacing(pair, m, g);
}

void alignTriangleTurns(const ComponentTurns& g, ArapModel* m) {
  // Every triangle's half turn in its component's sense: the same rotation
  // R_f, reached by 2π − φ_f about −axis where the quaternion's sign (its
  // rounding, at φ_f = π) gave the other sense.
  for (Face& f : m->faces) {
    const uint32_t c = m->component[f.v[0]];
    if (f.angle > kPi - kArapHalfTurn && g.angle[c] > 0.0 && f.axis.dot(g.axis[c]) < 0.0) {
      f.axis = -f.axis;
      f.angle = 2.0 * kPi - f.angle;
    }
    m->stats.max_angle = std::max(m->stats.max_angle, f.angle);
  }
}

void planCentroidPaths(const MeshPair& pair, const ComponentTurns& g, ArapModel* m) {
  const size_t n = pair.vertexCount();
  double size = 0.0;  // the largest |position|: the scale of "P' = P" for the centroid
  for (size_t v = 0; v < n; ++v)
    size = std::max({size, double(glm::length(pair.from[v])), double(glm::length(pair.to[v]))});
  m->centroid_path.assign(m->stats.components, Screw{});
  for (size_t c = 0; c < m->stats.components; ++c)
    if (g.angle[c] > 0.0)
      m->centroid_path[c] = screwOf(m->centroid_from[c], m->centroid_to[c], g.axis[c], g.angle[c],
                                    1e-12 * std::max(size, 1e-300));
}

}  // namespace morph::arap_detail
