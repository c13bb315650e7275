// Golden tests in the style of rustc's UI tests and LLVM's lit: every tests/cases/**/*.weld
// and *.csv is run through weldc, and what it prints on stderr must equal the .stderr file
// beside it. The command is `weldc check FILE`, unless the case's first line says another:
//
//   // RUN: weldc compile %s --target tp -o %t
//
// with %s the case file and %t a scratch folder (the standard library is always the
// repository's). A case named fail_* must fail (exit 1); warn_* must pass (exit 0) and say
// what the .stderr holds; any other must pass and print nothing on stderr. Files under a
// lib/ folder are used by cases, not cases themselves.
//
// WELDC_BLESS=1 rewrites the .stderr files from what weldc prints now: review the diff.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include "compiler/driver/cli.h"
#include "compiler/front/diagnostics.h"

namespace weldc {
namespace {

namespace fs = std::filesystem;

const fs::path kRoot = WELDC_SOURCE_DIR;

std::vector<std::string> case_files(const fs::path& folder) {
  std::vector<std::string> out;
  for (const auto& entry : fs::recursive_directory_iterator(kRoot / folder)) {
    const fs::path relative = fs::relative(entry.path(), kRoot);
    if (entry.path().extension() != ".weld" && entry.path().extension() != ".csv") continue;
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

// The case's command: its RUN line, or `check FILE`.
std::vector<std::string> command_of(const std::string& relative, const fs::path& scratch) {
  const std::string text = read(kRoot / relative);
  const std::string run = "// RUN: weldc ";
  if (!text.starts_with(run)) return {"check", "--stdlib", "stdlib", relative};
  std::vector<std::string> args;
  std::istringstream words(text.substr(run.size(), text.find('\n') - run.size()));
  for (std::string w; words >> w;) {
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"%s", relative}, {"%t", scratch.string()}}) {
      for (size_t at = w.find(from); at != std::string::npos; at = w.find(from, at + to.size())) w.replace(at, 2, to);
    }
    args.push_back(w);
    if (args.size() == 1) {
      args.push_back("--stdlib");
      args.push_back("stdlib");
    }
  }
  return args;
}

CheckRun run_case(const std::string& relative) {
  // Paths print as given: relative to the repository, the same on every machine.
  fs::current_path(kRoot);
  static int cases = 0;
  const fs::path scratch = fs::temp_directory_path() / fmt::format("weldc-golden-{}-{}", getpid(), ++cases);
  fs::create_directories(scratch);
  std::ostringstream out, err;
  const int code = run_cli(command_of(relative, scratch), out, err, false);
  fs::remove_all(scratch);
  return {code, out.str(), err.str()};
}

class Golden : public testing::TestWithParam<std::string> {};

TEST_P(Golden, MatchesExpectedDiagnostics) {
  const std::string& file = GetParam();
  const CheckRun run = run_case(file);
  const std::string name = fs::path(file).filename().string();
  const bool should_fail = name.starts_with("fail_");
  const bool says_something = should_fail || name.starts_with("warn_");
  EXPECT_EQ(run.code, should_fail ? 1 : 0) << run.err;
  const fs::path expected = kRoot / fs::path(file).replace_extension(".stderr");
  if (const char* bless = std::getenv("WELDC_BLESS"); bless && std::string(bless) == "1") {
    if (says_something) std::ofstream(expected, std::ios::binary) << run.err;
    return;
  }
  if (!says_something) {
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
  const CheckRun run = run_case(GetParam());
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

// Every diagnostic weldc can report is shown by at least one golden case (here, or in
// tests/golden: the example block's refusals), so that its whole text is reviewed. The few no input file can cause are listed with the test that makes
// them, and that test must name the id.
TEST(Golden, EveryDiagnosticHasACase) {
  const std::map<std::string, std::string> elsewhere = {
      {"E0003", "tests/hostile_test.cc"},         // a file over 16 MB
      {"E0709", "tests/compile_test.cc"},  // a disk that fails
      {"W0709", "tests/compile_test.cc"},  // a folder a disk will not remove, a swap stopped halfway
      {"E0711", "compiler/build/readback_test.cc"},  // a bug in weldc
      {"E0800", "compiler/backends/ref_reader_test.cc"},  // a job file, read by weldc import
      {"E0704", "compiler/lower/section_job_test.cc"},    // an IK held to one iteration
      {"E0720", "compiler/lower/section_job_test.cc"},    // joint ranges narrowed to the job's points
      {"E0723", "compiler/lower/section_job_test.cc"},    // a configuration-change limit made tight
      {"W0703", "tests/compile_test.cc"},  // a compile simulating a robot without link volumes
      {"W0704", "compiler/driver/cli_test.cc"},  // weldc view of a robot whose mesh is not found
      {"E0810", "compiler/urdf/urdf_test.cc"},  // URDF files, read by weldc import-urdf
      {"E0811", "compiler/urdf/urdf_test.cc"},
      {"E0812", "compiler/urdf/urdf_test.cc"},
      {"E0813", "compiler/urdf/urdf_test.cc"},
      {"E0814", "compiler/urdf/urdf_test.cc"},
      {"W0810", "compiler/urdf/urdf_test.cc"},
      {"E0820", "compiler/ocx/read_test.cc"},  // OCX files, read by weldc import-ocx
      {"E0821", "compiler/ocx/read_test.cc"},
      {"E0822", "compiler/ocx/read_test.cc"},
      {"E0823", "compiler/ocx/read_test.cc"},
      {"E0824", "compiler/ocx/read_test.cc"},
      {"E0825", "compiler/ocx/read_test.cc"},
      {"E0826", "compiler/ocx/read_test.cc"},
      {"W0820", "compiler/ocx/read_test.cc"},
      {"W0821", "compiler/ocx/read_test.cc"},
  };
  std::string shown;
  for (const char* folder : {"tests/cases", "tests/golden"}) {
    for (const auto& entry : fs::recursive_directory_iterator(kRoot / folder)) {
      if (entry.path().extension() == ".stderr") shown += read(entry.path());
    }
  }
  for (const DiagInfo& d : all_diagnostics()) {
    const std::string id = d.id;
    if (const auto it = elsewhere.find(id); it != elsewhere.end()) {
      EXPECT_NE(read(kRoot / it->second).find(id), std::string::npos) << id << " is not in " << it->second;
      continue;
    }
    EXPECT_NE(shown.find("[" + id + "]"), std::string::npos) << id << " has no golden case";
  }
}

}  // namespace
}  // namespace weldc
