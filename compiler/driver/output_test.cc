#include "compiler/driver/output.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "compiler/driver/test_files.h"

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

}  // namespace
}  // namespace weldc
