#include "stages/circle.h"

#include "morph/mesh.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace morph {
namespace {

constexpr double kParallel = 1e-9;  // |sin| below which two unit vectors are parallel

Arc linear(LinearReason why) {
  Arc a;
  a.linear = why;
  return a;
}

// Rotation of v about unit axis k by angle (Rodrigues).
glm::dvec3 rotate(const glm::dvec3& v, const glm::dvec3& k, double angle) {
  double c = std::cos(angle), s = std::sin(angle);
  return v * c + glm::cross(k, v) * s + k * glm::dot(k, v) * (1.0 - c);
}

}  // namespace

double Arc::radius(const glm::dvec3& p) const { return glm::length(p - centre); }

Arc ownCircle(const glm::dvec3& p, const glm::dvec3& p_target, const glm::dvec3& n1,
              const glm::dvec3& n2, double tiny) {
  const glm::dvec3 d = p_target - p;
  const double chord = glm::length(d);
  if (!(chord > tiny)) return linear(LinearReason::Stationary);
  if (glm::dot(n1, n1) == 0.0 || glm::dot(n2, n2) == 0.0) return linear(LinearReason::NoNormal);

  const glm::dvec3 dn = d / chord;
  const glm::dvec3 m = glm::cross(n1, dn);  // normal of the plane holding n1 and the chord
  const double m_len = glm::length(m);
  if (m_len < kParallel) return linear(LinearReason::NormalAlongChord);
  const glm::dvec3 mh = m / m_len;
  glm::dvec3 n2p = n2 - glm::dot(n2, mh) * mh;  // n2' (eq. 7's coplanarity)
  const double n2p_len = glm::length(n2p);
  if (n2p_len < kParallel) return linear(LinearReason::ParallelNormals);
  n2p /= n2p_len;

  const glm::dvec3 x = glm::cross(n1, n2p);
  const double x_len2 = glm::dot(x, x);
  if (std::sqrt(x_len2) < kParallel) return linear(LinearReason::ParallelNormals);
  // I = P + s·n1 = P' + u·n2' (coplanar lines).
  const double s = glm::dot(glm::cross(d, n2p), x) / x_len2;
  const double u = glm::dot(glm::cross(d, n1), x) / x_len2;
  const glm::dvec3 intersection = p + s * n1;

  const double theta = std::atan2(std::sqrt(x_len2), glm::dot(n1, n2p));  // eq. 8
  if (!(theta > 0.0)) return linear(LinearReason::ZeroAngle);

  const glm::dvec3 mid = 0.5 * (p + p_target);
  // p = PP' × (PI × PP') (eq. 9): perpendicular to the chord, towards I.
  glm::dvec3 toward_i = glm::cross(d, glm::cross(intersection - p, d));
  double ti_len = glm::length(toward_i);
  if (!(ti_len > 0.0)) return linear(LinearReason::NormalAlongChord);
  toward_i /= ti_len;
  const double half = 0.5 * chord;
  const double cm = half / std::tan(0.5 * theta);  // eq. 13, sign slip fixed
  // Side rule: IP has n1's sense when P − I = −s·n1 points along n1 (s < 0),
  // and IP' has n2''s sense when u < 0.
  const bool same_side = (s < 0.0) && (u < 0.0);
  Arc arc;
  arc.theta = theta;
  arc.centre = mid + (same_side ? cm : -cm) * toward_i;
  glm::dvec3 axis = glm::cross(p - arc.centre, p_target - arc.centre);
  double axis_len = glm::length(axis);
  if (!(axis_len > 0.0)) return linear(LinearReason::OnAxis);
  arc.axis = axis / axis_len;
  arc.axial = glm::dot(d, arc.axis);
  return arc;
}

Arc planeCircle(const glm::dvec3& p, const glm::dvec3& p_target, const glm::dvec3& u,
                double theta, const glm::dvec3* own_centre, double sense, double tiny) {
  if (!(theta > 0.0)) return linear(LinearReason::ZeroAngle);
  const glm::dvec3 d = p_target - p;
  const double along = glm::dot(d, u);
  const glm::dvec3 dpp = d - along * u;  // P'' − P, in the plane
  const double chord = glm::length(dpp);
  if (!(chord > tiny)) return linear(LinearReason::OnAxis);
  theta = std::min(theta, kPi);
  const glm::dvec3 mid = p + 0.5 * dpp;
  // Candidate C+ = M + |CM|·(u × d'')^ turns P onto P'' counter-clockwise
  // about u; C− = M − |CM|·(u × d'')^ clockwise.
  const glm::dvec3 side = glm::cross(u, dpp) / chord;  // unit: u ⊥ d''
  const double cm = 0.5 * chord / std::tan(0.5 * theta);
  const glm::dvec3 c_plus = mid + cm * side, c_minus = mid - cm * side;
  bool plus;
  if (own_centre) {
    // |C+ − O|² − |C− − O|² = 4|CM|·(M − O)·ŝ: C+ is nearer (or as near) when
    // (O − M)·ŝ ≥ 0.
    plus = glm::dot(*own_centre - mid, side) >= 0.0;
  } else {
    plus = sense >= 0.0;
  }
  Arc arc;
  arc.theta = theta;
  arc.centre = plus ? c_plus : c_minus;
  arc.axis = plus ? u : -u;
  arc.axial = glm::dot(d, arc.axis);
  return arc;
}

glm::dvec3 arcPointUniform(const Arc& arc, const glm::dvec3& p, const glm::dvec3& p_target,
                           double t) {
  if (!arc.isArc()) return p + t * (p_target - p);
  return arc.centre + rotate(p - arc.centre, arc.axis, t * arc.theta) + (t * arc.axial) * arc.axis;
}

}  // namespace morph
