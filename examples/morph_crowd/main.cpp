// examples/morph_crowd/main.cpp — a crowd: 64 members of one morph, each at its
// own t, evaluated by ONE recorded call (Evaluator::cmdEvaluateInstances) from
// an instance table in a buffer, straight into the host's vertex buffer
// (float3 positions, stride 12), then drawn: one command buffer per frame.
// The host's Vulkan (instance, device, attachments, pipeline) is
// ../morph_draw/renderer.h, as in morph_draw, whose main.cpp explains lending
// the device; this file shows what a crowd adds.
//
//   morph_crowd [--validate] [-o DIR] [FROM TO]
//   (default: morph_draw's two arms; DIR: the current folder)
//
// --validate: the Khronos validation layer with synchronisation validation; any
// message it prints makes the exit status 1. Bad input: one line, exit 1;
// usage errors exit 2.
#include "renderer.h"

#include <cmath>
#include <filesystem>
#include <memory>

#include "crowd_frag.h"  // kCrowdVert, kCrowdFrag: SPIR-V compiled at build time
#include "crowd_vert.h"
#include "morph/io.h"
#include "morph/morph.h"
#include "morph/plan_layout.h"
#include "morph/vk/embed.h"

namespace {

constexpr uint32_t kFrames = 4, kColumns = 8, kMembers = kColumns * kColumns;

// Member i's t in frame f: a wave across the crowd, every member somewhere else on its way.
float memberTime(uint32_t i, uint32_t f) {
  const float phase = float(i) / kMembers + float(f) / kFrames;
  return 0.5f - 0.5f * std::cos(6.2831853f * phase);
}

}  // namespace

int main(int argc, char** argv) {
  program = "morph_crowd";
  bool validate = false;
  std::string out = ".", paths[2] = {MORPH_CROWD_FROM, MORPH_CROWD_TO};
  int given = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--validate") validate = true;
    else if (arg == "-o" && i + 1 < argc) out = argv[++i];
    else if (arg[0] != '-' && given < 2) paths[given++] = arg;
    else given = 3;
  }
  if (given % 2) {
    std::fprintf(stderr, "usage: morph_crowd [--validate] [-o DIR] [FROM TO]\n");
    return 2;
  }
  morph::Mesh from, to;
  morph::MeshPair pair;
  morph::Morph m;
  morph::Status s = morph::readMesh(paths[0], &from);
  if (s) s = morph::readMesh(paths[1], &to);
  if (s) s = morph::validatePair(from, to, &pair);
  if (s) s = morph::Morph::create(pair, morph::defaultMethod(), {}, &m);
  if (!s) die(s.message);
  const uint32_t V = uint32_t(pair.vertexCount());

  createInstance(validate);
  const uint32_t family = createDevice(true);
  VkQueue queue;
  vkGetDeviceQueue(device, family, 0, &queue);
  morph::vk::EmbedCreateInfo info{};
  info.instance = instance;
  info.physical_device = gpu;
  info.device = device;
  info.queue_family = family;
  info.get_instance_proc_addr = vkGetInstanceProcAddr;
  std::unique_ptr<morph::vk::Evaluator> evaluator;
  std::unique_ptr<morph::vk::GpuPlanSet> plans;  // every plan the crowd uses (here one), in one buffer
  destroy.push_back([&] { plans.reset(), evaluator.reset(); });
  s = morph::vk::Evaluator::create(info, &evaluator);
  if (s) s = evaluator->upload({{&m.plan(), m.evaluation()}}, &plans);
  if (!s) die(s.message);

  // The host's buffers: the crowd's vertices (member i's at vertex i·V), which
  // morph writes (storage) and the draw reads (vertex); the instance table,
  // which cmdUpdateInstances writes (transfer) and the dispatch reads (storage).
  const VkBufferUsageFlags vertex_usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
  morph::vk::VertexBufferLayout layout{};
  layout.size = VkDeviceSize(12) * V * kMembers;
  layout.buffer = createBuffer(layout.size, vertex_usage, kDeviceLocal).buffer;
  layout.stride = 12;  // float3 positions, packed
  layout.position_components = 3;
  const VkDeviceSize table_bytes = sizeof(morph::gpu::MorphInstance) * kMembers;
  const VkBuffer table = createBuffer(table_bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                      kDeviceLocal).buffer;
  const Buffer indices = createBuffer(12 * pair.triangles.size(), VK_BUFFER_USAGE_INDEX_BUFFER_BIT, kHostVisible);
  std::memcpy(indices.mapped, pair.triangles.data(), 12 * pair.triangles.size());

  // The draw: position at location 0 (stride 12); the grid cell from gl_InstanceIndex.
  const Target target = createTarget();
  struct {
    glm::mat4 view_proj;
    glm::vec4 cell;  // columns, spacing
  } push;
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const std::vector<glm::vec3>* shape : {&pair.from, &pair.to})
    for (const glm::vec3& p : *shape) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const float spacing = 1.2f * std::fmax(hi.x - lo.x, hi.z - lo.z), half = 0.5f * (kColumns - 1) * spacing;
  push.view_proj = camera(lo - glm::vec3(half, 0, half), hi + glm::vec3(half, 0, half));
  push.cell = glm::vec4(kColumns, spacing, 0, 0);
  const VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof push};
  VkPipelineLayoutCreateInfo li{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO, nullptr, 0, 0, nullptr, 1, &range};
  VkPipelineLayout pipeline_layout;
  VK(vkCreatePipelineLayout(device, &li, nullptr, &pipeline_layout));
  destroy.push_back([pipeline_layout] { vkDestroyPipelineLayout(device, pipeline_layout, nullptr); });
  const VkVertexInputBindingDescription binding{0, layout.stride, VK_VERTEX_INPUT_RATE_VERTEX};
  const VkVertexInputAttributeDescription position{0, 0, VK_FORMAT_R32G32B32_SFLOAT, layout.position_offset};
  const VkPipelineVertexInputStateCreateInfo input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO, nullptr,
                                                   0, 1, &binding, 1, &position};
  const VkPipeline pipeline =
      createPipeline(pipeline_layout, {kCrowdVert, sizeof kCrowdVert}, {kCrowdFrag, sizeof kCrowdFrag}, input);

  const Frame frame = createFrame(family);  // one command buffer and its fence, re-recorded each frame
  const VkCommandBuffer cmd = frame.cmd;
  std::filesystem::create_directories(out);

  morph::gpu::MorphInstance members[kMembers];
  for (uint32_t f = 0; f < kFrames; ++f) {
    // Each member's t (and a keyed plan's segment for it): plan 0 of the set,
    // its vertices from vertex i·V of the layout.
    for (uint32_t i = 0; i < kMembers; ++i)
      members[i] = morph::gpu::morphInstanceAt(0, i * V, memberTime(i, f), m.plan().segments);
    evaluator->beginFrame();
    beginCommands(frame);
    evaluator->cmdUpload(cmd, *plans);  // staged copies on a discrete GPU; nothing where mapped
    // The table, then the whole crowd in one dispatch. Both calls record their
    // own barriers (table: transfer → compute; vertices: compute → vertex fetch).
    evaluator->cmdUpdateInstances(cmd, table, 0, members, kMembers);
    if (!(s = evaluator->cmdEvaluateInstances(cmd, *plans, table, 0, kMembers, layout))) die(s.message);
    beginDraw(cmd, target);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vkCmdPushConstants(cmd, pipeline_layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof push, &push);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &layout.buffer, &zero);
    vkCmdBindIndexBuffer(cmd, indices.buffer, 0, VK_INDEX_TYPE_UINT32);
    for (uint32_t i = 0; i < kMembers; ++i)  // member i: its vertices, its cell (gl_InstanceIndex = i)
      vkCmdDrawIndexed(cmd, uint32_t(3 * pair.triangles.size()), 1, 0, int32_t(i * V), i);
    endDraw(cmd, target);
    VK(vkEndCommandBuffer(cmd));
    submitAndWait(queue, frame);
    plans->releaseStaging();
    writePng(target, out + "/frame_" + std::to_string(f) + ".png");
  }
  std::printf("morph_crowd: %u frames of %u members x %u vertices (%s) in one dispatch each on '%s' into %s\n",
              kFrames, kMembers, V, m.method().name(), evaluator->deviceName().c_str(), out.c_str());
  VK(vkDeviceWaitIdle(device));
  for (auto it = destroy.rbegin(); it != destroy.rend(); ++it) (*it)();
  if (messages) die(std::to_string(messages) + " validation messages");
  return 0;
}
