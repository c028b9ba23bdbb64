// Reading a name map file (morph/rig_io.h readRigNameMap): CSV records
// COLUMN,TARGET… through io/src/csv.h.
#include <map>

#include "csv.h"
#include "detail.h"
#include "morph/rig_io.h"

namespace morph {
namespace {

Status parseMap(const std::string& path, const std::string& text, RigNameMap* out) {
  RigNameMap map;
  map.path = path;
  std::map<std::string, size_t> seen;  // lower-case column → line
  io_detail::CsvReader reader(text, /*comments=*/true);
  io_detail::CsvRecord record;
  std::string error;
  while (reader.next(&record, &error)) {
    const std::string where = path + ":" + std::to_string(record.line) + ": ";
    RigNameMap::Entry entry;
    entry.column = record.fields[0];
    entry.line = record.line;
    if (entry.column.empty()) return Status::failure(where + "empty column name (expected COLUMN,TARGET)");
    auto [it, fresh] = seen.emplace(io_detail::lowerAscii(entry.column), record.line);
    if (!fresh)
      return Status::failure(where + "column '" + io_detail::printable(entry.column, 60) + "' is mapped on line " +
                             std::to_string(it->second) + " too");
    for (size_t i = 1; i < record.fields.size(); ++i) {
      if (record.fields[i].empty()) {
        if (record.fields.size() == 2) break;  // "COLUMN,": ignored
        return Status::failure(where + "field " + std::to_string(i + 1) + ": empty target name");
      }
      entry.targets.push_back(record.fields[i]);
    }
    map.entries.push_back(std::move(entry));
  }
  if (!error.empty()) return Status::failure(path + ":" + error);
  if (map.entries.empty()) return Status::failure(path + ": empty: expected lines COLUMN,TARGET");
  *out = std::move(map);
  return Status::success();
}

}  // namespace

Status parseRigNameMap(const std::string& path, const std::string& text, RigNameMap* out) {
  return io_detail::guarded(path, "the name map", [&] { return parseMap(path, text, out); });
}

Status readRigNameMap(const std::string& path, RigNameMap* out) {
  return io_detail::guarded(path, "the name map", [&]() -> Status {
    std::string text;
    if (Status s = io_detail::readWholeFile(path, &text); !s) return s;
    return parseMap(path, text, out);
  });
}

}  // namespace morph
