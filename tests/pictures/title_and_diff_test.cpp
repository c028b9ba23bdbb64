// `morph render`'s title and --diff view (tools/pictures/filmstrip.h) on a
// validated device, and the TrueType text (font.h) behind them:
//  - the title is drawn in the picture's top band, inside its width, with
//    anti-aliased edges (many grey levels, not only ink and paper); a title
//    too long for the picture is cut at its end with "…" and still fits;
//  - --diff against the rows' own method colours every vertex with the
//    scale's zero colour (shaded: each pixel a multiple of it), and against
//    another method shows other colours where the frames part (the turned
//    cube: linear against arap in the middle of the motion, not at t = 0).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "canvas.h"
#include "colour_scale.h"
#include "filmstrip.h"
#include "font.h"
#include "morph/shapes.h"
#include "morph/vk/context.h"
#include "support/validated_context.h"

namespace morph::tools {
namespace {

class TitleAndDiff : public ::testing::Test {
 protected:
  void SetUp() override { openValidatedContext(&context_); }
  void TearDown() override {
    if (context_) EXPECT_EQ(context_->validationMessages(), 0u) << "validation messages (printed above)";
  }
  Filmstrip render(const FilmstripOptions& options) {
    const Mesh cube = cubeMesh(4);
    MeshPair pair;
    EXPECT_TRUE(validatePair(cube, rotated(cube, {0, 0, 1}, kPi / 2), &pair).ok());
    Filmstrip f;
    const Status s = renderFilmstrip(*context_, pair, PlanOptions{}, options, &f);
    EXPECT_TRUE(s.ok()) << s.message;
    return f;
  }
  std::unique_ptr<vk::Context> context_;
};

const uint8_t* pixel(const Filmstrip& f, int x, int y) { return &f.rgb[(size_t(y) * f.width + x) * 3]; }

struct Ink {
  int x0 = 1 << 30, x1 = -1, y0 = 1 << 30, y1 = -1;
  std::set<int> greys;  // distinct levels strictly between ink and paper
};

/// The non-white pixels of rows [y0, y1).
Ink inkIn(const Filmstrip& f, int y0, int y1) {
  Ink ink;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < f.width; ++x) {
      const uint8_t* p = pixel(f, x, y);
      if (p[0] == 255 && p[1] == 255 && p[2] == 255) continue;
      ink.x0 = std::min(ink.x0, x), ink.x1 = std::max(ink.x1, x);
      ink.y0 = std::min(ink.y0, y), ink.y1 = std::max(ink.y1, y);
      if (p[0] > 20 && p[0] < 235) ink.greys.insert(p[0]);
    }
  return ink;
}

TEST_F(TitleAndDiff, TheTitleIsAntiAliasedTextInsideThePicture) {
  ASSERT_NE(pictureFont(false), nullptr) << "DejaVu Sans is in packages.txt: " << pictureFontNote();
  FilmstripOptions options;
  ASSERT_TRUE(parseMethodList("linear,arap", &options.methods).ok());
  options.width = 900, options.height = 500;
  options.title = "cube.obj \u2192 turned.obj";
  const Filmstrip f = render(options);
  EXPECT_EQ(f.title, options.title);
  // The title's band: above the subtitle line.
  const Ink ink = inkIn(f, 0, (f.layout.title_y + f.layout.subtitle_y) / 2);
  ASSERT_GE(ink.x1, 0) << "no title drawn";
  EXPECT_GT(ink.x0, 8);
  EXPECT_LT(ink.x1, f.width - 8);
  EXPECT_GT(ink.x1 - ink.x0, 200) << "a title of 24 characters at 2.2 pixels per unit";
  EXPECT_NEAR((ink.x0 + ink.x1) / 2.0, f.width / 2.0, 6.0) << "centred";
  EXPECT_GE(ink.greys.size(), 40u) << "anti-aliased: grey levels between ink and paper";
  EXPECT_GT(ink.y1 - ink.y0, 10) << "capitals 7 units × 2.2 pixels high, and the arrow";
}

TEST_F(TitleAndDiff, ALongTitleIsCutAtItsEndWithAnEllipsis) {
  FilmstripOptions options;
  ASSERT_TRUE(parseMethodList("linear", &options.methods).ok());
  options.width = 640, options.height = 300;
  options.title = "/a/very/long/folder/name/that/nobody/wants/to/read/" + std::string(200, 'x') + "/from.obj";
  const Filmstrip f = render(options);
  ASSERT_GT(f.title.size(), 3u);
  EXPECT_EQ(f.title.substr(f.title.size() - 3), "\u2026");
  EXPECT_EQ(options.title.rfind(f.title.substr(0, f.title.size() - 3), 0), 0u) << "its start: " << f.title;
  EXPECT_GT(f.title.size(), 40u) << "cut only as far as needed";
  const Ink ink = inkIn(f, 0, (f.layout.title_y + f.layout.subtitle_y) / 2);
  EXPECT_GT(ink.x0, 4) << "not cut off at the left";
  EXPECT_LT(ink.x1, f.width - 4) << "not cut off at the right";
}

/// Whether every covered pixel of the cell is `c` shaded (a multiple of it
/// within rounding; anti-aliased edges, blended with white, left out).
bool shadedAs(const Filmstrip& f, const FilmstripLayout::Rect& r, const std::array<float, 3>& c, int* covered) {
  *covered = 0;
  for (int y = r.y + 2; y < r.y + r.height - 2; ++y)
    for (int x = r.x + 2; x < r.x + r.width - 2; ++x) {
      bool inside = true;  // all 8 neighbours covered too: not an edge pixel
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const uint8_t* q = pixel(f, x + dx, y + dy);
          inside = inside && !(q[0] == 255 && q[1] == 255 && q[2] == 255);
        }
      if (!inside) continue;
      ++*covered;
      const uint8_t* p = pixel(f, x, y);
      const double shade = p[2] / (255.0 * c[2]);
      for (int k = 0; k < 3; ++k)
        if (std::abs(p[k] - shade * 255.0 * c[k]) > 2.5) return false;
    }
  return true;
}

TEST_F(TitleAndDiff, DiffAgainstItselfIsTheZeroColourEverywhere) {
  FilmstripOptions options;
  ASSERT_TRUE(parseMethodList("arap", &options.methods).ok());
  options.width = 900, options.height = 360;
  options.view = View::Iso;
  options.diff = true;
  ASSERT_TRUE(parseMethod("arap", &options.diff_method));
  const Filmstrip f = render(options);
  EXPECT_EQ(f.diff_max, 0.0);
  const std::array<float, 3> zero = scaleColour(0.0);
  for (int k = 0; k < options.frames; ++k) {
    int covered = 0;
    EXPECT_TRUE(shadedAs(f, f.layout.cells[0][k], zero, &covered)) << "cell " << k;
    EXPECT_GT(covered, 500) << "cell " << k;
  }
}

TEST_F(TitleAndDiff, DiffShowsWhereLinearLeavesArapsPath) {
  FilmstripOptions options;
  ASSERT_TRUE(parseMethodList("linear", &options.methods).ok());
  options.width = 900, options.height = 360;
  options.view = View::Front;
  options.diff = true;
  ASSERT_TRUE(parseMethod("arap", &options.diff_method));
  const Filmstrip f = render(options);
  // Linear's corners at t = 0.5 lie at (1 − t)P + tRP, |P| = √3 … the cube's
  // half-turn path differs by about 0.29·|P|xy: far from zero.
  EXPECT_GT(f.diff_max, 0.2);
  const std::array<float, 3> zero = scaleColour(0.0);
  int covered = 0;
  EXPECT_TRUE(shadedAs(f, f.layout.cells[0][0], zero, &covered)) << "t = 0: both are the input";
  EXPECT_FALSE(shadedAs(f, f.layout.cells[0][2], zero, &covered)) << "t = 0.5: linear is off arap's path";
  // The legend: the scale's top colour (plum) in the subtitle's band.
  const std::array<float, 3> top = scaleColour(1.0);
  bool legend = false;
  for (int y = f.layout.title_y + 8; y < f.layout.header_y - 8 && !legend; ++y)
    for (int x = 0; x < f.width && !legend; ++x) {
      const uint8_t* p = pixel(f, x, y);
      legend = std::abs(p[0] - 255 * top[0]) < 6 && std::abs(p[1] - 255 * top[1]) < 6 && std::abs(p[2] - 255 * top[2]) < 6;
    }
  EXPECT_TRUE(legend) << "no colour scale under the title";
}

TEST(PictureText, FitLineCutsWholeCharactersAtTheEnd) {
  EXPECT_EQ(fitLine("short", 2.0, 1000.0), "short");
  const std::string cut = fitLine("\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9", 2.0, 40.0);
  EXPECT_EQ(cut.substr(cut.size() - 3), "\u2026");
  EXPECT_EQ((cut.size() - 3) % 2, 0u) << "whole two-byte characters: " << cut;
  EXPECT_LE(fontWidth(cut) * 2.0, 40.0);
  EXPECT_GT(fontWidth(cut + "\u00e9") * 2.0, 40.0 - fontWidth("\u00e9") * 2.0 - 1e-9);
  EXPECT_LE(fontWidth(fitLine(std::string(100000, 'x'), 1.0, 300.0)), 300.0) << "a huge line, quickly";
}

}  // namespace
}  // namespace morph::tools
