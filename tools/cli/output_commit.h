// tools/cli/output_commit.h — the one way every subcommand puts its outputs
// (frames, report.json, glTF, PNG, SVG, JSON, CSV) on disk; docs/outputs.md
// describes the protocol for users.
//
// A command declares each output before any work (addFile, addFolder): the
// declaration refuses an empty path, an output that is also an input or
// holds one, two outputs that overlap, and a folder holding files morph did
// not write (usage errors, exit 2); it takes a lock beside the target
// (.morph-lock-NAME, flock), removes what a killed run left for that target,
// and returns a staging path beside the target (.morph-partial-PID-NAME, same
// filesystem) for the command to write into. commit() then moves every
// existing target aside (.morph-old-PID-NAME), every staged output into
// place and removes the old ones; a failure half-way puts everything back.
// Without a commit (a failure, an interrupt) the destructor removes the
// staging, the locks and the parent folders it created, and the previous
// results stay as they were.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "morph/status.h"

namespace morph::tools {

/// Whether an entry of an existing folder output (its path relative to the
/// folder, '/'-separated) is one the command writes: replacing the folder
/// deletes only such entries, and a folder holding anything else is refused.
/// Directories for which it returns true are looked into.
using OwnedEntry = std::function<bool(const std::string& relative, bool is_directory)>;

/// The entries of `morph run` and `morph rig`: frame_NNNN.obj and report.json.
bool isFrameFolderEntry(const std::string& relative, bool is_directory);

/// One run's outputs, staged and then committed together (see above).
class OutputCommit {
 public:
  /// `inputs`: the files this run reads (empty names are ignored); no output
  /// may be one of them (same path or same file) or a folder that holds one.
  explicit OutputCommit(std::vector<std::string> inputs = {});
  /// Without a commit: removes the staging, the locks and the parent folders
  /// this object created (when empty); the targets are left as they were.
  ~OutputCommit();
  OutputCommit(const OutputCommit&) = delete;
  OutputCommit& operator=(const OutputCommit&) = delete;

  /// Declares the file `path`, given by `option` (named in messages, e.g.
  /// "--gltf"); its folder must exist. Sets *staged to where the command
  /// writes it. Fails with one line; failureCode() says 2 or 1.
  Status addFile(const std::string& option, const std::string& path, std::string* staged);
  /// Declares the folder `path`, replaced whole on commit; its missing parent
  /// folders are created (and removed again without a commit). *staged is an
  /// empty folder to fill. An existing folder must hold only `owned` entries.
  Status addFolder(const std::string& option, const std::string& path, const OwnedEntry& owned,
                   std::string* staged);
  /// Puts every declared output in place together, replacing what was there;
  /// on failure everything is as it was before and the message names the
  /// output. For tests, MORPH_OUTPUT_FAULT=commit:N fails the Nth rename.
  Status commit();

  /// `message` with each staged path replaced by its output's path as given,
  /// for errors of the code that wrote into the staging.
  std::string shown(std::string message) const;
  /// The exit status for the last failure: 2 for a usage error (a path that
  /// is empty, an input, overlapping or holding foreign files), else 1.
  int failureCode() const { return usage_error_ ? 2 : 1; }

 private:
  struct Output;
  Status add(const std::string& option, const std::string& path, bool folder, const OwnedEntry& owned,
             std::string* staged);
  Status checkPaths(const Output& out) const;
  Status usage(std::string message);
  /// The destructor's work, also run by the interrupt watchdog (interrupt.h).
  void releaseAll();

  std::vector<std::string> inputs_;
  std::vector<std::unique_ptr<Output>> outputs_;
  bool usage_error_ = false;
  int cleanup_id_ = 0;
};

}  // namespace morph::tools
