// ARAP shape interpolation (arap/arap.h): expected shapes derived from the
// motions that made the targets, never from the solver's own output.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <random>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "arap/arap.h"
#include "arap/midpoint.h"
#include "morph/shapes.h"
#include "stages/volume.h"
#include "support/rigid_turn.h"

namespace morph {
namespace {

using test::pairOf;

ArapInterpolation interpolationOf(const MeshPair& pair) {
  ArapInterpolation arap;
  EXPECT_TRUE(ArapInterpolation::create(pair, &arap).ok());
  return arap;
}

using test::surfaceCentroid;
using test::Turn;

// p turned by `angle` about the axis through `origin` along unit `axis`.
glm::dvec3 turnAbout(const glm::dvec3& p, const glm::dvec3& axis, double angle, const glm::dvec3& origin) {
  const glm::dvec3 v = p - origin;
  return origin + std::cos(angle) * v + std::sin(angle) * glm::cross(axis, v) +
         (1.0 - std::cos(angle)) * glm::dot(axis, v) * axis;
}

// Largest distance between the ARAP shape at t and `want(i, t)` over
// t = 0.05, 0.10, …, 0.95, relative to the pair's bounding diagonal.
template <class Want>
double worstOver(const ArapInterpolation& arap, const MeshPair& pair, Want want) {
  std::vector<glm::dvec3> got(pair.vertexCount());
  double worst = 0.0;
  for (int k = 1; k < 20; ++k) {
    const double t = k / 20.0;
    arap.shape(t, got.data());
    for (size_t i = 0; i < got.size(); ++i) worst = std::max(worst, glm::length(got[i] - want(i, t)));
  }
  return worst / boundingDiagonal(pair);
}

class ArapRigid : public ::testing::TestWithParam<Turn> {};

// A rigid turn about an axis through the centroid is an ARAP motion with zero
// energy at every t: the interpolation is the turn by t·angle. The targets
// are float-rounded turns, so A_f is a rotation only to float precision; the
// tolerance is a few float ulps of the diagonal.
TEST_P(ArapRigid, EqualsTheTurnThroughTheCentroid) {
  const Turn turn = GetParam();
  const glm::dvec3 axis = glm::normalize(turn.axis);
  const double angle = turn.degrees * kPi / 180.0;
  for (const Mesh& mesh : {cubeMesh(3), capsuleMesh(12, 10, 4, 0.4, 2.0)}) {
    const glm::dvec3 c = surfaceCentroid(mesh);
    const MeshPair pair = pairOf(mesh, rotated(mesh, axis, angle, c));
    const ArapInterpolation arap = interpolationOf(pair);
    EXPECT_EQ(arap.stats().components, 1u);
    EXPECT_NEAR(arap.stats().max_angle, angle, 1e-5);
    EXPECT_LE(worstOver(arap, pair, [&](size_t i, double t) {
                return turnAbout(glm::dvec3(pair.from[i]), axis, t * angle, c);
              }),
              2e-6);
  }
}

INSTANTIATE_TEST_SUITE_P(Axes, ArapRigid,
                         ::testing::Values(Turn{{0, 0, 1}, 30}, Turn{{1, 2, 3}, 30}, Turn{{1, 2, 3}, 120},
                                           Turn{{-2, 1, 0.5}, 175}, Turn{{0, 1, 0}, 175}, Turn{{1, 1, 0}, 90}));

// A rigid turn of 180° (and just below) about any axis, through any point.
// At exactly 180° both senses are the same rotation and equally short: the
// header's rule picks one for the whole component (halfTurnSense computes it
// from the rule's words), so every triangle and the centroid turn the same
// way and the in-between shapes are the mesh turned by t·180° that way. The
// other sense, at t = 0.5, is a visibly different shape (the test can fail).
// 179.9° is outside the half-turn tolerance: the shorter way, always.
using test::RigidTurn;

class ArapHalfTurn : public ::testing::TestWithParam<RigidTurn> {};

TEST_P(ArapHalfTurn, FollowsTheTurnOneWay) {
  const RigidTurn turn = GetParam();
  const glm::dvec3 axis = glm::normalize(turn.axis);
  const double angle = turn.degrees * kPi / 180.0;
  const bool half = turn.degrees == 180.0;
  for (const Mesh& mesh : {cubeMesh(3), capsuleMesh(12, 10, 4, 0.4, 2.0)}) {
    const MeshPair pair = pairOf(mesh, rotated(mesh, axis, angle, turn.origin));
    const ArapInterpolation arap = interpolationOf(pair);
    ASSERT_EQ(arap.stats().components, 1u);
    EXPECT_EQ(arap.stats().half_turn_components, half ? 1u : 0u);
    EXPECT_EQ(arap.stats().half_turns, half ? pair.triangles.size() : 0u);
    const double sense = half ? test::halfTurnSense(mesh, axis) : 1.0;
    const Boundary boundary = findBoundary(pair.vertexCount(), pair.triangles);
    const double v0 = cappedVolume(pair.from, pair.triangles, boundary);
    const double diagonal = boundingDiagonal(pair);
    std::vector<glm::dvec3> got(pair.vertexCount());
    for (double t : {0.25, 0.5, 0.75}) {
      arap.shape(t, got.data());
      double worst = 0.0, other = 0.0;
      for (size_t i = 0; i < got.size(); ++i) {
        const glm::dvec3 p(pair.from[i]);
        worst = std::max(worst, glm::length(got[i] - turnAbout(p, axis, sense * t * angle, turn.origin)));
        other = std::max(other, glm::length(got[i] - turnAbout(p, axis, -sense * t * angle, turn.origin)));
      }
      EXPECT_LE(worst / diagonal, 2e-6) << "t = " << t << ", sense " << sense;
      EXPECT_GT(other / diagonal, 0.1) << "t = " << t;
      const std::vector<glm::vec3> rounded(got.begin(), got.end());  // as frames are written
      const double v = cappedVolume(rounded, pair.triangles, boundary);
      EXPECT_LE(std::abs(v - v0) / std::abs(v0), 1e-6) << "t = " << t;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Turns, ArapHalfTurn, ::testing::ValuesIn(test::halfTurnCases()));

// A flat sheet (a 4 × 4 grid in z = 0, counter-clockwise seen from +z)
// turned by exactly 180° about z through its centre, (x, y) → (−x, −y), exact
// in float: every vertex lies in the plane through the centroid perpendicular
// to the axis, so the header's rule (b) decides: the axis on the side the
// triangles face, +z for this winding, −z for the reversed one. The same
// sheet with both windings (every triangle twice) faces nowhere: rule (c),
// the axis whose largest coordinate is positive, +z.
TEST(Arap, FlatHalfTurnTurnsTowardsTheFacingSide) {
  Mesh sheet;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) sheet.positions.push_back({float(i) - 1.5f, float(j) - 1.5f, 0.0f});
  for (uint32_t j = 0; j < 3; ++j)
    for (uint32_t i = 0; i < 3; ++i) {
      const uint32_t a = 4 * j + i;
      sheet.triangles.push_back({a, a + 1, a + 5});
      sheet.triangles.push_back({a, a + 5, a + 4});
    }
  Mesh reversed = sheet, both = sheet;
  for (Triangle& t : reversed.triangles) std::swap(t[1], t[2]);
  both.triangles.insert(both.triangles.end(), reversed.triangles.begin(), reversed.triangles.end());
  const struct {
    const Mesh* mesh;
    double sense;  // of the turn about +z
  } cases[] = {{&sheet, 1.0}, {&reversed, -1.0}, {&both, 1.0}};
  for (const auto& c : cases) {
    const MeshPair pair = pairOf(*c.mesh, rotated(*c.mesh, {0, 0, 1}, kPi));
    const ArapInterpolation arap = interpolationOf(pair);
    EXPECT_EQ(arap.stats().half_turn_components, 1u);
    EXPECT_LE(worstOver(arap, pair, [&](size_t i, double t) {
                return turnAbout(glm::dvec3(pair.from[i]), {0, 0, 1}, c.sense * t * kPi, glm::dvec3(0.0));
              }),
              1e-12)
        << "sense " << c.sense << ", " << c.mesh->triangles.size() << " triangles";
  }
}

// A rod twisted by 180° (both meshes then turned by 1.1 rad about an oblique
// axis, so that nothing is aligned with the coordinates): its far cap turns
// by exactly π, its middle by about π/2 — the component's best fit is no half
// turn, and the cap's triangles, ambiguous on their own, must turn its way,
// the twist's. So at t = 0.25, 0.5, 0.75 every vertex of the cap's ring has
// turned about the rod's axis by the same angle (a cap that tore would spread
// over tens of degrees), in the twist's sense and within 45° of t·180° (ARAP
// is not the linear twist: it lags at the ends).
TEST(Arap, HalfTwistTurnsTheCapWithTheTwist) {
  const double length = 3.0, angle = 1.1;
  const glm::dvec3 g = glm::normalize(glm::dvec3(3.0, 0.0, 1.1));
  const Mesh rod = rodMesh(8, 13, 0.4, length);
  const MeshPair pair = pairOf(rotated(rod, g, angle), rotated(twisted(rod, kPi, length), g, angle));
  const ArapInterpolation arap = interpolationOf(pair);
  EXPECT_EQ(arap.stats().half_turn_components, 0u);
  EXPECT_GE(arap.stats().half_turns, 6u);  // the far cap's fan, at least
  std::vector<glm::dvec3> got(pair.vertexCount());
  for (double t : {0.25, 0.5, 0.75}) {
    arap.shape(t, got.data());
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < got.size(); ++i) {
      const glm::vec3& p = rod.positions[i];
      if (!(p.z > float(length) - 1e-4f) || glm::length(glm::dvec2(p.x, p.y)) < 1e-3) continue;  // the ring only
      const glm::dvec3 q = turnAbout(got[i], g, -angle, glm::dvec3(0.0));  // back in the rod's frame
      const double turned = std::remainder(std::atan2(q.y, q.x) - std::atan2(double(p.y), double(p.x)), 2.0 * kPi);
      lo = std::min(lo, turned);
      hi = std::max(hi, turned);
    }
    EXPECT_LE(hi - lo, kPi / 180.0) << "t = " << t;
    EXPECT_NEAR(0.5 * (lo + hi), t * kPi, kPi / 4.0) << "t = " << t;
  }
}

// A quarter turn about z of the cube [-1, 1]³ is exact in float (x, y, z) →
// (−y, x, z): then the interpolation is the turn to double precision.
TEST(Arap, ExactQuarterTurnToDoublePrecision) {
  const Mesh cube = cubeMesh(4);
  Mesh turned = cube;
  for (glm::vec3& p : turned.positions) p = glm::vec3(-p.y, p.x, p.z);
  const MeshPair pair = pairOf(cube, turned);
  const ArapInterpolation arap = interpolationOf(pair);
  EXPECT_LE(worstOver(arap, pair, [&](size_t i, double t) {
              return turnAbout(glm::dvec3(pair.from[i]), {0, 0, 1}, t * kPi / 2, glm::dvec3(0.0));
            }),
            1e-12);
}

// A turn about an axis off the centroid: the centroid follows the screw of
// the best-fit rigid motion, which is the turn itself, so the result is the
// exact turn about the true axis.
TEST(Arap, OffCentroidTurnIsFollowed) {
  const Mesh mesh = capsuleMesh(12, 10, 4, 0.4, 2.0);
  const glm::dvec3 axis = glm::normalize(glm::dvec3(1, 2, 3)), origin(2.0, -1.0, 0.5);
  const double angle = 100.0 * kPi / 180.0;
  const MeshPair pair = pairOf(mesh, rotated(mesh, axis, angle, origin));
  const ArapInterpolation arap = interpolationOf(pair);
  EXPECT_LE(worstOver(arap, pair, [&](size_t i, double t) {
              return turnAbout(glm::dvec3(pair.from[i]), axis, t * angle, origin);
            }),
            2e-6);
}

// A uniform scaling about the centroid: A_f = s·I, no rotation, so every
// A_f(t) = (1 − t + t·s)·I and the shape is the linear interpolation.
TEST(Arap, UniformScalingIsLinear) {
  const Mesh mesh = capsuleMesh(10, 8, 3, 0.5, 2.0);
  const glm::dvec3 c = surfaceCentroid(mesh);
  Mesh big = mesh;
  for (glm::vec3& p : big.positions) p = glm::vec3(c + 2.5 * (glm::dvec3(p) - c));
  const MeshPair pair = pairOf(mesh, big);
  const ArapInterpolation arap = interpolationOf(pair);
  EXPECT_LE(arap.stats().max_angle, 1e-6);
  EXPECT_LE(worstOver(arap, pair, [&](size_t i, double t) {
              return (1.0 - t) * glm::dvec3(pair.from[i]) + t * glm::dvec3(pair.to[i]);
            }),
            2e-6);
}

TEST(Arap, EndpointsAreBitExact) {
  const Mesh rod = capsuleMesh(10, 12, 3, 0.3, 3.0);
  const MeshPair pair = pairOf(rod, bent(rod, kPi / 2, 0.5, 3.0));
  const ArapInterpolation arap = interpolationOf(pair);
  std::vector<glm::vec3> got(pair.vertexCount());
  for (double t : {0.0, -0.5}) {
    arap.shape(t, got.data());
    EXPECT_EQ(0, std::memcmp(got.data(), pair.from.data(), got.size() * sizeof(glm::vec3)));
  }
  for (double t : {1.0, 1.5}) {
    arap.shape(t, got.data());
    EXPECT_EQ(0, std::memcmp(got.data(), pair.to.data(), got.size() * sizeof(glm::vec3)));
  }
}

double maxVolumeDeviation(const MeshPair& pair, const std::function<void(double, std::vector<glm::vec3>*)>& shape) {
  const Boundary boundary = findBoundary(pair.vertexCount(), pair.triangles);
  const double v0 = cappedVolume(pair.from, pair.triangles, boundary), v1 = cappedVolume(pair.to, pair.triangles, boundary);
  std::vector<glm::vec3> x(pair.vertexCount());
  double worst = 0.0;
  for (int k = 1; k < 20; ++k) {
    const double t = k / 20.0;
    shape(t, &x);
    worst = std::max(worst, std::abs(cappedVolume(x, pair.triangles, boundary) - ((1 - t) * v0 + t * v1)));
  }
  return worst / (0.5 * (std::abs(v0) + std::abs(v1)));
}

// A bend is where straight lines shrink the rod; ARAP keeps its volume better.
TEST(Arap, BentRodKeepsVolumeBetterThanLinear) {
  const Mesh rod = capsuleMesh(12, 24, 4, 0.3, 3.0);
  const MeshPair pair = pairOf(rod, bent(rod, kPi / 2, 0.5, 3.0));
  const ArapInterpolation arap = interpolationOf(pair);
  const double linear = maxVolumeDeviation(pair, [&](double t, std::vector<glm::vec3>* x) {
    for (size_t i = 0; i < x->size(); ++i)
      (*x)[i] = glm::vec3((1.0 - t) * glm::dvec3(pair.from[i]) + t * glm::dvec3(pair.to[i]));
  });
  const double got = maxVolumeDeviation(pair, [&](double t, std::vector<glm::vec3>* x) { arap.shape(t, x->data()); });
  EXPECT_GT(linear, 0.05);  // the case is a real test: linear loses several per cent
  EXPECT_LT(got, 0.5 * linear);
}

// The factorisation is reused: many shapes later, the result is the one a
// freshly built interpolation gives, bit for bit.
TEST(Arap, ReusedFactorisationEqualsAFreshSolve) {
  const Mesh rod = capsuleMesh(10, 12, 3, 0.3, 3.0);
  const MeshPair pair = pairOf(rod, twisted(bent(rod, kPi / 3, 0.5, 3.0), kPi / 2, 3.0));
  const ArapInterpolation reused = interpolationOf(pair);
  std::vector<glm::dvec3> a(pair.vertexCount()), b(pair.vertexCount());
  for (double t : {0.9, 0.1, 0.5, 0.77}) reused.shape(t, a.data());
  reused.shape(0.3, a.data());
  const ArapInterpolation fresh = interpolationOf(pair);
  fresh.shape(0.3, b.data());
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::dvec3)));
}

// The solve minimises the energy as defined (energy() evaluates the sum
// directly, not through the factorised system): along random directions the
// energy has no linear term at the solution and grows quadratically.
TEST(Arap, SolutionIsTheEnergyMinimum) {
  const Mesh rod = capsuleMesh(10, 12, 3, 0.3, 3.0);
  const MeshPair pair = pairOf(rod, twisted(bent(rod, kPi / 2, 0.5, 3.0), kPi / 3, 3.0));
  const ArapInterpolation arap = interpolationOf(pair);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double t : {0.25, 0.5, 0.8}) {
    std::vector<glm::dvec3> x(pair.vertexCount());
    arap.shape(t, x.data());
    const double e0 = arap.energy(t, x.data());
    for (int trial = 0; trial < 3; ++trial) {
      std::vector<glm::dvec3> plus = x, minus = x;
      for (size_t i = 0; i < x.size(); ++i) {
        const glm::dvec3 d = 1e-3 * glm::dvec3(u(rng), u(rng), u(rng));
        plus[i] += d;
        minus[i] -= d;
      }
      const double ep = arap.energy(t, plus.data()), em = arap.energy(t, minus.data());
      const double quadratic = ep + em - 2.0 * e0, linear = ep - em;
      EXPECT_GT(quadratic, 0.0);
      EXPECT_LE(std::abs(linear), 1e-6 * quadratic) << "t = " << t;
    }
  }
  // At t = 1 the target itself has zero energy.
  std::vector<glm::dvec3> target(pair.to.begin(), pair.to.end());
  EXPECT_LE(arap.energy(1.0, target.data()), 1e-10);
}

Mesh appended(Mesh a, const Mesh& b) {
  const uint32_t base = uint32_t(a.positions.size());
  a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
  for (Triangle t : b.triangles) a.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  return a;
}

// Two components with different motions, an isolated vertex, a triangle with
// a repeated index joining the components and a zero-area triangle of three
// otherwise unused vertices: every part does what the header says.
TEST(Arap, ComponentsIsolatedAndDegenerate) {
  const Mesh cube = cubeMesh(2);
  Mesh far = cube;
  for (glm::vec3& p : far.positions) p += glm::vec3(10.0f, 0.0f, 0.0f);
  Mesh from = appended(cube, far);
  Mesh to = appended(rotated(cube, {0, 0, 1}, kPi / 2), far);
  const size_t half = cube.positions.size();
  for (size_t i = half; i < to.positions.size(); ++i)  // the far cube doubles about its centre
    to.positions[i] = glm::vec3(10.0f, 0.0f, 0.0f) + 2.0f * (to.positions[i] - glm::vec3(10.0f, 0.0f, 0.0f));
  from.triangles.push_back({0, 0, uint32_t(half)});  // repeated index, across the components
  const uint32_t extra = uint32_t(from.positions.size());
  for (int k = 0; k < 3; ++k) {  // three collinear points: zero area
    from.positions.push_back(glm::vec3(0.0f, 5.0f + float(k), 0.0f));
    to.positions.push_back(glm::vec3(1.0f, 5.0f + 2.0f * float(k), 3.0f));
  }
  from.triangles.push_back({extra, extra + 1, extra + 2});
  from.positions.push_back(glm::vec3(-4, -4, -4));  // isolated
  to.positions.push_back(glm::vec3(4, 2, 0));
  to.triangles = from.triangles;
  const MeshPair pair = pairOf(from, to);
  const ArapInterpolation arap = interpolationOf(pair);
  EXPECT_EQ(arap.stats().components, 2u);
  EXPECT_EQ(arap.stats().skipped_triangles, 2u);
  EXPECT_EQ(arap.stats().linear_vertices, 4u);
  EXPECT_LE(worstOver(arap, pair, [&](size_t i, double t) {
              const glm::dvec3 p(pair.from[i]);
              if (i < half) return turnAbout(p, {0, 0, 1}, t * kPi / 2, glm::dvec3(0.0));
              if (i < 2 * half) return glm::dvec3(10, 0, 0) + (1.0 + t) * (p - glm::dvec3(10, 0, 0));
              return (1.0 - t) * p + t * glm::dvec3(pair.to[i]);
            }),
            1e-6);
}

// An open mesh (a box without its top) turned about its centroid; the top's
// inner vertices are isolated now and move linearly.
TEST(Arap, OpenMeshFollowsARigidTurn) {
  Mesh box = cubeMesh(3);
  std::vector<Triangle> kept;
  for (const Triangle& t : box.triangles) {
    const bool top = box.positions[t[0]].z > 0.99f && box.positions[t[1]].z > 0.99f && box.positions[t[2]].z > 0.99f;
    if (!top) kept.push_back(t);
  }
  ASSERT_LT(kept.size(), box.triangles.size());
  box.triangles = kept;
  const glm::dvec3 axis = glm::normalize(glm::dvec3(1, -1, 2));
  const glm::dvec3 c = surfaceCentroid(box);
  const MeshPair pair = pairOf(box, rotated(box, axis, 2.0, c));
  const ArapInterpolation arap = interpolationOf(pair);
  std::vector<uint8_t> used(pair.vertexCount(), 0);
  for (const Triangle& t : box.triangles) used[t[0]] = used[t[1]] = used[t[2]] = 1;
  EXPECT_EQ(arap.stats().linear_vertices, 4u);  // the 2 × 2 inner vertices of the top
  EXPECT_LE(worstOver(arap, pair, [&](size_t i, double t) {
              const glm::dvec3 p(pair.from[i]);
              return used[i] ? turnAbout(p, axis, 2.0 * t, c) : (1.0 - t) * p + t * glm::dvec3(pair.to[i]);
            }),
            2e-6);
}

// Moving, turning and scaling both meshes together moves, turns and scales
// the in-between shapes the same way.
TEST(Arap, EquivariantUnderSimilarity) {
  const Mesh rod = capsuleMesh(10, 12, 3, 0.3, 3.0);
  const Mesh bend = twisted(bent(rod, kPi / 2, 0.5, 3.0), kPi / 4, 3.0);
  const glm::dvec3 axis = glm::normalize(glm::dvec3(0.3, 1, -0.4)), shift(7.0, -3.0, 11.0);
  const double scale = 3.7, angle = 1.1;
  auto similar = [&](const glm::dvec3& p) { return shift + scale * turnAbout(p, axis, angle, glm::dvec3(0.0)); };
  auto moved = [&](const Mesh& m) {
    Mesh out = m;
    for (glm::vec3& p : out.positions) p = glm::vec3(similar(glm::dvec3(p)));
    return out;
  };
  const MeshPair pair = pairOf(rod, bend), pair2 = pairOf(moved(rod), moved(bend));
  const ArapInterpolation a = interpolationOf(pair), b = interpolationOf(pair2);
  std::vector<glm::dvec3> x(pair.vertexCount());
  for (double t : {0.3, 0.5}) {
    a.shape(t, x.data());
    std::vector<glm::dvec3> y(pair.vertexCount());
    b.shape(t, y.data());
    double worst = 0.0;
    for (size_t i = 0; i < x.size(); ++i) worst = std::max(worst, glm::length(y[i] - similar(x[i])));
    EXPECT_LE(worst / boundingDiagonal(pair2), 2e-6) << "t = " << t;
  }
}

// A mirrored target (x → −x): with the normal column taken from each target
// triangle's own edges, A_f = mirror · (reflection of the normal), det > 0 —
// the identity for the faces x = ±1 (normal ±x), a half turn about the
// remaining in-plane axis for the other four faces. Those half turns are
// counted, and the in-between shapes stay finite. Collapsing one target
// triangle makes its map singular.
TEST(Arap, MirroredAndCollapsedTargets) {
  const Mesh cube = cubeMesh(2);
  Mesh mirrored = cube;
  for (glm::vec3& p : mirrored.positions) p.x = -p.x;
  const MeshPair pair = pairOf(cube, mirrored);
  const ArapInterpolation arap = interpolationOf(pair);
  EXPECT_EQ(arap.stats().singular_triangles, 0u);
  EXPECT_EQ(arap.stats().half_turns, pair.triangles.size() * 2 / 3);
  EXPECT_NEAR(arap.stats().max_angle, kPi, 1e-6);
  std::vector<glm::dvec3> x(pair.vertexCount());
  for (double t : {0.25, 0.5, 0.75}) {
    arap.shape(t, x.data());
    for (const glm::dvec3& p : x) ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
  }
  Mesh collapsed = cube;
  const Triangle t0 = cube.triangles[0];
  collapsed.positions[t0[2]] = 0.5f * (collapsed.positions[t0[0]] + collapsed.positions[t0[1]]);
  const ArapInterpolation c = interpolationOf(pairOf(cube, collapsed));
  EXPECT_GE(c.stats().singular_triangles, 1u);
}

// A sliver whose smallest angle has a sine of 1.04e-8, just above the
// degenerate threshold (tests/bad_input/obj_arap_sliver.obj): with vertex 0
// pinned its stiffness is [[x² + y², −x], [−x, 1]] / 2y, x = 1.01,
// y = 1.05e-8, entries near 5e7 where doubles are 7.5e-9 apart, and a last
// pivot of about y/2 = 5e-9 that rounding loses (to exactly 0). create()
// fails with one line naming the vertex and the thinnest triangle; the
// midpoint plan, which starts from ARAP, too. With y = 1e-6 the same
// triangle factorises (the control).
TEST(Arap, SliverFailsWithOneLine) {
  Mesh sliver;
  sliver.positions = {{0, 0, 0}, {1, 0, 0}, {1.01f, 1.05e-8f, 0}};
  sliver.triangles = {{0, 1, 2}};
  const MeshPair pair = pairOf(sliver, sliver);
  ArapInterpolation arap;
  const Status s = ArapInterpolation::create(pair, &arap);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message.find('\n'), std::string::npos);
  EXPECT_EQ(s.message.rfind("arap: the system matrix is not positive definite in floating point (the pivot of vertex ", 0), 0u)
      << s.message;
  EXPECT_TRUE(s.message.find("vertex 1 ") != std::string::npos || s.message.find("vertex 2 ") != std::string::npos)
      << s.message;  // a free vertex: 0 is pinned
  EXPECT_NE(s.message.find("the thinnest triangle, 0, has an angle of sine 1.04e-08)"), std::string::npos) << s.message;
  Plan plan;
  EXPECT_EQ(buildMidpointPlan(pair, &plan).message, s.message);

  Mesh fine = sliver;
  fine.positions[2].y = 1e-6f;
  EXPECT_TRUE(ArapInterpolation::create(pairOf(fine, fine), &arap).ok());
}

// Nothing but degenerate triangles: no system at all, every vertex linear.
TEST(Arap, OnlyDegenerateTrianglesMoveLinearly) {
  Mesh from, to;
  from.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  to.positions = {{0, 1, 0}, {1, 3, 0}, {2, 5, 1}};
  from.triangles = to.triangles = {{0, 1, 2}};
  const MeshPair pair = pairOf(from, to);
  const ArapInterpolation arap = interpolationOf(pair);
  EXPECT_EQ(arap.stats().components, 0u);
  EXPECT_EQ(arap.stats().linear_vertices, 3u);
  EXPECT_LE(worstOver(arap, pair, [&](size_t i, double t) {
              return (1.0 - t) * glm::dvec3(pair.from[i]) + t * glm::dvec3(pair.to[i]);
            }),
            1e-15);
}

}  // namespace
}  // namespace morph
