// Files for the driver's tests: a folder of each test's own, and a file's whole text.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

namespace weldc::testing_files {

// An empty folder for the running test, named after it and the process (ctest runs the tests
// as parallel processes): `prefix` says which suite's.
inline std::filesystem::path scratch(const std::string& prefix) {
  const auto* test = testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / (prefix + "-" + test->name() + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace weldc::testing_files
