// tests/support/validated_context.h — the GPU tests' device: the default
// Vulkan device (lavapipe, or MORPH_DEVICE) with the Khronos validation layer
// and synchronisation validation on. Without a device the calling test skips,
// unless MORPH_REQUIRE_GPU is set (CI sets it): then it fails.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

#include "morph/vk/context.h"

namespace morph {

/// Call from a fixture's SetUp(); *out stays empty when the test skips or
/// fails. Check context->validationMessages() == 0 in TearDown().
inline void openValidatedContext(std::unique_ptr<vk::Context>* out) {
  vk::ContextOptions options;
  options.validation = true;
  options.sync_validation = true;
  Status s = vk::Context::create(options, out);
  if (!s) {
    out->reset();
    if (std::getenv("MORPH_REQUIRE_GPU")) FAIL() << "MORPH_REQUIRE_GPU is set: " << s.message;
    GTEST_SKIP() << "no Vulkan device: " << s.message;
  }
}

}  // namespace morph
