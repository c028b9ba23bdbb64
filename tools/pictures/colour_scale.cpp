// tools/pictures/colour_scale.cpp — the --diff colour scale (colour_scale.h).
#include "colour_scale.h"

#include <algorithm>
#include <cmath>

#include "raster_interface.h"

namespace morph::tools {

std::array<float, 3> scaleColour(double v) {
  static const float stops[MORPH_RASTER_SCALE_STOPS][3] = {{MORPH_RASTER_SCALE_0}, {MORPH_RASTER_SCALE_1},
                                                           {MORPH_RASTER_SCALE_2}, {MORPH_RASTER_SCALE_3},
                                                           {MORPH_RASTER_SCALE_4}};
  const double x = std::clamp(v, 0.0, 1.0) * (MORPH_RASTER_SCALE_STOPS - 1);
  const int i = std::min(int(x), MORPH_RASTER_SCALE_STOPS - 2);
  const float f = float(x - i);
  return {stops[i][0] + (stops[i + 1][0] - stops[i][0]) * f, stops[i][1] + (stops[i + 1][1] - stops[i][1]) * f,
          stops[i][2] + (stops[i + 1][2] - stops[i][2]) * f};
}

double drawScaleLegend(Canvas* canvas, double centre_x, double y, const std::string& caption,
                       const std::string& top, double bar_width, double bar_height, double scale) {
  const double gap = 6 * scale;
  const double caption_w = fontWidth(caption) * scale, zero_w = fontWidth("0") * scale, top_w = fontWidth(top) * scale;
  const double total = caption_w + gap + zero_w + gap + bar_width + gap + top_w;
  double x = centre_x - total / 2;
  const Rgb text{60, 60, 60};
  canvas->text(caption, x, y, scale, Align::Left, false, text);
  x += caption_w + gap;
  canvas->text("0", x, y, scale, Align::Left, false, text);
  x = std::round(x + zero_w + gap);  // whole pixels: no column blended twice at its edges
  bar_width = std::round(bar_width);
  const double bar_x = x;
  for (int i = 0; i < int(std::ceil(bar_width)); ++i) {
    const auto c = scaleColour((i + 0.5) / bar_width);
    const Rgb rgb{uint8_t(std::lround(c[0] * 255)), uint8_t(std::lround(c[1] * 255)), uint8_t(std::lround(c[2] * 255))};
    canvas->fillRect(x + i, y - bar_height / 2, std::min(x + i + 1, x + bar_width), y + bar_height / 2, rgb);
  }
  canvas->text(top, x + bar_width + gap, y, scale, Align::Left, false, text);
  return bar_x;
}

}  // namespace morph::tools
