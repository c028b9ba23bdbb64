// tests/support/temp_dir.h — a GoogleTest fixture with an empty directory of
// its own for each test, removed afterwards (the io tests write their inputs
// and outputs there).
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace morph::test {

/// Each test gets a fresh directory under ::testing::TempDir(), named
/// `prefix` plus six random characters, removed with its contents afterwards.
class TempDirTest : public ::testing::Test {
 protected:
  /// `prefix`: the start of the directory's name (e.g. "morph_io_").
  explicit TempDirTest(std::string prefix) : prefix_(std::move(prefix)) {}

  /// Creates the directory (a failure is a fatal test failure).
  void SetUp() override;
  /// Removes the directory and everything in it; errors are ignored.
  void TearDown() override;

  /// The path of `name` in the test's directory.
  std::string path(const std::string& name) const;
  /// The names of the directory's entries, in the order the system lists them.
  std::vector<std::string> entries() const;

 private:
  std::string prefix_;
  std::filesystem::path dir_;
};

}  // namespace morph::test
