// Interleaved output (morph/vk/vertex_layout.h): cmdEvaluate and cmdNormals
// into a host-style vertex buffer (position, normal, UV … in one stride, float3
// or float4, at offsets that are no multiple of minStorageBufferOffsetAlignment)
// write the vec4 overloads' values bit for bit, within the CPU reference's
// tolerance, and no other byte; checkLayout refuses bad layouts with a message
// and nothing is recorded. Validation and synchronisation validation on.
#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <vector>

#include "support/gpu_support.h"  // first: volk before Vulkan's header
#include "support/gpu_reference.h"

namespace morph {
namespace {

using test::kSentinel;

// Every method with a GPU plan, made on the bent rod once.
const std::vector<Morph>& morphs() {
  static const std::vector<Morph> all = [] {
    const test::BentRod rod = test::bentRod();
    std::vector<Morph> out;
    for (MethodId id : {MethodId::Linear, MethodId::Paper, MethodId::Uniform, MethodId::Axis, MethodId::Midpoint,
                        MethodId::Keyed}) {
      Morph m;
      EXPECT_TRUE(Morph::create(rod.pair, MethodSpec{id}, PlanOptions{}, &m).ok());
      out.push_back(std::move(m));
    }
    return out;
  }();
  return all;
}

// The three layouts: position, normal and UV in 32 bytes; a float4 position
// at byte 8 of 36, from byte 4; bare float3 positions from byte 12.
std::vector<vk::VertexBufferLayout> layouts(size_t n) {
  vk::VertexBufferLayout a, b, c;
  a.stride = 32, a.position_components = 3, a.normal_offset = 12, a.normal_components = 3;
  b.offset = 4, b.stride = 36, b.position_offset = 8, b.position_components = 4;
  c.offset = 12, c.stride = 12, c.position_components = 3;
  std::vector<vk::VertexBufferLayout> all = {a, b, c};
  for (auto& l : all) l.size = n * l.stride + 64;  // 64 bytes of sentinels past the last vertex
  return all;
}

class Interleaved : public test::ValidatedGpuTest {
 protected:
  std::vector<uint32_t> words(size_t bytes, const std::function<void(VkCommandBuffer, VkBuffer)>& record) {
    return test::sentinelWords(context_.get(), bytes, record);
  }

  // The vec4 overload's xyz of `plan` at t.
  std::vector<glm::vec3> vec4Frame(const vk::GpuPlan& gp, float t, Evaluation m) {
    const size_t n = gp.vertexCount();
    const std::vector<uint32_t> w = test::recordedWords(
        context_.get(), n, [&](VkCommandBuffer cmd, VkBuffer out) { evaluator_->cmdEvaluate(cmd, gp, t, m, out, 0); });
    std::vector<glm::vec3> p(n);
    for (size_t i = 0; i < n; ++i) std::memcpy(&p[i], &w[4 * i], 12);
    return p;
  }
};

// The attribute at `at` (3 floats) of every vertex; marks its words (and the
// fourth, checked to be `w`, with 4 components) in `written`.
std::vector<glm::vec3> attribute(const std::vector<uint32_t>& w, const vk::VertexBufferLayout& l, size_t n,
                                 uint32_t at, uint32_t components, float want_w, std::vector<bool>* written) {
  std::vector<glm::vec3> out(n);
  for (size_t v = 0; v < n; ++v) {
    const size_t word = (l.offset + v * l.stride + at) / 4;
    std::memcpy(&out[v], &w[word], 12);
    for (uint32_t c = 0; c < components; ++c) (*written)[word + c] = true;
    if (components == 4) EXPECT_EQ(reinterpret_cast<const float&>(w[word + 3]), want_w) << "vertex " << v;
  }
  return out;
}

// Every word not in `written` still holds the sentinel.
void expectUntouched(const std::vector<uint32_t>& w, const std::vector<bool>& written) {
  size_t bad = 0;
  for (size_t i = 0; i < w.size(); ++i)
    if (!written[i] && w[i] != kSentinel && bad++ < 5) ADD_FAILURE() << "word " << i << " was written";
  EXPECT_EQ(bad, 0u);
}

TEST_F(Interleaved, EveryMethodWritesTheVec4PositionsIntoEachLayout) {
  if (!context_) return;
  for (const Morph& m : morphs()) {
    const Plan& plan = m.plan();
    const size_t n = plan.vertexCount();
    std::unique_ptr<vk::GpuPlan> gp;
    ASSERT_TRUE(evaluator_->upload(plan, &gp).ok());
    for (const vk::VertexBufferLayout& layout : layouts(n))
      for (float t : {0.0f, 0.3f, 0.7f, 1.0f}) {
        const std::string what = std::string(m.method().name()) + " stride " + std::to_string(layout.stride);
        Status s;
        const std::vector<uint32_t> w = words(layout.offset + layout.size, [&](VkCommandBuffer cmd, VkBuffer out) {
          vk::VertexBufferLayout l = layout;
          l.buffer = out;
          s = evaluator_->cmdEvaluate(cmd, *gp, t, m.evaluation(), l);
        });
        ASSERT_TRUE(s.ok()) << s.message;
        std::vector<bool> written(w.size(), false);
        const std::vector<glm::vec3> got =
            attribute(w, layout, n, layout.position_offset, layout.position_components, 1.0f, &written);
        expectUntouched(w, written);
        const std::vector<glm::vec3> want = vec4Frame(*gp, t, m.evaluation());
        EXPECT_EQ(std::memcmp(got.data(), want.data(), n * 12), 0) << what << " t=" << t;
        test::expectNearReference(plan, got, t, m.evaluation(), what);
      }
  }
}

TEST_F(Interleaved, NormalsPassWritesTheVec4NormalsBesideThePositions) {
  if (!context_) return;
  const test::BentRod rod = test::bentRod();
  const size_t n = rod.plan.vertexCount();
  std::unique_ptr<vk::GpuPlan> gp;
  std::unique_ptr<vk::GpuTopology> topology;
  ASSERT_TRUE(evaluator_->upload(rod.plan, &gp).ok());
  ASSERT_TRUE(evaluator_->uploadTopology(n, rod.pair.triangles, &topology).ok());
  const std::vector<uint32_t> vec4 = test::recordedWords(context_.get(), 2 * n, [&](VkCommandBuffer cmd, VkBuffer out) {
    evaluator_->cmdEvaluate(cmd, *gp, 0.6f, Evaluation::Uniform, out, 0);
    evaluator_->cmdNormals(cmd, *topology, out, 0, out, n * 16);
  });
  vk::VertexBufferLayout wide = layouts(n)[0];  // float3 position and normal, then UV
  wide.offset = 8, wide.stride = 48, wide.position_offset = 16, wide.position_components = 4, wide.normal_offset = 0,
  wide.normal_components = 4, wide.size = n * 48 + 64;
  for (const vk::VertexBufferLayout& layout : {layouts(n)[0], wide}) {
    Status s1, s2;
    const std::vector<uint32_t> w = words(layout.offset + layout.size, [&](VkCommandBuffer cmd, VkBuffer out) {
      vk::VertexBufferLayout l = layout;
      l.buffer = out;
      s1 = evaluator_->cmdEvaluate(cmd, *gp, 0.6f, Evaluation::Uniform, l);
      s2 = evaluator_->cmdNormals(cmd, *topology, l);
    });
    ASSERT_TRUE(s1.ok() && s2.ok()) << s1.message << s2.message;
    std::vector<bool> written(w.size(), false);
    attribute(w, layout, n, layout.position_offset, layout.position_components, 1.0f, &written);
    const std::vector<glm::vec3> normals =
        attribute(w, layout, n, layout.normal_offset, layout.normal_components, 0.0f, &written);
    expectUntouched(w, written);
    size_t bad = 0;
    for (size_t v = 0; v < n; ++v)
      if (std::memcmp(&normals[v], &vec4[4 * (n + v)], 12) != 0 && bad++ < 5)
        ADD_FAILURE() << "stride " << layout.stride << " vertex " << v << ": not the vec4 pass's normal";
    EXPECT_EQ(bad, 0u);
  }
}

TEST_F(Interleaved, SmallBindingsOneWorkgroupAndDescriptorSetsGiveTheSameFrame) {
  // A keyed plan of 4 segments through 8 KiB bindings (chunks of 128
  // vertices, each output binding from the aligned byte below its first
  // vertex) and one workgroup per dispatch; then the descriptor-set fallback.
  if (!context_) return;
  const Morph& keyed = morphs().back();
  ASSERT_EQ(keyed.evaluation(), Evaluation::Keyed);
  const Plan& plan = keyed.plan();
  const size_t n = plan.vertexCount();
  vk::EmbedCreateInfo info = context_->embedInfo();
  info.max_binding_bytes = 8192;
  info.max_workgroups_per_dispatch = 1;
  std::unique_ptr<vk::Evaluator> small, sets;
  ASSERT_TRUE(vk::Evaluator::create(info, &small).ok());
  info = context_->embedInfo();
  info.no_push_descriptor = true;
  ASSERT_TRUE(vk::Evaluator::create(info, &sets).ok());
  for (float t : {0.2f, 0.45f, 0.9f}) {
    std::vector<std::vector<uint32_t>> frames;
    for (const vk::Evaluator* ev : {evaluator_.get(), small.get(), sets.get()}) {
      std::unique_ptr<vk::GpuPlan> gp;
      ASSERT_TRUE(ev->upload(plan, &gp).ok());
      const vk::VertexBufferLayout layout = layouts(n)[1];
      ev->beginFrame();
      Status s;
      frames.push_back(words(layout.offset + layout.size, [&](VkCommandBuffer cmd, VkBuffer out) {
        vk::VertexBufferLayout l = layout;
        l.buffer = out;
        s = ev->cmdEvaluate(cmd, *gp, t, Evaluation::Keyed, l);
      }));
      ASSERT_TRUE(s.ok()) << s.message;
    }
    EXPECT_EQ(frames[1], frames[0]) << "chunked, t=" << t;
    EXPECT_EQ(frames[2], frames[0]) << "descriptor sets, t=" << t;
  }
}

TEST_F(Interleaved, BadLayoutsFailWithTheirFaultAndRecordNothing) {
  if (!context_) return;
  const test::BentRod rod = test::bentRod();
  const uint32_t n = uint32_t(rod.plan.vertexCount());
  std::unique_ptr<vk::GpuPlan> gp;
  std::unique_ptr<vk::GpuTopology> topology;
  ASSERT_TRUE(evaluator_->upload(rod.plan, &gp).ok());
  ASSERT_TRUE(evaluator_->uploadTopology(n, rod.pair.triangles, &topology).ok());
  struct Case {
    const char* message;
    std::function<void(vk::VertexBufferLayout*)> change;
    bool normals;
  };
  const std::vector<Case> cases = {
      {"stride 20 is too small for the normal (bytes 12-23)", [](auto* l) { l->stride = 20; }, false},
      {"stride 8 is too small for the position (bytes 0-11)", [](auto* l) { l->stride = 8; }, false},
      {"the position (bytes 0-11) and the normal (bytes 8-19) overlap", [](auto* l) { l->normal_offset = 8; }, false},
      {"are too small for 1298 vertices of stride 32 (41516 bytes)", [](auto* l) { l->size = 41515; }, false},
      {"offset 2 is not a multiple of 4", [](auto* l) { l->offset = 2; }, false},
      {"stride 30 is not a multiple of 4", [](auto* l) { l->stride = 30; }, false},
      {"position_offset 6 is not a multiple of 4", [](auto* l) { l->position_offset = 6; }, false},
      {"position_components 2 is neither 3 nor 4", [](auto* l) { l->position_components = 2; }, false},
      {"no buffer", [](auto* l) { l->buffer = VK_NULL_HANDLE; }, false},
      {"no normal (normal_components is 0)", [](auto* l) { l->normal_components = 0; }, true},
      {"(41528 bytes)", [](auto* l) { l->size = 41527; }, true},  // the normal ends 12 bytes later
  };
  for (const Case& c : cases) {
    Status s1 = Status::success(), s2 = Status::success();
    const std::vector<uint32_t> w = words(64 + n * 32, [&](VkCommandBuffer cmd, VkBuffer out) {
      vk::VertexBufferLayout l = layouts(n)[0];
      l.buffer = out;
      l.normal_components = 3, l.normal_offset = 12;
      l.size = n * 32 + 64;
      c.change(&l);
      if (c.normals) s2 = evaluator_->cmdNormals(cmd, *topology, l);
      else s1 = evaluator_->cmdEvaluate(cmd, *gp, 0.5f, Evaluation::Uniform, l);
    });
    const Status& s = c.normals ? s2 : s1;
    ASSERT_FALSE(s.ok()) << c.message;
    EXPECT_NE(s.message.find(c.message), std::string::npos) << s.message;
    EXPECT_NE(s.message.find(evaluator_->deviceName() + ": vertex layout: "), std::string::npos) << s.message;
    EXPECT_EQ(std::count(w.begin(), w.end(), kSentinel), std::ptrdiff_t(w.size())) << "recorded for " << c.message;
  }
}

}  // namespace
}  // namespace morph
