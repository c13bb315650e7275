// Files for the tests: a folder of each test's own, and a file's whole text.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

namespace weldc::testing_files {

// Removes `dir` when the test program ends, so that runs leave nothing behind in the
// temporary folder.
inline void remove_at_exit(const std::filesystem::path& dir) {
  struct Folders {
    std::vector<std::filesystem::path> paths;
    ~Folders() {
      std::error_code ignored;  // a folder a test made unremovable stays
      for (const std::filesystem::path& path : paths) std::filesystem::remove_all(path, ignored);
    }
  };
  static Folders folders;
  folders.paths.push_back(dir);
}

// An empty folder for the running test, removed at the end, named after it and the process (ctest runs the tests
// as parallel processes): `prefix` says which suite's.
inline std::filesystem::path scratch(const std::string& prefix) {
  const auto* test = testing::UnitTest::GetInstance()->current_test_info();
  std::string name = test->name();  // a parameterised test's is "Name/0"
  std::replace(name.begin(), name.end(), '/', '_');
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / (prefix + "-" + name + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  remove_at_exit(dir);
  return dir;
}

inline std::string read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace weldc::testing_files
