#include "compiler/front/workspace.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "tests/test_files.h"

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

// A device or a pipe is not read at all: a pipe nobody writes hung every command that read it
// (check, compile, fmt, lint, calibrate, import, the language server), and a device need not
// end (`weldc check /dev/zero` once grew past 1 GB).
TEST(Workspace, RefusesADeviceAndAPipeUnread) {
  const std::filesystem::path dir = testing_files::scratch("weldc-workspace");
  const std::filesystem::path fifo = dir / "section.weld";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& path : {std::string("/dev/zero"), fifo.string()}) {
    Diagnostics diags;
    Workspace ws(diags, {});
    EXPECT_LT(ws.load(path), 0);
    ASSERT_EQ(diags.all().size(), 1u);
    EXPECT_EQ(diags.all()[0].message, "cannot read '" + path + "': it is not a regular file (a pipe, a device or a socket)");
  }
  RealFileReader reader;
  EXPECT_EQ(reader.read("/dev/zero", 1000).status, FileReader::Status::kNotRegular);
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
