// Linked into the executables that create Vulkan instances (morph_gpu_tests,
// morph_render_tests, morph, morph_draw, morph_crowd), in sanitizer builds only
// (MORPH_SANITIZE, top-level CMakeLists.txt).
//
// The Vulkan loader dlcloses the validation layer and the driver at
// vkDestroyInstance. LeakSanitizer reports at exit, when they are gone: their
// globals no longer root their allocations, and the report cannot name the
// library (the frames show as "<executable>+0x…"), so no suppression can be
// scoped to it. Opening both once more with RTLD_NODELETE keeps them mapped;
// lsan.supp then names the one library that really leaks. Absent libraries
// are no error (dlopen returns null and nothing changes).
#include <dlfcn.h>

#include <initializer_list>

namespace {

struct KeepVulkanLibrariesLoaded {
  KeepVulkanLibrariesLoaded() {
    // The names as the manifests give them (/usr/share/vulkan/…/*.json).
    for (const char* name : {"libVkLayer_khronos_validation.so", "libvulkan_lvp.so"})
      (void)::dlopen(name, RTLD_LAZY | RTLD_LOCAL | RTLD_NODELETE);
  }
} keep_vulkan_libraries_loaded;

}  // namespace
