// morph/vk/gpu_frames.h — whole frames evaluated on a Vulkan device and read
// back into host memory: the standalone context (morph/vk/context.h) plays
// the host of the embeddable evaluator (morph/vk/embed.h). What `morph run
// --device gpu` and the Python module's device="gpu" both call.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <glm/vec3.hpp>

#include "morph/plan.h"
#include "morph/status.h"
#include "morph/vk/context.h"

namespace morph::vk {

class GpuFrames {
 public:
  /// Opens the device of `options` (ContextOptions::device: index or name
  /// substring, empty for the default of morph/vk/context.h; validation if
  /// asked) and uploads the plan. Fails with the context's or the upload's
  /// one-line message ("no Vulkan driver found", …).
  static Status create(const Plan& plan, const ContextOptions& options, std::unique_ptr<GpuFrames>* out);
  ~GpuFrames();
  GpuFrames(const GpuFrames&) = delete;
  GpuFrames& operator=(const GpuFrames&) = delete;

  /// Evaluates at t on the device and copies the positions into `out`
  /// (plan.vertexCount() of them), within morph/vk/tolerance.h of the CPU's
  /// evaluate(plan, t, method). Not for several threads at once: one output
  /// buffer. Fails with the context's one line (a lost device, …).
  Status evaluate(float t, Evaluation method, glm::vec3* out);
  /// The device's name, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& deviceName() const;
  /// The driver's name and version (Context::driverInfo).
  std::string driverInfo() const;
  /// Validation messages seen so far (0 without ContextOptions::validation).
  uint32_t validationMessages() const;

 private:
  GpuFrames() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace morph::vk
