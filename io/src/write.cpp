// Writing files atomically (temporary file beside the destination + rename),
// writing OBJ frames, and the number formatting the writers share.
#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "morph/io.h"
#include "detail.h"

namespace morph {
namespace {

Status cannotWrite(const std::string& path, int error) {
  return Status::failure(path + ": cannot write (" + std::strerror(error) + ")");
}

// ".NAME.tmp-PID-N" in the destination's directory, N unique in this process.
std::string temporaryPathFor(const std::string& path) {
  static std::atomic<unsigned long> counter{0};
  const size_t slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  return dir + "." + name + ".tmp-" + std::to_string(static_cast<long>(::getpid())) + "-" +
         std::to_string(counter.fetch_add(1));
}

}  // namespace

namespace io_detail {

void appendFloat(std::string* out, float value) {
  char buffer[32];
  // Precision 9 in general format is printf's %.9g: enough to round-trip a float.
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value,
                                    std::chars_format::general, 9);
  out->append(buffer, result.ptr);
}

void appendIndex(std::string* out, uint64_t value) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out->append(buffer, result.ptr);
}

void appendVectors(std::string* out, const char* keyword, const std::vector<glm::vec3>& values) {
  for (const glm::vec3& p : values) {
    *out += keyword;
    appendFloat(out, p.x);
    *out += ' ';
    appendFloat(out, p.y);
    *out += ' ';
    appendFloat(out, p.z);
    *out += '\n';
  }
}

void appendComment(std::string* out, const std::string& comment) {
  if (comment.empty()) return;
  size_t length = comment.size();
  while (length > 0 && (comment[length - 1] == '\n' || comment[length - 1] == '\r')) --length;
  for (size_t start = 0; start <= length;) {
    size_t end = comment.find('\n', start);
    if (end == std::string::npos || end > length) end = length;
    *out += "# ";
    out->append(comment, start, end - start);
    *out += '\n';
    start = end + 1;
  }
}

}  // namespace io_detail

Status writeFileAtomic(const std::string& path, const std::string& contents) {
  if (path.empty() || path.back() == '/') return cannotWrite(path, EISDIR);
  const std::string temporary = temporaryPathFor(path);
  // O_EXCL: never write through a stale file or a link someone left there.
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) return cannotWrite(path, errno);
  std::FILE* file = ::fdopen(fd, "wb");
  if (file == nullptr) {
    const int error = errno;
    ::close(fd);
    std::remove(temporary.c_str());
    return cannotWrite(path, error);
  }
  int error = 0;
  if (!contents.empty() && std::fwrite(contents.data(), 1, contents.size(), file) != contents.size())
    error = errno ? errno : EIO;
  if (std::fflush(file) != 0 && error == 0) error = errno ? errno : EIO;
  if (std::fclose(file) != 0 && error == 0) error = errno ? errno : EIO;
  if (error == 0 && std::rename(temporary.c_str(), path.c_str()) != 0) error = errno;
  if (error != 0) {
    std::remove(temporary.c_str());
    return cannotWrite(path, error);
  }
  return Status::success();
}

Status writeObj(const std::string& path, const std::vector<glm::vec3>& positions,
                const std::vector<Triangle>& triangles, const std::string& comment) {
  for (size_t i = 0; i < positions.size(); ++i) {
    const glm::vec3& p = positions[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return Status::failure(path + ": cannot write vertex " + std::to_string(i) +
                             ": it has a non-finite coordinate");
  }
  for (size_t i = 0; i < triangles.size(); ++i) {
    for (uint32_t index : triangles[i]) {
      if (index >= positions.size())
        return Status::failure(path + ": cannot write triangle " + std::to_string(i) +
                               ": index " + std::to_string(index) + " is out of range (" +
                               std::to_string(positions.size()) + " vertices)");
    }
  }

  std::string text;
  text.reserve(positions.size() * 40 + triangles.size() * 24 + comment.size() + 16);
  io_detail::appendComment(&text, comment);
  io_detail::appendVectors(&text, "v ", positions);
  for (const Triangle& t : triangles) {
    text += 'f';
    for (uint32_t index : t) {
      text += ' ';
      io_detail::appendIndex(&text, uint64_t{index} + 1);
    }
    text += '\n';
  }
  return writeFileAtomic(path, text);
}

}  // namespace morph
