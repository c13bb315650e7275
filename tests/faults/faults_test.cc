// The attacks of the reliability rounds, each reproduced as it was made: a manifest named
// twice, output edited and its lists forged to match, files planted in the output folder,
// names at the file system's limits, lists nested to take the stack, left-overs of killed
// runs, files that never end, names that break the view's page, links planted where weldc
// writes. Each test fails on the code the attack was made against. The next attack starts
// from here. Beside them: tests/faults/inputs_that_never_end (pipes and devices given to every
// command), and the language server's attacks in compiler/lsp/lsp_test.cc, beside its scripted
// client (a message nested 150 000 deep, an imported file's errors, an object id, a change of
// a document never opened).
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "compiler/build/build.h"
#include "compiler/build/build_cache.h"
#include "compiler/build/disk.h"
#include "compiler/build/remember.h"
#include "tests/test_files.h"

namespace weldc {
namespace {

namespace fs = std::filesystem;
using testing_files::read;

const fs::path kRoot = WELDC_SOURCE_DIR;

struct Outcome {
  int code;
  std::string out, err;
};

// A manifest of its own in a scratch folder, compiled there (paths print as given: relative).
class Faults : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing_files::scratch("weldc-faults");
    fs::current_path(dir_);
  }
  void TearDown() override { fs::current_path(kRoot); }

  static void write(const fs::path& path, const std::string& text) {
    if (path.has_parent_path()) fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
  }

  // Two sections of a block B on cart01, the first `depth` deep.
  static std::string manifest(int depth = 300, const std::string& second_robot = "cart01") {
    return fmt::format("import programs/vertical_fillet\nimport robots/cart01\n"
                       "block B \"two sections\" {{\n"
                       "  section S0 : vertical_fillet {{ depth = {} mm }} robot cart01\n"
                       "  section S1 : vertical_fillet {{ depth = 305 mm }} robot {}\n"
                       "}}\n",
                       depth, second_robot);
  }

  static Outcome compile(const std::vector<std::string>& files, const std::string& out = "out", bool rebuild = false) {
    CompileOptions options;
    options.out_dir = out;
    options.threads = 2;
    options.common.stdlib = {(kRoot / "stdlib").string()};
    options.targets = {"ref"};
    options.simulate = false;
    options.rebuild = rebuild;
    std::ostringstream o, e;
    const int code = run_compile(files, options, o, e);
    return {code, o.str(), e.str()};
  }

  // The files under `folder`, by path relative to it, with their bytes.
  static std::map<std::string, std::string> tree(const fs::path& folder) {
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(folder)) {
      if (entry.is_regular_file()) files[fs::relative(entry.path(), folder).string()] = read(entry.path());
    }
    return files;
  }

  fs::path dir_;
};

// Round 3, 1: `weldc compile B21P.weld *.weld` names the manifest twice; it wrote nothing, said
// nothing and exited 0, the old jobs left in place after an edit.
TEST_F(Faults, AManifestNamedTwiceIsCompiledOnce) {
  write("m.weld", manifest(300));
  ASSERT_EQ(compile({"m.weld"}).code, 0);
  const std::string old_job = read("out/B/cart01/S0.job");
  write("m.weld", manifest(301));
  const Outcome twice = compile({"m.weld", "m.weld", "./m.weld", (dir_ / "m.weld").string()});
  EXPECT_EQ(twice.code, 0) << twice.err;
  EXPECT_EQ(twice.err, "");
  EXPECT_EQ(twice.out, "block B: 2 of 2 sections compiled, 1 reused -> out/B\n");
  EXPECT_NE(read("out/B/cart01/S0.job"), old_job) << "the edit is compiled";
}

// Round 3, minor: the manifest's path spelled otherwise (absolute, not relative) reused nothing.
TEST_F(Faults, AManifestSpelledOtherwiseIsTheSameManifest) {
  write("m.weld", manifest());
  ASSERT_EQ(compile({"m.weld"}).code, 0);
  EXPECT_EQ(compile({(dir_ / "m.weld").string()}).out,
            "block B: 2 of 2 sections compiled, 2 reused, its folder unchanged -> out/B\n");
  EXPECT_EQ(compile({"../" + dir_.filename().string() + "/m.weld"}).out,
            "block B: 2 of 2 sections compiled, 2 reused, its folder unchanged -> out/B\n");
}

// Round 3, 4: a robot system of a 256-byte name: its section is refused, and its folder (for its
// summary) was still made, which failed, so that no section of the block was written.
TEST_F(Faults, ARobotSystemNameTooLongForAFolderLosesOnlyItsSections) {
  const std::string name(256, 's');
  write("m.weld", fmt::format("import robots/mini6\n"
                              "system {} : mini6 calibrated 2026-11-02 from \"a test\" {{\n"
                              "  base = pose(428 mm, 814 mm, 343 mm, -90 deg, 0 deg, 0 deg)\n"
                              "  tool = pose(0 mm, 0 mm, 428 mm, 0 deg, -18 deg, 0 deg)\n"
                              "}}\n",
                              name) +
                      manifest(300, name));
  const Outcome run = compile({"m.weld"});
  EXPECT_EQ(run.code, 1);
  EXPECT_NE(run.err.find(fmt::format("m.weld:10:11: error: section 'S1' cannot be written: its robot system's folder "
                                     "'{}...{}' is 256 bytes long, and a file name here can be 255 at most [E0714]",
                                     name.substr(0, 24), name.substr(0, 8))),
            std::string::npos)
      << run.err;
  EXPECT_EQ(run.out, "block B: 1 of 2 sections compiled, 1 refused -> out/B\n");
  EXPECT_TRUE(fs::is_regular_file("out/B/cart01/S0.job"));
  EXPECT_NE(read("out/B/summary.txt").find(name.substr(0, 12)), std::string::npos) << "the block's summary counts it";
}

// Round 3, 5: the output folder's list, or a block's cache file, nested 200 000 deep (400 KB):
// every later compile died (SIGSEGV, nlohmann's recursive copy) until it was deleted. A damaged
// list is no list: a clean rebuild.
TEST_F(Faults, ListsNestedTooDeepAreNoListsNotACrash) {
  write("m.weld", manifest());
  ASSERT_EQ(compile({"m.weld"}).code, 0);
  const std::map<std::string, std::string> built = tree("out/B");
  const std::string deep = std::string(200000, '[') + std::string(200000, ']');
  // Sealed with this user's key, as weldc itself would: the bound is what stops them.
  ASSERT_TRUE(Seal::mine());
  write(fs::path("out") / kBlockListFile, Seal::mine()->sealed("{\"format\": 4, \"run\": \"x\", \"blocks\": " + deep + ",\n"));
  write(fs::path("out/B") / kBuildCacheFile,
        Seal::mine()->sealed("{\"format\": 4, \"sections\": " + deep + ", \"block_files\": {},\n"));
  const Outcome run = compile({"m.weld"});
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(run.out, "block B: 2 of 2 sections compiled -> out/B\n") << "nothing reused";
  EXPECT_TRUE(tree("out/B") == built) << "a clean build's folder";
}

// Round 3, 3: files added to a block's folder (an old job of cart01, a whole cart09/) survived
// the next compile, "its folder unchanged", though docs/compile.md says they are removed.
TEST_F(Faults, FilesAddedToABlockFolderAreRemoved) {
  write("m.weld", manifest());
  ASSERT_EQ(compile({"m.weld"}).code, 0);
  const std::map<std::string, std::string> built = tree("out/B");
  write("out/B/cart01/S45FG_old.job", "001 MOVJ T00\n");
  write("out/B/cart09/S1.job", "001 MOVJ T00\n");
  const Outcome run = compile({"m.weld"});
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(run.out, "block B: 2 of 2 sections compiled, 2 reused -> out/B\n") << "written again, not unchanged";
  EXPECT_FALSE(fs::exists("out/B/cart01/S45FG_old.job"));
  EXPECT_FALSE(fs::exists("out/B/cart09"));
  EXPECT_TRUE(tree("out/B") == built) << "a clean build's folder";
  // An empty folder added is as foreign as a file.
  fs::create_directories("out/B/cart09");
  EXPECT_EQ(compile({"m.weld"}).out, "block B: 2 of 2 sections compiled, 2 reused -> out/B\n");
  EXPECT_FALSE(fs::exists("out/B/cart09"));
  EXPECT_EQ(compile({"m.weld"}).out, "block B: 2 of 2 sections compiled, 2 reused, its folder unchanged -> out/B\n");
}

// Round 3, 6: a `.B.new` left by a run killed while it synced (13 MB of old jobs) stayed as long
// as the block did not change; docs/compile.md says the next run removes it. So it does,
// whether the block is compiled, found unchanged, or passed over unread.
TEST_F(Faults, WhatAKilledRunLeftBesideABlockIsRemovedByTheNextRun) {
  write("m.weld", manifest());
  ASSERT_EQ(compile({"m.weld"}).code, 0);
  for (const char* leftover : {"out/.B.new/cart01/S0.job", "out/.B.new-3/cart01/S0.job", "out/.B.old/index.json"}) {
    write(leftover, "old\n");
  }
  const Outcome passed_over = compile({"m.weld"});
  EXPECT_EQ(passed_over.out, "block B: 2 of 2 sections compiled, 2 reused, its folder unchanged -> out/B\n");
  EXPECT_EQ(passed_over.err, "");
  for (const char* leftover : {"out/.B.new", "out/.B.new-3", "out/.B.old"}) EXPECT_FALSE(fs::exists(leftover)) << leftover;
  // Found unchanged (the list gone, so the block is read and its sections reused).
  write("out/.B.new/index.json", "old\n");
  fs::remove(fs::path("out") / kBlockListFile);
  EXPECT_EQ(compile({"m.weld"}).out, "block B: 2 of 2 sections compiled, 2 reused, its folder unchanged -> out/B\n");
  EXPECT_FALSE(fs::exists("out/.B.new"));
}

// Replaces the first `from` in the file with `to`; the test fails if there is none.
void replace_in(const fs::path& path, const std::string& from, const std::string& to) {
  std::string text = read(path);
  const size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << "no '" << from << "' in " << path;
  std::ofstream(path, std::ios::binary) << text.replace(at, from.size(), to);
}

// Round 3, 2: a job edited by hand (one joint 0.8 rad off), its size and hash updated in the
// block's cache file and the folder's hash in the block list: "its folder unchanged", exit 0,
// and the forged job survived the next rebuild too; a forged cycle time (99 999 s) reached
// summary.txt. The lists now carry a seal that only this user's weldc can make.
TEST_F(Faults, AJobEditedWithItsHashesForgedIsCompiledAgain) {
  write("m.weld", manifest());
  ASSERT_EQ(compile({"m.weld"}).code, 0);
  const std::map<std::string, std::string> built = tree("out/B");
  const std::string job = read("out/B/cart01/S0.job");
  const size_t joint = job.find("T01 = ") + 6;
  std::string forged = job;
  forged.replace(joint, 7, forged.substr(joint, 1) == "-" ? "-0.5305" : "-0.8000");
  ASSERT_NE(forged, job);
  write("out/B/cart01/S0.job", forged);
  replace_in("out/B/.weldc-cache.json", content_hash(job), content_hash(forged));
  replace_in("out/B/.weldc-cache.json", "\"cycle_s\":131.1", "\"cycle_s\":99999.1");
  RealDisk disk;
  const std::string listed = read(fs::path("out") / kBlockListFile);
  const size_t folder = listed.find("\"folder\":\"") + 10;
  replace_in(fs::path("out") / kBlockListFile, listed.substr(folder, 32), *folder_description_hash(disk, "out/B"));

  const Outcome run = compile({"m.weld"});
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(run.out, "block B: 2 of 2 sections compiled -> out/B\n") << "nothing of the forged lists is believed";
  EXPECT_EQ(read("out/B/cart01/S0.job"), job);
  EXPECT_EQ(read("out/B/cart01/summary.txt").find("99999"), std::string::npos);
  EXPECT_TRUE(tree("out/B") == built) << "a clean build's folder";
}

// Round 3, 9: `weldc view -o DIR` wrote three.js through a `DIR/three` link planted to point
// elsewhere. The folders weldc makes inside the one named are its own, never a link.
TEST_F(Faults, TheViewWritesNothingThroughALinkPlantedInItsFolder) {
  write("m.weld", manifest());
  fs::create_directories("elsewhere");
  fs::create_directories("view");
  fs::create_symlink(dir_ / "elsewhere", "view/three");
  CompileOptions options;
  options.view_dir = "view";
  options.common.stdlib = {(kRoot / "stdlib").string()};
  std::ostringstream out, err;
  EXPECT_EQ(run_view({"m.weld"}, options, out, err), 1);
  EXPECT_NE(err.str().find("error: the view of block 'B' not written: cannot write into 'view/three': it is not a "
                           "folder of its own (a link, or a file), which weldc does not write through [E0709]"),
            std::string::npos)
      << err.str();
  EXPECT_TRUE(fs::is_empty("elsewhere"));
}

// A link planted at the name of the temporary file weldc writes a page under (before renaming
// it into place) is not written through either.
TEST_F(Faults, NoFileIsWrittenThroughALinkAtItsName) {
  RealDisk disk;
  std::string error;
  fs::create_symlink(dir_ / "target", "planted");
  EXPECT_FALSE(disk.write_file("planted", "text\n", &error));
  EXPECT_EQ(error, "cannot write 'planted': Too many levels of symbolic links");
  EXPECT_FALSE(fs::exists("target"));
}

// Round 3, minor: a CSV file named with a terminal's escape codes had them printed raw in the
// `block ...:` line and the messages (recolouring, or rewriting, what the terminal showed).
TEST_F(Faults, ControlCharactersInANameAreEscapedWhereverPrinted) {
  write("bad\x1b[31mred.csv", "section,type,robot,depth [mm]\nS0,vertical_fillet,cart01,300\n");
  const Outcome run = compile({"bad\x1b[31mred.csv"});
  EXPECT_EQ(run.out, "block bad\\x1b[31mred: 1 of 1 sections compiled -> out/bad__31mred\n");
  EXPECT_NE(run.err.find("bad\\x1b[31mred.csv:1:1: warning:"), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find('\x1b'), std::string::npos);
}

// Round 3, minor: block names of 249 and 250 bytes were refused, though the hidden folder they
// are first written under (`.NAME.new`) fits a 255-byte file name.
TEST_F(Faults, ABlockNameWhoseHiddenFolderFitsIsWritten) {
  const std::string name = "B" + std::string(249, 'b');
  std::string text = manifest();
  text.replace(text.find("block B "), 8, "block " + name + " ");
  write("m.weld", text);
  const Outcome run = compile({"m.weld"});
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_TRUE(fs::is_regular_file(fs::path("out") / name / "cart01/S0.job"));
}

// Round 3, minor: robot systems whose names differ only in case had folders of their own,
// which a file system that tells names apart without case would merge.
TEST_F(Faults, RobotSystemsThatDifferOnlyInCaseAreRefusedAsSectionIdsAre) {
  write("m.weld", "import robots/mini6\n"
                  "system CART01 : mini6 calibrated 2026-11-02 from \"a test\" {\n"
                  "  base = pose(428 mm, 814 mm, 343 mm, -90 deg, 0 deg, 0 deg)\n"
                  "  tool = pose(0 mm, 0 mm, 428 mm, 0 deg, -18 deg, 0 deg)\n"
                  "}\n" +
                      manifest(300, "CART01"));
  const Outcome run = compile({"m.weld"});
  EXPECT_EQ(run.code, 1);
  EXPECT_NE(run.err.find("m.weld:10:57: error: section 'S1' cannot be written: its robot system 'CART01' would write the "
                         "folder that 'cart01' writes [E0713]"),
            std::string::npos)
      << run.err;
  EXPECT_EQ(run.out, "block B: 1 of 2 sections compiled, 1 refused -> out/B\n");
  EXPECT_FALSE(fs::exists("out/B/CART01"));
}

}  // namespace
}  // namespace weldc
