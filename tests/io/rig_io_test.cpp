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
  EXPECT_EQ(parse("jawOpen,jawOpen\n0,0\n", &w).message,
            "w.csv:1: target 'jawOpen' is driven by column 1 'jawOpen' and column 2 'jawOpen'");
  EXPECT_EQ(parse("jawOpen,eyeBlink_L\n0,0\n\n0.5\n", &w).message, "w.csv:4: 1 fields, the header has 2");
  EXPECT_EQ(parse("jawOpen\n0.1\nabc\n", &w).message, "w.csv:3: column 1: 'abc' is not a number");
  EXPECT_EQ(parse("jawOpen\n1.5\n", &w).message, "w.csv:2: column 1: weight 1.5 is outside [0, 1]");
  EXPECT_EQ(parse("jawOpen\n-0.1\n", &w).message, "w.csv:2: column 1: weight -0.1 is outside [0, 1]");
  EXPECT_EQ(parse("jawOpen\nnan\n", &w).message.rfind("w.csv:2: column 1: 'nan' is not", 0), 0u);
  EXPECT_EQ(parse("jawOpen\n\n", &w).message, "w.csv:2: no frames after the header");
  EXPECT_EQ(parse("\n", &w).message, "w.csv: empty: expected a header row of target names");
  EXPECT_TRUE(w.frames.empty()) << "a failed parse leaves the output alone";
}

TEST(RigIo, WeightsAsRfc4180QuotesThem) {
  RigWeights w;
  // Quoted names and numbers, CRLF, a quoted field holding a comma and a doubled quote (a target's name).
  const std::vector<std::string> names = {"jawOpen", "a,b", "say \"x\""};
  ASSERT_TRUE(parseRigWeights("w.csv", "\"jawOpen\", \"a,b\" ,\"say \"\"x\"\"\"\r\n\"0.5\",1,0.25\r\n", names, &w).ok());
  ASSERT_EQ(w.frames.size(), 1u);
  EXPECT_EQ(w.frames[0], (std::vector<float>{0.5f, 1.0f, 0.25f}));
  EXPECT_TRUE(w.times.empty());
  // A quoted name spanning two lines: the next record's line number counts both.
  EXPECT_EQ(parse("\"jaw\nOpen\"\n0\n", &w).message.rfind("w.csv:1: 'jaw\\x0aOpen' is not a target", 0), 0u);
  EXPECT_EQ(parse("jawOpen\n\"0.5\n", &w).message, "w.csv:2: a quoted field is not closed");
  EXPECT_EQ(parse("jawOpen\n\"0.5\"x\n", &w).message, "w.csv:2: text after a closing quote");
  EXPECT_EQ(parse("jaw\"Open\n0\n", &w).message.rfind("w.csv:1: a quote inside an unquoted field", 0), 0u);
}

TEST(RigIo, LiveLinkFaceColumnsAndTimes) {
  RigWeights w;
  // Live Link Face: Timecode HH:MM:SS:FF.sub at 60 fps, BlendShapeCount and head angles are no targets.
  const std::string csv =
      "Timecode,BlendShapeCount,jawOpen,HeadYaw\r\n"
      "14:05:22:10.500,61,0.1,-0.3\r\n"
      "14:05:22:11.500,61,0.2,-0.2\r\n"
      "14:05:23:00.000,61,0.3,0.1\r\n";
  ASSERT_TRUE(parse(csv, &w).ok());
  ASSERT_EQ(w.frames.size(), 3u);
  EXPECT_EQ(w.frames[2], (std::vector<float>{0.3f, 0.0f, 0.0f}));
  EXPECT_EQ(w.time_column, "Timecode");
  EXPECT_EQ(w.ignored_columns, (std::vector<std::string>{"BlendShapeCount", "HeadYaw"}));
  ASSERT_EQ(w.times.size(), 3u);
  EXPECT_EQ(w.times[0], 0.0);
  EXPECT_NEAR(w.times[1], 1.0 / 60.0, 1e-9);
  EXPECT_NEAR(w.times[2], 49.5 / 60.0, 1e-9);  // frame 60 of second 22 less 10.5 frames
  // At 30 fps the frames are twice as long.
  RigWeightsOptions fps30;
  fps30.timecode_fps = 30;
  ASSERT_TRUE(parseRigWeights("w.csv", csv, kNames, &w, fps30).ok());
  EXPECT_NEAR(w.times[1], 1.0 / 30.0, 1e-9);
  RigWeightsOptions ntsc;
  ntsc.timecode_fps = 29.97;
  EXPECT_EQ(parseRigWeights("w.csv", "Timecode,jawOpen\n01:00:00:30,0\n", kNames, &w, ntsc).message,
            "w.csv:2: column 1: '01:00:00:30': frame 30 is not below the timecode's 29.97 frames per second");
  // Past midnight; a seconds column.
  ASSERT_TRUE(parse("timecode,jawOpen\n23:59:59:59,0\n00:00:00;01,1\n", &w).ok());
  EXPECT_NEAR(w.times[1], 2.0 / 60.0, 1e-9);
  ASSERT_TRUE(parse("jawOpen,Time\n0,1.5\n1,2.25\n", &w).ok());
  EXPECT_EQ(w.times, (std::vector<double>{0.0, 0.75}));
  EXPECT_EQ(w.time_column, "Time");
  // Bad times.
  EXPECT_EQ(parse("Timecode,jawOpen\n14:05:22:60,0\n", &w).message,
            "w.csv:2: column 1: '14:05:22:60': frame 60 is not below the timecode's 60 frames per second");
  EXPECT_EQ(parse("Timecode,jawOpen\n14:05:22,0\n", &w).message,
            "w.csv:2: column 1: '14:05:22' is not a timecode HH:MM:SS:FF[.ffff]");
  EXPECT_EQ(parse("Timecode,jawOpen\n14:75:22:01,0\n", &w).message,
            "w.csv:2: column 1: '14:75:22:01' is not a time of day");
  EXPECT_EQ(parse("time,jawOpen\n1,0\n0.5,0\n", &w).message, "w.csv:3: column 1: time 0.5 is before the previous row's");
  EXPECT_EQ(parse("time,jawOpen\nsoon,0\n", &w).message, "w.csv:2: column 1: 'soon' is not a number of seconds");
  EXPECT_EQ(parse("time,Timecode\n1,0\n", &w).message,
            "w.csv:1: column 2 'Timecode' is a second time column (column 1 is one)");
}

TEST(RigIo, NameMapDrivesTargets) {
  RigNameMap map;
  ASSERT_TRUE(parseRigNameMap("m.csv",
                              "# ARKit → this rig\n"
                              "JawOpen,jawOpen\r\n"
                              "\"eyeBlinkLeft\", eyeBlink_L\n"
                              "\n"
                              "browInnerUp,eyeBlink_R,eyeBlink_L\n"
                              "tongueOut\n"
                              "cheekPuff,\n",
                              &map)
                  .ok());
  ASSERT_EQ(map.entries.size(), 5u);
  EXPECT_EQ(map.entries[1].column, "eyeBlinkLeft");
  EXPECT_EQ(map.entries[1].line, 3u);
  EXPECT_EQ(map.entries[2].targets, (std::vector<std::string>{"eyeBlink_R", "eyeBlink_L"}));
  EXPECT_TRUE(map.entries[3].targets.empty());
  EXPECT_TRUE(map.entries[4].targets.empty());
  RigWeightsOptions options;
  options.map = &map;
  RigWeights w;
  // Case is ignored for a map's columns: Live Link Face writes EyeBlinkLeft.
  ASSERT_TRUE(parseRigWeights("w.csv", "jawopen,TongueOut\n0.5,1\n", kNames, &w, options).ok());
  EXPECT_EQ(w.frames[0], (std::vector<float>{0.5f, 0.0f, 0.0f}));
  EXPECT_EQ(w.ignored_columns, (std::vector<std::string>{"TongueOut"}));
  ASSERT_TRUE(parseRigWeights("w.csv", "browInnerUp\n0.5\n", kNames, &w, options).ok());
  EXPECT_EQ(w.frames[0], (std::vector<float>{0.0f, 0.5f, 0.5f}));
  EXPECT_EQ(parseRigWeights("w.csv", "EyeBlinkLeft,browInnerUp\n0,0\n", kNames, &w, options).message,
            "w.csv:1: target 'eyeBlink_L' is driven by column 1 'EyeBlinkLeft' and column 2 'browInnerUp'");
  EXPECT_EQ(parseRigWeights("w.csv", "smile\n0\n", kNames, &w, options).message,
            "w.csv:1: 'smile' is not a target or a column of m.csv (targets: jawOpen, eyeBlink_L, eyeBlink_R)");
  // A map naming a target the rig lacks fails on the map's line.
  RigNameMap typo;
  ASSERT_TRUE(parseRigNameMap("m.csv", "jawOpen,jawOpen\neyeBlinkLeft,eyeBlink_X\n", &typo).ok());
  options.map = &typo;
  EXPECT_EQ(parseRigWeights("w.csv", "jawOpen\n0\n", kNames, &w, options).message,
            "m.csv:2: 'eyeBlink_X' is not a target (targets: jawOpen, eyeBlink_L, eyeBlink_R)");
}

TEST(RigIo, BadNameMapLinesAreOneLineErrors) {
  RigNameMap map;
  EXPECT_EQ(parseRigNameMap("m.csv", "a,b\nA,c\n", &map).message, "m.csv:2: column 'A' is mapped on line 1 too");
  EXPECT_EQ(parseRigNameMap("m.csv", "a,b\n,c\n", &map).message, "m.csv:2: empty column name (expected COLUMN,TARGET)");
  EXPECT_EQ(parseRigNameMap("m.csv", "a,b,,c\n", &map).message, "m.csv:1: field 3: empty target name");
  EXPECT_EQ(parseRigNameMap("m.csv", "a,\"b\n", &map).message, "m.csv:1: a quoted field is not closed");
  EXPECT_EQ(parseRigNameMap("m.csv", "# only a comment\n\n", &map).message, "m.csv: empty: expected lines COLUMN,TARGET");
  EXPECT_EQ(parseRigNameMap("m.csv", "a\x1b[2J,b\nA\x1b[2J\n", &map).message,
            "m.csv:2: column 'A\\x1b[2J' is mapped on line 1 too");
  EXPECT_TRUE(map.entries.empty()) << "a failed parse leaves the output alone";
}

TEST(RigIo, UnknownNameListsTheTargetsCutToOneLine) {
  std::vector<std::string> many;
  for (int k = 0; k < 60; ++k) many.push_back("mouthStretch_" + std::to_string(k));
  RigWeights w;
  const std::string message = parseRigWeights("w.csv", "smile\n0\n", many, &w).message;
  EXPECT_EQ(message.rfind("w.csv:1: 'smile' is not a target (targets: mouthStretch_0, mouthStretch_1, ", 0), 0u);
  EXPECT_NE(message.find("…)"), std::string::npos) << message;
  EXPECT_EQ(message.find("mouthStretch_59"), std::string::npos) << message;
  EXPECT_LE(message.size(), 300u + 2u) << message;  // "…" is 3 bytes, one character
  EXPECT_GE(message.size(), 250u) << "the list fills the line: " << message;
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
