// Tests for morph/gltf_rig.h: a rig written as glTF and read back as the same
// rig (its targets, its weights from the animation), and the in-between
// weights a viewer blends.
#include "morph/gltf_rig.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "morph/io.h"
#include "morph/rig_io.h"
#include "morph/shapes.h"
#include "support/temp_dir.h"

namespace morph {
namespace {

class GltfRigTest : public test::TempDirTest {
 protected:
  GltfRigTest() : TempDirTest("morph_gltf_rig_") {}
};

// A rod with two targets: its top twisted by 90°, its bottom bent by 60°.
Rig rodRig(Evaluation method, std::vector<NamedMesh>* targets) {
  const Mesh rod = rodMesh(6, 9, 0.5, 4.0);
  *targets = {{"twist", twisted(rod, kPi / 2, 4.0)}, {"bend", bent(rod, kPi / 3, 0.0, 4.0)}};
  PlanOptions options;
  options.planes = candidatePlanes(3);
  Rig rig;
  EXPECT_TRUE(buildRig(rod, *targets, options, method, &rig).ok());
  return rig;
}

TEST_F(GltfRigTest, ReadsBackAsTheSameRigAndWeights) {
  std::vector<NamedMesh> targets;
  const Rig rig = rodRig(Evaluation::Uniform, &targets);
  RigWeights weights;
  weights.frames = {{0.0f, 0.0f}, {1.0f, 0.0f}, {0.3f, 0.85f}, {0.5f, 1.0f}};
  weights.times = {0.0, 0.5, 1.0, 2.0};
  GltfRigExportReport report;
  const std::string path = this->path("rig.glb");
  ASSERT_TRUE(exportRigGltf(rig, weights, {}, path, &report).ok());
  ASSERT_EQ(report.inbetweens.size(), 2u);
  EXPECT_GT(report.inbetweens[0], 1);  // a 90° twist needs in-betweens
  EXPECT_EQ(report.targets, size_t(report.inbetweens[0] + report.inbetweens[1]));
  EXPECT_TRUE(report.times_from_weights);
  EXPECT_EQ(report.duration, 2.0);

  Mesh neutral;
  std::vector<NamedMesh> back;
  ASSERT_TRUE(readGltfRig(path, &neutral, &back).ok());
  EXPECT_EQ(neutral.positions, rig.neutral);
  ASSERT_EQ(back.size(), 2u);
  size_t differ = 0;
  for (size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(back[k].name, targets[k].name);
    for (size_t i = 0; i < neutral.positions.size(); ++i)
      for (int c = 0; c < 3; ++c) differ += back[k].mesh.positions[i][c] != targets[k].mesh.positions[i][c];
  }
  EXPECT_EQ(differ, report.inexact);  // every other coordinate is the target's, bit for bit

  RigWeights animated;
  ASSERT_TRUE(readGltfRigWeights(path, &animated).ok());
  ASSERT_EQ(animated.frames.size(), weights.frames.size());
  for (size_t f = 0; f < weights.frames.size(); ++f)
    for (size_t k = 0; k < 2; ++k) EXPECT_NEAR(animated.frames[f][k], weights.frames[f][k], 1e-6) << f << " " << k;
  EXPECT_EQ(animated.times, weights.times);
}

// An extras.morph.rig whose in-betweens do not tile the targets is an error.
TEST_F(GltfRigTest, MalformedRigLayoutIsOneLine) {
  std::vector<NamedMesh> targets;
  const Rig rig = rodRig(Evaluation::Linear, &targets);
  RigWeights weights;
  weights.frames = {{0.5f, 0.5f}};
  const std::string path = this->path("rig.gltf");
  ASSERT_TRUE(exportRigGltf(rig, weights, {}, path, nullptr).ok());
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = text.find("\"first\": 1");  // the second target's first in-between
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 10, "\"first\": 5");
  ASSERT_TRUE(writeFileAtomic(path, text).ok());
  Mesh neutral;
  std::vector<NamedMesh> back;
  const Status s = readGltfRig(path, &neutral, &back);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message.find("extras.morph.rig"), std::string::npos) << s.message;
}

}  // namespace
}  // namespace morph
