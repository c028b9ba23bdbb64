// The shared GPU/CPU layout: record size, the polynomial sin/cos, the axis code.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "stages/circle.h"
#include "morph/morph.h"
#include "morph/plan.h"
#include "stages/pack.h"
#include "morph/plan_layout.h"

namespace morph {
namespace {

TEST(PlanLayout, RecordIsTwoVec4) {
  EXPECT_EQ(sizeof(gpu::MorphArcRecord), 32u);
  EXPECT_EQ(offsetof(gpu::MorphArcRecord, radius_axial), 16u);
}

TEST(PlanLayout, SinCosPolynomialMatchesLibm) {
  // The bound the layout header promises: < 2e-7 absolute on [−π/2, π/2].
  double worst = 0.0;
  for (int i = -100000; i <= 100000; ++i) {
    float x = float(1.5707963267948966 * i / 100000.0);
    glm::vec2 sc = gpu::morphSinCos(x);
    worst = std::max(worst, std::abs(double(sc.x) - std::sin(double(x))));
    worst = std::max(worst, std::abs(double(sc.y) - std::cos(double(x))));
  }
  EXPECT_LT(worst, 2e-7);
}

TEST(PlanLayout, AxisSurvivesPacking) {
  // Random radius vectors and axes perpendicular to them: the decoded axis is
  // within a few float ulps of the true one.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  for (int i = 0; i < 20000; ++i) {
    glm::dvec3 e1(u(rng), u(rng), u(rng));
    glm::dvec3 r(u(rng), u(rng), u(rng));
    if (glm::length(e1) < 1e-3) continue;
    glm::dvec3 axis = glm::cross(e1, r);
    if (glm::length(axis) < 1e-3) continue;
    axis = glm::normalize(axis);
    Arc arc;
    arc.theta = 1.0;
    arc.axis = axis;
    glm::vec3 p(0.5f, -0.25f, 2.0f);
    arc.centre = glm::dvec3(p) - e1;
    gpu::MorphArcRecord rec;
    uint32_t word = 0;
    packArc(arc, p, p, gpu::MORPH_KIND_OWN, &rec, &word);
    EXPECT_EQ(gpu::morphKind(word), gpu::MORPH_KIND_OWN);
    glm::vec3 w = gpu::morphDecodeAxis(glm::vec3(rec.radius_axial), word);
    worst = std::max(worst, glm::length(glm::dvec3(w) - axis));
  }
  EXPECT_LT(worst, 2e-6);
}

}  // namespace
}  // namespace morph
