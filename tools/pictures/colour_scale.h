// tools/pictures/colour_scale.h — the colour scale of `morph render --diff`
// (the surfaces' per-vertex values, tools/pictures/raster.h) and its legend.
#pragma once

#include <array>
#include <string>

#include "canvas.h"

namespace morph::tools {

/// The colour at v (clamped to [0, 1]) as the surface shader computes it
/// (shaders/raster_interface.h): RGB in [0, 1].
std::array<float, 3> scaleColour(double v);

/// The legend on one line centred at (centre_x, y): `caption`, a bar of the
/// scale `bar_width` × `bar_height` pixels, 0 at its left end and `top` (the
/// value at 1) at its right, text `scale` pixels per font unit. Returns the
/// bar's left x.
double drawScaleLegend(Canvas* canvas, double centre_x, double y, const std::string& caption,
                       const std::string& top, double bar_width, double bar_height, double scale);

}  // namespace morph::tools
