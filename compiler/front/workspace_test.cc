#include "compiler/front/workspace.h"

#include <gtest/gtest.h>

namespace weldc {
namespace {

// Files from memory, as a language server has them: the imports are followed there too.
TEST(Workspace, ReadsThroughItsFileReader) {
  MemoryFileReader files;
  files.files["lib/std/robots/arm.weld"] = "robot arm {\n}\n";
  files.files["work/a.weld"] = "import robots/arm\nimport \"b.weld\"\n";
  files.files["work/b.weld"] = "import \"a.weld\"\n";
  Diagnostics diags;
  Workspace ws(diags, {"lib/std"}, &files);
  EXPECT_GE(ws.load("work/a.weld"), 0);
  EXPECT_TRUE(ws.robot("arm")) << "found along the stdlib path, in memory";
  // The cycle a.weld -> b.weld -> a.weld is seen by the reader's identity of the files.
  EXPECT_EQ(render_text(diags, ws.sources()),
            "work/b.weld:1:1: error: import cycle: a.weld imports b.weld imports a.weld [E0203]\n"
            "1 | import \"a.weld\"\n"
            "  | ^^^^^^^^^^^^^^^\n"
            "  = help: move what both files need into a third one that imports neither\n"
            "1 error\n");
}

TEST(Workspace, SaysWhatItCannotRead) {
  MemoryFileReader files;
  Diagnostics diags;
  Workspace ws(diags, {}, &files);
  EXPECT_LT(ws.load("missing.weld"), 0);
  ASSERT_EQ(diags.all().size(), 1u);
  EXPECT_EQ(diags.all()[0].message, "cannot read 'missing.weld': no such file");
}

// A device or a pipe has no size to check before reading: it is read up to the limit and no
// further (`weldc check /dev/zero` once grew past 1 GB).
TEST(Workspace, ReadsADeviceOnlyUpToTheLimit) {
  Diagnostics diags;
  Workspace ws(diags, {});
  EXPECT_LT(ws.load("/dev/zero"), 0);
  ASSERT_EQ(diags.all().size(), 1u);
  EXPECT_EQ(diags.all()[0].message,
            "'/dev/zero' is not a regular file and gives more than the 16 MB a weld file may have: read no further");
  RealFileReader reader;
  const FileReader::Result r = reader.read("/dev/zero", 1000);
  EXPECT_EQ(r.status, FileReader::Status::kTooLarge);
  EXPECT_FALSE(r.regular);
  EXPECT_EQ(r.size, 1001u);
}

// A UTF-8 byte-order mark, as spreadsheets write before a CSV, is not part of the first name,
// and columns count from after it.
TEST(Workspace, SkipsAByteOrderMark) {
  MemoryFileReader files;
  files.files["B1.csv"] = "\xEF\xBB\xBFsection,type,robot\nS1,corner_v,cart01\n";
  files.files["a.weld"] = "\xEF\xBB\xBFrobot arm {\n}\n";
  Diagnostics diags;
  Workspace ws(diags, {}, &files);
  EXPECT_GE(ws.load("a.weld"), 0);
  EXPECT_TRUE(ws.robot("arm"));
  const int table = ws.load("B1.csv");
  ASSERT_GE(table, 0) << render_text(diags, ws.sources());
  EXPECT_TRUE(ws.block("B1"));
  EXPECT_EQ(ws.block("B1").decl->sections.at(0).id.text, "S1");
  EXPECT_FALSE(diags.has_errors()) << render_text(diags, ws.sources());
}

}  // namespace
}  // namespace weldc
