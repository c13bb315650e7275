// Golden tests in the style of rustc's UI tests: every tests/cases/**/*.weld is checked
// with `weldc check`, and what it prints must equal the .stderr file beside it. A case
// named fail_* must fail (exit 1); any other must pass (exit 0) and print nothing.
// Files under a lib/ folder are imported by cases, not cases themselves.
//
// WELDC_BLESS=1 rewrites the .stderr files from what weldc prints now: review the diff.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "compiler/driver/commands.h"

namespace weldc {
namespace {

namespace fs = std::filesystem;

const fs::path kRoot = WELDC_SOURCE_DIR;

std::vector<std::string> case_files(const fs::path& folder) {
  std::vector<std::string> out;
  for (const auto& entry : fs::recursive_directory_iterator(kRoot / folder)) {
    const fs::path relative = fs::relative(entry.path(), kRoot);
    if (entry.path().extension() != ".weld") continue;
    if (relative.string().find("/lib/") != std::string::npos) continue;
    out.push_back(relative.string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct CheckRun {
  int code;
  std::string out, err;
};

CheckRun check(const std::string& relative) {
  // Paths print as given: relative to the repository, the same on every machine.
  fs::current_path(kRoot);
  CommonOptions options;
  options.stdlib = {"stdlib"};
  std::ostringstream out, err;
  const int code = run_check({relative}, options, out, err);
  return {code, out.str(), err.str()};
}

class Golden : public testing::TestWithParam<std::string> {};

TEST_P(Golden, MatchesExpectedDiagnostics) {
  const std::string& file = GetParam();
  const CheckRun run = check(file);
  const bool should_fail = fs::path(file).filename().string().starts_with("fail_");
  EXPECT_EQ(run.code, should_fail ? 1 : 0) << run.err;
  EXPECT_EQ(run.out, "");
  const fs::path expected = kRoot / fs::path(file).replace_extension(".stderr");
  if (const char* bless = std::getenv("WELDC_BLESS"); bless && std::string(bless) == "1") {
    if (should_fail) std::ofstream(expected, std::ios::binary) << run.err;
    return;
  }
  if (!should_fail) {
    EXPECT_EQ(run.err, "");
    EXPECT_FALSE(fs::exists(expected)) << "a passing case has no .stderr";
    return;
  }
  ASSERT_TRUE(fs::exists(expected)) << "no " << expected << "; run with WELDC_BLESS=1 to write it";
  EXPECT_EQ(run.err, read(expected));
}

INSTANTIATE_TEST_SUITE_P(Cases, Golden, testing::ValuesIn(case_files("tests/cases")),
                         [](const testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param.substr(std::string("tests/cases/").size());
                           for (char& c : name) {
                             if (!isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name;
                         });

// The standard library checks clean, file by file.
class Stdlib : public testing::TestWithParam<std::string> {};

TEST_P(Stdlib, ChecksClean) {
  const CheckRun run = check(GetParam());
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(run.err, "");
}

INSTANTIATE_TEST_SUITE_P(Files, Stdlib, testing::ValuesIn(case_files("stdlib")),
                         [](const testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& c : name) {
                             if (!isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace weldc
