// `morph render`'s picture (tools/filmstrip.h, tools/raster.h) on lavapipe
// (or MORPH_DEVICE) with the validation layer and synchronisation validation
// on: any message fails. The picture itself is checked against geometry:
//
// A cube [−1, 1]³ turned by 90° about z, seen from the front (along −z), so
// the silhouette of a frame is the projection of its vertices onto XY.
//  - Circular methods (paper, uniform, axis) turn it rigidly (README: exact
//    for a rigid turn in the plane XOY that the plan chooses here): at every
//    t the silhouette is a 2 × 2 square, turned by 90°·t — area 4.
//  - Linear moves every vertex to (1 − t)·P + t·R·P, the linear map
//    (1 − t)·I + t·R with R the 90° turn: [[1 − t, −t], [t, 1 − t]] in XY,
//    determinant (1 − t)² + t². The silhouette is the t = 0 square under that
//    map: area 4·((1 − t)² + t²), so 1/2 of the t = 0 area at t = 0.5 and
//    5/8 at t = 0.25 and 0.75.
//  - Superimposed, linear: every frame lies inside the t = 0 square (the map
//    takes the corners (±1, ±1) to points with |x|, |y| ≤ 1, and the square
//    is convex), so the union is that square: area ratio 1. Uniform: the
//    union contains the square and its 45° turn, whose intersection is the
//    regular octagon of inradius 1 (area 8·tan 22.5° = 8(√2 − 1)), so the
//    union is at least 8 − 8(√2 − 1) = 4.686, ratio ≥ 1.17; and it lies in the
//    circle of radius √2 (area 2π, ratio ≤ π/2).
//  - Scale: the union bounding box of all frames is |x|, |y| ≤ √2 (the 45°
//    frames' corners), so the camera's half-height is √2/(1 − margin) and a
//    cell of c pixels shows the t = 0 square as 4·(c(1 − margin)/(2√2))² px.
// Pixel areas count every pixel that is not background (anti-aliased edge
// pixels count whole), which adds about half the perimeter: tolerances 4 %.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "filmstrip.h"
#include "morph/shapes.h"
#include "morph/vk/context.h"
#include "raster.h"
#include "support/validated_context.h"
#include "support/common.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#include <stb/stb_image.h>
#pragma GCC diagnostic pop

namespace morph::tools {
namespace {


class RenderPicture : public ::testing::Test {
 protected:
  void SetUp() override { openValidatedContext(&context_); }
  void TearDown() override {
    if (context_) EXPECT_EQ(context_->validationMessages(), 0u) << "validation messages (printed above)";
  }

  std::unique_ptr<vk::Context> context_;
};

MeshPair turnedCube() {
  const Mesh cube = cubeMesh(4);
  MeshPair pair;
  EXPECT_TRUE(validatePair(cube, rotated(cube, {0, 0, 1}, kPi / 2), &pair).ok());
  return pair;
}

using Rect = FilmstripLayout::Rect;

bool isBackground(const Filmstrip& f, int x, int y) {
  const uint8_t* p = &f.rgb[(size_t(y) * f.width + x) * 3];
  return p[0] == 255 && p[1] == 255 && p[2] == 255;
}

/// Pixels of the cell that are not background.
double area(const Filmstrip& f, const Rect& c) {
  double n = 0;
  for (int y = c.y; y < c.y + c.height; ++y)
    for (int x = c.x; x < c.x + c.width; ++x) n += isBackground(f, x, y) ? 0 : 1;
  return n;
}

bool samePixels(const Filmstrip& f, const Rect& a, const Rect& b) {
  for (int y = 0; y < a.height; ++y)
    if (std::memcmp(&f.rgb[(size_t(a.y + y) * f.width + a.x) * 3], &f.rgb[(size_t(b.y + y) * f.width + b.x) * 3],
                    size_t(a.width) * 3) != 0)
      return false;
  return true;
}

TEST_F(RenderPicture, CubeTurnedAboutZSeenFromTheFront) {
  const MeshPair pair = turnedCube();
  FilmstripOptions options;
  ASSERT_TRUE(parseMethodList("linear,paper,uniform,axis", &options.methods).ok());
  options.frames = 5;  // t = 0, 0.25, 0.5, 0.75, 1
  options.view = View::Front;
  options.width = 1100;
  options.height = 760;
  options.title = "cube turned by 90 degrees about z";
  Filmstrip f;
  const Status s = renderFilmstrip(*context_, pair, PlanOptions{}, options, &f);
  ASSERT_TRUE(s.ok()) << s.message;
  ASSERT_EQ(f.width, 1100);
  ASSERT_EQ(f.height, 760);
  ASSERT_EQ(f.rgb.size(), size_t(1100) * 760 * 3);
  EXPECT_EQ(f.plane, "XOY");

  // The PNG decodes to the requested size and to exactly these pixels.
  int w = 0, h = 0, channels = 0;
  unsigned char* decoded = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(f.png.data()),
                                                 int(f.png.size()), &w, &h, &channels, 3);
  ASSERT_NE(decoded, nullptr);
  EXPECT_EQ(w, 1100);
  EXPECT_EQ(h, 760);
  EXPECT_EQ(channels, 3);
  EXPECT_EQ(std::memcmp(decoded, f.rgb.data(), f.rgb.size()), 0);
  stbi_image_free(decoded);

  const auto& cells = f.layout.cells;
  ASSERT_EQ(cells.size(), 4u);
  const int c = cells[0][0].width;
  const double cell_area = double(c) * c;
  for (const auto& row : cells) {
    ASSERT_EQ(row.size(), 6u);
    for (const Rect& r : row) {
      EXPECT_EQ(r.width, c);
      EXPECT_EQ(r.height, c);
      ASSERT_GE(r.x, 0);
      ASSERT_LE(r.x + r.width, f.width);
      ASSERT_LE(r.y + r.height, f.height);
      // Every cell shows something, and not everything.
      const double covered = area(f, r) / cell_area;
      EXPECT_GT(covered, 0.1);
      EXPECT_LT(covered, 0.8);
      // Its outermost two pixel rings are background: the margin keeps the
      // shapes off the edges.
      for (int k = 0; k < c; ++k)
        for (int d = 0; d < 2; ++d) {
          EXPECT_TRUE(isBackground(f, r.x + k, r.y + d) && isBackground(f, r.x + k, r.y + c - 1 - d) &&
                      isBackground(f, r.x + d, r.y + k) && isBackground(f, r.x + c - 1 - d, r.y + k))
              << "cell at " << r.x << "," << r.y << " touches its edge";
        }
    }
  }
  // Between the cells of a row and between rows: background only.
  for (size_t r = 0; r < cells.size(); ++r)
    for (size_t k = 0; k + 1 < cells[r].size(); ++k)
      for (int x = cells[r][k].x + c; x < cells[r][k + 1].x; ++x)
        for (int y = cells[r][k].y; y < cells[r][k].y + c; ++y) ASSERT_TRUE(isBackground(f, x, y)) << x << "," << y;
  for (size_t r = 0; r + 1 < cells.size(); ++r)
    for (int y = cells[r][0].y + c; y < cells[r + 1][0].y; ++y)
      for (int x = cells[r][0].x; x < cells[r].back().x + c; ++x) ASSERT_TRUE(isBackground(f, x, y)) << x << "," << y;

  // t = 0 is the input and t = 1 the target, bit for bit, for every method:
  // the same pixels in every row.
  for (size_t r = 1; r < cells.size(); ++r) {
    EXPECT_TRUE(samePixels(f, cells[0][0], cells[r][0])) << "t = 0, row " << r;
    EXPECT_TRUE(samePixels(f, cells[0][4], cells[r][4])) << "t = 1, row " << r;
  }

  // Scale of the t = 0 square from the framing (see the top of the file).
  const double a0 = area(f, cells[0][0]);
  const double expected_a0 = 4.0 * std::pow(c * (1.0 - kFilmstripMargin) / (2.0 * std::sqrt(2.0)), 2.0);
  EXPECT_NEAR(a0 / expected_a0, 1.0, 0.04);

  // Head-on, the front face's normal (0, 0, 1) points at the headlight:
  // Lambert 1, so its centre has the frame's colour exactly (±1 rounding).
  {
    const auto colour = frameColour(0.0);
    const uint8_t* p = &f.rgb[(size_t(cells[0][0].y + c / 2) * f.width + cells[0][0].x + c / 2) * 3];
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(p[ch], colour[ch] * 255.0, 1.01) << "channel " << ch;
  }

  // Silhouette areas relative to t = 0: linear (1 − t)² + t², circular 1.
  const double t_of[5] = {0.0, 0.25, 0.5, 0.75, 1.0};
  for (int k = 0; k < 5; ++k) {
    const double t = t_of[k];
    EXPECT_NEAR(area(f, cells[0][k]) / a0, (1 - t) * (1 - t) + t * t, 0.04) << "linear, t = " << t;
    for (size_t r = 1; r < 4; ++r)
      EXPECT_NEAR(area(f, cells[r][k]) / a0, 1.0, 0.04) << options.methods[r].name() << ", t = " << t;
  }
  std::printf("silhouette area / t = 0 area, t = 0 .. 1 (expected linear 1, 0.625, 0.5, 0.625, 1; circular 1):\n");
  for (size_t r = 0; r < 4; ++r) {
    std::printf("  %-8s", options.methods[r].name());
    for (int k = 0; k <= 5; ++k) std::printf(" %6.3f", area(f, cells[r][k]) / a0);
    std::printf("   (last: superimposed)\n");
  }
  std::printf("t = 0 area %.0f px, expected from the framing %.0f px\n", a0, expected_a0);
  // Linear is measurably thinner in the middle than uniform.
  EXPECT_LT(area(f, cells[0][2]), 0.6 * area(f, cells[2][2]));

  // The superimposed cells: linear stays inside its t = 0 square, the
  // circular methods sweep beyond it.
  EXPECT_NEAR(area(f, cells[0][5]) / a0, 1.0, 0.04);
  for (size_t r = 1; r < 4; ++r) {
    const double ratio = area(f, cells[r][5]) / a0;
    EXPECT_GT(ratio, 1.17 - 0.04) << options.methods[r].name();
    EXPECT_LT(ratio, kPi / 2 + 0.04) << options.methods[r].name();
  }
  // And it shows every frame: its coverage holds each frame's.
  for (size_t r = 0; r < 4; ++r)
    for (int k = 0; k < 5; ++k) EXPECT_GE(area(f, cells[r][5]) + 0.01 * a0, area(f, cells[r][k]));
}

TEST_F(RenderPicture, RasteriserRejectsBadDraws) {
  std::unique_ptr<Rasteriser> raster;
  ASSERT_TRUE(Rasteriser::create(*context_, 64, 48, &raster).ok());
  EXPECT_EQ(raster->width(), 64);
  RasterMesh mesh;
  mesh.positions = {{0, 0, 0.5f}, {1, 0, 0.5f}, {0, 1, 0.5f}};
  mesh.normals = mesh.positions;
  std::vector<uint8_t> rgba;
  RasterDraw outside;
  outside.x = 40, outside.width = 30, outside.height = 10;
  EXPECT_FALSE(raster->render({0, 1, 2}, {mesh}, {outside}, {1, 1, 1}, &rgba).ok());
  RasterDraw d;
  d.width = 64, d.height = 48;
  EXPECT_FALSE(raster->render({0, 1, 3}, {mesh}, {d}, {1, 1, 1}, &rgba).ok());  // index past the mesh
  EXPECT_FALSE(raster->render({0, 1}, {mesh}, {d}, {1, 1, 1}, &rgba).ok());     // not whole triangles
  d.mesh = 1;
  EXPECT_FALSE(raster->render({0, 1, 2}, {mesh}, {d}, {1, 1, 1}, &rgba).ok());  // no such mesh
}

// One opaque triangle covering the lower-left half of the clip square (the
// identity camera: clip = world): half the pixels are covered (alpha 255,
// colour = colour · (ambient + (1 − ambient)·|n·l|) with n = l), and the
// background stays background with alpha 0.
TEST_F(RenderPicture, OneTriangleCoversHalfTheImage) {
  std::unique_ptr<Rasteriser> raster;
  ASSERT_TRUE(Rasteriser::create(*context_, 64, 64, &raster).ok());
  RasterMesh mesh;
  mesh.positions = {{-1, -1, 0.5f}, {1, 1, 0.5f}, {-1, 1, 0.5f}};  // y down: x ≤ y is covered
  mesh.normals = {{0, 0, 2}, {0, 0, 2}, {0, 0, 2}};               // not unit: the shader normalises
  RasterDraw d;
  d.width = d.height = 64;
  d.light = {0, 0, 1};
  d.ambient = 0.25f;
  d.colour = {0.5f, 0.25f, 1.0f, 1.0f};
  std::vector<uint8_t> rgba;
  const Status s = raster->render({0, 1, 2}, {mesh}, {d}, {1.0f, 1.0f, 1.0f}, &rgba);
  ASSERT_TRUE(s.ok()) << s.message;
  ASSERT_EQ(rgba.size(), 64u * 64u * 4u);
  int covered = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const uint8_t* p = &rgba[(size_t(y) * 64 + x) * 4];
      if (x + 1 < y) {  // well inside
        EXPECT_EQ(p[3], 255);
        EXPECT_NEAR(p[0], 127.5, 1.0);
        EXPECT_NEAR(p[1], 63.75, 1.0);
        EXPECT_EQ(p[2], 255);
      } else if (x > y + 1) {  // well outside
        EXPECT_EQ(p[3], 0);
        EXPECT_EQ(p[0], 255);
      }
      covered += p[3] >= 128;
    }
  EXPECT_NEAR(covered, 64 * 64 / 2, 64 + 2);  // the diagonal itself goes either way
}

}  // namespace
}  // namespace morph::tools
