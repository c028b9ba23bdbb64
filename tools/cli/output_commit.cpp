// tools/cli/output_commit.cpp — staging, locking and committing a run's
// outputs (output_commit.h, docs/outputs.md).
#include "output_commit.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <regex>
#include <system_error>

#include "interrupt.h"

namespace fs = std::filesystem;

namespace morph::tools {
namespace {

/// The absolute path `path` names, symbolic links resolved as far as it
/// exists, without a trailing separator.
fs::path resolve(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::absolute(path, ec).lexically_normal();
  if (p.filename().empty() && p.has_parent_path()) p = p.parent_path();
  fs::path r = fs::weakly_canonical(p, ec);
  return ec ? p : r;
}

/// True when `inner` lies strictly below the folder `outer` (both resolved).
bool isInside(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin(), o = outer.begin();
  for (; o != outer.end(); ++i, ++o)
    if (i == inner.end() || *i != *o) return false;
  return i != inner.end();
}

/// True when both paths exist and are one file (device and inode).
bool sameFile(const fs::path& a, const fs::path& b) {
  struct stat sa {}, sb {};
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev &&
         sa.st_ino == sb.st_ino;
}

/// The folder among `input`'s parents that is `folder` (same file), if any:
/// also through bind mounts and other names of it.
bool holds(const fs::path& folder, const fs::path& input) {
  for (fs::path p = input.parent_path(); !p.empty(); p = p.parent_path()) {
    if (sameFile(p, folder)) return true;
    if (p == p.root_path()) break;
  }
  return false;
}

/// What a run of this process leaves beside target NAME, and what a killed
/// run left: staging, old results moved aside, temporary files.
std::string stagingName(const std::string& name) { return ".morph-partial-" + std::to_string(::getpid()) + "-" + name; }
std::string asideName(const std::string& name) { return ".morph-old-" + std::to_string(::getpid()) + "-" + name; }

/// Names morph gives its own passing files anywhere: never a user's.
bool isMorphLeftover(const std::string& name) {
  static const std::regex pattern(R"(\.+morph-(partial|old)-[0-9]+.*|\..*\.tmp-[0-9]+-[0-9]+)");
  return std::regex_match(name, pattern);
}

/// Fails the Nth rename of commit() when MORPH_OUTPUT_FAULT=commit:N (tests).
bool injectedFault() {
  static int countdown = [] {
    const char* fault = std::getenv("MORPH_OUTPUT_FAULT");
    return fault && std::strncmp(fault, "commit:", 7) == 0 ? std::atoi(fault + 7) : 0;
  }();
  return countdown > 0 && --countdown == 0;
}

int renameFor(const fs::path& from, const fs::path& to) {
  if (injectedFault()) return EIO;
  return std::rename(from.c_str(), to.c_str()) == 0 ? 0 : errno;
}

}  // namespace

bool isFrameFolderEntry(const std::string& relative, bool is_directory) {
  static const std::regex frame(R"(frame_[0-9]+\.(obj|ply))");
  return !is_directory && (relative == "report.json" || std::regex_match(relative, frame));
}

struct OutputCommit::Output {
  std::string option, shown;  // as given on the command line
  bool folder = false;
  fs::path target, staged, aside, lock;
  int lock_fd = -1;
  std::vector<fs::path> created;  // parent folders made for it, outermost first
  bool moved_aside = false, placed = false;

  fs::path parent() const { return target.parent_path(); }
  std::string name() const { return target.filename().string(); }
  Status cannot(const std::string& what, int error) const {
    return Status::failure(shown + ": " + what + " (" + std::strerror(error) + ")");
  }

  /// Takes .morph-lock-NAME beside the target; refuses when another run holds it.
  Status takeLock() {
    lock = parent() / (".morph-lock-" + name());
    for (;;) {
      const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
      if (fd < 0) return cannot("cannot write", errno);
      if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        char pid[32] = {};
        const ssize_t n = ::pread(fd, pid, sizeof pid - 1, 0);
        ::close(fd);
        const std::string who = n > 0 ? "another morph (process " + std::string(pid, size_t(n)) + ")" : "another morph";
        return Status::failure(shown + ": " + who + " is writing it; try again when it has finished");
      }
      // The file may have been removed by the run that held it just before.
      struct stat open_file {}, on_disk {};
      if (::fstat(fd, &open_file) == 0 && ::stat(lock.c_str(), &on_disk) == 0 &&
          open_file.st_dev == on_disk.st_dev && open_file.st_ino == on_disk.st_ino) {
        lock_fd = fd;
        const std::string pid = std::to_string(::getpid());
        if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) < 0) {}  // the pid is a courtesy
        return Status::success();
      }
      ::close(fd);
    }
  }

  /// Under the lock: no other run writes this target, so whatever staging
  /// is left beside it is a killed run's. An old result moved aside by a run
  /// killed before it put the new one in place is put back.
  void removeLeftovers() {
    static const std::regex special(R"([.^$|()\[\]{}*+?\\])");
    const std::string literal = std::regex_replace(name(), special, R"(\$&)");
    const std::regex mine(R"(\.+morph-(partial|old)-[0-9]+-)" + literal + R"((\.tmp-[0-9]+-[0-9]+)?)");
    std::error_code ec;
    std::vector<fs::path> found;
    for (const fs::directory_entry& e : fs::directory_iterator(parent(), ec))
      if (std::regex_match(e.path().filename().string(), mine)) found.push_back(e.path());
    for (const fs::path& p : found) {
      const bool old = p.filename().string().rfind(".morph-old-", 0) == 0;
      if (old && !fs::exists(fs::symlink_status(target, ec)) && std::rename(p.c_str(), target.c_str()) == 0) continue;
      fs::remove_all(p, ec);
    }
  }

  /// Creates the missing parents of a folder output, remembering which.
  Status makeParents() {
    std::error_code ec;
    std::vector<fs::path> missing;
    for (fs::path p = parent(); !p.empty() && !fs::exists(fs::symlink_status(p, ec)); p = p.parent_path())
      missing.insert(missing.begin(), p);
    for (const fs::path& p : missing) {
      if (!fs::create_directory(p, ec) && ec)
        return Status::failure(shown + ": cannot create directory (" + ec.message() + ")");
      created.push_back(p);
    }
    return Status::success();
  }

  /// Undoes what the declaration did: staging, lock, created parents.
  void release(bool remove_staging) {
    std::error_code ec;
    // Retried: on the interrupt watchdog (interrupt.h) the command may still
    // be writing a file into the staging folder while it goes.
    for (int attempt = 0; attempt < 5 && remove_staging && !staged.empty(); ++attempt)
      if (fs::remove_all(staged, ec) != static_cast<std::uintmax_t>(-1) && !ec) break;
    if (lock_fd >= 0) {
      ::unlink(lock.c_str());
      ::close(lock_fd);
      lock_fd = -1;
    }
    for (auto p = created.rbegin(); p != created.rend(); ++p) fs::remove(*p, ec);  // only when empty
    created.clear();
  }
};

OutputCommit::OutputCommit(std::vector<std::string> inputs) : inputs_(std::move(inputs)) {
  cleanup_id_ = registerCleanup([this] { releaseAll(); });
}

OutputCommit::~OutputCommit() {
  auto lock = cleanupLock();
  releaseAll();
  lock.unlock();
  unregisterCleanup(cleanup_id_);
}

void OutputCommit::releaseAll() {
  for (auto o = outputs_.rbegin(); o != outputs_.rend(); ++o) (*o)->release(true);
  outputs_.clear();
}

Status OutputCommit::usage(std::string message) {
  usage_error_ = true;
  return Status::failure(std::move(message));
}

Status OutputCommit::addFile(const std::string& option, const std::string& path, std::string* staged) {
  return add(option, path, false, {}, staged);
}

Status OutputCommit::addFolder(const std::string& option, const std::string& path, const OwnedEntry& owned,
                               std::string* staged) {
  return add(option, path, true, owned, staged);
}

/// The usage checks of one output against the inputs and the outputs
/// declared before it.
Status OutputCommit::checkPaths(const Output& out) const {
  const std::string me = out.option + " " + out.shown;
  for (const std::string& input : inputs_) {
    if (input.empty()) continue;
    const fs::path in = resolve(input);
    if (in == out.target || sameFile(in, out.target))
      return Status::failure(me + ": is an input of this run (" + input + "); write the output elsewhere");
    if (out.folder && (isInside(in, out.target) || (fs::is_directory(out.target) && holds(out.target, in))))
      return Status::failure(me + ": holds an input of this run (" + input +
                             "), which replacing the folder would delete; write the output elsewhere");
  }
  for (const auto& other : outputs_) {
    const std::string them = other->option + " " + other->shown;
    if (other->target == out.target || sameFile(other->target, out.target))
      return Status::failure(me + ": is also " + them + "; give each output its own path");
    if ((other->folder && isInside(out.target, other->target)) || (out.folder && isInside(other->target, out.target)))
      return Status::failure(me + ": overlaps " + them + " (a folder output is replaced whole); give each its own path");
  }
  return Status::success();
}

Status OutputCommit::add(const std::string& option, const std::string& path, bool folder, const OwnedEntry& owned,
                         std::string* staged) {
  const auto lock = cleanupLock();  // the interrupt watchdog undoes what this does
  usage_error_ = false;
  if (path.empty()) return usage(option + " needs a path (got \"\")");
  auto out = std::make_unique<Output>();
  out->option = option;
  out->shown = path;
  out->folder = folder;
  out->target = resolve(path);
  if (out->target == out->target.root_path()) return usage(option + " " + path + ": cannot be an output");
  if (Status s = checkPaths(*out); !s) return usage(s.message);
  std::error_code ec;
  const fs::file_status status = fs::status(out->target, ec);
  if (folder && fs::exists(status) && !fs::is_directory(status)) return Status::failure(path + ": is not a directory");
  if (!folder && fs::is_directory(status)) return out->cannot("cannot write", EISDIR);
  Output& o = *out;
  outputs_.push_back(std::move(out));  // from here on the destructor undoes what follows
  if (folder) {
    if (Status s = o.makeParents(); !s) return s;
  }
  if (Status s = o.takeLock(); !s) return s;
  o.removeLeftovers();
  if (folder && fs::is_directory(o.target, ec)) {
    for (auto it = fs::recursive_directory_iterator(o.target, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec)) {
      const std::string name = it->path().filename().string();
      const std::string relative = it->path().lexically_relative(o.target).generic_string();
      const bool dir = it->is_directory(ec);
      if (isMorphLeftover(name)) {
        if (dir) it.disable_recursion_pending();
      } else if (!owned || !owned(relative, dir)) {
        return usage(option + " " + path + ": holds " + relative +
                     ", which morph did not write: not replacing the folder (give a new or empty one)");
      }
    }
  }
  o.staged = o.parent() / stagingName(o.name());
  o.aside = o.parent() / asideName(o.name());
  if (folder && !fs::create_directory(o.staged, ec)) {
    const std::string why = ec ? ec.message() : "exists";
    o.staged.clear();  // not ours to remove
    return Status::failure(path + ": cannot write (" + why + ")");
  }
  *staged = o.staged.string();
  return Status::success();
}

Status OutputCommit::commit() {
  usage_error_ = false;
  if (Status s = beginCommit(); !s) return s;  // no watchdog cuts the renames short
  struct EndCommit {
    ~EndCommit() { endCommit(); }
  } end_commit;
  auto undo = [this](const Output& failed, const std::string& what, int error) {
    for (auto o = outputs_.rbegin(); o != outputs_.rend(); ++o) {
      if ((*o)->placed) std::rename((*o)->target.c_str(), (*o)->staged.c_str());
      if ((*o)->moved_aside) std::rename((*o)->aside.c_str(), (*o)->target.c_str());
      (*o)->placed = (*o)->moved_aside = false;
    }
    return failed.cannot(what, error);
  };
  std::error_code ec;
  // An output declared but not written (its staging absent) replaces nothing.
  auto written = [&ec](const Output& o) { return fs::exists(fs::symlink_status(o.staged, ec)); };
  for (auto& o : outputs_) {
    if (!written(*o) || !fs::exists(fs::symlink_status(o->target, ec))) continue;
    if (int error = renameFor(o->target, o->aside)) return undo(*o, "cannot replace", error);
    o->moved_aside = true;
  }
  for (auto& o : outputs_) {
    if (!written(*o)) continue;
    if (int error = renameFor(o->staged, o->target)) return undo(*o, "cannot write", error);
    o->placed = true;
  }
  for (auto& o : outputs_) {
    if (o->moved_aside) fs::remove_all(o->aside, ec);
    o->staged.clear();
    o->release(false);
  }
  outputs_.clear();
  return Status::success();
}

std::string OutputCommit::shown(std::string message) const {
  for (const auto& o : outputs_) {
    const std::string staged = o->staged.string();
    if (staged.empty()) continue;
    for (size_t at = message.find(staged); at != std::string::npos; at = message.find(staged, at + o->shown.size()))
      message.replace(at, staged.size(), o->shown);
  }
  return message;
}

}  // namespace morph::tools
