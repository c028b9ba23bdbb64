// Reading input files with a size limit and a format check on the first
// bytes, and making the readers' messages safe to print (io_detail, declared
// in detail.h).
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>
#include <vector>

#include "morph/io.h"
#include "detail.h"

namespace morph {
namespace {

std::atomic<uint64_t> g_max_input_bytes{kDefaultMaxInputBytes};

// The format check sees at least this many bytes at once (or the whole file).
constexpr size_t kCheckBlock = size_t{1} << 16;

constexpr const char* kEllipsis = "…";

// One byte (or the ellipsis at text[i]) as shown: itself, or \xNN.
std::string shownAt(std::string_view text, size_t* i) {
  static const char* const kHex = "0123456789abcdef";
  const unsigned char c = static_cast<unsigned char>(text[*i]);
  if (c >= 0x20 && c < 0x7f) {
    ++*i;
    return std::string(1, static_cast<char>(c));
  }
  if (text.compare(*i, 3, kEllipsis) == 0) {
    *i += 3;
    return kEllipsis;
  }
  ++*i;
  return std::string("\\x") + kHex[c >> 4] + kHex[c & 15];
}

// Characters `piece` takes on a terminal ("…" is one).
size_t width(const std::string& piece) { return piece == kEllipsis ? 1 : piece.size(); }

}  // namespace

void setMaxInputBytes(uint64_t bytes) { g_max_input_bytes = bytes == 0 ? kDefaultMaxInputBytes : bytes; }

uint64_t maxInputBytes() { return g_max_input_bytes; }

namespace io_detail {

std::string printable(std::string_view text, size_t max) {
  std::string out;
  size_t shown = 0;
  for (size_t i = 0; i < text.size();) {
    const std::string piece = shownAt(text, &i);
    if (shown + width(piece) > max) return out + kEllipsis;
    out += piece;
    shown += width(piece);
  }
  return out;
}

std::string printablePath(const std::string& path) {
  std::vector<std::string> pieces;
  size_t total = 0;
  for (size_t i = 0; i < path.size();) {
    pieces.push_back(shownAt(path, &i));
    total += width(pieces.back());
  }
  std::string out;
  if (total <= kMaxShownPath) {
    for (const std::string& piece : pieces) out += piece;
    return out;
  }
  // Too long: the end, which names the file, after "…".
  size_t first = pieces.size(), shown = 1;
  while (first > 0 && shown + width(pieces[first - 1]) <= kMaxShownPath) shown += width(pieces[--first]);
  out = kEllipsis;
  for (size_t i = first; i < pieces.size(); ++i) out += pieces[i];
  return out;
}

Status finish(const std::string& path, Status status) {
  if (status.ok()) return status;
  const std::string& message = status.message;
  if (!path.empty() && message.compare(0, path.size(), path) == 0) {
    const std::string shownPath = printablePath(path);
    size_t shown = 0;
    for (size_t i = 0; i < shownPath.size();) shown += width(shownAt(shownPath, &i));
    const size_t room = kMaxMessage > shown ? kMaxMessage - shown : 0;
    return Status::failure(shownPath + printable(std::string_view(message).substr(path.size()), room));
  }
  return Status::failure(printable(message, kMaxMessage));
}

Status outOfMemory(const std::string& path, const char* what) {
  return finish(path, Status::failure(path + ": out of memory while reading " + what));
}

Status readInput(const std::string& path, std::string* contents, uint64_t* budget, const BlockCheck& check) {
  const auto fail = [&](const std::string& what, int error) {
    return Status::failure(path + ": " + what + " (" + std::strerror(error) + ")");
  };
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) return fail("cannot open", errno);
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat info {};
  if (::fstat(fd, &info) != 0) return fail("cannot open", errno);
  if (S_ISDIR(info.st_mode)) return fail("cannot open", EISDIR);
  const bool regular = S_ISREG(info.st_mode);
  const uint64_t limit = *budget;
  const auto tooLarge = [&] {
    return Status::failure(path + ": larger than the input limit of " + std::to_string(limit) + " bytes");
  };
  contents->clear();
  size_t checked = 0;
  const auto checkBlocks = [&](bool atEnd) -> Status {
    const size_t unchecked = contents->size() - checked;
    if (!check || (unchecked < kCheckBlock && !atEnd) || (unchecked == 0 && checked > 0)) return Status::success();
    if (std::string why = check(contents->data() + checked, contents->size() - checked, checked); !why.empty())
      return Status::failure(path + ": " + why);
    checked = contents->size();
    return Status::success();
  };
  bool sized = false;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return fail("cannot read", errno);
    if (n == 0) break;
    if (static_cast<uint64_t>(n) > limit - contents->size()) {
      // Past the limit: the format check on what is there first, as its message says more.
      if (Status s = checkBlocks(true); !s) return s;
      return tooLarge();
    }
    contents->append(buffer, static_cast<size_t>(n));
    if (Status s = checkBlocks(false); !s) return s;
    if (!sized && (!check || checked > 0)) {
      // The first block passed the format check: now the size, then room for all of it.
      sized = true;
      if (regular && static_cast<uint64_t>(info.st_size) > limit) return tooLarge();
      if (regular) contents->reserve(static_cast<size_t>(info.st_size));
    }
  }
  if (Status s = checkBlocks(true); !s) return s;
  *budget -= contents->size();
  return Status::success();
}

Status readWholeFile(const std::string& path, std::string* contents, const BlockCheck& check) {
  uint64_t budget = maxInputBytes();
  return readInput(path, contents, &budget, check);
}

}  // namespace io_detail
}  // namespace morph
