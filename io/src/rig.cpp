#include "morph/rig_io.h"

#include <filesystem>
#include <map>

#include "detail.h"
#include "morph/io.h"

namespace morph {
namespace {

std::string trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && (s[a] == ' ' || s[a] == '\t')) ++a;
  while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t' || s[b - 1] == '\r')) --b;
  return s.substr(a, b - a);
}

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  size_t start = 0;
  for (;;) {
    const size_t comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

}  // namespace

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

namespace {

Status parseWeights(const std::string& path, const std::string& text, const std::vector<std::string>& target_names,
                    RigWeights* out) {
  std::map<std::string, size_t> index;
  for (size_t k = 0; k < target_names.size(); ++k) index[target_names[k]] = k;
  std::vector<size_t> columns;  // column → target
  bool have_header = false;
  RigWeights w;
  size_t line_no = 0, pos = 0;
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) pos = 3;  // a UTF-8 byte order mark, as spreadsheets write
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string line = trim(text.substr(pos, end - pos));
    pos = end + 1;
    ++line_no;
    if (line.empty()) continue;
    const std::string where = path + ":" + std::to_string(line_no) + ": ";
    const std::vector<std::string> fields = splitFields(line);
    if (!have_header) {
      std::vector<bool> used(target_names.size(), false);
      for (const std::string& name : fields) {
        auto it = index.find(name);
        if (it == index.end()) {
          std::string known;
          for (size_t k = 0; k < target_names.size() && k < 8; ++k)
            known += (k ? ", " : "") + io_detail::printable(target_names[k], 40);
          if (target_names.size() > 8) known += ", …";
          return Status::failure(where + "'" + io_detail::printable(name, 60) + "' is not a target (targets: " +
                                 (known.empty() ? std::string("none") : known) + ")");
        }
        if (used[it->second])
          return Status::failure(where + "target '" + io_detail::printable(name, 60) + "' is named twice");
        used[it->second] = true;
        columns.push_back(it->second);
      }
      have_header = true;
      continue;
    }
    if (fields.size() != columns.size())
      return Status::failure(where + std::to_string(fields.size()) + " fields, the header has " +
                             std::to_string(columns.size()));
    std::vector<float> frame(target_names.size(), 0.0f);
    for (size_t c = 0; c < fields.size(); ++c) {
      const std::string& f = fields[c];
      float value = 0.0f;
      if (std::string why = io_detail::parseFloat(f.data(), f.data() + f.size(), &value); !why.empty())
        return Status::failure(where + "column " + std::to_string(c + 1) + ": " + why);
      if (!(value >= 0.0f && value <= 1.0f))
        return Status::failure(where + "column " + std::to_string(c + 1) + ": weight " + io_detail::printable(f, 40) +
                               " is outside [0, 1]");
      frame[columns[c]] = value;
    }
    w.frames.push_back(std::move(frame));
  }
  if (!have_header) return Status::failure(path + ": empty: expected a header row of target names");
  if (w.frames.empty()) return Status::failure(path + ":" + std::to_string(line_no) + ": no frames after the header");
  *out = std::move(w);
  return Status::success();
}

}  // namespace

Status parseRigWeights(const std::string& path, const std::string& text, const std::vector<std::string>& target_names,
                       RigWeights* out) {
  return io_detail::guarded(path, "the weights", [&] { return parseWeights(path, text, target_names, out); });
}

Status readRigWeights(const std::string& path, const std::vector<std::string>& target_names, RigWeights* out) {
  return io_detail::guarded(path, "the weights", [&]() -> Status {
    std::string text;
    if (Status s = io_detail::readWholeFile(path, &text); !s) return s;
    return parseWeights(path, text, target_names, out);
  });
}

}  // namespace morph
