// EmbedCreateInfo's options for hosts (morph/vk/embed.h): the host's pipeline
// cache reaches every vkCreateComputePipelines, and with debug_utils the
// library names its objects through VK_EXT_debug_utils (which the validated
// context enables), without it not at both entry points wrapped to record
// their arguments. Validated (test::ValidatedGpuTest).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "support/gpu_support.h"  // first: volk before Vulkan's header
#include "morph/vk/rig.h"

namespace morph {
namespace {

// What the wrapped entry points saw (tests run one at a time).
std::vector<VkPipelineCache> g_caches;
std::vector<std::string> g_names;
PFN_vkCreateComputePipelines g_create = nullptr;
PFN_vkSetDebugUtilsObjectNameEXT g_set_name = nullptr;

VKAPI_ATTR VkResult VKAPI_CALL recordingCreate(VkDevice d, VkPipelineCache cache, uint32_t count,
                                               const VkComputePipelineCreateInfo* infos,
                                               const VkAllocationCallbacks* a, VkPipeline* out) {
  g_caches.push_back(cache);
  return g_create(d, cache, count, infos, a, out);
}

VKAPI_ATTR VkResult VKAPI_CALL recordingSetName(VkDevice d, const VkDebugUtilsObjectNameInfoEXT* info) {
  g_names.push_back(info->pObjectName);
  return g_set_name(d, info);
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL recordingDeviceProcAddr(VkDevice d, const char* name) {
  if (std::strcmp(name, "vkCreateComputePipelines") != 0) return vkGetDeviceProcAddr(d, name);
  g_create = reinterpret_cast<PFN_vkCreateComputePipelines>(vkGetDeviceProcAddr(d, name));
  return reinterpret_cast<PFN_vkVoidFunction>(&recordingCreate);
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL recordingInstanceProcAddr(VkInstance i, const char* name) {
  if (std::strcmp(name, "vkSetDebugUtilsObjectNameEXT") != 0) return vkGetInstanceProcAddr(i, name);
  g_set_name = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(vkGetInstanceProcAddr(i, name));
  return reinterpret_cast<PFN_vkVoidFunction>(&recordingSetName);
}

using EmbedOptions = test::ValidatedGpuTest;

TEST_F(EmbedOptions, EveryPipelineGoesThroughTheHostsCache) {
  VkPipelineCacheCreateInfo ci{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
  VkPipelineCache cache = VK_NULL_HANDLE;
  ASSERT_EQ(vkCreatePipelineCache(context_->device(), &ci, nullptr, &cache), VK_SUCCESS);
  vk::EmbedCreateInfo info = context_->embedInfo();
  info.get_device_proc_addr = &recordingDeviceProcAddr;
  for (VkPipelineCache want : {VkPipelineCache(VK_NULL_HANDLE), cache}) {
    info.pipeline_cache = want;
    g_caches.clear();
    std::unique_ptr<vk::Evaluator> ev;
    std::unique_ptr<vk::RigEvaluator> rigs;
    ASSERT_TRUE(vk::Evaluator::create(info, &ev).ok());
    ASSERT_TRUE(vk::RigEvaluator::create(*ev, &rigs).ok());
    EXPECT_EQ(g_caches.size(), 9u) << "arc, lerp, copy, normals, the two interleaved, instances, rig, linear rig";
    EXPECT_EQ(std::count(g_caches.begin(), g_caches.end(), want), 9);
  }
  size_t bytes = 0;
  ASSERT_EQ(vkGetPipelineCacheData(context_->device(), cache, &bytes, nullptr), VK_SUCCESS);
  RecordProperty("pipeline_cache_bytes", std::to_string(bytes));
  vkDestroyPipelineCache(context_->device(), cache, nullptr);
}

TEST_F(EmbedOptions, ObjectsAreNamedWhereTheHostEnabledDebugUtils) {
  Plan plan;  // one random arc: names need no more
  plan.records.resize(1);
  plan.axes.resize(1);
  plan.targets.resize(1);
  std::mt19937 rng(1);
  plan.targets[0] = test::randomArc(rng, glm::vec3(1.0f), 1.0, &plan.records[0], &plan.axes[0]);
  vk::EmbedCreateInfo info = context_->embedInfo();
  info.get_instance_proc_addr = &recordingInstanceProcAddr;
  info.staged_upload = true;
  for (bool names : {false, true}) {
    info.debug_utils = names;
    g_names.clear();
    std::unique_ptr<vk::Evaluator> ev;
    std::unique_ptr<vk::RigEvaluator> rigs;
    std::unique_ptr<vk::GpuPlan> gp;
    ASSERT_TRUE(vk::Evaluator::create(info, &ev).ok());
    ASSERT_TRUE(vk::RigEvaluator::create(*ev, &rigs).ok());
    ASSERT_TRUE(ev->upload(plan, &gp).ok());
    if (!names) {
      EXPECT_TRUE(g_names.empty()) << g_names.front();
      continue;
    }
    for (const char* want : {"morph: arc pipeline", "morph: lerp pipeline", "morph: copy pipeline",
                             "morph: normals pipeline", "morph: rig pipeline", "morph: linear rig pipeline",
                             "morph: evaluation pipeline layout", "morph: normals set layout",
                             "morph: rig pipeline layout", "morph: the plan", "morph: the staging buffer of the plan"})
      EXPECT_NE(std::find(g_names.begin(), g_names.end(), want), g_names.end()) << want;
  }
}

}  // namespace
}  // namespace morph
