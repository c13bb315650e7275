#include "compiler/build/folder_swap.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "tests/test_files.h"

namespace weldc {
namespace {

namespace fs = std::filesystem;
using testing_files::read;

fs::path scratch() { return testing_files::scratch("weldc-output"); }

// The reason is the failing call's, not whatever errno a later call left ("Success").
TEST(Output, AFailedWriteSaysWhyTheCallFailed) {
  const fs::path dir = scratch();
  RealDisk disk;
  std::string error;
  EXPECT_FALSE(disk.write_file(dir, "x", &error));
  EXPECT_EQ(error, "cannot write '" + dir.string() + "': Is a directory");
  EXPECT_FALSE(disk.write_file(dir / "none" / "f.weld", "x", &error));
  EXPECT_EQ(error, "cannot write '" + (dir / "none" / "f.weld").string() + "': No such file or directory");
}

// A symlink, a pipe or a folder where the output goes is refused and left as it was: the
// rename would have replaced it with a regular file (it replaced a device node once).
TEST(Output, AnythingButARegularFileIsNotReplaced) {
  const fs::path dir = scratch();
  std::ofstream(dir / "real.weld") << "mine";
  fs::create_symlink(dir / "real.weld", dir / "link.weld");
  ASSERT_EQ(::mkfifo((dir / "pipe.weld").c_str(), 0644), 0);
  fs::create_directory(dir / "folder.weld");
  RealDisk disk;
  for (const char* name : {"link.weld", "pipe.weld", "folder.weld"}) {
    std::string error;
    EXPECT_FALSE(write_file_atomically(disk, dir / name, "new", &error)) << name;
    EXPECT_EQ(error, "cannot write '" + (dir / name).string() +
                         "': it is not a regular file (a folder, a device, a pipe or a symlink), which weldc does not replace");
  }
  EXPECT_TRUE(fs::is_symlink(dir / "link.weld"));
  EXPECT_EQ(read(dir / "real.weld"), "mine");
  EXPECT_TRUE(fs::is_fifo(dir / "pipe.weld"));
  EXPECT_TRUE(fs::is_directory(dir / "folder.weld"));
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 4) << "no temporary file left";
}

// The temporary file is weldc's own: a user's `X.tmp` beside the target is not written over.
TEST(Output, AUsersTmpFileIsLeftAlone) {
  const fs::path dir = scratch();
  std::ofstream(dir / "cart09.weld.tmp") << "my notes";
  RealDisk disk;
  std::string error;
  ASSERT_TRUE(write_file_atomically(disk, dir / "cart09.weld", "system", &error)) << error;
  EXPECT_EQ(read(dir / "cart09.weld"), "system");
  EXPECT_EQ(read(dir / "cart09.weld.tmp"), "my notes");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 2);
}

// Logs the calls that change the disk, as "what path" relative to `root`.
class LoggingDisk : public RealDisk {
 public:
  explicit LoggingDisk(fs::path root) : root_(std::move(root)) {}
  bool write_file(const fs::path& path, const std::string& contents, std::string* error) override {
    note("write", path);
    return RealDisk::write_file(path, contents, error);
  }
  bool sync(const fs::path& path, std::string* error) override {
    note("sync", path);
    return fail_sync_ ? fail(path, error) : RealDisk::sync(path, error);
  }
  bool sync_file_system(const fs::path& path, std::string* error) override {
    note("syncfs", path);
    return fail_sync_ ? fail(path, error) : RealDisk::sync_file_system(path, error);
  }
  Exchange exchange(const fs::path& a, const fs::path& b, std::string* error) override {
    note("exchange", a);
    return RealDisk::exchange(a, b, error);
  }
  std::vector<std::string> log;
  bool fail_sync_ = false;

 private:
  void note(const char* what, const fs::path& path) { log.push_back(fmt::format("{} {}", what, fs::relative(path, root_).string())); }
  static bool fail(const fs::path& path, std::string* error) {
    *error = "cannot make '" + path.string() + "': Input/output error";
    return false;
  }
  fs::path root_;
};

// Durable once it says so: every file written, one sync of the file system before the new
// folder is swapped in, and the parent's entries synced after; not a sync a file.
TEST(Output, AReplacedFolderIsSyncedOnceBeforeTheSwapAndItsParentAfter) {
  const fs::path dir = scratch();
  LoggingDisk disk(dir);
  std::string error;
  ReplaceNotes notes;
  const std::map<std::string, std::string> files = {{"a/1.job", "1"}, {"a/2.job", "2"}, {"index.json", "{}"}};
  ASSERT_TRUE(replace_folder(disk, dir, "B", files, &error, &notes)) << error;
  EXPECT_EQ(disk.log, (std::vector<std::string>{"write .B.new/a/1.job", "write .B.new/a/2.job", "write .B.new/index.json",
                                                "syncfs .B.new", "sync ."}));
  disk.log.clear();
  ASSERT_TRUE(replace_folder(disk, dir, "B", files, &error, &notes)) << error;
  EXPECT_EQ(disk.log, (std::vector<std::string>{"write .B.new/a/1.job", "write .B.new/a/2.job", "write .B.new/index.json",
                                                "syncfs .B.new", "exchange .B.new", "sync ."}));
  EXPECT_TRUE(notes.warnings.empty());

  // A sync that fails (a full disk may say so only then) leaves the old output, and says why.
  disk.fail_sync_ = true;
  EXPECT_FALSE(replace_folder(disk, dir, "B", {{"index.json", "new"}}, &error, &notes));
  EXPECT_EQ(error, "cannot make '" + (dir / ".B.new").string() + "': Input/output error");
  EXPECT_EQ(read(dir / "B/index.json"), "{}");
  EXPECT_FALSE(fs::exists(dir / ".B.new"));
}

// Folders staged together are made durable together: one sync of the file system for all,
// then each swapped in, and their parent synced once. A sync that fails fails every one of
// them, each old output left as it was and no hidden folder left behind.
TEST(Output, StagedFoldersShareOneSync) {
  const fs::path dir = scratch();
  LoggingDisk disk(dir);
  std::string error;
  ReplaceNotes notes;
  ASSERT_TRUE(replace_folder(disk, dir, "B", {{"index.json", "old B"}}, &error, &notes)) << error;
  std::vector<StagedFolder> staged;
  for (const char* block : {"A", "B", "C"}) {
    std::optional<StagedFolder> s = stage_folder(disk, dir, block, {{"index.json", std::string("new ") + block}}, &error, &notes);
    ASSERT_TRUE(s) << error;
    staged.push_back(*s);
  }
  disk.log.clear();
  const std::vector<PlacedFolder> placed = put_in_place(disk, staged);
  EXPECT_EQ(disk.log, (std::vector<std::string>{"syncfs .A.new", "exchange .B.new", "sync ."}));
  ASSERT_EQ(placed.size(), 3u);
  for (const PlacedFolder& p : placed) {
    EXPECT_TRUE(p.written) << p.error;
    EXPECT_TRUE(p.warnings.empty());
  }
  for (const char* block : {"A", "B", "C"}) EXPECT_EQ(read(dir / block / "index.json"), std::string("new ") + block);

  staged.clear();
  for (const char* block : {"A", "B"}) staged.push_back(*stage_folder(disk, dir, block, {{"index.json", "newer"}}, &error, &notes));
  disk.fail_sync_ = true;
  for (const PlacedFolder& p : put_in_place(disk, staged)) {
    EXPECT_FALSE(p.written);
    EXPECT_EQ(p.error, "cannot make '" + (dir / ".A.new").string() + "': Input/output error");
  }
  EXPECT_EQ(read(dir / "A" / "index.json"), "new A");
  EXPECT_EQ(read(dir / "B" / "index.json"), "new B");
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"A", "B", "C"}));
}

// The committer puts in place every folder it is given, on its own thread, and says each
// one's outcome before wait() returns.
TEST(Output, TheCommitterPlacesEveryFolderBeforeWaitReturns) {
  const fs::path dir = scratch();
  RealDisk disk;
  std::vector<PlacedFolder> placed(20);
  {
    FolderCommitter committer(disk);
    for (size_t i = 0; i < placed.size(); ++i) {
      std::string error;
      ReplaceNotes notes;
      const std::string block = fmt::format("B{}", i);
      std::optional<StagedFolder> s = stage_folder(disk, dir, block, {{"cart01/S.job", block}}, &error, &notes);
      ASSERT_TRUE(s) << error;
      committer.commit(std::move(*s), [&placed, i](PlacedFolder p) { placed[i] = std::move(p); });
    }
    committer.wait();
    for (size_t i = 0; i < placed.size(); ++i) {
      EXPECT_TRUE(placed[i].written) << placed[i].error;
      EXPECT_EQ(read(dir / fmt::format("B{}", i) / "cart01" / "S.job"), fmt::format("B{}", i));
    }
  }
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 20) << "no hidden folder left";
}

// Folders given while the committer gathers share one sync of the file system; wait() ends
// the gathering (here an hour long) rather than waiting it out.
TEST(Output, TheCommitterGathersFoldersForOneSync) {
  const fs::path dir = scratch();
  LoggingDisk disk(dir);
  {
    FolderCommitter committer(disk, std::chrono::hours(1));
    for (int i = 0; i < 5; ++i) {
      std::string error;
      ReplaceNotes notes;
      std::optional<StagedFolder> s = stage_folder(disk, dir, fmt::format("B{}", i), {{"S.job", "job"}}, &error, &notes);
      ASSERT_TRUE(s) << error;
      committer.commit(std::move(*s), [](PlacedFolder p) { EXPECT_TRUE(p.written) << p.error; });
    }
    committer.wait();
  }
  EXPECT_EQ(std::count_if(disk.log.begin(), disk.log.end(), [](const std::string& e) { return e.starts_with("syncfs"); }), 1)
      << fmt::format("{}", fmt::join(disk.log, "\n"));
  for (int i = 0; i < 5; ++i) EXPECT_EQ(read(dir / fmt::format("B{}", i) / "S.job"), "job");
}

}  // namespace
}  // namespace weldc
