// morph/vk/gpu_frames.h — whole frames evaluated on a Vulkan device and read
// back into host memory: the standalone context (morph/vk/context.h) plays
// the host of the embeddable evaluators (morph/vk/embed.h, morph/vk/rig.h).
// What `morph run --device gpu`, `morph rig --device gpu` and the Python
// module's device="gpu" call.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <glm/vec3.hpp>

#include <vector>

#include "morph/plan.h"
#include "morph/rig.h"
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

/// A face rig's frames (morph/rig.h) on a Vulkan device: the rig uploaded once
/// (RigEvaluator::upload), each frame one dispatch of the rig's kernel,
/// read back.
class GpuRigFrames {
 public:
  /// Opens the device of `options` and uploads the rig. A failure to open it
  /// reads "no Vulkan device: WHY" (what `morph rig` has always said); the
  /// others are the evaluator's and the upload's one line.
  static Status create(const Rig& rig, const ContextOptions& options, std::unique_ptr<GpuRigFrames>* out);
  ~GpuRigFrames();
  GpuRigFrames(const GpuRigFrames&) = delete;
  GpuRigFrames& operator=(const GpuRigFrames&) = delete;

  /// Evaluates the rig's kernel for `weights` (one per target) and copies
  /// the positions into `out` (rig.vertexCount() of them), within
  /// morph/vk/rig_tolerance.h of the CPU's evaluateRig. Not for several
  /// threads at once.
  Status evaluate(const std::vector<float>& weights, glm::vec3* out);
  const std::string& deviceName() const;
  std::string driverInfo() const;
  uint32_t validationMessages() const;

 private:
  GpuRigFrames() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace morph::vk
