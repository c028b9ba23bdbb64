// tests/support/memory_counter.h — counts the vkAllocateMemory and
// vkFreeMemory calls of an Evaluator: pass countingDeviceProcAddr as
// EmbedCreateInfo::get_device_proc_addr, and it hands out wrappers of those
// two entry points (and volk's vkGetDeviceProcAddr's answer for every other).
// One counter for the process: GPU tests run one at a time.
#pragma once

#include <cstring>

#include "morph/vk/context.h"  // volk

namespace morph::test {

/// The calls counted so far (reset them freely).
inline int g_memory_allocations = 0, g_memory_frees = 0;

namespace detail {
inline PFN_vkAllocateMemory g_allocate = nullptr;
inline PFN_vkFreeMemory g_free = nullptr;

inline VKAPI_ATTR VkResult VKAPI_CALL countingAllocate(VkDevice d, const VkMemoryAllocateInfo* info,
                                                       const VkAllocationCallbacks* a, VkDeviceMemory* out) {
  ++g_memory_allocations;
  return g_allocate(d, info, a, out);
}

inline VKAPI_ATTR void VKAPI_CALL countingFree(VkDevice d, VkDeviceMemory memory, const VkAllocationCallbacks* a) {
  if (memory) ++g_memory_frees;
  g_free(d, memory, a);
}
}  // namespace detail

/// A vkGetDeviceProcAddr whose vkAllocateMemory and vkFreeMemory count.
inline VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL countingDeviceProcAddr(VkDevice d, const char* name) {
  if (std::strcmp(name, "vkAllocateMemory") == 0) {
    detail::g_allocate = reinterpret_cast<PFN_vkAllocateMemory>(vkGetDeviceProcAddr(d, name));
    return reinterpret_cast<PFN_vkVoidFunction>(&detail::countingAllocate);
  }
  if (std::strcmp(name, "vkFreeMemory") == 0) {
    detail::g_free = reinterpret_cast<PFN_vkFreeMemory>(vkGetDeviceProcAddr(d, name));
    return reinterpret_cast<PFN_vkVoidFunction>(&detail::countingFree);
  }
  return vkGetDeviceProcAddr(d, name);
}

}  // namespace morph::test
