// tools/pictures/font.cpp — TrueType text through stb_truetype (font.h).
#include "font.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <vector>

#if !__has_include(<stb/stb_truetype.h>)
#error "stb_truetype.h not found: install libstb-dev (listed in packages.txt)"
#endif
// Static, so nothing clashes with a libstb linked elsewhere; /usr/include is
// a system folder, whose warnings the compilers keep to themselves.
#define STB_TRUETYPE_IMPLEMENTATION
#define STBTT_STATIC
#include <stb/stb_truetype.h>

namespace morph::tools {
namespace {

constexpr const char* kRegular = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr const char* kBold = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

// The code points of UTF-8 text; a malformed byte is U+FFFD.
std::vector<int> codepoints(const std::string& s) {
  std::vector<int> out;
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const size_t n = c < 0x80 ? 1 : (c & 0xE0) == 0xC0 ? 2 : (c & 0xF0) == 0xE0 ? 3 : (c & 0xF8) == 0xF0 ? 4 : 0;
    int cp = n == 1 ? c : n == 2 ? c & 0x1F : n == 3 ? c & 0x0F : c & 0x07;
    bool ok = n > 0 && i + n <= s.size();
    for (size_t k = 1; ok && k < n; ++k) {
      const unsigned char d = static_cast<unsigned char>(s[i + k]);
      ok = (d & 0xC0) == 0x80;
      cp = (cp << 6) | (d & 0x3F);
    }
    out.push_back(ok ? (cp < 32 ? ' ' : cp) : 0xFFFD);
    i += ok ? n : 1;
  }
  return out;
}

}  // namespace

struct Font::Impl {
  std::vector<unsigned char> bytes;
  stbtt_fontinfo info{};
  double cap_units = 0;  // height of 'H' in font units

  int glyph(int cp) const {
    const int g = stbtt_FindGlyphIndex(&info, cp);
    return g != 0 ? g : stbtt_FindGlyphIndex(&info, '?');
  }
  float scale(double cap_px) const { return float(cap_px / cap_units); }
};

Font::~Font() = default;

std::unique_ptr<Font> Font::load(const std::string& path, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": cannot open";
    return nullptr;
  }
  auto impl = std::make_unique<Impl>();
  impl->bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  if (impl->bytes.size() < 12 || stbtt_GetNumberOfFonts(impl->bytes.data()) < 1 ||
      !stbtt_InitFont(&impl->info, impl->bytes.data(), stbtt_GetFontOffsetForIndex(impl->bytes.data(), 0)) ||
      !stbtt_GetCodepointBox(&impl->info, 'H', &x0, &y0, &x1, &y1) || y1 <= 0) {
    *error = path + ": not a TrueType font";
    return nullptr;
  }
  impl->cap_units = y1;
  std::unique_ptr<Font> font(new Font);
  font->impl_ = std::move(impl);
  return font;
}

double Font::width(const std::string& utf8, double cap_px) const {
  const float s = impl_->scale(cap_px);
  double w = 0;
  int previous = 0;
  for (int cp : codepoints(utf8)) {
    const int g = impl_->glyph(cp);
    int advance = 0, lsb = 0;
    stbtt_GetGlyphHMetrics(&impl_->info, g, &advance, &lsb);
    if (previous) w += s * stbtt_GetGlyphKernAdvance(&impl_->info, previous, g);
    w += s * advance;
    previous = g;
  }
  return w;
}

void Font::draw(const std::string& utf8, double pen_x, int baseline, double cap_px, const Plot& plot) const {
  const float s = impl_->scale(cap_px);
  std::vector<unsigned char> bitmap;
  double pen = pen_x;
  int previous = 0;
  for (int cp : codepoints(utf8)) {
    const int g = impl_->glyph(cp);
    if (previous) pen += s * stbtt_GetGlyphKernAdvance(&impl_->info, previous, g);
    previous = g;
    int advance = 0, lsb = 0;
    stbtt_GetGlyphHMetrics(&impl_->info, g, &advance, &lsb);
    const double whole = std::floor(pen);
    const float shift = float(pen - whole);
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    stbtt_GetGlyphBitmapBoxSubpixel(&impl_->info, g, s, s, shift, 0.0f, &x0, &y0, &x1, &y1);
    const int w = x1 - x0, h = y1 - y0;
    if (w > 0 && h > 0 && w < 4096 && h < 4096) {
      bitmap.assign(size_t(w) * h, 0);
      stbtt_MakeGlyphBitmapSubpixel(&impl_->info, bitmap.data(), w, h, w, s, s, shift, 0.0f, g);
      for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i)
          if (const unsigned char c = bitmap[size_t(j) * w + i])
            plot(int(whole) + x0 + i, baseline + y0 + j, c / 255.0);
    }
    pen += s * advance;
  }
}

namespace {

struct Fonts {
  std::unique_ptr<Font> regular, bold;
  std::string note;
  Fonts() {
    const char* env = std::getenv("MORPH_FONT");
    const std::string path = env && *env ? env : kRegular;
    std::string error;
    regular = Font::load(path, &error);
    if (!regular) {
      note = "note: " + error + " (Debian: fonts-dejavu-core); the pictures' text uses the bitmap font";
      return;
    }
    if (!(env && *env)) bold = Font::load(kBold, &error);
  }
};

const Fonts& fonts() {
  static const Fonts f;
  return f;
}

}  // namespace

const Font* pictureFont(bool bold) {
  const Fonts& f = fonts();
  return bold && f.bold ? f.bold.get() : f.regular.get();
}

std::string pictureFontNote() { return fonts().note; }

}  // namespace morph::tools
