// python/src/device.cpp — see device.h.
#include "device.h"

#include <pybind11/pybind11.h>

#include "morph/vk/tolerance.h"

namespace morph::python {

void checkDevice(const std::string& device, const MethodSpec& method) {
  if (device != "cpu" && device != "gpu" && device != "auto")
    throw pybind11::value_error("device must be cpu, gpu or auto (got '" + device + "')");
  if (device == "gpu" && !method.hasGpuPlan())
    throw pybind11::value_error(std::string("method ") + method.name() +
                                " runs on the CPU only (a sparse solve per frame): use device \"cpu\" or \"auto\"");
}

Status FrameDevice::open(const std::string& device, const Morph& morph, bool validation) {
  std::lock_guard<std::mutex> lock(mutex_);
  requested_ = device;
  if (device == "cpu") return Status::success();
  if (!morph.method().hasGpuPlan()) {
    fallback_ = std::string("method ") + morph.method().name() + " runs on the CPU only";
    return Status::success();
  }
  vk::ContextOptions options;
  options.validation = validation;
  options.sync_validation = validation;
  if (Status s = vk::GpuFrames::create(morph.plan(), options, &gpu_); !s) {
    gpu_.reset();
    if (device == "gpu") return Status::failure("device gpu: " + s.message);
    fallback_ = s.message;
  }
  return Status::success();
}

Status FrameDevice::frame(const Morph& morph, float t, glm::vec3* out) const {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (gpu_) {
      const Status s = gpu_->evaluate(t, morph.evaluation(), out);
      if (s) return s;
      if (requested_ == "gpu") return Status::failure("device gpu: " + s.message);
      messages_ = gpu_->validationMessages();
      gpu_.reset();
      fallback_ = s.message;
    }
  }
  morph.frame(t, out);
  return Status::success();
}

std::string FrameDevice::device() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return gpu_ ? "gpu" : "cpu";
}

std::string FrameDevice::info() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (gpu_) return "gpu: " + gpu_->deviceName() + " (" + gpu_->driverInfo() + ")";
  return fallback_.empty() ? std::string("cpu") : "cpu (device auto: " + fallback_ + ")";
}

uint32_t FrameDevice::validationMessages() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return gpu_ ? gpu_->validationMessages() : messages_;
}

std::vector<double> gpuBounds(const Morph& morph, float t) {
  const Plan& plan = morph.plan();
  const size_t n = plan.vertexCount();
  std::vector<double> bounds(n, 0.0);
  if (!(t > 0.0f && t < 1.0f)) return bounds;
  const Evaluation m = morph.evaluation();
  const size_t first = m == Evaluation::Keyed ? gpu::morphKeyedSegment(t, plan.segments) * n : 0;
  for (size_t i = 0; i < n; ++i) bounds[i] = vk::gpuTolerance(plan.records[first + i], plan.targets[i], m, t);
  return bounds;
}

}  // namespace morph::python
