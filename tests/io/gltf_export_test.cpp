// Tests for morph/gltf_export.h: how K is chosen, the file's structure
// (min/max, names, the weights animation), the round trip through the
// engine's own glTF reader, and the plan attributes.
#include "morph/gltf_export.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "morph/evaluate.h"
#include "morph/io.h"
#include "morph/morph.h"
#include "morph/plan.h"
#include "stages/pack.h"
#include "morph/shapes.h"
#include "support/common.h"
#include "support/temp_dir.h"

namespace morph {
namespace {

namespace fs = std::filesystem;
using test::pairOf;
using test::planOf;

class GltfExportTest : public test::TempDirTest {
 protected:
  GltfExportTest() : TempDirTest("morph_gltf_") {}
};

// The paper's rod (76 triangles) twisted by 90°: not a rigid motion.
MeshPair twistedRod() {
  const Mesh rod = rodMesh(4, 10, 0.5, 4.0);
  return pairOf(rod, twisted(rod, kPi / 2, 4.0));
}

// Three vertices: vertex 0 on the unit circle about the z axis through the
// origin, turning by θ = π/2 from (1, 0, 0) to (0, 1, 0); vertices 1 and 2 at
// (0, 0, 0) and (0, 0, 1) stay. The box of P and P' is [0, 1]³: diagonal √3.
Plan quarterTurn() {
  Plan plan;
  plan.records.resize(3);
  plan.axes.resize(3);
  Arc arc;
  arc.theta = kPi / 2;
  arc.centre = glm::dvec3(0.0);
  arc.axis = glm::dvec3(0, 0, 1);
  packArc(arc, {1, 0, 0}, {0, 1, 0}, gpu::MORPH_KIND_OWN, &plan.records[0], &plan.axes[0]);
  Arc still;
  still.linear = LinearReason::Stationary;
  packArc(still, {0, 0, 0}, {0, 0, 0}, gpu::MORPH_KIND_LINE, &plan.records[1], &plan.axes[1]);
  packArc(still, {0, 0, 1}, {0, 0, 1}, gpu::MORPH_KIND_LINE, &plan.records[2], &plan.axes[2]);
  plan.targets = {{0, 1, 0}, {0, 0, 0}, {0, 0, 1}};
  return plan;
}

// Chord error of one of K equal steps of the quarter turn: 1 − cos(π/4K).
double quarterError(int k) { return 1.0 - std::cos(kPi / (4.0 * k)); }

std::string readFile(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<unsigned char> base64(const std::string& text) {
  std::vector<unsigned char> out;
  uint32_t bits = 0;
  int count = 0;
  for (char c : text) {
    int v;
    if (c >= 'A' && c <= 'Z') v = c - 'A';
    else if (c >= 'a' && c <= 'z') v = c - 'a' + 26;
    else if (c >= '0' && c <= '9') v = c - '0' + 52;
    else if (c == '+') v = 62;
    else if (c == '/') v = 63;
    else continue;  // '=' and anything else
    bits = (bits << 6) | uint32_t(v);
    count += 6;
    if (count >= 8) {
      count -= 8;
      out.push_back(static_cast<unsigned char>((bits >> count) & 0xff));
    }
  }
  return out;
}

// The floats of a float accessor of a .gltf written by exportGltf (one data URI buffer).
std::vector<float> floats(const nlohmann::json& gltf, const std::vector<unsigned char>& buffer, int accessor) {
  const auto& a = gltf["accessors"][accessor];
  EXPECT_EQ(a["componentType"], 5126);
  const auto& view = gltf["bufferViews"][a["bufferView"].get<int>()];
  const size_t offset = view.value("byteOffset", size_t{0}) + a.value("byteOffset", size_t{0});
  static const std::map<std::string, size_t> components = {{"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4}};
  const size_t n = a["count"].get<size_t>() * components.at(a["type"].get<std::string>());
  std::vector<float> out(n);
  EXPECT_LE(offset + 4 * n, buffer.size());
  std::memcpy(out.data(), buffer.data() + offset, 4 * n);
  return out;
}

double maxMagnitude(const std::vector<glm::vec3>& points) {
  double m = 0.0;
  for (const glm::vec3& p : points)
    for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(double(p[c])));
  return m;
}

TEST_F(GltfExportTest, TargetCountIsTheSmallestMeetingTheChordBound) {
  // error(K) = r(1 − cos(θ/2K)) = 1 − cos(π/4K); a tolerance halfway between
  // error(N) and error(N − 1) (relative to the diagonal √3) needs exactly N.
  const Plan plan = quarterTurn();
  const double diagonal = std::sqrt(3.0);
  for (int n : {2, 3, 4, 7, 16, 40}) {
    GltfExportOptions options;
    options.tolerance = 0.5 * (quarterError(n) + quarterError(n - 1)) / diagonal;
    GltfExportReport report;
    ASSERT_TRUE(chooseGltfTargetCount(plan, options, &report).ok());
    EXPECT_EQ(report.targets, n) << "tolerance " << options.tolerance;
    EXPECT_EQ(report.targets_needed, n);
    EXPECT_FALSE(report.capped);
    EXPECT_NEAR(report.diagonal, diagonal, 1e-12);
    EXPECT_NEAR(report.bound_error, quarterError(n), 1e-6 * quarterError(n));
    // The blend of the float samples is within the bound (plus float noise).
    EXPECT_LE(report.measured_error, report.bound_error + 1e-6);
    EXPECT_GT(report.measured_error, 0.5 * report.bound_error);
  }
  // Loose enough for one step: K = 1 (the chord from P to P').
  GltfExportOptions loose;
  loose.tolerance = 1.01 * quarterError(1) / diagonal;
  GltfExportReport report;
  ASSERT_TRUE(chooseGltfTargetCount(plan, loose, &report).ok());
  EXPECT_EQ(report.targets, 1);
  // Capped: the report says what the tolerance needed and what was achieved.
  GltfExportOptions capped;
  capped.tolerance = 0.5 * (quarterError(16) + quarterError(15)) / diagonal;
  capped.max_targets = 5;
  ASSERT_TRUE(chooseGltfTargetCount(plan, capped, &report).ok());
  EXPECT_EQ(report.targets, 5);
  EXPECT_EQ(report.targets_needed, 16);
  EXPECT_TRUE(report.capped);
  EXPECT_NEAR(report.bound_error, quarterError(5), 1e-6 * quarterError(5));
  // Straight lines need one target whatever the tolerance.
  GltfExportOptions linear;
  linear.method = Evaluation::Linear;
  linear.tolerance = 1e-12;
  ASSERT_TRUE(chooseGltfTargetCount(plan, linear, &report).ok());
  EXPECT_EQ(report.targets, 1);
  EXPECT_EQ(report.bound_error, 0.0);
}

TEST_F(GltfExportTest, PaperMethodMeetsTheToleranceItsTimingNeeds) {
  const MeshPair pair = twistedRod();
  const Plan plan = planOf(pair);
  GltfExportOptions options;
  options.method = Evaluation::Projection;
  options.max_targets = kGltfMaxTargets;
  GltfExportReport report;
  ASSERT_TRUE(chooseGltfTargetCount(plan, options, &report).ok());
  EXPECT_LE(report.measured_error, report.tolerance_abs);
  EXPECT_FALSE(report.capped);
}

TEST_F(GltfExportTest, RoundTripThroughTheReaderGivesThePlansSamples) {
  const MeshPair pair = twistedRod();
  const Plan plan = planOf(pair);
  GltfExportOptions options;
  options.tolerance = 1e-3;
  GltfExportReport report;
  const std::string file = path("rod.glb");
  ASSERT_TRUE(exportGltf(plan, pair.triangles, options, file, &report).ok());
  ASSERT_GE(report.targets, 2);
  EXPECT_EQ(report.bytes, fs::file_size(file));
  EXPECT_EQ(entries(), std::vector<std::string>{"rod.glb"});  // no temporary left

  const int count = report.targets;
  const std::vector<glm::vec3> base = evaluate(plan, 0.0f, options.method);
  double worst_sample = 0.0, worst_between = 0.0;
  std::vector<glm::vec3> previous = base;
  for (int k = 1; k <= count; ++k) {
    Mesh from, to;
    const Status s = readGltfPair(file, std::to_string(k - 1), &from, &to);
    ASSERT_TRUE(s.ok()) << s.message;
    ASSERT_EQ(from.positions.size(), plan.vertexCount());
    EXPECT_EQ(from.triangles, pair.triangles);
    EXPECT_EQ(from.positions, base);  // the base is P, bit for bit
    const std::vector<glm::vec3> want = evaluate(plan, float(k) / float(count), options.method);
    const double precision = 4.0 * FLT_EPSILON * std::max(maxMagnitude(want), maxMagnitude(base));
    for (size_t i = 0; i < want.size(); ++i) {
      const double error = glm::length(glm::dvec3(to.positions[i]) - glm::dvec3(want[i]));
      worst_sample = std::max(worst_sample, error);
      ASSERT_LE(error, precision) << "vertex " << i << " at t_" << k;
    }
    // Halfway between two samples, the viewer's blend is within the tolerance.
    const float t_mid = float((k - 0.5) / count);
    const std::vector<glm::vec3> mid = evaluate(plan, t_mid, options.method);
    for (size_t i = 0; i < mid.size(); ++i) {
      const glm::dvec3 blend = 0.5 * (glm::dvec3(previous[i]) + glm::dvec3(to.positions[i]));
      worst_between = std::max(worst_between, glm::length(blend - glm::dvec3(mid[i])));
    }
    previous = to.positions;
  }
  EXPECT_LE(worst_between, report.tolerance_abs);
  EXPECT_LE(worst_between, report.bound_error + 1e-6);
  // The last target is the target shape (to float precision).
  Mesh from, to;
  ASSERT_TRUE(readGltfPair(file, std::to_string(count - 1), &from, &to).ok());
  for (size_t i = 0; i < to.positions.size(); ++i)
    EXPECT_LE(glm::length(glm::dvec3(to.positions[i]) - glm::dvec3(pair.to[i])), 1e-6);
  std::cout << "[ gltf     ] " << count << " targets; sample error " << worst_sample << ", midpoint error "
            << worst_between << " (bound " << report.bound_error << ", tolerance " << report.tolerance_abs
            << ")\n";
  RecordProperty("targets", count);
  RecordProperty("sample_error", std::to_string(worst_sample));
  RecordProperty("midpoint_error", std::to_string(worst_between));
}

TEST_F(GltfExportTest, FileHasMinMaxNamesWeightsAndTheAnimation) {
  const MeshPair pair = twistedRod();
  const Plan plan = planOf(pair);
  GltfExportOptions options;
  options.tolerance = 2e-3;
  options.seconds = 3.0f;
  GltfExportReport report;
  const std::string file = path("rod.gltf");
  ASSERT_TRUE(exportGltf(plan, pair.triangles, options, file, &report).ok());
  const int count = report.targets;
  ASSERT_GE(count, 2);

  const nlohmann::json gltf = nlohmann::json::parse(readFile(file));
  EXPECT_EQ(gltf["asset"]["version"], "2.0");
  ASSERT_EQ(gltf["buffers"].size(), 1u);
  const std::string uri = gltf["buffers"][0]["uri"];
  ASSERT_EQ(uri.rfind("data:", 0), 0u);
  const std::vector<unsigned char> buffer = base64(uri.substr(uri.find(',') + 1));
  ASSERT_EQ(buffer.size(), gltf["buffers"][0]["byteLength"].get<size_t>());

  const auto& mesh = gltf["meshes"][0];
  ASSERT_EQ(mesh["primitives"].size(), 1u);
  const auto& primitive = mesh["primitives"][0];
  EXPECT_EQ(primitive["mode"], 4);
  ASSERT_EQ(primitive["targets"].size(), size_t(count));
  ASSERT_EQ(mesh["weights"].size(), size_t(count));
  for (const auto& w : mesh["weights"]) EXPECT_EQ(w.get<double>(), 0.0);
  ASSERT_EQ(mesh["extras"]["targetNames"].size(), size_t(count));
  char name[32];
  std::snprintf(name, sizeof name, "t=%g", 1.0 / count);
  EXPECT_EQ(mesh["extras"]["targetNames"][0], name);
  EXPECT_EQ(mesh["extras"]["targetNames"][count - 1], "t=1");
  EXPECT_FALSE(primitive["attributes"].contains("_MORPH_ORIGIN_ANGLE"));

  // min/max of every POSITION accessor: the base's positions, each target's deltas.
  const auto checkMinMax = [&](int accessor, const std::vector<glm::vec3>& values) {
    const auto& a = gltf["accessors"][accessor];
    ASSERT_TRUE(a.contains("min") && a.contains("max")) << "accessor " << accessor;
    const std::vector<float> stored = floats(gltf, buffer, accessor);
    ASSERT_EQ(stored.size(), 3 * values.size());
    for (int c = 0; c < 3; ++c) {
      float lo = values[0][c], hi = values[0][c];
      for (size_t i = 0; i < values.size(); ++i) {
        lo = std::min(lo, values[i][c]);
        hi = std::max(hi, values[i][c]);
        EXPECT_EQ(stored[3 * i + c], values[i][c]);
      }
      EXPECT_EQ(a["min"][c].get<double>(), double(lo)) << "accessor " << accessor;
      EXPECT_EQ(a["max"][c].get<double>(), double(hi)) << "accessor " << accessor;
    }
  };
  const std::vector<glm::vec3> base = evaluate(plan, 0.0f, options.method);
  checkMinMax(primitive["attributes"]["POSITION"], base);
  for (int k = 1; k <= count; ++k) {
    std::vector<glm::vec3> delta = evaluate(plan, float(k) / float(count), options.method);
    for (size_t i = 0; i < delta.size(); ++i) delta[i] -= base[i];
    checkMinMax(primitive["targets"][k - 1]["POSITION"], delta);
  }

  // One node, one scene, one LINEAR weights animation: keyframe j at
  // seconds·j/K with weight 1 on target j alone (keyframe 0: the base).
  EXPECT_EQ(gltf["nodes"][0]["mesh"], 0);
  EXPECT_EQ(gltf["scene"], 0);
  ASSERT_EQ(gltf["animations"].size(), 1u);
  const auto& animation = gltf["animations"][0];
  EXPECT_EQ(animation["channels"][0]["target"]["path"], "weights");
  EXPECT_EQ(animation["channels"][0]["target"]["node"], 0);
  const auto& sampler = animation["samplers"][0];
  EXPECT_EQ(sampler["interpolation"], "LINEAR");
  const std::vector<float> times = floats(gltf, buffer, sampler["input"]);
  const std::vector<float> weights = floats(gltf, buffer, sampler["output"]);
  ASSERT_EQ(times.size(), size_t(count + 1));
  ASSERT_EQ(weights.size(), size_t(count) * size_t(count + 1));
  EXPECT_EQ(gltf["accessors"][sampler["input"].get<int>()]["min"][0], 0.0);
  EXPECT_EQ(gltf["accessors"][sampler["input"].get<int>()]["max"][0], 3.0);
  for (int j = 0; j <= count; ++j) {
    EXPECT_NEAR(times[size_t(j)], 3.0 * j / count, 1e-6);
    if (j > 0) EXPECT_LT(times[size_t(j - 1)], times[size_t(j)]);
    for (int k = 0; k < count; ++k)
      EXPECT_EQ(weights[size_t(j) * count + k], (j > 0 && k == j - 1) ? 1.0f : 0.0f) << j << " " << k;
  }
  EXPECT_EQ(mesh["extras"]["morph"]["method"], "uniform");
}

TEST_F(GltfExportTest, OneTriangle) {
  Mesh a;
  a.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  a.triangles = {{0, 1, 2}};
  const MeshPair pair = pairOf(a, rotated(a, {0, 0, 1}, kPi / 3, {0.3, 0.3, 0}));
  const Plan plan = planOf(pair);
  GltfExportOptions options;
  GltfExportReport report;
  const std::string file = path("tri.glb");
  ASSERT_TRUE(exportGltf(plan, pair.triangles, options, file, &report).ok());
  ASSERT_GE(report.targets, 1);
  Mesh from, to;
  const Status s = readGltfPair(file, "t=1", &from, &to);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(from.triangles, a.triangles);
  EXPECT_EQ(from.positions, a.positions);
  for (size_t i = 0; i < 3; ++i) EXPECT_LE(glm::length(to.positions[i] - pair.to[i]), 1e-6f);
}

TEST_F(GltfExportTest, PlanAttributesRoundTripExactly) {
  const MeshPair pair = twistedRod();
  const Plan plan = planOf(pair);
  for (const char* name : {"plan.glb", "plan.gltf"}) {
    GltfExportOptions options;
    options.plan_attributes = true;
    const std::string file = path(name);
    ASSERT_TRUE(exportGltf(plan, pair.triangles, options, file, nullptr).ok());
    Plan back;
    const Status s = importGltfPlan(file, &back);
    ASSERT_TRUE(s.ok()) << s.message;
    ASSERT_EQ(back.vertexCount(), plan.vertexCount());
    EXPECT_EQ(std::memcmp(back.records.data(), plan.records.data(), plan.records.size() * sizeof(plan.records[0])),
              0);
    EXPECT_EQ(back.axes, plan.axes);
    EXPECT_EQ(back.targets, plan.targets);
    EXPECT_EQ(back.report.chosenTrial().plane.name, plan.report.chosenTrial().plane.name);
    EXPECT_EQ(back.report.chosenTrial().plane.normal, plan.report.chosenTrial().plane.normal);
    EXPECT_EQ(back.report.volume_initial, plan.report.volume_initial);
    EXPECT_EQ(back.report.volume_target, plan.report.volume_target);
    for (float t : {0.0f, 0.1f, 0.5f, 0.77f, 1.0f})
      for (Evaluation m : {Evaluation::Projection, Evaluation::Uniform, Evaluation::Linear})
        EXPECT_EQ(evaluate(back, t, m), evaluate(plan, t, m)) << name << " t " << t;
    // The file stays a normal morph-target asset for the reader.
    Mesh from, to;
    EXPECT_TRUE(readGltfPair(file, "0", &from, &to).ok());
  }
  // A file without the attributes says so.
  GltfExportOptions plain;
  ASSERT_TRUE(exportGltf(plan, pair.triangles, plain, path("plain.glb"), nullptr).ok());
  Plan back;
  const Status s = importGltfPlan(path("plain.glb"), &back);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message.rfind(path("plain.glb") + ": ", 0), 0u) << s.message;
}

TEST_F(GltfExportTest, FailuresNameTheFileAndWriteNothing) {
  const Plan plan = quarterTurn();
  const std::vector<Triangle> triangles = {{0, 1, 2}};
  GltfExportOptions options;
  Status s = exportGltf(plan, triangles, options, path("out.obj"), nullptr);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message.rfind(path("out.obj") + ": ", 0), 0u) << s.message;
  s = exportGltf(plan, triangles, options, path("missing/out.glb"), nullptr);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message.rfind(path("missing/out.glb") + ": ", 0), 0u) << s.message;
  s = exportGltf(plan, {{0, 1, 3}}, options, path("out.glb"), nullptr);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message.find("out of range"), std::string::npos) << s.message;
  GltfExportOptions bad = options;
  bad.tolerance = 0.0;
  EXPECT_FALSE(exportGltf(plan, triangles, bad, path("out.glb"), nullptr).ok());
  bad = options;
  bad.max_targets = 0;
  EXPECT_FALSE(exportGltf(plan, triangles, bad, path("out.glb"), nullptr).ok());
  EXPECT_TRUE(entries().empty());
  // An existing file is replaced only on success.
  ASSERT_TRUE(exportGltf(plan, triangles, options, path("out.glb"), nullptr).ok());
  const std::string before = readFile(path("out.glb"));
  EXPECT_FALSE(exportGltf(plan, triangles, bad, path("out.glb"), nullptr).ok());
  EXPECT_EQ(readFile(path("out.glb")), before);
  EXPECT_EQ(entries(), std::vector<std::string>{"out.glb"});
}

}  // namespace
}  // namespace morph
