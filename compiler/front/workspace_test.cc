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

}  // namespace
}  // namespace weldc
