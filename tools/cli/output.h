// tools/cli/output.h — writing a run's results: staged frame directories and the
// report. Nothing appears under the destination until everything is written.
#pragma once

#include <string>
#include <vector>

#include "morph/status.h"

namespace morph::tools {

/// A destination directory filled through a hidden staging directory inside
/// it: files are written to DIR/.morph-partial-PID/…, then commit() renames
/// each into place (replacing files of the same name only then). If commit()
/// is never reached, the destructor removes the staging directory, and DIR
/// itself when this object created it.
class StagedDirectory {
 public:
  StagedDirectory() = default;
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;
  ~StagedDirectory();

  /// Creates DIR (if needed) and the staging directory. Fails with
  /// "DIR: cannot create directory (reason)" or "DIR: is not a directory".
  Status open(const std::string& dir);
  /// Where to write the file that will become DIR/relative (subdirectories of
  /// `relative` are created on demand).
  Status stagedPath(const std::string& relative, std::string* path);
  /// Moves every staged file into DIR. Fails (and rolls back what it can)
  /// with a message naming the file.
  Status commit();
  const std::string& directory() const { return dir_; }

 private:
  std::string dir_, staging_;
  std::vector<std::string> files_;
  bool created_dir_ = false;
  bool committed_ = false;
};

/// frame_0000.obj style names.
std::string frameName(size_t index);

}  // namespace morph::tools
