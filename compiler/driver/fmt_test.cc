#include "compiler/driver/fmt.h"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/test_files.h"

namespace weldc {
namespace {

namespace fs = std::filesystem;

const char* const kMessy = "rules for s {\n   let a=1 mm\n point H1 = (a,a,a)   // the corner\n}\n";
const char* const kTidy = "rules for s {\n  let a = 1 mm\n  point H1 = (a, a, a)  // the corner\n}\n";

struct FmtRun {
  int code;
  std::string out, err;
};

// A folder of its own for each test, the tests' files in it, and the current folder there so
// that paths print as given.
class FmtCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    previous_ = fs::current_path();
    dir_ = testing_files::scratch("weldc-fmt");
    fs::current_path(dir_);
  }
  void TearDown() override {
    fs::current_path(previous_);
    fs::remove_all(dir_);
  }

  static void write(const fs::path& path, const std::string& text) {
    if (path.has_parent_path()) fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
  }
  static std::string read(const fs::path& path) { return testing_files::read(path); }
  static FmtRun fmt(std::vector<std::string> files, bool check = false, bool diff = false) {
    RealDisk disk;
    std::ostringstream out, err;
    const int code = run_fmt(files, {check, diff}, {}, disk, out, err);
    return {code, out.str(), err.str()};
  }

  fs::path dir_, previous_;
};

TEST_F(FmtCommand, RewritesAFileInPlaceAndThenLeavesItAlone) {
  write("a.weld", kMessy);
  const FmtRun first = fmt({"a.weld"});
  EXPECT_EQ(first.code, 0) << first.err;
  EXPECT_EQ(first.out + first.err, "");
  EXPECT_EQ(read("a.weld"), kTidy);
  EXPECT_EQ(fmt({"a.weld"}).code, 0);
  EXPECT_EQ(read("a.weld"), kTidy);
}

TEST_F(FmtCommand, CheckListsTheFilesThatWouldChangeAndWritesNothing) {
  write("messy.weld", kMessy);
  write("tidy.weld", kTidy);
  const FmtRun run = fmt({"messy.weld", "tidy.weld"}, true);
  EXPECT_EQ(run.code, 1);
  EXPECT_EQ(run.out, "messy.weld\n");
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(read("messy.weld"), kMessy);
  EXPECT_EQ(fmt({"tidy.weld"}, true).code, 0);
}

TEST_F(FmtCommand, DiffIsAUnifiedDiffThatPatchApplies) {
  write("a.weld", kMessy);
  const FmtRun run = fmt({"a.weld"}, false, true);
  EXPECT_EQ(run.code, 0);
  EXPECT_EQ(run.out,
            "--- a.weld\n+++ a.weld\n@@ -1,4 +1,4 @@\n rules for s {\n-   let a=1 mm\n- point H1 = (a,a,a)   // the corner\n"
            "+  let a = 1 mm\n+  point H1 = (a, a, a)  // the corner\n }\n");
  EXPECT_EQ(read("a.weld"), kMessy) << "--diff writes nothing";
  write("a.diff", run.out);
  ASSERT_EQ(std::system("patch --quiet -p0 < a.diff"), 0);
  EXPECT_EQ(read("a.weld"), kTidy);
  // With --check too: the diff, and exit 1.
  write("b.weld", kMessy);
  EXPECT_EQ(fmt({"b.weld"}, true, true).code, 1);
}

TEST_F(FmtCommand, AFileWithASyntaxErrorIsReportedAndTheOthersFormatted) {
  write("bad.weld", "rules for s {\n  let = 1 mm\n}\n");
  write("good.weld", kMessy);
  const FmtRun run = fmt({"bad.weld", "good.weld"});
  EXPECT_EQ(run.code, 1);
  EXPECT_EQ(run.err,
            "bad.weld:2:7: error: expected a name [E0100]\n"
            "2 |   let = 1 mm\n"
            "  |       ^\n"
            "1 error\n");
  EXPECT_EQ(read("bad.weld"), "rules for s {\n  let = 1 mm\n}\n");
  EXPECT_EQ(read("good.weld"), kTidy);
}

TEST_F(FmtCommand, AFolderMeansItsWeldFilesAtAnyDepth) {
  write("lib/a.weld", kMessy);
  write("lib/deeper/b.weld", kMessy);
  write("lib/notes.txt", "not weld");
  const FmtRun run = fmt({"lib"}, true);
  EXPECT_EQ(run.code, 1);
  EXPECT_EQ(run.out, "lib/a.weld\nlib/deeper/b.weld\n");
}

TEST_F(FmtCommand, ACsvManifestIsRefused) {
  write("B.csv", "id,type,robot\n");
  const FmtRun run = fmt({"B.csv"});
  EXPECT_EQ(run.code, 2);
  EXPECT_EQ(run.err,
            "weldc fmt: error: 'B.csv' is a table (a CSV manifest): weldc fmt formats weld files\n"
            "Run with --help for more information.\n");
}

TEST_F(FmtCommand, AMissingFileIsAnErrorWithItsName) {
  const FmtRun run = fmt({"nowhere.weld"});
  EXPECT_EQ(run.code, 1);
  EXPECT_EQ(run.err, "nowhere.weld:1:1: error: cannot read 'nowhere.weld': no such file [E0001]\n1 error\n");
}

}  // namespace
}  // namespace weldc
