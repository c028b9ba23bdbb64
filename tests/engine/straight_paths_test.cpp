// Collapse into straight lines is reported with its cause
// (morph/straight_paths.h), and an exact half turn follows a rigid path with
// the default method (issue 13, item 7).
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "morph/evaluate.h"
#include "morph/morph.h"
#include "morph/shapes.h"
#include "morph/straight_paths.h"
#include "support/common.h"

namespace morph {
namespace {

using test::pairOf;

constexpr double kPi = 3.14159265358979323846;

Mesh capsule() { return capsuleMesh(12, 8, 3, 0.5, 3.0); }

Mesh transformed(const Mesh& mesh, double scale, const glm::dvec3& offset) {
  Mesh out = mesh;
  for (glm::vec3& p : out.positions) p = glm::vec3(glm::dvec3(p) * scale + offset);
  return out;
}

Mesh insideOut(Mesh mesh) {
  for (Triangle& t : mesh.triangles) std::swap(t[1], t[2]);
  return mesh;
}

StraightPaths pathsOf(const MeshPair& pair, MethodId id, Morph* morph_out = nullptr) {
  Morph morph;
  MethodSpec method;
  method.id = id;
  EXPECT_TRUE(Morph::create(pair, method, PlanOptions{}, &morph).ok());
  StraightPaths r = straightPaths(pair, morph);
  if (morph_out) *morph_out = std::move(morph);
  return r;
}

// A pair turned by `angle` about the x axis through the middle of the
// capsule (whose length is 3·scale).
MeshPair turnedPair(const Mesh& mesh, double angle, double scale = 1.0) {
  return pairOf(mesh, rotated(mesh, glm::dvec3(1, 0, 0), angle, glm::dvec3(0, 0, 1.5 * scale)));
}

TEST(StraightPaths, AnOrdinaryTurnReportsNothing) {
  const MeshPair pair = turnedPair(capsule(), 1.0);
  for (MethodId id : {MethodId::Keyed, MethodId::Uniform, MethodId::Midpoint}) {
    const StraightPaths r = pathsOf(pair, id);
    EXPECT_EQ(r.cause, StraightCause::None) << r.message;
    EXPECT_TRUE(r.message.empty());
    EXPECT_EQ(r.moving, pair.vertexCount());
    EXPECT_NEAR(r.turn_degrees, 180.0 / kPi, 1e-6);
  }
}

TEST(StraightPaths, LinearAndArapNeverReport) {
  const MeshPair pair = turnedPair(capsule(), kPi);
  EXPECT_EQ(pathsOf(pair, MethodId::Linear).cause, StraightCause::None);
  EXPECT_EQ(pathsOf(pair, MethodId::Arap).cause, StraightCause::None);
}

// The paper's arcs at an exact half turn: normals antiparallel, no circles.
TEST(StraightPaths, AHalfTurnIsNamedForThePapersArcs) {
  const MeshPair pair = turnedPair(capsule(), kPi);
  const StraightPaths r = pathsOf(pair, MethodId::Uniform);
  EXPECT_GT(double(r.straight + r.fallback), kStraightPathsShare * double(r.moving));
  EXPECT_EQ(r.cause, StraightCause::HalfTurn);
  EXPECT_NEAR(r.turn_degrees, 180.0, 1e-6);
  EXPECT_NE(r.message.find("the pair turns by 180 degrees"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("try --method keyed"), std::string::npos) << r.message;
}

// The default method follows a rigid path through an exact half turn: every
// edge keeps its length in every frame, and no vertex goes straight.
TEST(StraightPaths, AHalfTurnIsRigidWithTheDefaultMethod) {
  const MeshPair pair = turnedPair(capsule(), kPi);
  Morph morph;
  const StraightPaths r = pathsOf(pair, MethodSpec{}.id, &morph);
  EXPECT_EQ(morph.method().id, MethodId::Keyed);
  EXPECT_EQ(r.straight, 0u);
  EXPECT_EQ(r.cause, StraightCause::None) << r.message;
  std::vector<glm::vec3> x(pair.vertexCount());
  double worst = 0.0;
  for (int k = 1; k < 16; ++k) {
    morph.frame(float(k) / 16.0f, x.data());
    for (const Triangle& t : pair.triangles)
      for (int e = 0; e < 3; ++e) {
        const uint32_t a = t[e], b = t[(e + 1) % 3];
        const double rest = glm::length(glm::dvec3(pair.from[a]) - glm::dvec3(pair.from[b]));
        const double now = glm::length(glm::dvec3(x[a]) - glm::dvec3(x[b]));
        worst = std::max(worst, std::fabs(now / rest - 1.0));
      }
  }
  // Arcs through float keys: edges of ~0.3 on a mesh 4 long keep their
  // length to float rounding of the positions (a few 2^-24 of 4 / 0.3).
  EXPECT_LT(worst, 1e-4);
}

TEST(StraightPaths, AnInsideOutMeshIsNamed) {
  const MeshPair pair = turnedPair(insideOut(capsule()), kPi);
  const StraightPaths r = pathsOf(pair, MethodId::Uniform);
  EXPECT_EQ(r.cause, StraightCause::InsideOut) << r.message;
  EXPECT_NE(r.message.find("inside out"), std::string::npos);
}

TEST(StraightPaths, SizesOutsideFloatArcsAreNamed) {
  for (double scale : {1e20, 1e-20}) {
    const Mesh mesh = transformed(capsule(), scale, glm::dvec3(0.0));
    const MeshPair pair = turnedPair(mesh, 1.0, scale);
    for (MethodId id : {MethodId::Keyed, MethodId::Uniform}) {
      const StraightPaths r = pathsOf(pair, id);
      EXPECT_EQ(r.straight, r.moving) << scale << ": " << r.message;
      EXPECT_EQ(r.cause, StraightCause::Scale) << r.message;
      EXPECT_NE(r.message.find("scale them"), std::string::npos);
    }
  }
}

TEST(StraightPaths, MeshesFarFromTheOriginAreNamed) {
  const Mesh near = capsule();
  const Mesh far = transformed(near, 1.0, glm::dvec3(1e7, 0, 0));
  const Mesh far_turned = transformed(rotated(near, glm::dvec3(1, 0, 0), 1.0, glm::dvec3(0, 0, 1.5)), 1.0,
                                      glm::dvec3(1e7, 0, 0));
  const StraightPaths r = pathsOf(pairOf(far, far_turned), MethodId::Uniform);
  EXPECT_EQ(r.cause, StraightCause::FarFromOrigin) << r.message;
  EXPECT_NE(r.message.find("move them near the origin"), std::string::npos);
}

TEST(StraightPaths, StationaryVerticesAreNoCollapse) {
  // Only the far end moves (a bend above z = 2.5): the rest stays put.
  const Mesh mesh = capsule();
  const MeshPair pair = pairOf(mesh, bent(mesh, 0.5, 2.5, 3.0));
  const StraightPaths r = pathsOf(pair, MethodId::Keyed);
  EXPECT_LT(r.moving, pair.vertexCount());
  EXPECT_GT(r.moving, 0u);
  EXPECT_EQ(r.cause, StraightCause::None) << r.message;
}

}  // namespace
}  // namespace morph
