// Many instances per dispatch (morph/vk/embed.h cmdEvaluateInstances): a plan
// set of every GPU method (and a smaller plan), instances each at its own t
// (keyed ones in every segment, t = 0 and t = 1) written by
// cmdUpdateInstances into an interleaved vertex buffer with gaps: each
// instance's vertices are cmdEvaluate's layout output bit for bit, within the
// CPU reference's tolerance (morph/vk/tolerance.h), t = 0 and 1 exact, and
// nothing else is written; a table entry out of range writes nothing out of
// range; indirect, split and descriptor-set dispatches give the same frame.
// Validation and synchronisation validation on.
#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <vector>

#include "support/gpu_support.h"  // first: volk before Vulkan's header
#include "support/gpu_reference.h"

namespace morph {
namespace {

using test::kSentinel;

// The plans of the set: every method with a GPU plan on the bent rod, then
// the uniform plan's first 200 vertices.
struct Crowd {
  std::vector<Morph> morphs;
  Plan small;
  std::vector<vk::PlanRef> refs;
};

const Crowd& crowd() {
  static const Crowd c = [] {
    Crowd c;
    const test::BentRod rod = test::bentRod();
    PlanOptions options;
    options.segments = 4;  // the keyed plan's K, which the checks below reason about (not the default)
    for (MethodId id : {MethodId::Linear, MethodId::Paper, MethodId::Uniform, MethodId::Axis, MethodId::Midpoint,
                        MethodId::Keyed}) {
      Morph m;
      EXPECT_TRUE(Morph::create(rod.pair, MethodSpec{id}, options, &m).ok());
      c.morphs.push_back(std::move(m));
    }
    const Plan& u = c.morphs[2].plan();
    c.small.records.assign(u.records.begin(), u.records.begin() + 200);
    c.small.axes.assign(u.axes.begin(), u.axes.begin() + 200);
    c.small.targets.assign(u.targets.begin(), u.targets.begin() + 200);
    for (const Morph& m : c.morphs) c.refs.push_back({&m.plan(), m.evaluation()});
    c.refs.push_back({&c.small, Evaluation::Uniform});
    return c;
  }();
  return c;
}

// A float3 position at byte 0 of a 32-byte vertex (normal and UV after it),
// from byte 4 of the buffer.
vk::VertexBufferLayout crowdLayout(size_t vertices) {
  vk::VertexBufferLayout l;
  l.offset = 4, l.stride = 32, l.position_components = 3, l.normal_offset = 12, l.normal_components = 3;
  l.size = vertices * 32;
  return l;
}

// 22 instances over the 7 plans, at times in every keyed segment and both
// ends, each 3 vertices after the one before (a gap of sentinels).
std::vector<gpu::MorphInstance> instances(const vk::GpuPlanSet& set, size_t* vertices) {
  const float ts[] = {0.0f, 0.1f, 0.3f, 0.45f, 0.6f, 0.8f, 0.99f, 1.0f, 0.25f, 0.5f, 0.75f};
  std::vector<gpu::MorphInstance> out;
  uint32_t at = 0;
  for (uint32_t i = 0; i < 22; ++i) {
    const uint32_t plan = i % set.planCount();
    out.push_back(gpu::morphInstanceAt(plan, at, ts[i % 11], set.entry(plan).segments));
    at += set.entry(plan).vertex_count + 3;
  }
  *vertices = at;
  return out;
}

class Instances : public test::ValidatedGpuTest {
 protected:
  std::vector<uint32_t> words(size_t bytes, const std::function<void(VkCommandBuffer, VkBuffer)>& record) {
    return test::sentinelWords(context_.get(), bytes, record);
  }

  // The crowd's frame by `ev`: the table written by cmdUpdateInstances, then
  // one cmdEvaluateInstances (or its indirect form, the command written on
  // the GPU by vkCmdUpdateBuffer), into a fresh buffer; its words.
  std::vector<uint32_t> frame(const vk::Evaluator& ev, const vk::GpuPlanSet& set,
                              const std::vector<gpu::MorphInstance>& table, size_t vertices, bool indirect = false) {
    vk::HostBuffer t, cmd_buffer;
    EXPECT_TRUE(context_->createHostBuffer(table.size() * 32, &t).ok());
    EXPECT_TRUE(context_->createHostBuffer(16, &cmd_buffer).ok());
    Status s;
    const vk::VertexBufferLayout layout = crowdLayout(vertices);
    std::vector<uint32_t> w = words(layout.offset + layout.size + 64, [&](VkCommandBuffer cmd, VkBuffer out) {
      vk::VertexBufferLayout l = layout;
      l.buffer = out;
      ev.cmdUpdateInstances(cmd, t.buffer, 0, table.data(), uint32_t(table.size()));
      if (!indirect) {
        s = ev.cmdEvaluateInstances(cmd, set, t.buffer, 0, uint32_t(table.size()), l);
        return;
      }
      const VkDispatchIndirectCommand dispatch{(set.maxVertexCount() + 255) / 256, uint32_t(table.size()), 1};
      vkCmdUpdateBuffer(cmd, cmd_buffer.buffer, 0, sizeof dispatch, &dispatch);
      VkBufferMemoryBarrier b{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
      b.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
      b.dstAccessMask = VK_ACCESS_INDIRECT_COMMAND_READ_BIT;
      b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
      b.buffer = cmd_buffer.buffer;
      b.size = VK_WHOLE_SIZE;
      vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT, 0, 0, nullptr, 1,
                           &b, 0, nullptr);
      s = ev.cmdEvaluateInstancesIndirect(cmd, set, t.buffer, 0, uint32_t(table.size()), cmd_buffer.buffer, 0, l);
    });
    EXPECT_TRUE(s.ok()) << s.message;
    context_->destroyHostBuffer(&t);
    context_->destroyHostBuffer(&cmd_buffer);
    return w;
  }

  // Plan `ref` at t by cmdEvaluate's layout overload, its xyz.
  std::vector<glm::vec3> single(const vk::PlanRef& ref, float t) {
    std::unique_ptr<vk::GpuPlan> gp;
    EXPECT_TRUE(evaluator_->upload(*ref.plan, &gp).ok());
    const size_t n = ref.plan->vertexCount();
    const vk::VertexBufferLayout layout = crowdLayout(n);
    const std::vector<uint32_t> w = words(layout.offset + layout.size, [&](VkCommandBuffer cmd, VkBuffer out) {
      vk::VertexBufferLayout l = layout;
      l.buffer = out;
      EXPECT_TRUE(evaluator_->cmdEvaluate(cmd, *gp, t, ref.method, l).ok());
    });
    std::vector<glm::vec3> p(n);
    for (size_t v = 0; v < n; ++v) std::memcpy(&p[v], &w[(4 + v * 32) / 4], 12);
    return p;
  }
};

TEST_F(Instances, EachInstanceIsItsPlanAtItsOwnTime) {
  if (!context_) return;
  const Crowd& c = crowd();
  std::unique_ptr<vk::GpuPlanSet> set;
  ASSERT_TRUE(evaluator_->upload(c.refs, &set).ok());
  ASSERT_EQ(set->planCount(), 7u);
  EXPECT_EQ(set->maxVertexCount(), 1298u);
  EXPECT_EQ(set->entry(5).segments, 4u);
  size_t vertices = 0;
  const std::vector<gpu::MorphInstance> table = instances(*set, &vertices);
  const std::vector<uint32_t> w = frame(*evaluator_, *set, table, vertices);
  std::vector<bool> written(w.size(), false);
  for (const gpu::MorphInstance& inst : table) {
    const vk::PlanRef& ref = c.refs[inst.plan];
    const size_t n = ref.plan->vertexCount();
    std::vector<glm::vec3> got(n);
    for (size_t v = 0; v < n; ++v) {
      const size_t word = (4 + (inst.output_vertex + v) * 32) / 4;
      std::memcpy(&got[v], &w[word], 12);
      written[word] = written[word + 1] = written[word + 2] = true;
    }
    const std::string what = "instance of plan " + std::to_string(inst.plan) + " at vertex " +
                             std::to_string(inst.output_vertex);
    const std::vector<glm::vec3> want = single(ref, inst.t);
    EXPECT_EQ(std::memcmp(got.data(), want.data(), n * 12), 0) << what << " t=" << inst.t;
    test::expectNearReference(*ref.plan, got, inst.t, ref.method, what);
  }
  size_t bad = 0;
  for (size_t i = 0; i < w.size(); ++i)
    if (!written[i] && w[i] != kSentinel && bad++ < 5) ADD_FAILURE() << "word " << i << " was written";
  EXPECT_EQ(bad, 0u);
}

TEST_F(Instances, IndirectSplitAndDescriptorSetDispatchesGiveTheSameFrame) {
  if (!context_) return;
  vk::EmbedCreateInfo info = context_->embedInfo();
  info.max_workgroups_per_dispatch = 4;  // 6 columns (256 vertices each) and 22 rows: 2 × 6 dispatches
  std::unique_ptr<vk::Evaluator> split, sets;
  ASSERT_TRUE(vk::Evaluator::create(info, &split).ok());
  info = context_->embedInfo();
  info.no_push_descriptor = true;
  ASSERT_TRUE(vk::Evaluator::create(info, &sets).ok());
  std::vector<std::vector<uint32_t>> frames;
  for (const vk::Evaluator* ev : {evaluator_.get(), split.get(), sets.get()}) {
    std::unique_ptr<vk::GpuPlanSet> set;
    ASSERT_TRUE(ev->upload(crowd().refs, &set).ok());
    size_t vertices = 0;
    const std::vector<gpu::MorphInstance> table = instances(*set, &vertices);
    ev->beginFrame();
    frames.push_back(frame(*ev, *set, table, vertices));
    if (ev == evaluator_.get()) frames.push_back(frame(*ev, *set, table, vertices, true));
  }
  EXPECT_EQ(frames[1], frames[0]) << "indirect";
  EXPECT_EQ(frames[2], frames[0]) << "split";
  EXPECT_EQ(frames[3], frames[0]) << "descriptor sets";
}

TEST_F(Instances, TableEntriesOutOfRangeWriteNothingOutOfRange) {
  // A plan index past the set writes nothing; an instance whose last 10
  // vertices fall past the layout's end writes the others and nothing past
  // (64 bytes of sentinels follow the layout); a keyed segment past the last
  // is clamped to it. (lavapipe bounds every storage-buffer access, so there
  // the output binding's range alone keeps the cut vertices out; the
  // kernel's own check is for devices without robust access.)
  if (!context_) return;
  const Crowd& c = crowd();
  std::unique_ptr<vk::GpuPlanSet> set;
  ASSERT_TRUE(evaluator_->upload(c.refs, &set).ok());
  const uint32_t n = 1298, keyed = 5;
  std::vector<gpu::MorphInstance> table = {gpu::morphInstanceAt(7, 0, 0.5f, 1),
                                           gpu::morphInstanceAt(keyed, n + 5, 0.9f, 4),
                                           gpu::morphInstanceAt(2, 2 * n + 10, 0.5f, 1)};
  gpu::MorphInstance clamped = table[1];
  table[1].segment = 9;  // past K − 1 = 3: read as 3, which 0.9 is in
  const std::vector<uint32_t> w = frame(*evaluator_, *set, table, 3 * n);  // room for 3n vertices
  const std::vector<glm::vec3> want_keyed = single(c.refs[keyed], clamped.t);
  const std::vector<glm::vec3> want_uniform = single(c.refs[2], 0.5f);
  for (size_t v = 0; v < 3 * size_t(n); ++v) {
    const uint32_t* p = &w[(4 + v * 32) / 4];
    const bool a = v >= n + 5 && v < 2 * n + 5, b = v >= 2 * n + 10;
    if (a) ASSERT_EQ(std::memcmp(p, &want_keyed[v - n - 5], 12), 0) << v;
    else if (b) ASSERT_EQ(std::memcmp(p, &want_uniform[v - 2 * n - 10], 12), 0) << v;
    else ASSERT_TRUE(p[0] == kSentinel && p[1] == kSentinel && p[2] == kSentinel) << "vertex " << v << " written";
  }
  ASSERT_EQ(w.size(), 3 * n * 8 + 1 + 16);
  for (size_t i = 3 * n * 8 + 1; i < w.size(); ++i) ASSERT_EQ(w[i], kSentinel) << "word " << i << " past the layout";
}

TEST_F(Instances, BadSetsAndCallsFailWithTheirFault) {
  if (!context_) return;
  const Crowd& c = crowd();
  std::unique_ptr<vk::GpuPlanSet> set;
  Status s = evaluator_->upload(std::vector<vk::PlanRef>{}, &set);
  EXPECT_NE(s.message.find("a plan set needs at least one plan"), std::string::npos) << s.message;
  s = evaluator_->upload({{&c.morphs[5].plan(), Evaluation::Uniform}}, &set);
  EXPECT_NE(s.message.find("plan 0: a plan of 4 segments evaluated as uniform"), std::string::npos) << s.message;
  vk::EmbedCreateInfo info = context_->embedInfo();
  info.max_binding_bytes = 8192;
  std::unique_ptr<vk::Evaluator> small;
  ASSERT_TRUE(vk::Evaluator::create(info, &small).ok());
  s = small->upload(c.refs, &set);
  EXPECT_NE(s.message.find("exceeds one storage-buffer binding (8192 bytes)"), std::string::npos) << s.message;
  ASSERT_TRUE(evaluator_->upload(c.refs, &set).ok());
  vk::HostBuffer table;
  ASSERT_TRUE(context_->createHostBuffer(64, &table).ok());
  const std::vector<uint32_t> w = words(4 + 32 * 2000, [&](VkCommandBuffer cmd, VkBuffer out) {
    vk::VertexBufferLayout l = crowdLayout(2000);
    l.buffer = out;
    s = evaluator_->cmdEvaluateInstances(cmd, *set, table.buffer, 4, 2, l);
    EXPECT_NE(s.message.find("instance table needs a buffer and an offset that is a multiple of"), std::string::npos)
        << s.message;
    l.stride = 8;
    s = evaluator_->cmdEvaluateInstances(cmd, *set, table.buffer, 0, 2, l);
    EXPECT_NE(s.message.find("stride 8 is too small"), std::string::npos) << s.message;
  });
  EXPECT_EQ(std::count(w.begin(), w.end(), kSentinel), std::ptrdiff_t(w.size())) << "something was recorded";
  context_->destroyHostBuffer(&table);
}

}  // namespace
}  // namespace morph
