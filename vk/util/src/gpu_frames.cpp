// morph/vk/gpu_frames.h: the evaluators on a standalone context, one host
// buffer of vec4 positions read back after each frame.
#include "morph/vk/gpu_frames.h"

#include <algorithm>

#include "morph/vk/embed.h"
#include "morph/vk/rig.h"

namespace morph::vk {
namespace {

// The context, its evaluator and the readback buffer both kinds of frames use.
struct Host {
  std::unique_ptr<Context> context;
  std::unique_ptr<Evaluator> evaluator;
  HostBuffer output;
  size_t count = 0;

  Status open(const ContextOptions& options, const char* context_prefix) {
    if (Status s = Context::create(options, &context); !s) return Status::failure(context_prefix + s.message);
    return Evaluator::create(context->embedInfo(), &evaluator);
  }
  // The output for `n` vertices (at least one vec4: a buffer may not be empty).
  Status allocate(size_t n) {
    count = n;
    return context->createHostBuffer(std::max<size_t>(n, 1) * 16, &output);
  }
  // Records with `record` into `output`, waits and copies the positions out.
  Status run(const std::function<void(VkCommandBuffer)>& record, glm::vec3* out) {
    if (Status s = context->submitAndWait(record); !s) return s;
    const float* f = static_cast<const float*>(output.mapped);
    for (size_t i = 0; i < count; ++i) out[i] = glm::vec3(f[4 * i], f[4 * i + 1], f[4 * i + 2]);
    return Status::success();
  }
  // The output first; the evaluator's objects are the owner's, released before.
  void close() {
    evaluator.reset();
    if (context) context->destroyHostBuffer(&output);
  }
};

}  // namespace

struct GpuFrames::Impl {
  Host host;
  std::unique_ptr<GpuPlan> plan;
  ~Impl() {
    plan.reset();
    host.close();
  }
};

Status GpuFrames::create(const Plan& plan, const ContextOptions& options, std::unique_ptr<GpuFrames>* out) {
  std::unique_ptr<GpuFrames> g(new GpuFrames());
  g->impl_ = std::make_unique<Impl>();
  Impl& m = *g->impl_;
  if (Status s = m.host.open(options, ""); !s) return s;
  if (Status s = m.host.evaluator->upload(plan, &m.plan); !s) return s;
  if (Status s = m.host.context->finishUpload(*m.host.evaluator, m.plan.get()); !s) return s;
  if (Status s = m.host.allocate(plan.vertexCount()); !s) return s;
  *out = std::move(g);
  return Status::success();
}

GpuFrames::~GpuFrames() = default;

Status GpuFrames::evaluate(float t, Evaluation method, glm::vec3* out) {
  Impl& m = *impl_;
  return m.host.run(
      [&](VkCommandBuffer cmd) { m.host.evaluator->cmdEvaluate(cmd, *m.plan, t, method, m.host.output.buffer, 0); },
      out);
}

const std::string& GpuFrames::deviceName() const { return impl_->host.context->deviceName(); }
std::string GpuFrames::driverInfo() const { return impl_->host.context->driverInfo(); }
uint32_t GpuFrames::validationMessages() const { return impl_->host.context->validationMessages(); }

struct GpuRigFrames::Impl {
  Host host;
  std::unique_ptr<RigEvaluator> rig_evaluator;
  std::unique_ptr<GpuRig> rig;
  ~Impl() {
    rig.reset();
    rig_evaluator.reset();
    host.close();
  }
};

Status GpuRigFrames::create(const Rig& rig, const ContextOptions& options, std::unique_ptr<GpuRigFrames>* out) {
  std::unique_ptr<GpuRigFrames> g(new GpuRigFrames());
  g->impl_ = std::make_unique<Impl>();
  Impl& m = *g->impl_;
  if (Status s = m.host.open(options, "no Vulkan device: "); !s) return s;
  if (Status s = RigEvaluator::create(*m.host.evaluator, &m.rig_evaluator); !s) return s;
  if (Status s = m.rig_evaluator->upload(rig, &m.rig); !s) return s;
  if (Status s = m.host.context->finishUpload(*m.rig_evaluator, m.rig.get()); !s) return s;
  if (Status s = m.host.allocate(rig.vertexCount()); !s) return s;
  *out = std::move(g);
  return Status::success();
}

GpuRigFrames::~GpuRigFrames() = default;

Status GpuRigFrames::evaluate(const std::vector<float>& weights, glm::vec3* out) {
  Impl& m = *impl_;
  return m.host.run(
      [&](VkCommandBuffer cmd) { m.rig_evaluator->cmdEvaluate(cmd, *m.rig, weights.data(), m.host.output.buffer, 0); },
      out);
}

const std::string& GpuRigFrames::deviceName() const { return impl_->host.context->deviceName(); }
std::string GpuRigFrames::driverInfo() const { return impl_->host.context->driverInfo(); }
uint32_t GpuRigFrames::validationMessages() const { return impl_->host.context->validationMessages(); }

}  // namespace morph::vk
