// Tests for morph/gltf_asset.h: any Morph baked (arap's own frames), and the
// input asset with the morph added, read back by the engine's glTF reader.
#include "morph/gltf_asset.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "morph/io.h"
#include "morph/morph.h"
#include "morph/shapes.h"
#include "support/common.h"
#include "support/temp_dir.h"

namespace morph {
namespace {

using test::pairOf;

class GltfAssetTest : public test::TempDirTest {
 protected:
  GltfAssetTest() : TempDirTest("morph_gltf_asset_") {}
};

MeshPair twistedRod() {
  const Mesh rod = rodMesh(4, 10, 0.5, 4.0);
  return pairOf(rod, twisted(rod, kPi / 2, 4.0));
}

Morph morphOf(const MeshPair& pair, MethodId id) {
  Morph morph;
  EXPECT_TRUE(Morph::create(pair, MethodSpec{id}, {}, &morph).ok());
  return morph;
}

double maxDistance(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  double worst = 0.0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, double(glm::length(a[i] - b[i])));
  return worst;
}

// The first baked target of an arap export is ARAP's own frame at t = 1/K,
// within the float rounding of base + delta; not its midpoint plan's arcs.
TEST_F(GltfAssetTest, ArapBakesItsOwnFrames) {
  const MeshPair pair = twistedRod();
  const Morph arap = morphOf(pair, MethodId::Arap);
  GltfExportReport report;
  const std::string path = this->path("arap.glb");
  ASSERT_TRUE(exportMorphGltf(arap, pair, {}, path, &report).ok());
  ASSERT_GE(report.targets, 2);
  EXPECT_LE(report.measured_error, report.tolerance_abs);
  Mesh from, to;
  ASSERT_TRUE(readGltfPair(path, "0", &from, &to).ok());
  const std::vector<glm::vec3> frame = arap.frame(1.0f / float(report.targets));
  EXPECT_LE(maxDistance(to.positions, frame), 1e-6);
  const std::vector<glm::vec3> arcs = morphOf(pair, MethodId::Midpoint).frame(1.0f / float(report.targets));
  EXPECT_GT(maxDistance(to.positions, arcs), 1e-5);
}

// Into an asset: the export of another morph is the input; its target 0 stays
// where it was, the new targets follow it, and the last is the pair's TO.
TEST_F(GltfAssetTest, AddsTargetsAfterTheAssetsOwn) {
  const MeshPair pair = twistedRod();
  const std::string asset = path("asset.glb"), out = path("out.gltf");
  GltfExportOptions linear;
  linear.method = Evaluation::Linear;
  ASSERT_TRUE(exportMorphGltf(morphOf(pair, MethodId::Linear), pair, linear, asset, nullptr).ok());
  Mesh from, to;
  ASSERT_TRUE(readGltfPair(asset, "0", &from, &to).ok());
  MeshPair read;
  ASSERT_TRUE(validatePair(from, to, &read).ok());
  GltfExportReport report;
  ASSERT_TRUE(exportMorphIntoGltf(morphOf(read, MethodId::Keyed), read, asset, {}, out, &report).ok());
  Mesh base, old, last;
  ASSERT_TRUE(readGltfPair(out, "0", &base, &old).ok());
  EXPECT_EQ(base.positions, from.positions);
  EXPECT_EQ(old.positions, to.positions);
  ASSERT_TRUE(readGltfPair(out, "morph t=1", &base, &last).ok());
  EXPECT_LE(maxDistance(last.positions, to.positions), 1e-6);
  ASSERT_TRUE(readGltfPair(out, std::to_string(report.targets), &base, &last).ok());  // index K: t = 1
  EXPECT_LE(maxDistance(last.positions, to.positions), 1e-6);
}

// A pair that is not the asset's fails before anything is written.
TEST_F(GltfAssetTest, RefusesAPairThatIsNotTheAssets) {
  const MeshPair pair = twistedRod();
  const std::string asset = path("asset.glb"), out = path("out.glb");
  ASSERT_TRUE(exportMorphGltf(morphOf(pair, MethodId::Linear), pair, {}, asset, nullptr).ok());
  MeshPair other = pair;
  other.from[3].x += 0.25f;
  const Status s = exportMorphIntoGltf(morphOf(other, MethodId::Uniform), other, asset, {}, out, nullptr);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message.find("changed since it was read"), std::string::npos) << s.message;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace morph
