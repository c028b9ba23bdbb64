#include "gpu_frames.h"

#include "morph/vk/context.h"
#include "morph/vk/embed.h"

namespace morph::tools {

struct GpuFrames::Impl {
  std::unique_ptr<vk::Context> context;
  std::unique_ptr<vk::Evaluator> evaluator;
  std::unique_ptr<vk::GpuPlan> plan;
  vk::HostBuffer output;
  size_t count = 0;
  ~Impl() {
    plan.reset();
    evaluator.reset();
    if (context) context->destroyHostBuffer(&output);
  }
};

Status GpuFrames::create(const Plan& plan, const std::string& device, std::unique_ptr<GpuFrames>* out) {
  std::unique_ptr<GpuFrames> g(new GpuFrames());
  g->impl_ = std::make_unique<Impl>();
  Impl& m = *g->impl_;
  vk::ContextOptions options;
  options.device = device;
  if (Status s = vk::Context::create(options, &m.context); !s) return s;
  if (Status s = vk::Evaluator::create(m.context->embedInfo(), &m.evaluator); !s) return s;
  if (Status s = m.evaluator->upload(plan, &m.plan); !s) return s;
  if (Status s = m.context->finishUpload(*m.evaluator, m.plan.get()); !s) return s;
  m.count = plan.vertexCount();
  if (Status s = m.context->createHostBuffer(m.count * 16, &m.output); !s) return s;
  *out = std::move(g);
  return Status::success();
}

GpuFrames::~GpuFrames() = default;

Status GpuFrames::evaluate(float t, Evaluation method, glm::vec3* out) {
  Impl& m = *impl_;
  if (Status s = m.context->submitAndWait([&](VkCommandBuffer cmd) {
        m.evaluator->cmdEvaluate(cmd, *m.plan, t, method, m.output.buffer, 0);
      });
      !s)
    return s;
  const float* f = static_cast<const float*>(m.output.mapped);
  for (size_t i = 0; i < m.count; ++i) out[i] = glm::vec3(f[4 * i], f[4 * i + 1], f[4 * i + 2]);
  return Status::success();
}

const std::string& GpuFrames::deviceName() const { return impl_->context->deviceName(); }
std::string GpuFrames::driverInfo() const { return impl_->context->driverInfo(); }

}  // namespace morph::tools
