// vk/util/src/driver_files.h — why the Vulkan loader found no usable driver
// when the user pointed it at driver files (VK_DRIVER_FILES and the like).
#pragma once

#include <string>

namespace morph::vk {

/// When vkCreateInstance fails, the loader says little (a garbage driver
/// file reads as VK_ERROR_OUT_OF_HOST_MEMORY). This looks at the driver
/// manifests named by VK_DRIVER_FILES, VK_ICD_FILENAMES and
/// VK_ADD_DRIVER_FILES (':'-separated files or folders of *.json) and returns
/// the first fault in one phrase — "VK_DRIVER_FILES names /x.json, which does
/// not exist", "… which is not a driver manifest (not JSON)", "… whose
/// library_path /y.so does not exist" — or "" when none is named or all look
/// sound. Paths are shown escaped (bytes outside printable ASCII as \xNN).
std::string driverFileProblem();

}  // namespace morph::vk
