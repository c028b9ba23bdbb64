// tools/pictures/canvas.h — an RGB picture in memory for the tools' PNGs (`morph plot`,
// `morph render`): anti-aliased rectangles and strokes, anti-aliased text in
// DejaVu Sans (tools/pictures/font.h), PNG encoding by stb_image_write
// (Debian's libstb-dev).
//
// Without the font file, text falls back to stb_easy_font's bitmap font,
// which is ASCII only: "°" becomes " deg", "−" and dashes "-", "×" "x", and
// other non-ASCII characters "?".
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "morph/status.h"

namespace morph::tools {

using Rgb = std::array<uint8_t, 3>;

enum class Align { Left, Centre, Right };

/// What stb_easy_font can draw: printable ASCII, with a few common symbols
/// spelled out (see above); control characters become spaces.
std::string asciiText(const std::string& utf8);

/// Width of a line of text (UTF-8) in font units, capitals being 7 units
/// high (stb_easy_font's units: its digits advance 6), as Canvas::text draws
/// it with the font in use (`bold`: its bold face); 0 for "".
double fontWidth(const std::string& utf8, bool bold = false);

/// `utf8` as one line at most `avail` pixels wide at `scale` pixels per font
/// unit (`bold`: in the bold face): itself when it fits, else its start
/// (whole characters) and "…".
std::string fitLine(const std::string& utf8, double scale, double avail, bool bold = false);

/// A width × height RGB picture, every pixel starting white. Coordinates are
/// pixels, x to the right and y down; pixel (x, y) covers [x, x+1) × [y, y+1).
/// Drawing outside the picture is clipped.
class Canvas {
 public:
  Canvas(int width, int height);

  /// Axis-aligned rectangle with exact area coverage at its edges.
  void fillRect(double x0, double y0, double x1, double y1, const Rgb& c, double alpha = 1.0);

  /// One stroke (round caps and joins) of connected segments (x0, y0, x1, y1),
  /// `width` pixels wide, drawn through a coverage mask so that overlapping
  /// segments of one stroke blend once; only pixel centres inside the clip
  /// rectangle are drawn.
  void stroke(const std::vector<std::array<double, 4>>& segments, double width, const Rgb& c,
              double clip_x0 = -1e30, double clip_y0 = -1e30, double clip_x1 = 1e30, double clip_y1 = 1e30);

  /// One line of text (UTF-8; asciiText with the bitmap font): `scale` pixels per font
  /// unit; (x, y) is the anchor, y the vertical centre of the capitals, x the
  /// left end, centre or right end by `align`. `vertical` turns it 90°
  /// counter-clockwise (reads bottom to top); `bold` draws the glyphs twice.
  void text(const std::string& utf8, double x, double y, double scale, Align align = Align::Left,
            bool vertical = false, const Rgb& colour = {30, 30, 30}, bool bold = false);

  /// Blends colour `c` over pixel (x, y) with opacity `a` in [0, 1] (more is
  /// clamped); (x, y) must be inside the picture.
  void blend(int x, int y, const Rgb& c, double a);

  /// The pixels, rows top to bottom, 3 bytes (R, G, B) each.
  std::vector<unsigned char> bytes() const;

  /// The picture as a PNG file's bytes (RGB, 8 bits). Fails only if the
  /// encoder does.
  Status png(std::string* out) const;

  int width() const { return w_; }
  int height() const { return h_; }

 private:
  /// text() in the TrueType font.
  void fontText(const std::string& utf8, double x, double y, double scale, Align align, bool vertical,
                const Rgb& colour, bool bold);
  int w_, h_;
  std::vector<float> rgb_, mask_;
};

}  // namespace morph::tools
