// python/src/device.cpp — see device.h.
#include "device.h"

#include <pybind11/pybind11.h>

#include "morph/vk/rig_tolerance.h"
#include "morph/vk/tolerance.h"

namespace morph::python {

void checkDeviceName(const std::string& device) {
  if (device != "cpu" && device != "gpu" && device != "auto")
    throw pybind11::value_error("device must be cpu, gpu or auto (got '" + device + "')");
}

void checkDevice(const std::string& device, const MethodSpec& method) {
  checkDeviceName(device);
  if (device == "gpu" && !method.hasGpuPlan())
    throw pybind11::value_error(std::string("method ") + method.name() +
                                " runs on the CPU only (a sparse solve per frame): use device \"cpu\" or \"auto\"");
}

vk::ContextOptions contextOptions(bool validation) {
  vk::ContextOptions options;
  options.validation = validation;
  options.sync_validation = validation;
  return options;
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

std::vector<double> gpuRigBounds(const Rig& rig, const std::vector<float>& weights) {
  const RigCsr csr = rigVertexMajor(rig);
  std::vector<double> bounds(rig.vertexCount());
  for (uint32_t v = 0; v < bounds.size(); ++v)
    bounds[v] = vk::gpuRigTolerance(csr, rig.neutral[v], v, weights.data(), rig.method, vk::RigKernel::Arc);
  return bounds;
}

}  // namespace morph::python
