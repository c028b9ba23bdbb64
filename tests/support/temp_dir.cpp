// tests/support/temp_dir.cpp — see temp_dir.h.
#include "support/temp_dir.h"

#include <stdlib.h>  // mkdtemp

#include <system_error>

namespace morph::test {

namespace fs = std::filesystem;

void TempDirTest::SetUp() {
  std::string pattern = (fs::path(::testing::TempDir()) / (prefix_ + "XXXXXX")).string();
  ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
  dir_ = pattern;
}

void TempDirTest::TearDown() {
  std::error_code ignored;
  fs::remove_all(dir_, ignored);
}

std::string TempDirTest::path(const std::string& name) const { return (dir_ / name).string(); }

std::vector<std::string> TempDirTest::entries() const {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir_)) names.push_back(entry.path().filename().string());
  return names;
}

}  // namespace morph::test
