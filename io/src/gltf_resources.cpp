// io/src/gltf_resources.cpp — a glTF asset's JSON depth bounded and its
// external files checked and read in advance (io/src/gltf_resources.h).
#include "gltf_resources.h"

#include <fcntl.h>
#include <limits.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <utility>

#include "detail.h"

namespace morph::io_detail {
namespace {

using Json = nlohmann::json;

// tinygltf's JoinPath: how it names the file of a URI in base_dir.
std::string joinPath(const std::string& folder, const std::string& name) {
  if (folder.empty()) return name;
  return folder.back() == '/' ? folder + name : folder + "/" + name;
}


// Why a decoded URI cannot name a file inside the asset's folder, or "".
std::string uriFault(const std::string& uri) {
  if (uri.find('\0') != std::string::npos) return "holds a NUL byte";
  if (uri.front() == '/') return "is an absolute path";
  const size_t colon = uri.find(':');
  if (colon != std::string::npos && colon < uri.find('/') && colon > 0 &&
      std::isalpha(static_cast<unsigned char>(uri[0])) &&
      std::all_of(uri.begin(), uri.begin() + static_cast<std::ptrdiff_t>(colon), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.';
      }))
    return "has a URI scheme";
  size_t depth = 0;
  for (size_t start = 0; start <= uri.size();) {
    size_t end = uri.find('/', start);
    if (end == std::string::npos) end = uri.size();
    const std::string_view part = std::string_view(uri).substr(start, end - start);
    if (part == "..") {
      if (depth == 0) return "climbs out of the asset's folder";
      --depth;
    } else if (!part.empty() && part != ".") {
      ++depth;
    }
    start = end + 1;
  }
  return {};
}

// A JSON number that is a whole number ≥ 0.
bool unsignedValue(const Json& value, uint64_t* out) {
  if (value.is_number_unsigned()) {
    *out = value.get<uint64_t>();
    return true;
  }
  if (value.is_number_integer() && value.get<int64_t>() >= 0) {
    *out = static_cast<uint64_t>(value.get<int64_t>());
    return true;
  }
  return false;
}

// The end of the furthest bufferView on buffer `index` (0 when none).
uint64_t viewsEnd(const Json& doc, size_t index) {
  uint64_t end = 0;
  const auto views = doc.find("bufferViews");
  if (views == doc.end() || !views->is_array()) return 0;
  for (const Json& view : *views) {
    uint64_t buffer = 0, offset = 0, length = 0;
    if (!view.is_object() || !view.contains("buffer") || !unsignedValue(view["buffer"], &buffer) ||
        buffer != index || !view.contains("byteLength") || !unsignedValue(view["byteLength"], &length))
      continue;
    if (view.contains("byteOffset") && !unsignedValue(view["byteOffset"], &offset)) continue;
    end = std::max(end, offset > UINT64_MAX - length ? UINT64_MAX : offset + length);
  }
  return end;
}

// The JSON chunk of a GLB file; false when the header does not hold one
// (tinygltf then fails on the header before it parses any JSON).
bool glbJson(const std::string& glb, size_t* length) {
  if (glb.size() < 20 || glb.compare(0, 4, "glTF") != 0) return false;
  uint32_t chunk = 0;
  for (int i = 3; i >= 0; --i) chunk = (chunk << 8) | static_cast<unsigned char>(glb[12 + static_cast<size_t>(i)]);
  if (uint64_t{chunk} + 20 > glb.size()) return false;
  *length = chunk;
  return true;
}

void putWord(std::string* out, size_t at, uint32_t word) {
  for (size_t i = 0; i < 4; ++i) (*out)[at + i] = static_cast<char>((word >> (8 * i)) & 0xff);
}

// `glb` with its JSON chunk replaced by `json` (padded with spaces); false
// when its header is not one tinygltf accepts (it then fails on it).
bool replaceGlbJson(std::string* glb, const std::string& json) {
  const auto word = [&](size_t at) {
    uint32_t w = 0;
    for (int i = 3; i >= 0; --i) w = (w << 8) | static_cast<unsigned char>((*glb)[at + static_cast<size_t>(i)]);
    return w;
  };
  const uint64_t total = word(8), chunk = word(12);
  if (total > glb->size() || 20 + chunk > total) return false;
  const size_t padded = (json.size() + 3) / 4 * 4;
  if (20 + padded + (total - 20 - chunk) > UINT32_MAX) return false;
  std::string out = glb->substr(0, 20) + json + std::string(padded - json.size(), ' ') +
                    glb->substr(20 + chunk, total - 20 - chunk);
  putWord(&out, 8, static_cast<uint32_t>(out.size()));
  putWord(&out, 12, static_cast<uint32_t>(padded));
  *glb = std::move(out);
  return true;
}

const char* fileKind(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a plain file";
}

// The real path of an open file ("" when it cannot be told).
std::string realPathOf(int fd, const std::string& path, const struct stat& opened) {
  char buffer[PATH_MAX + 1];
  const std::string link = "/proc/self/fd/" + std::to_string(fd);
  const ssize_t n = ::readlink(link.c_str(), buffer, PATH_MAX);
  if (n > 0) return std::string(buffer, static_cast<size_t>(n));
  // No /proc: the path's real path, if it is still the file opened.
  char* real = ::realpath(path.c_str(), nullptr);
  if (real == nullptr) return {};
  std::string out = real;
  ::free(real);
  struct stat again {};
  if (::stat(out.c_str(), &again) != 0 || again.st_dev != opened.st_dev || again.st_ino != opened.st_ino) return {};
  return out;
}

}  // namespace

// tinygltf's URI decoding (dlib::urldecode): '+' is a space, "%XY" the byte
// 0xXY with an invalid hex digit counting 0.
std::string urlDecode(const std::string& uri) {
  const auto hex = [](char c) -> unsigned {
    if (c >= '0' && c <= '9') return unsigned(c - '0');
    if (c >= 'a' && c <= 'f') return unsigned(c - 'a' + 10);
    if (c >= 'A' && c <= 'F') return unsigned(c - 'A' + 10);
    return 0;
  };
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '+') {
      out += ' ';
    } else if (uri[i] == '%' && uri.size() > i + 2) {
      out += static_cast<char>((hex(uri[i + 1]) << 4) | hex(uri[i + 2]));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

std::string urlEncode(const std::string& path) {
  static const char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : path) {
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~' || c == '/') {
      out += char(c);
    } else {
      out += '%';
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  return out;
}

std::string checkJsonDepth(std::string_view json, int max) {
  int depth = 0;
  bool inString = false, escaped = false;
  for (size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (inString) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max)
        return "JSON nested deeper than " + std::to_string(max) + " levels (at byte " + std::to_string(i) + ")";
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return {};
}

struct GltfResources::Buffer {
  size_t index = 0;
  std::string what;  // "buffer N ('URI')" for messages
  std::string uri;   // decoded
  uint64_t byteLength = 0;
  uint64_t need = 0;  // the bytes read: what its bufferViews cover, at most byteLength
};

Status GltfResources::prepare(const std::string& path, bool glb, std::string* asset, uint64_t* budget) {
  const size_t slash = path.rfind('/');
  folder_ = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  files_.clear();
  size_t jsonLength = asset->size();
  if (glb && !glbJson(*asset, &jsonLength)) return Status::success();
  const std::string_view json = std::string_view(*asset).substr(glb ? 20 : 0, jsonLength);
  if (std::string why = checkJsonDepth(json, kMaxJsonDepth); !why.empty()) return Status::failure(path + ": " + why);

  // Only the arrays that name files are kept.
  const Json::parser_callback_t keep = [](int depth, Json::parse_event_t event, Json& parsed) {
    if (depth != 1 || event != Json::parse_event_t::key) return true;
    const std::string& key = parsed.get_ref<const std::string&>();
    return key == "buffers" || key == "bufferViews" || key == "images";
  };
  const Json doc = Json::parse(json.begin(), json.end(), keep, false);
  if (doc.is_discarded() || !doc.is_object()) return Status::success();  // tinygltf says what is wrong

  const auto external = [&](const char* kind, size_t i, const Json& item, std::string* uri, std::string* what) {
    if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) return Status::success();
    const std::string& raw = item["uri"].get_ref<const std::string&>();
    if (raw.empty() || raw.compare(0, 5, "data:") == 0) return Status::success();
    *what = std::string(kind) + " " + std::to_string(i) + " ('" + printable(raw, 60) + "')";
    *uri = urlDecode(raw);
    if (const std::string fault = uriFault(*uri); !fault.empty())
      return Status::failure(path + ": " + *what + " " + fault + "; external files must be inside the asset's folder");
    return Status::success();
  };
  std::vector<std::pair<size_t, uint64_t>> rewrites;  // buffer, new byteLength
  if (const auto buffers = doc.find("buffers"); buffers != doc.end() && buffers->is_array()) {
    for (size_t i = 0; i < buffers->size(); ++i) {
      Buffer buffer;
      buffer.index = i;
      const Json& item = (*buffers)[i];
      if (Status s = external("buffer", i, item, &buffer.uri, &buffer.what); !s) return s;
      if (buffer.uri.empty() || !item.contains("byteLength") || !unsignedValue(item["byteLength"], &buffer.byteLength))
        continue;  // nothing to read, or tinygltf refuses it
      buffer.need = std::min(buffer.byteLength, std::max<uint64_t>(viewsEnd(doc, i), 1));
      if (Status s = readBuffer(path, buffer, budget); !s) return s;
      if (buffer.need < buffer.byteLength) rewrites.emplace_back(i, buffer.need);
    }
  }
  if (const auto images = doc.find("images"); images != doc.end() && images->is_array()) {
    for (size_t i = 0; i < images->size(); ++i) {
      std::string uri, what;  // checked only: images are never read
      if (Status s = external("image", i, (*images)[i], &uri, &what); !s) return s;
    }
  }
  if (rewrites.empty()) return Status::success();
  Json full = Json::parse(json.begin(), json.end(), nullptr, false);
  if (full.is_discarded()) return Status::success();
  for (const auto& [index, length] : rewrites) full["buffers"][index]["byteLength"] = length;
  const std::string text = full.dump();
  if (!glb) *asset = text;
  else replaceGlbJson(asset, text);
  return Status::success();
}

Status GltfResources::readBuffer(const std::string& path, const Buffer& buffer, uint64_t* budget) {
  const std::string where = path + ": " + buffer.what + " ";
  const auto fail = [&](const std::string& what) { return Status::failure(where + what); };
  const auto failErrno = [&](const char* what) { return fail(std::string(what) + " (" + std::strerror(errno) + ")"); };
  if (buffer.need > *budget)
    return fail("needs " + std::to_string(buffer.need) + " bytes, more than the input limit leaves");
  const std::string file = joinPath(folder_, buffer.uri);
  // The type first, so that opening a FIFO or a device has no effect; then
  // opened without blocking and checked again, for a file swapped meanwhile.
  struct stat info {};
  if (::stat(file.c_str(), &info) != 0) return failErrno("cannot be opened");
  if (!S_ISREG(info.st_mode)) return fail(std::string("is ") + fileKind(info.st_mode) + ", not a regular file");
  const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) return failErrno("cannot be opened");
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  if (::fstat(fd, &info) != 0) return failErrno("cannot be opened");
  if (!S_ISREG(info.st_mode)) return fail(std::string("is ") + fileKind(info.st_mode) + ", not a regular file");
  char* folder = ::realpath(folder_.c_str(), nullptr);
  if (folder == nullptr) return failErrno("cannot be opened: the asset's folder");
  std::string inside = folder;
  ::free(folder);
  if (inside.back() != '/') inside += '/';
  if (realPathOf(fd, file, info).compare(0, inside.size(), inside) != 0)
    return fail("lies outside the asset's folder (through a symbolic link)");
  const std::string shorter = "is shorter than its byteLength " + std::to_string(buffer.byteLength);
  if (static_cast<uint64_t>(info.st_size) < buffer.byteLength) return fail(shorter);
  std::vector<unsigned char> bytes(static_cast<size_t>(buffer.need));
  for (size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::pread(fd, bytes.data() + done, bytes.size() - done, static_cast<off_t>(done));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return failErrno("cannot be read");
    if (n == 0) return fail(shorter);  // it shrank since fstat
    done += static_cast<size_t>(n);
  }
  *budget -= buffer.need;
  files_[file].push_back(std::move(bytes));
  return Status::success();
}

tinygltf::FsCallbacks GltfResources::callbacks() {
  tinygltf::FsCallbacks fs{};
  fs.FileExists = [](const std::string& file, void* self) {
    const auto& files = static_cast<GltfResources*>(self)->files_;
    const auto it = files.find(file);
    return it != files.end() && !it->second.empty();
  };
  fs.ExpandFilePath = [](const std::string& file, void*) { return file; };
  fs.ReadWholeFile = [](std::vector<unsigned char>* out, std::string* err, const std::string& file, void* self) {
    auto& files = static_cast<GltfResources*>(self)->files_;
    const auto it = files.find(file);
    if (it == files.end() || it->second.empty()) {
      *err = "not a prepared buffer";
      return false;
    }
    *out = std::move(it->second.front());
    it->second.pop_front();
    return true;
  };
  fs.WriteWholeFile = [](std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    *err = "writing is not allowed";
    return false;
  };
  fs.user_data = this;
  return fs;
}

}  // namespace morph::io_detail
