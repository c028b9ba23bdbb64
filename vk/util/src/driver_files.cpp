#include "driver_files.h"

#include <sys/stat.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <vector>

namespace morph::vk {
namespace {

// Bytes outside printable ASCII as \xNN, cut at 120 characters.
std::string shown(const std::string& text) {
  static const char* const kHex = "0123456789abcdef";
  std::string out;
  for (unsigned char c : text) {
    if (out.size() >= 120) return out + "…";
    if (c >= 0x20 && c < 0x7f)
      out += char(c);
    else
      out += std::string("\\x") + kHex[c >> 4] + kHex[c & 15];
  }
  return out;
}

bool isDirectory(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode);
}

bool exists(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0;
}

// The fault of one manifest file (named by `variable`), or "".
std::string manifestProblem(const std::string& variable, const std::string& path) {
  const std::string named = variable + " names " + shown(path);
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return named + ", which does not exist";
  if (!S_ISREG(info.st_mode)) return named + ", which is not a regular file";
  if (info.st_size > (1 << 20)) return named + ", which is too large for a driver manifest";
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) return named + ", which cannot be read";
  const nlohmann::json manifest = nlohmann::json::parse(text, nullptr, false);
  if (manifest.is_discarded() || !manifest.is_object()) return named + ", which is not a driver manifest (not JSON)";
  const auto icd = manifest.find("ICD");
  if (icd == manifest.end() || !icd->is_object() || !icd->contains("library_path") ||
      !(*icd)["library_path"].is_string())
    return named + ", which is not a driver manifest (no ICD.library_path)";
  std::string library = (*icd)["library_path"].get<std::string>();
  if (library.find('/') == std::string::npos) return "";  // a bare name: the dynamic linker's search path
  if (library[0] != '/') {
    const size_t slash = path.rfind('/');
    library = (slash == std::string::npos ? std::string() : path.substr(0, slash + 1)) + library;
  }
  if (!exists(library)) return named + ", whose library_path " + shown(library) + " does not exist";
  return "";
}

}  // namespace

std::string driverFileProblem() {
  for (const char* variable : {"VK_DRIVER_FILES", "VK_ICD_FILENAMES", "VK_ADD_DRIVER_FILES"}) {
    const char* value = std::getenv(variable);
    if (value == nullptr || *value == '\0') continue;
    const std::string list = value;
    for (size_t start = 0; start <= list.size();) {
      size_t end = list.find(':', start);
      if (end == std::string::npos) end = list.size();
      const std::string path = list.substr(start, end - start);
      start = end + 1;
      if (path.empty() || isDirectory(path)) continue;  // a folder: the loader reads its *.json itself
      if (std::string problem = manifestProblem(variable, path); !problem.empty()) return problem;
    }
  }
  return "";
}

}  // namespace morph::vk
