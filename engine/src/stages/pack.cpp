// Packing arcs into the plan's records (stages/pack.h).
#include "stages/pack.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "morph/evaluate.h"
#include "stages/volume.h"

namespace morph {

void finishSingleTrial(const MeshPair& pair, const Boundary& boundary, PlaneTrial trial, Plan* plan,
                       Evaluation evaluation) {
  plan->report.volume_initial = cappedVolume(pair.from, pair.triangles, boundary);
  plan->report.volume_target = cappedVolume(pair.to, pair.triangles, boundary);
  trial.volume_half = cappedVolume(evaluate(*plan, 0.5f, evaluation), pair.triangles, boundary);
  trial.deviation = std::abs(0.5 * (plan->report.volume_initial + plan->report.volume_target) - trial.volume_half);
  plan->report.trials = {trial};
  plan->report.chosen = 0;
}

void packArc(const Arc& arc, const glm::vec3& p, const glm::vec3& p_target, uint32_t kind,
             gpu::MorphArcRecord* record, uint32_t* axis_word) {
  constexpr float kBelowPi = 3.14159250f;  // the largest float below π
  record->origin_angle = glm::vec4(p, 0.0f);
  const glm::vec3 straight = glm::vec3(glm::dvec3(p_target) - glm::dvec3(p));
  auto packLine = [&] {
    record->origin_angle.w = 0.0f;
    record->radius_axial = glm::vec4(straight, 0.0f);
    *axis_word = gpu::MORPH_KIND_LINE << gpu::MORPH_KIND_SHIFT;
  };
  if (!arc.isArc()) return packLine();
  const float theta = std::min(float(arc.theta), kBelowPi);
  // The float evaluation squares |e1|: outside [2^-60, 2^60] that leaves
  // float's normal range (and a GPU may flush denormals to zero, which Vulkan
  // allows), so such an arc — a radius below 1e-18 moves the vertex by less
  // than that, one above 1e18 is straight to float precision at any sensible
  // size — is packed as a line. Components below 2^-60 of the radius are
  // zeroed for the same reason (a denormal e1.z would pick the other branch
  // of the basis on such a GPU).
  const glm::dvec3 e1d = glm::dvec3(p) - arc.centre;
  const double radius = glm::length(e1d);
  if (!(theta > 0.0f) || !(radius >= 0x1p-60) || !(radius <= 0x1p60)) return packLine();
  glm::vec3 e1 = glm::vec3(e1d);
  for (int k = 0; k < 3; ++k)
    if (std::abs(double(e1[k])) < 0x1p-60 * radius) e1[k] = 0.0f;
  // ψ: the axis in the basis the decoder builds from the stored (float) e1.
  const glm::dvec3 n = glm::normalize(glm::dvec3(e1));
  const double sgn = n.z >= 0.0 ? 1.0 : -1.0;
  const double a = -1.0 / (sgn + n.z);
  const double b = n.x * n.y * a;
  const glm::dvec3 b1(1.0 + sgn * n.x * n.x * a, sgn * b, -sgn * n.x);
  const glm::dvec3 b2(b, sgn + n.y * n.y * a, -n.y);
  // ψ is the angle of the axis in (b1, b2): cos ψ = w·b1, sin ψ = w·b2. The
  // code is tan(ψ/4) in [−1, 1], by half angles without trigonometry:
  // T = tan(ψ/2) = sin ψ/(1 + cos ψ), tan(ψ/4) = T/(1 + sqrt(1 + T²)); at ψ = ±π
  // it is ±1, and 1 is the same axis as −1 (code 0).
  const double x = glm::dot(arc.axis, b1), y = glm::dot(arc.axis, b2);
  const double norm = std::sqrt(x * x + y * y);
  const double cos_psi = x / norm, sin_psi = y / norm;
  double quarter_tan = -1.0;
  if (1.0 + cos_psi > 1e-300) {
    const double half_tan = sin_psi / (1.0 + cos_psi);
    quarter_tan = half_tan / (1.0 + std::sqrt(1.0 + half_tan * half_tan));
  }
  const uint32_t q = uint32_t(std::llround((quarter_tan + 1.0) * 8388608.0)) & gpu::MORPH_AXIS_MASK;
  record->origin_angle.w = theta;
  record->radius_axial = glm::vec4(e1, float(arc.axial));
  *axis_word = q | (kind << gpu::MORPH_KIND_SHIFT);
}

}  // namespace morph
