#include "compiler/lsp/text_ranges.h"

#include <gtest/gtest.h>

namespace weldc {
namespace {

}  // namespace
std::ostream& operator<<(std::ostream& out, const FoldingRange& r) {
  return out << "{" << r.start_line << ", " << r.end_line << ", \"" << r.kind << "\"}";
}
namespace {

// Braces fold to the line before their closing one; runs of comments and of imports fold;
// a brace in a string or a comment is not one; one line folds nothing.
TEST(FoldingRanges, BracesCommentRunsAndImports) {
  const std::string text =
      "// one\n"                                 // 0
      "// two\n"                                 // 1
      "import robots/mini6\n"                    // 2
      "import rules/vertical_fillet\n"           // 3
      "program p for s \"a { brace\" {\n"        // 4
      "  teach {\n"                              // 5
      "    T00 fixed joints(0, 0, 0, 0, 0, 0) deg  // {\n"  // 6
      "  }\n"                                    // 7
      "  condition c { speed = 1 mm/s }\n"       // 8
      "  do {\n"                                 // 9
      "    home 1 speed 20 %\n"                  // 10
      "  } }\n";                                 // 11
  EXPECT_EQ(folding_ranges(text), (std::vector<FoldingRange>{
                                      {0, 1, "comment"}, {2, 3, "imports"}, {4, 10, ""}, {5, 6, ""}, {9, 10, ""}}));
  EXPECT_EQ(folding_ranges("section s {\n  param a : length\n"), std::vector<FoldingRange>{});  // unclosed
}

TEST(CallAt, TheInnermostCallAndItsArgument) {
  const std::string line = "  plate p = box_at(pose(10 mm, 20 mm, 0 mm, 0 deg, 12 deg, 0 deg), (1, 2, 3) mm)";
  auto at = [&](std::string_view before) { return call_at(line, line.find(before) + before.size()); };
  ASSERT_TRUE(at("pose(10 mm, 20"));
  EXPECT_EQ(at("pose(10 mm, 20")->function, "pose");
  EXPECT_EQ(at("pose(10 mm, 20")->argument, 1);
  EXPECT_EQ(at("12 deg")->argument, 4);
  // Past pose(...), in box_at's second argument; inside a list that is no call, still box_at's.
  EXPECT_EQ(at("0 deg), (1")->function, "box_at");
  EXPECT_EQ(at("0 deg), (1")->argument, 1);
  EXPECT_FALSE(at("plate p"));
  EXPECT_FALSE(call_at("  let a = 1 mm  // sin(", 22));  // in a comment
}

}  // namespace
}  // namespace weldc
