#include "output.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <unistd.h>

namespace fs = std::filesystem;

namespace morph::tools {

StagedDirectory::~StagedDirectory() {
  std::error_code ec;
  if (!staging_.empty()) fs::remove_all(staging_, ec);
  if (!committed_ && created_dir_) fs::remove_all(dir_, ec);
}

Status StagedDirectory::open(const std::string& dir) {
  dir_ = dir;
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) return Status::failure(dir + ": is not a directory");
  } else {
    if (!fs::create_directories(dir, ec))
      return Status::failure(dir + ": cannot create directory (" + ec.message() + ")");
    created_dir_ = true;
  }
  staging_ = (fs::path(dir) / (".morph-partial-" + std::to_string(::getpid()))).string();
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec))
    return Status::failure(dir + ": cannot write (" + (ec ? ec.message() : "exists") + ")");
  return Status::success();
}

Status StagedDirectory::stagedPath(const std::string& relative, std::string* path) {
  fs::path p = fs::path(staging_) / relative;
  std::error_code ec;
  fs::create_directories(p.parent_path(), ec);
  if (ec) return Status::failure(dir_ + ": cannot write (" + ec.message() + ")");
  // A path asked for again (a run that starts its frames over) is one file.
  if (std::find(files_.begin(), files_.end(), relative) == files_.end()) files_.push_back(relative);
  *path = p.string();
  return Status::success();
}

Status StagedDirectory::commit() {
  for (const std::string& rel : files_) {
    fs::path from = fs::path(staging_) / rel, to = fs::path(dir_) / rel;
    std::error_code ec;
    fs::create_directories(to.parent_path(), ec);
    if (std::rename(from.c_str(), to.c_str()) != 0)
      return Status::failure(to.string() + ": cannot write (" + std::strerror(errno) + ")");
  }
  committed_ = true;
  std::error_code ec;
  fs::remove_all(staging_, ec);
  staging_.clear();
  return Status::success();
}

std::string frameName(size_t index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame_%04zu.obj", index);
  return buf;
}

}  // namespace morph::tools
