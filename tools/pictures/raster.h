// tools/pictures/raster.h — headless rasterisation of shaded triangle meshes into an
// offscreen image on a Vulkan device (the standalone context of
// morph/vk/context.h; lavapipe by default), read back as RGBA8 pixels.
//
// One graphics pipeline (shaders/raster.vert, raster.frag): orthographic
// positions from the draw's matrix, headlight Lambert + ambient, two-sided,
// source-over blending, depth test. Colour is 8-bit UNORM, 4× multisampled
// and resolved when the device can (else 1×). All draws of one render() are
// recorded into one command buffer, submitted, and waited for.
//
// Each run of consecutive draws with the same viewport rectangle is one
// render pass drawn at the attachments' origin and copied into its place in
// the picture, so identical draws give identical pixels wherever their
// rectangle lies (a viewport offset in float would round differently).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "morph/status.h"

namespace morph::vk {
class Context;
}

namespace morph::tools {

/// Per-vertex data of one drawn shape; `normals` need not be unit length (a
/// zero normal is drawn with the ambient term only). Both the same size.
/// `values`, when not empty (one per vertex, in [0, 1]), colour the vertices
/// by the colour scale (tools/pictures/colour_scale.h) instead of the draw's
/// colour.
struct RasterMesh {
  std::vector<glm::vec3> positions, normals;
  std::vector<float> values;
};

/// One mesh drawn into one viewport rectangle.
struct RasterDraw {
  size_t mesh = 0;                     ///< index into render()'s `meshes`
  int x = 0, y = 0, width = 0, height = 0;  ///< viewport in pixels, inside the image, y down
  glm::mat4 view_proj{1.0f};           ///< world → Vulkan clip space (see camera.h)
  glm::vec3 light{0, 0, 1};            ///< unit direction towards the light (world)
  float ambient = 0.3f;                ///< in [0, 1]
  std::array<float, 4> colour{0.7f, 0.7f, 0.7f, 1.0f};  ///< RGB in [0, 1]; opacity (< 1: translucent)
  /// Clear the viewport's depth to the far plane before this draw, so that
  /// the mesh is hidden only by itself (for frames superimposed in one cell).
  bool clear_depth = false;
};

class Rasteriser {
 public:
  /// Pipeline, attachments and readback buffer for `width` × `height` pixels
  /// (each 1 … the device's maxImageDimension2D) on `context`'s device, which
  /// it borrows: `context` must outlive the rasteriser. Fails with one line if
  /// the context's queue cannot draw or the device lacks what is needed.
  static Status create(vk::Context& context, int width, int height, std::unique_ptr<Rasteriser>* out);
  ~Rasteriser();
  Rasteriser(const Rasteriser&) = delete;
  Rasteriser& operator=(const Rasteriser&) = delete;

  /// Clears the image to `background` (RGB, alpha 0), then draws `draws` in
  /// order, each run of the same rectangle starting from cleared colour and
  /// depth (so runs must not overlap): each one's mesh indexed by `indices` (3 per
  /// triangle, each < that mesh's vertex count). Writes width × height × 4
  /// bytes to `rgba`, rows top to bottom; alpha is coverage: 0 where nothing
  /// was drawn, 255 under opaque surfaces. Every mesh is uploaded at once
  /// (32 bytes per vertex per mesh, host-visible). Fails (naming the problem)
  /// on bad draws or a device error; then `rgba` is unspecified.
  Status render(const std::vector<uint32_t>& indices, const std::vector<RasterMesh>& meshes,
                const std::vector<RasterDraw>& draws, const std::array<float, 3>& background,
                std::vector<uint8_t>* rgba);

  int width() const;
  int height() const;
  /// Samples per pixel of the colour and depth attachments (4, or 1).
  int samples() const;

 private:
  Rasteriser() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace morph::tools
