// Reading a rig's files (morph/rig_io.h): target names from file stems, and
// the weights CSV with its one-line, line-numbered errors.
#include <gtest/gtest.h>

#include <filesystem>

#include "morph/io.h"
#include "morph/rig_io.h"
#include "morph/shapes.h"

namespace morph {
namespace {

const std::vector<std::string> kNames = {"jawOpen", "eyeBlink_L", "eyeBlink_R"};

Status parse(const std::string& text, RigWeights* w) { return parseRigWeights("w.csv", text, kNames, w); }

TEST(RigIo, WeightsByHeaderNameUnnamedTargetsAreZero) {
  RigWeights w;
  ASSERT_TRUE(parse("eyeBlink_R, jawOpen\r\n0.5,1\n\n 0 , 0.25e0 \n", &w).ok());
  ASSERT_EQ(w.frames.size(), 2u);
  EXPECT_EQ(w.frames[0], (std::vector<float>{1.0f, 0.0f, 0.5f}));
  EXPECT_EQ(w.frames[1], (std::vector<float>{0.25f, 0.0f, 0.0f}));
  ASSERT_TRUE(parse("\xEF\xBB\xBFjawOpen\n0.5\n", &w).ok());  // a spreadsheet's byte order mark
  EXPECT_EQ(w.frames[0], (std::vector<float>{0.5f, 0.0f, 0.0f}));
}

TEST(RigIo, BadWeightsNameTheFileAndLine) {
  RigWeights w;
  EXPECT_EQ(parse("jawOpen,smile\n0,0\n", &w).message.rfind("w.csv:1: 'smile' is not a target (targets: jawOpen", 0), 0u);
  EXPECT_EQ(parse("jawOpen,jawOpen\n0,0\n", &w).message, "w.csv:1: target 'jawOpen' is named twice");
  EXPECT_EQ(parse("jawOpen,eyeBlink_L\n0,0\n\n0.5\n", &w).message, "w.csv:4: 1 fields, the header has 2");
  EXPECT_EQ(parse("jawOpen\n0.1\nabc\n", &w).message, "w.csv:3: column 1: 'abc' is not a number");
  EXPECT_EQ(parse("jawOpen\n1.5\n", &w).message, "w.csv:2: column 1: weight 1.5 is outside [0, 1]");
  EXPECT_EQ(parse("jawOpen\n-0.1\n", &w).message, "w.csv:2: column 1: weight -0.1 is outside [0, 1]");
  EXPECT_EQ(parse("jawOpen\nnan\n", &w).message.rfind("w.csv:2: column 1: 'nan' is not", 0), 0u);
  EXPECT_EQ(parse("jawOpen\n\n", &w).message, "w.csv:2: no frames after the header");
  EXPECT_EQ(parse("\n", &w).message, "w.csv: empty: expected a header row of target names");
  EXPECT_TRUE(w.frames.empty()) << "a failed parse leaves the output alone";
}

TEST(RigIo, TargetsAreNamedByFileStem) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("morph_rig_io_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::create_directories(dir / "more");
  const Mesh cube = cubeMesh(1);
  const std::string neutral = (dir / "neutral.obj").string(), a = (dir / "smile.obj").string(),
                    b = (dir / "more" / "smile.ply").string(), c = (dir / "more" / "blink.obj").string();
  for (const std::string& p : {neutral, a, c}) ASSERT_TRUE(writeObj(p, cube.positions, cube.triangles).ok());
  ASSERT_TRUE(writeObj((dir / "more" / "smile.obj").string(), cube.positions, cube.triangles).ok());
  Mesh n;
  std::vector<NamedMesh> targets;
  ASSERT_TRUE(readRigMeshes(neutral, {a, c}, &n, &targets).ok());
  ASSERT_EQ(targets.size(), 2u);
  EXPECT_EQ(targets[0].name, "smile");
  EXPECT_EQ(targets[1].name, "blink");
  EXPECT_EQ(targets[1].mesh.positions, cube.positions);
  const Status dup = readRigMeshes(neutral, {a, (dir / "more" / "smile.obj").string()}, &n, &targets);
  EXPECT_EQ(dup.message, (dir / "more" / "smile.obj").string() + ": target name 'smile' is also " + a + "'s");
  const Status missing = readRigMeshes(neutral, {b}, &n, &targets);
  EXPECT_EQ(missing.message.rfind(b + ": ", 0), 0u) << missing.message;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace morph
