// Names of files beside an input, as seen from an output's folder (detail.h):
// an OBJ frame's mtllib, an output glTF's external images.
#include <filesystem>
#include <system_error>

#include "detail.h"

namespace morph::io_detail {

namespace fs = std::filesystem;

std::string folderOf(const std::string& file) {
  std::error_code ec;
  fs::path folder = fs::path(file).parent_path();
  if (folder.empty()) folder = ".";
  return fs::weakly_canonical(fs::absolute(folder, ec), ec).string();
}

std::string relocated(const std::string& name, const std::string& from_folder, const std::string& to_folder) {
  const fs::path path(name);
  if (path.is_absolute() || from_folder.empty() || to_folder.empty()) return name;
  std::error_code ec;
  const fs::path target = fs::weakly_canonical(fs::path(from_folder) / path, ec);
  if (ec) return name;
  const fs::path relative = target.lexically_relative(fs::path(to_folder));
  return relative.empty() ? target.string() : relative.string();
}

}  // namespace morph::io_detail
