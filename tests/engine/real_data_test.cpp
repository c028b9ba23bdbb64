// Real meshes made by other people, from ../shared/data (skipped when absent).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "arap/arap.h"
#include "morph/evaluate.h"
#include "morph/io.h"
#include "arap/midpoint.h"
#include "morph/morph.h"
#include "morph/plan.h"
#include "morph/rig_io.h"
#include "stages/volume.h"
#include "support/common.h"

namespace morph {
namespace {

using test::sharedDataDir;

// Loads FROM and TO under the shared data folder, or skips the test.
#define LOAD_PAIR_OR_SKIP(from_rel, to_rel, pair)                                                 \
  do {                                                                                            \
    const std::string from_path = sharedDataDir() + "/" + (from_rel);                                \
    const std::string to_path = sharedDataDir() + "/" + (to_rel);                                    \
    if (!std::filesystem::exists(from_path) || !std::filesystem::exists(to_path))                 \
      GTEST_SKIP() << "shared data not found (" << from_path << "); set MORPH_SHARED_DATA";       \
    Mesh a, b;                                                                                    \
    Status sa = readMesh(from_path, &a);                                                          \
    ASSERT_TRUE(sa.ok()) << sa.message;                                                           \
    Status sb = readMesh(to_path, &b);                                                            \
    ASSERT_TRUE(sb.ok()) << sb.message;                                                           \
    Status sp = validatePair(a, b, &(pair));                                                      \
    ASSERT_TRUE(sp.ok()) << sp.message;                                                           \
  } while (0)

void expectExactEndpointsAndFiniteFrames(const MeshPair& pair, const Plan& plan) {
  for (Evaluation m : {Evaluation::Projection, Evaluation::Uniform, Evaluation::Linear}) {
    const std::vector<glm::vec3> a = evaluate(plan, 0.0f, m), b = evaluate(plan, 1.0f, m);
    ASSERT_EQ(a, pair.from) << toString(m);
    ASSERT_EQ(b, pair.to) << toString(m);
    for (float t : {0.1f, 0.5f, 0.9f}) {
      for (const glm::vec3& p : evaluate(plan, t, m))
        ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) << toString(m);
    }
  }
}

// Max over t of |V(t) − lerp(V0, V1, t)| / mean |V|.
double volumeDeviation(const MeshPair& pair, const Plan& plan, Evaluation m) {
  const Boundary boundary = findBoundary(pair.vertexCount(), pair.triangles);
  const double v0 = plan.report.volume_initial, v1 = plan.report.volume_target;
  double worst = 0.0;
  for (int k = 1; k < 20; ++k) {
    const float t = float(k) / 20.0f;
    const double v = cappedVolume(evaluate(plan, t, m), pair.triangles, boundary);
    worst = std::max(worst, std::abs(v - ((1 - t) * v0 + t * v1)));
  }
  return worst / (0.5 * (std::abs(v0) + std::abs(v1)));
}

TEST(RealData, FaceRigJawOpen) {
  MeshPair pair;
  LOAD_PAIR_OR_SKIP("ict-facekit/generic_neutral_mesh.obj", "ict-facekit/jawOpen.obj", pair);
  EXPECT_EQ(pair.vertexCount(), 26719u);
  EXPECT_EQ(pair.triangles.size(), 52220u);
  Plan plan;
  ASSERT_TRUE(buildPlan(pair, PlanOptions{}, &plan).ok());
  expectExactEndpointsAndFiniteFrames(pair, plan);
  // An open head of many parts: the capped volume is defined and positive.
  EXPECT_FALSE(findBoundary(pair.vertexCount(), pair.triangles).closed());
  EXPECT_GT(plan.report.volume_initial, 0.0);
}

TEST(RealData, BendingRodKeepsVolumeBetterThanLinear) {
  MeshPair pair;
  LOAD_PAIR_OR_SKIP("khronos-riggedsimple/baked/rest.obj",
                    "khronos-riggedsimple/baked/frame_004_t1.042.obj", pair);
  ASSERT_TRUE(findBoundary(pair.vertexCount(), pair.triangles).closed());
  for (int planes : {3, 12}) {
    PlanOptions options;
    options.planes = candidatePlanes(planes);
    Plan plan;
    ASSERT_TRUE(buildPlan(pair, options, &plan).ok());
    expectExactEndpointsAndFiniteFrames(pair, plan);
    const double linear = volumeDeviation(pair, plan, Evaluation::Linear);
    // Measured: linear 1.49 %; uniform 0.67 % (3 planes), 0.09 % (12).
    EXPECT_LT(volumeDeviation(pair, plan, Evaluation::Uniform), 0.5 * linear) << planes << " planes";
    EXPECT_LT(volumeDeviation(pair, plan, Evaluation::Projection), 0.5 * linear) << planes << " planes";
  }
}

TEST(RealData, FaceRigOfAllShapes) {
  // The ICT face kit as a rig: the neutral mesh and every expression shape
  // beside it (57 files: the 55 ARKit-style shapes and more).
  const std::string dir = sharedDataDir() + "/ict-facekit";
  const std::string neutral_path = dir + "/generic_neutral_mesh.obj";
  if (!std::filesystem::exists(neutral_path)) GTEST_SKIP() << "shared data not found (" << neutral_path << ")";
  std::vector<std::string> paths;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".obj" && entry.path().filename() != "generic_neutral_mesh.obj")
      paths.push_back(entry.path().string());
  std::sort(paths.begin(), paths.end());
  ASSERT_GE(paths.size(), 55u);
  Mesh neutral;
  std::vector<NamedMesh> targets;
  Status s = readRigMeshes(neutral_path, paths, &neutral, &targets);
  ASSERT_TRUE(s.ok()) << s.message;
  Rig rig;
  s = buildRig(neutral, targets, PlanOptions{}, Evaluation::Uniform, &rig);
  ASSERT_TRUE(s.ok()) << s.message;
  const size_t k_count = rig.targets.size();
  // Sparse: every shape moves some vertices, none all of them, and the rig
  // holds far fewer entries than K full plans.
  for (const RigTarget& t : rig.targets) {
    EXPECT_GT(t.vertices.size(), 0u) << t.name;
    EXPECT_LT(t.vertices.size(), rig.vertexCount()) << t.name;
  }
  EXPECT_LT(rig.entryCount(), k_count * rig.vertexCount() / 2);
  std::vector<float> w(k_count, 0.0f);
  ASSERT_EQ(evaluateRig(rig, w), neutral.positions);
  for (size_t k = 0; k < k_count; ++k) {
    w.assign(k_count, 0.0f);
    w[k] = 1.0f;
    ASSERT_EQ(evaluateRig(rig, w), targets[k].mesh.positions) << targets[k].name;
  }
  // Every shape at once, at mixed weights: finite.
  for (size_t k = 0; k < k_count; ++k) w[k] = float(k % 7) / 6.0f;
  for (const glm::vec3& p : evaluateRig(rig, w))
    ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
}

TEST(RealData, GltfRigOfTheRobotsFace) {
  // RobotExpressive.glb's face: three morph targets (Angry, Surprised, Sad) as
  // a rig; each at weight 1 alone is what readGltfPair reads for it.
  const std::string path = sharedDataDir() + "/robot-expressive/RobotExpressive.glb";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data not found (" << path << ")";
  Mesh neutral;
  std::vector<NamedMesh> targets;
  Status s = readGltfRig(path, &neutral, &targets);
  ASSERT_TRUE(s.ok()) << s.message;
  ASSERT_EQ(targets.size(), 3u);
  EXPECT_EQ(targets[0].name, "Angry");
  Rig rig;
  s = buildRig(neutral, targets, PlanOptions{}, Evaluation::Uniform, &rig);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(evaluateRig(rig, {0.0f, 0.0f, 0.0f}), neutral.positions);
  for (size_t k = 0; k < 3; ++k) {
    Mesh from, to;
    ASSERT_TRUE(readGltfPair(path, targets[k].name, &from, &to).ok());
    std::vector<float> w(3, 0.0f);
    w[k] = 1.0f;
    EXPECT_EQ(evaluateRig(rig, w), to.positions) << targets[k].name;
    EXPECT_EQ(from.positions, neutral.positions);
  }
}

// The ARAP reference and the arcs through its midpoint on the same real rod
// bend: both keep the volume better than straight lines.
TEST(RealData, BendingRodArapAndMidpoint) {
  MeshPair pair;
  LOAD_PAIR_OR_SKIP("khronos-riggedsimple/baked/rest.obj",
                    "khronos-riggedsimple/baked/frame_004_t1.042.obj", pair);
  ArapInterpolation arap;
  ASSERT_TRUE(ArapInterpolation::create(pair, &arap).ok());
  Plan plan;
  ASSERT_TRUE(buildMidpointPlan(pair, arap, &plan).ok());
  expectExactEndpointsAndFiniteFrames(pair, plan);
  const double linear = volumeDeviation(pair, plan, Evaluation::Linear);
  EXPECT_LT(volumeDeviation(pair, plan, Evaluation::Uniform), 0.5 * linear);
  const Boundary boundary = findBoundary(pair.vertexCount(), pair.triangles);
  std::vector<glm::vec3> x(pair.vertexCount());
  double worst = 0.0;
  for (int k = 1; k < 20; ++k) {
    const double t = k / 20.0;
    arap.shape(t, x.data());
    const double ref = (1 - t) * plan.report.volume_initial + t * plan.report.volume_target;
    worst = std::max(worst, std::abs(cappedVolume(x, pair.triangles, boundary) - ref));
  }
  EXPECT_LT(worst / (0.5 * (std::abs(plan.report.volume_initial) + std::abs(plan.report.volume_target))), 0.5 * linear);
}

// The open face of many parts: ARAP and the midpoint plan are defined, finite
// and exact at the ends.
TEST(RealData, FaceRigArapAndMidpoint) {
  MeshPair pair;
  LOAD_PAIR_OR_SKIP("ict-facekit/generic_neutral_mesh.obj", "ict-facekit/jawOpen.obj", pair);
  ArapInterpolation arap;
  ASSERT_TRUE(ArapInterpolation::create(pair, &arap).ok());
  EXPECT_GT(arap.stats().components, 1u);
  Plan plan;
  ASSERT_TRUE(buildMidpointPlan(pair, arap, &plan).ok());
  expectExactEndpointsAndFiniteFrames(pair, plan);
  std::vector<glm::vec3> x(pair.vertexCount());
  arap.shape(0.5, x.data());
  for (const glm::vec3& p : x) ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
}

}  // namespace
}  // namespace morph
