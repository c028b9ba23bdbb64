// tools/pictures/canvas.cpp — the tools' RGB picture: rectangles, strokes, bitmap
// text and PNG encoding.
#include "canvas.h"

#include "font.h"

#include <algorithm>
#include <cmath>
#include <cstring>

// The PNG encoder and the bitmap font, both from Debian's libstb-dev. Static,
// so nothing clashes with a libstb linked elsewhere; warnings are theirs.
#if !__has_include(<stb/stb_image_write.h>) || !__has_include(<stb/stb_easy_font.h>)
#error "stb headers not found: install libstb-dev (listed in packages.txt)"
#endif
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>
#include <stb/stb_easy_font.h>
#pragma GCC diagnostic pop

namespace morph::tools {

std::string asciiText(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      out += (c >= 32 && c < 127) ? char(c) : ' ';
      ++i;
      continue;
    }
    size_t n = (c & 0xE0) == 0xC0 ? 2 : (c & 0xF0) == 0xE0 ? 3 : (c & 0xF8) == 0xF0 ? 4 : 1;
    const std::string seq = s.substr(i, n);
    if (seq == "\xC2\xB0") out += " deg";
    else if (seq == "\xE2\x88\x92" || seq == "\xE2\x80\x93" || seq == "\xE2\x80\x94") out += '-';
    else if (seq == "\xC3\x97") out += 'x';
    else if (seq == "\xC2\xB7") out += '*';
    else if (seq == "\xE2\x80\xA6") out += "...";
    else if (seq == "\xE2\x86\x92") out += "->";
    else if (seq.size() == 3 && seq[0] == '\xE2' && seq[1] == '\x82' && (unsigned char)seq[2] >= 0x80 &&
             (unsigned char)seq[2] <= 0x89)
      out += char('0' + ((unsigned char)seq[2] - 0x80));  // subscript digits
    else out += '?';
    i += n;
  }
  return out;
}

namespace {

// Capitals are this many font units high (stb_easy_font's).
constexpr double kCapUnits = 7.0;

double bitmapWidth(const std::string& ascii) {
  if (ascii.empty()) return 0.0;
  std::vector<char> buf(ascii.begin(), ascii.end());
  buf.push_back('\0');
  return std::max(0, stb_easy_font_width(buf.data()) - 1);  // no trailing gap
}

}  // namespace

double fontWidth(const std::string& utf8, bool bold) {
  if (const Font* font = pictureFont(bold)) {
    const bool twice = bold && font == pictureFont(false);  // drawn twice, a little apart (fontText)
    return font->width(utf8, kCapUnits) + (twice && !utf8.empty() ? 0.06 * kCapUnits : 0.0);
  }
  return bitmapWidth(asciiText(utf8)) + (bold && !utf8.empty() ? 0.45 : 0.0);
}

std::string fitLine(const std::string& utf8, double scale, double avail, bool bold) {
  if (fontWidth(utf8, bold) * scale <= avail) return utf8;
  std::string cut = utf8.substr(0, 512);  // no picture shows more; the loop below is quadratic
  while (!cut.empty()) {
    size_t end = cut.size() - 1;
    while (end > 0 && (static_cast<unsigned char>(cut[end]) & 0xC0) == 0x80) --end;  // a whole character
    cut.erase(end);
    if (fontWidth(cut + "\u2026", bold) * scale <= avail) break;
  }
  return cut + "\u2026";
}

Canvas::Canvas(int w, int h) : w_(w), h_(h), rgb_(size_t(w) * h * 3, 255.0f), mask_(size_t(w) * h, 0.0f) {}

void Canvas::fillRect(double x0, double y0, double x1, double y1, const Rgb& c, double alpha) {
  if (x1 < x0) std::swap(x0, x1);
  if (y1 < y0) std::swap(y0, y1);
  const int ix0 = std::max(0, int(std::floor(x0))), ix1 = std::min(w_ - 1, int(std::ceil(x1)) - 1);
  const int iy0 = std::max(0, int(std::floor(y0))), iy1 = std::min(h_ - 1, int(std::ceil(y1)) - 1);
  for (int y = iy0; y <= iy1; ++y) {
    const double cy = std::min(y1, y + 1.0) - std::max(y0, double(y));
    if (cy <= 0) continue;
    for (int x = ix0; x <= ix1; ++x) {
      const double cx = std::min(x1, x + 1.0) - std::max(x0, double(x));
      if (cx > 0) blend(x, y, c, alpha * cx * cy);
    }
  }
}

void Canvas::stroke(const std::vector<std::array<double, 4>>& segments, double width, const Rgb& c, double clip_x0,
                    double clip_y0, double clip_x1, double clip_y1) {
  if (segments.empty()) return;
  clip_x0 = std::max(clip_x0, 0.0), clip_y0 = std::max(clip_y0, 0.0);
  clip_x1 = std::min(clip_x1, double(w_)), clip_y1 = std::min(clip_y1, double(h_));
  const double hw = 0.5 * std::max(width, 0.5);
  int bx0 = w_, by0 = h_, bx1 = -1, by1 = -1;
  for (const auto& sg : segments) {
    const int x0 = std::max({0, int(std::floor(std::min(sg[0], sg[2]) - hw - 1)), int(std::floor(clip_x0))});
    const int x1 = std::min({w_ - 1, int(std::ceil(std::max(sg[0], sg[2]) + hw + 1)), int(std::ceil(clip_x1))});
    const int y0 = std::max({0, int(std::floor(std::min(sg[1], sg[3]) - hw - 1)), int(std::floor(clip_y0))});
    const int y1 = std::min({h_ - 1, int(std::ceil(std::max(sg[1], sg[3]) + hw + 1)), int(std::ceil(clip_y1))});
    if (x0 > x1 || y0 > y1) continue;
    bx0 = std::min(bx0, x0), by0 = std::min(by0, y0), bx1 = std::max(bx1, x1), by1 = std::max(by1, y1);
    const double dx = sg[2] - sg[0], dy = sg[3] - sg[1], len2 = dx * dx + dy * dy;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double qx = x + 0.5 - sg[0], qy = y + 0.5 - sg[1];
        double t = len2 > 0 ? (qx * dx + qy * dy) / len2 : 0.0;
        t = std::clamp(t, 0.0, 1.0);
        const double ex = qx - t * dx, ey = qy - t * dy;
        const double d = std::sqrt(ex * ex + ey * ey);
        const float cov = float(std::clamp(hw + 0.5 - d, 0.0, 1.0)) * (width < 1.0 ? float(width) : 1.0f);
        float& m = mask_[size_t(y) * w_ + x];
        m = std::max(m, cov);
      }
  }
  for (int y = by0; y <= by1; ++y)
    for (int x = bx0; x <= bx1; ++x) {
      float& m = mask_[size_t(y) * w_ + x];
      if (m > 0 && x + 0.5 >= clip_x0 && x + 0.5 <= clip_x1 && y + 0.5 >= clip_y0 && y + 0.5 <= clip_y1)
        blend(x, y, c, m);
      m = 0.0f;
    }
}

void Canvas::text(const std::string& utf8, double x, double y, double scale, Align align, bool vertical,
                  const Rgb& colour, bool bold) {
  if (pictureFont(false)) return fontText(utf8, x, y, scale, align, vertical, colour, bold);
  const std::string ascii = asciiText(utf8);
  if (ascii.empty()) return;
  std::vector<char> text(ascii.begin(), ascii.end());
  text.push_back('\0');
  std::vector<char> buffer(ascii.size() * 64 * 24 + 64);
  const int quads = stb_easy_font_print(0, 0, text.data(), nullptr, buffer.data(), int(buffer.size()));
  const double s = scale, w = fontWidth(utf8, bold) * s;
  const double start = align == Align::Left ? 0.0 : align == Align::Centre ? 0.5 * w : w;
  const int passes = bold ? 2 : 1;  // bold: the same glyphs again, a fraction of a unit to the right
  for (int pass = 0; pass < passes; ++pass) {
    const double dx = pass * 0.45 * s;
    for (int q = 0; q < quads; ++q) {
      float qx0 = 1e9f, qy0 = 1e9f, qx1 = -1e9f, qy1 = -1e9f;
      for (int v = 0; v < 4; ++v) {
        float xy[2];
        std::memcpy(xy, buffer.data() + (q * 4 + v) * 16, sizeof xy);
        qx0 = std::min(qx0, xy[0]), qx1 = std::max(qx1, xy[0]);
        qy0 = std::min(qy0, xy[1]), qy1 = std::max(qy1, xy[1]);
      }
      if (!vertical) {
        const double ox = x - start + dx, oy = y - 3.5 * s;
        fillRect(ox + qx0 * s, oy + qy0 * s, ox + qx1 * s, oy + qy1 * s, colour);
      } else {
        // Glyph right → screen up, glyph down → screen right.
        const double ox = x - 3.5 * s, oy = y + start - dx;
        fillRect(ox + qy0 * s, oy - qx1 * s, ox + qy1 * s, oy - qx0 * s, colour);
      }
    }
  }
}

void Canvas::fontText(const std::string& utf8, double x, double y, double scale, Align align, bool vertical,
                      const Rgb& colour, bool bold) {
  const Font* font = pictureFont(bold);
  const double cap = kCapUnits * scale, w = fontWidth(utf8, bold) * scale;
  const double start = align == Align::Left ? 0.0 : align == Align::Centre ? 0.5 * w : w;
  // Horizontal: the pen starts at x − start on the baseline half a capital
  // below y. Vertical (bottom to top): the text's x runs up the picture and
  // its y to the right, from the baseline half a capital right of x.
  const double along = vertical ? y + start : x - start;
  const int origin = int(std::floor(along)), baseline = int(std::lround((vertical ? x : y) + 0.5 * cap));
  const int passes = bold && font == pictureFont(false) ? 2 : 1;  // no bold face: the glyphs twice
  for (int pass = 0; pass < passes; ++pass)
    font->draw(utf8, along - origin + pass * 0.06 * cap, 0, cap, [&](int gx, int gy, double coverage) {
      const int px = vertical ? baseline + gy : origin + gx, py = vertical ? origin - 1 - gx : baseline + gy;
      if (px >= 0 && py >= 0 && px < w_ && py < h_) blend(px, py, colour, coverage);
    });
}

void Canvas::blend(int x, int y, const Rgb& c, double a) {
  float* p = &rgb_[(size_t(y) * w_ + x) * 3];
  for (int k = 0; k < 3; ++k) p[k] = float(p[k] + (c[k] - p[k]) * std::min(a, 1.0));
}

std::vector<unsigned char> Canvas::bytes() const {
  std::vector<unsigned char> out(rgb_.size());
  for (size_t i = 0; i < rgb_.size(); ++i) out[i] = (unsigned char)std::lround(std::clamp(rgb_[i], 0.0f, 255.0f));
  return out;
}

namespace {
void appendBytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), size_t(size));
}
}  // namespace

Status Canvas::png(std::string* out) const {
  const std::vector<unsigned char> rgb = bytes();
  out->clear();
  if (stbi_write_png_to_func(appendBytes, out, w_, h_, 3, rgb.data(), w_ * 3) == 0)
    return Status::failure("cannot encode the PNG");
  return Status::success();
}

}  // namespace morph::tools
