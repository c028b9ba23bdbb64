// tests/examples/png_stats.cpp — what tests/examples/morph_draw.sh checks in
// the example's pictures, measured with stb_image (not with the code that
// drew them). For each PNG: one line
//
//   FILE WIDTH HEIGHT COVERED SHADES TOP BOTTOM CHANGED JUMPS
//
// COVERED: pixels that differ from the top-left pixel (the background);
// SHADES: distinct red values among them; TOP, BOTTOM: the first and last
// rows holding one (-1 when none); CHANGED: pixels that differ from the
// previous file's (-1 for the first file, or when the sizes differ); JUMPS:
// pairs of covered pixels, side by side or one above the other, whose red
// differs by more than 32 (a smoothly lit surface has few). Exit 1
// when a file does not decode or the corners differ (no plain background).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>
#include <vector>

// The decoder from Debian's libstb-dev, compiled here (static: no clash).
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#include <stb/stb_image.h>

int main(int argc, char** argv) {
  std::vector<unsigned char> previous;
  int pw = 0, ph = 0;
  for (int a = 1; a < argc; ++a) {
    int w = 0, h = 0, channels = 0;
    unsigned char* data = stbi_load(argv[a], &w, &h, &channels, 4);
    if (!data) {
      std::fprintf(stderr, "%s: cannot decode (%s)\n", argv[a], stbi_failure_reason());
      return 1;
    }
    const std::vector<unsigned char> rgba(data, data + size_t(w) * h * 4);
    stbi_image_free(data);
    auto pixel = [&](int x, int y) { return &rgba[(size_t(y) * w + x) * 4]; };
    for (const unsigned char* corner : {pixel(w - 1, 0), pixel(0, h - 1), pixel(w - 1, h - 1)})
      if (std::memcmp(corner, pixel(0, 0), 4) != 0) {
        std::fprintf(stderr, "%s: the corners differ: no plain background\n", argv[a]);
        return 1;
      }
    long covered = 0, changed = -1, jumps = 0;
    int top = -1, bottom = -1;
    std::set<unsigned char> shades;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (std::memcmp(pixel(x, y), pixel(0, 0), 4) != 0) {
          ++covered;
          shades.insert(pixel(x, y)[0]);
          if (top < 0) top = y;
          bottom = y;
          for (const unsigned char* next : {x + 1 < w ? pixel(x + 1, y) : nullptr, y + 1 < h ? pixel(x, y + 1) : nullptr})
            if (next && std::memcmp(next, pixel(0, 0), 4) != 0 && std::abs(int(next[0]) - int(pixel(x, y)[0])) > 32) ++jumps;
        }
    if (pw == w && ph == h) {
      changed = 0;
      for (size_t i = 0; i < rgba.size(); i += 4) changed += std::memcmp(&rgba[i], &previous[i], 4) != 0;
    }
    std::printf("%s %d %d %ld %zu %d %d %ld %ld\n", argv[a], w, h, covered, shades.size(), top, bottom, changed, jumps);
    previous = rgba;
    pw = w, ph = h;
  }
  return 0;
}
