// Reading a weights CSV (morph/rig_io.h readRigWeights): the header's columns
// resolved to targets, a time column or ignored Live Link Face columns, then
// one weight vector per row.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>

#include "csv.h"
#include "detail.h"
#include "morph/rig_io.h"

namespace morph {
namespace {

enum class Kind { Target, Ignored, Timecode, Seconds };

struct Column {
  Kind kind = Kind::Ignored;
  std::vector<size_t> targets;  // Kind::Target: the targets it drives
};

// Live Link Face's columns that are no blend shape weight (lower case).
const char* const kLiveLinkOther[] = {"blendshapecount", "headyaw",      "headpitch",   "headroll",
                                      "lefteyeyaw",      "lefteyepitch", "lefteyeroll", "righteyeyaw",
                                      "righteyepitch",   "righteyeroll"};

// "(targets: a, b, …)" for a message that has `used` characters before it,
// cut with "…" so that the whole stays within kMaxMessage.
std::string targetList(const std::vector<std::string>& names, size_t used) {
  std::string known;
  for (size_t k = 0; k < names.size(); ++k) known += (k ? ", " : "") + io_detail::printable(names[k], 40);
  if (known.empty()) known = "none";
  // printable cuts to `room` characters and then adds "…".
  const size_t room = io_detail::kMaxMessage > used + 13 + 40 ? io_detail::kMaxMessage - used - 13 : 40;
  return " (targets: " + io_detail::printable(known, room) + ")";
}

Status notATarget(const std::string& where, const std::string& name, const std::string& also,
                  const std::vector<std::string>& names) {
  const std::string head = where + "'" + io_detail::printable(name, 60) + "' is not a target" + also;
  return Status::failure(head + targetList(names, io_detail::printable(head, 1000).size()));
}

// Every target a map entry names is one of the rig's.
Status checkMap(const RigNameMap& map, const std::map<std::string, size_t>& index,
                const std::vector<std::string>& names) {
  for (const RigNameMap::Entry& e : map.entries)
    for (const std::string& t : e.targets)
      if (!index.count(t)) return notATarget(map.path + ":" + std::to_string(e.line) + ": ", t, "", names);
  return Status::success();
}

struct Header {
  std::vector<Column> columns;
  std::string time_column;
  std::vector<std::string> ignored;
};

// What a header name is (see readRigWeights); "" or why not.
Status resolveColumn(const std::string& where, const std::string& name, const std::vector<std::string>& names,
                     const std::map<std::string, size_t>& index, const RigWeightsOptions& options, Column* out) {
  const std::string lower = io_detail::lowerAscii(name);
  if (options.map)
    for (const RigNameMap::Entry& e : options.map->entries)
      if (io_detail::lowerAscii(e.column) == lower) {
        out->kind = e.targets.empty() ? Kind::Ignored : Kind::Target;
        for (const std::string& t : e.targets) out->targets.push_back(index.at(t));
        return Status::success();
      }
  if (auto it = index.find(name); it != index.end()) {
    out->kind = Kind::Target;
    out->targets = {it->second};
    return Status::success();
  }
  if (lower == "timecode") {
    out->kind = Kind::Timecode;
    return Status::success();
  }
  if (lower == "time" || lower == "time_s" || lower == "seconds") {
    out->kind = Kind::Seconds;
    return Status::success();
  }
  for (const char* other : kLiveLinkOther)
    if (lower == other) {
      out->kind = Kind::Ignored;
      return Status::success();
    }
  const std::string also = options.map ? " or a column of " + io_detail::printablePath(options.map->path) : "";
  return notATarget(where, name, also, names);
}

Status readHeader(const std::string& where, const std::vector<std::string>& fields,
                  const std::vector<std::string>& names, const RigWeightsOptions& options, Header* out) {
  std::map<std::string, size_t> index;
  for (size_t k = 0; k < names.size(); ++k) index[names[k]] = k;
  if (options.map)
    if (Status s = checkMap(*options.map, index, names); !s) return s;
  std::vector<size_t> driven_by(names.size(), 0);  // target → 1 + its column, 0: none
  size_t time_at = 0;                              // 1 + the time column, 0: none
  for (size_t c = 0; c < fields.size(); ++c) {
    const std::string& name = fields[c];
    Column column;
    if (Status s = resolveColumn(where, name, names, index, options, &column); !s) return s;
    const std::string shown = "column " + std::to_string(c + 1) + " '" + io_detail::printable(name, 60) + "'";
    for (size_t k : column.targets) {
      if (driven_by[k])
        return Status::failure(where + "target '" + io_detail::printable(names[k], 60) + "' is driven by column " +
                               std::to_string(driven_by[k]) + " '" + io_detail::printable(fields[driven_by[k] - 1], 60) +
                               "' and " + shown);
      driven_by[k] = c + 1;
    }
    if (column.kind == Kind::Timecode || column.kind == Kind::Seconds) {
      if (time_at)
        return Status::failure(where + shown + " is a second time column (column " + std::to_string(time_at) +
                               " is one)");
      time_at = c + 1;
      out->time_column = name;
    }
    if (column.kind == Kind::Ignored) out->ignored.push_back(name);
    out->columns.push_back(std::move(column));
  }
  return Status::success();
}

// 1 to `max_digits` decimal digits at *p (advanced past them) into *out; with
// `fraction`, also an optional ".ddd" after them, as a fraction, into *fraction.
bool digits(const char** p, const char* end, size_t max_digits, long* out, double* fraction = nullptr) {
  const char* start = *p;
  long v = 0;
  while (*p < end && **p >= '0' && **p <= '9' && size_t(*p - start) < max_digits) v = v * 10 + (*(*p)++ - '0');
  if (*p == start) return false;
  *out = v;
  if (fraction) *fraction = 0.0;
  if (fraction && *p < end && **p == '.') {
    double scale = 0.1;
    const char* f = ++*p;
    while (*p < end && **p >= '0' && **p <= '9' && *p - f < 9) {
      *fraction += scale * (*(*p)++ - '0');
      scale /= 10;
    }
    if (*p == f) return false;
  }
  return true;
}

// A Timecode field HH:MM:SS:FF[.ffff] in seconds; "" or why not.
std::string parseTimecode(const std::string& f, double fps, double* seconds) {
  const char* p = f.data();
  const char* end = p + f.size();
  long h = 0, m = 0, s = 0, frame = 0;
  double sub = 0.0;
  auto separator = [&](bool semicolon) {
    if (p == end || !(*p == ':' || (semicolon && *p == ';'))) return false;
    ++p;
    return true;
  };
  const bool ok = digits(&p, end, 2, &h) && separator(false) && digits(&p, end, 2, &m) && separator(false) &&
                  digits(&p, end, 2, &s) && separator(true) && digits(&p, end, 3, &frame, &sub) && p == end;
  const std::string shown = "'" + io_detail::printable(f, 40) + "'";
  if (!ok) return shown + " is not a timecode HH:MM:SS:FF[.ffff]";
  if (h > 23 || m > 59 || s > 59) return shown + " is not a time of day";
  if (double(frame) >= fps) {
    char rate[32];
    std::snprintf(rate, sizeof rate, "%g", fps);
    return shown + ": frame " + std::to_string(frame) + " is not below the timecode's " + rate + " frames per second";
  }
  *seconds = double(h * 3600 + m * 60 + s) + (double(frame) + sub) / fps;
  return "";
}

// A seconds field; "" or why not.
std::string parseSeconds(const std::string& f, double* seconds) {
  const char* end = f.data() + f.size();
  auto [ptr, ec] = std::from_chars(f.data(), end, *seconds);
  if (ec != std::errc() || ptr != end || !std::isfinite(*seconds))
    return "'" + io_detail::printable(f, 40) + "' is not a number of seconds";
  return "";
}

// One row's fields into *frame and, with a time column, *time (absolute, in
// seconds; `previous` is the row before's, NaN for the first).
Status parseRow(const std::string& where, const std::vector<std::string>& fields, const Header& header,
                const RigWeightsOptions& options, double previous, std::vector<float>* frame, double* time) {
  for (size_t c = 0; c < fields.size(); ++c) {
    const std::string& f = fields[c];
    const std::string col = "column " + std::to_string(c + 1) + ": ";
    const Column& column = header.columns[c];
    if (column.kind == Kind::Timecode || column.kind == Kind::Seconds) {
      std::string why = column.kind == Kind::Timecode ? parseTimecode(f, options.timecode_fps, time)
                                                      : parseSeconds(f, time);
      if (!why.empty()) return Status::failure(where + col + why);
      if (column.kind == Kind::Timecode && *time < previous - 43200.0) *time += 86400.0;  // past midnight
      if (*time < previous)
        return Status::failure(where + col + "time " + io_detail::printable(f, 40) + " is before the previous row's");
      continue;
    }
    if (column.kind != Kind::Target) continue;
    float value = 0.0f;
    if (std::string why = io_detail::parseFloat(f.data(), f.data() + f.size(), &value); !why.empty())
      return Status::failure(where + col + why);
    if (!(value >= 0.0f && value <= 1.0f))
      return Status::failure(where + col + "weight " + io_detail::printable(f, 40) + " is outside [0, 1]");
    for (size_t k : column.targets) (*frame)[k] = value;
  }
  return Status::success();
}

Status parseWeights(const std::string& path, const std::string& text, const std::vector<std::string>& target_names,
                    const RigWeightsOptions& options, RigWeights* out) {
  if (!(options.timecode_fps >= 1.0 && options.timecode_fps <= 1000.0))
    return Status::failure(path + ": the timecode frame rate must be 1 to 1000");
  io_detail::CsvReader reader(text);
  io_detail::CsvRecord record;
  std::string error;
  if (!reader.next(&record, &error))
    return Status::failure(error.empty() ? path + ": empty: expected a header row of target names"
                                         : path + ":" + error);
  Header header;
  if (Status s = readHeader(path + ":" + std::to_string(record.line) + ": ", record.fields, target_names, options,
                            &header);
      !s)
    return s;
  RigWeights w;
  w.time_column = header.time_column;
  w.ignored_columns = header.ignored;
  double previous = -INFINITY, first = 0.0;
  while (reader.next(&record, &error)) {
    const std::string where = path + ":" + std::to_string(record.line) + ": ";
    if (record.fields.size() != header.columns.size())
      return Status::failure(where + std::to_string(record.fields.size()) + " fields, the header has " +
                             std::to_string(header.columns.size()));
    std::vector<float> frame(target_names.size(), 0.0f);
    double time = 0.0;
    if (Status s = parseRow(where, record.fields, header, options, previous, &frame, &time); !s) return s;
    if (!header.time_column.empty()) {
      if (w.frames.empty()) first = time;
      w.times.push_back(time - first);
      previous = time;
    }
    w.frames.push_back(std::move(frame));
  }
  if (!error.empty()) return Status::failure(path + ":" + error);
  if (w.frames.empty())
    return Status::failure(path + ":" + std::to_string(reader.line()) + ": no frames after the header");
  *out = std::move(w);
  return Status::success();
}

}  // namespace

Status parseRigWeights(const std::string& path, const std::string& text, const std::vector<std::string>& target_names,
                       RigWeights* out, const RigWeightsOptions& options) {
  return io_detail::guarded(path, "the weights", [&] { return parseWeights(path, text, target_names, options, out); });
}

Status readRigWeights(const std::string& path, const std::vector<std::string>& target_names, RigWeights* out,
                      const RigWeightsOptions& options) {
  return io_detail::guarded(path, "the weights", [&]() -> Status {
    std::string text;
    if (Status s = io_detail::readWholeFile(path, &text); !s) return s;
    return parseWeights(path, text, target_names, options, out);
  });
}

}  // namespace morph
