#include "morph/rig_io.h"

#include <filesystem>
#include <map>

#include "detail.h"
#include "morph/io.h"

namespace morph {
namespace {

// readRigMeshes; *current names the file being read.
Status readMeshes(const std::string& neutral_path, const std::vector<std::string>& target_paths, Mesh* neutral,
                  std::vector<NamedMesh>* targets, const std::string** current) {
  Mesh n;
  if (Status s = readMesh(neutral_path, &n); !s) return s;
  std::vector<NamedMesh> list;
  std::map<std::string, std::string> seen;  // name → path
  for (const std::string& path : target_paths) {
    *current = &path;
    const std::string name = std::filesystem::path(path).stem().string();
    if (auto it = seen.find(name); it != seen.end())
      return io_detail::finish(path, Status::failure(path + ": target name '" + io_detail::printable(name, 60) +
                                                     "' is also " + io_detail::printablePath(it->second) + "'s"));
    seen[name] = path;
    NamedMesh m;
    m.name = name;
    if (Status s = readMesh(path, &m.mesh); !s) return s;
    list.push_back(std::move(m));
  }
  *neutral = std::move(n);
  *targets = std::move(list);
  return Status::success();
}

}  // namespace

Status readRigMeshes(const std::string& neutral_path, const std::vector<std::string>& target_paths, Mesh* neutral,
                     std::vector<NamedMesh>* targets) {
  const std::string* current = &neutral_path;
  try {
    return readMeshes(neutral_path, target_paths, neutral, targets, &current);
  } catch (const std::bad_alloc&) {
    return io_detail::outOfMemory(*current, "the rig's meshes");
  }
}

}  // namespace morph
