// morph/vk/gpu_frames.h: the evaluator on a standalone context, one host
// buffer of vec4 positions read back after each frame.
#include "morph/vk/gpu_frames.h"

#include "morph/vk/embed.h"

namespace morph::vk {

struct GpuFrames::Impl {
  std::unique_ptr<Context> context;
  std::unique_ptr<Evaluator> evaluator;
  std::unique_ptr<GpuPlan> plan;
  HostBuffer output;
  size_t count = 0;
  ~Impl() {
    plan.reset();
    evaluator.reset();
    if (context) context->destroyHostBuffer(&output);
  }
};

Status GpuFrames::create(const Plan& plan, const ContextOptions& options, std::unique_ptr<GpuFrames>* out) {
  std::unique_ptr<GpuFrames> g(new GpuFrames());
  g->impl_ = std::make_unique<Impl>();
  Impl& m = *g->impl_;
  if (Status s = Context::create(options, &m.context); !s) return s;
  if (Status s = Evaluator::create(m.context->embedInfo(), &m.evaluator); !s) return s;
  if (Status s = m.evaluator->upload(plan, &m.plan); !s) return s;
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
uint32_t GpuFrames::validationMessages() const { return impl_->context->validationMessages(); }

}  // namespace morph::vk
