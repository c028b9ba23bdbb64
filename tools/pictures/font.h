// tools/pictures/font.h — the TrueType font of the pictures' text: Debian's
// DejaVu Sans (fonts-dejavu-core), rasterised anti-aliased by stb_truetype
// (libstb-dev). Where the font file is absent, pictureFont() is null and the
// canvas falls back to its bitmap font (tools/pictures/canvas.h).
#pragma once

#include <functional>
#include <memory>
#include <string>

namespace morph::tools {

/// One TrueType font file in memory.
class Font {
 public:
  /// Reads and checks the font file at `path`; null with *error set ("PATH:
  /// cannot open" or "PATH: not a TrueType font") when it cannot be used.
  static std::unique_ptr<Font> load(const std::string& path, std::string* error);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  /// The advance of `utf8` in pixels, its capitals `cap_px` high (kerning
  /// included; a character the font lacks counts as '?').
  double width(const std::string& utf8, double cap_px) const;

  /// Called with a pixel of the text and its coverage in (0, 1].
  using Plot = std::function<void(int x, int y, double coverage)>;
  /// Rasterises one line: its pen starts at x = `pen_x` (pixels, fractions
  /// kept) on the baseline row `baseline`, capitals `cap_px` high; each
  /// covered pixel (x, y) is passed to `plot` in the text's own frame (x to
  /// the right, y down).
  void draw(const std::string& utf8, double pen_x, int baseline, double cap_px, const Plot& plot) const;

 private:
  Font() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The pictures' font, regular or bold: $MORPH_FONT when set (for both), else
/// /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf (DejaVuSans-Bold.ttf for
/// bold, the regular one where that is absent). Loaded once; null when none
/// can be used, and then pictureFontNote() says why.
const Font* pictureFont(bool bold);

/// "" when pictureFont(false) is there, else one line: which file is missing
/// and that the pictures use the bitmap font (for the tools to print).
std::string pictureFontNote();

}  // namespace morph::tools
