#include "compiler/front/diagnostics.h"

#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace weldc {
namespace {

Span span_of(const SourceManager& sources, int file, std::string_view text) {
  const std::string& all = sources.file(file).text();
  const uint32_t at = static_cast<uint32_t>(all.find(text));
  return {file, at, at + static_cast<uint32_t>(text.size())};
}

TEST(Diagnostics, CaretUnderTheSpanWithLabels) {
  SourceManager sources;
  const int f = sources.add("rules.weld", "rules for corner_v {\n  let x = 10 mm + 2 deg\n}\n");
  Diagnostics diags;
  Diagnostic& d = diags.error(DiagId::E0301, span_of(sources, f, "+"), "cannot add a length and an angle");
  d.secondary = {{span_of(sources, f, "10 mm"), "length"}, {span_of(sources, f, "2 deg"), "angle"}};
  d.help = "convert one side, or fix the unit";
  EXPECT_EQ(render_text(diags, sources),
            "rules.weld:2:17: error: cannot add a length and an angle [E0301]\n"
            "2 |   let x = 10 mm + 2 deg\n"
            "  |                 ^\n"
            "  |           ----- length\n"
            "  |                   ----- angle\n"
            "  = help: convert one side, or fix the unit\n"
            "1 error\n");
}

TEST(Diagnostics, TabsAndWideCharactersKeepTheCaretInPlace) {
  SourceManager sources;
  const int f = sources.add("t.weld", "\t\"용접\" x\n");
  Diagnostics diags;
  diags.error(DiagId::E0100, span_of(sources, f, "x"), "expected a declaration");
  // The tab is 4 columns, each Hangul syllable 2: the caret lands under the x. The column
  // in the first line counts characters, as editors do.
  EXPECT_EQ(render_text(diags.all().front(), sources),
            "t.weld:1:7: error: expected a declaration [E0100]\n"
            "1 |     \"용접\" x\n"
            "  |            ^\n");
}

TEST(Diagnostics, InvalidBytesAreShownAsReplacementCharacters) {
  SourceManager sources;
  const int f = sources.add("b.weld", std::string("a\xff\x00z", 4));
  Diagnostics diags;
  diags.error(DiagId::E0002, {f, 1, 2}, "the file is not valid UTF-8: byte 0xFF");
  EXPECT_EQ(render_text(diags.all().front(), sources),
            "b.weld:1:2: error: the file is not valid UTF-8: byte 0xFF [E0002]\n"
            "1 | a\xEF\xBF\xBD\xEF\xBF\xBDz\n"
            "  |  ^\n");
}

TEST(Diagnostics, JsonHasPositionsAndLabels) {
  SourceManager sources;
  const int f = sources.add("r.weld", "let x = 1 mm\n");
  Diagnostics diags;
  Diagnostic& d = diags.error(DiagId::E0300, span_of(sources, f, "mm"), "unknown unit 'mm'");
  d.primary_label = "here";
  d.notes.push_back("a note");
  EXPECT_EQ(render_json(diags, sources), R"({
  "diagnostics": [
    {
      "id": "E0300",
      "severity": "error",
      "message": "unknown unit 'mm'",
      "file": "r.weld",
      "line": 1,
      "column": 11,
      "end_line": 1,
      "end_column": 13,
      "labels": [
        {
          "file": "r.weld",
          "line": 1,
          "column": 11,
          "end_line": 1,
          "end_column": 13,
          "message": "here",
          "primary": true
        }
      ],
      "notes": [
        "a note"
      ]
    }
  ],
  "errors": 1,
  "warnings": 0
}
)");
}

TEST(Diagnostics, RepeatsAreDroppedAndErrorsCounted) {
  SourceManager sources;
  const int f = sources.add("r.weld", "x\n");
  Diagnostics diags;
  Diagnostic d;
  d.id = DiagId::E0200;
  d.span = {f, 0, 1};
  d.message = "unknown name 'x'";
  diags.report(d);
  Diagnostic other = d;
  other.message = "unknown name 'y'";
  diags.report(other);
  // Met again later (a declaration checked, then where it is used): shown once, still counted.
  const int before = diags.error_count();
  diags.report(d);
  EXPECT_EQ(diags.error_count(), before + 1) << "a step that meets it again knows it failed";
  EXPECT_EQ(diags.all().size(), 2u);
  EXPECT_EQ(diags.distinct_error_count(), 2);
  const std::string text = render_text(diags, sources);
  EXPECT_TRUE(text.ends_with("\n2 errors\n")) << text;
}

TEST(Diagnostics, PastTheLimitErrorsAreCountedNotKept) {
  SourceManager sources;
  const int f = sources.add("r.weld", "x\n");
  Diagnostics diags;
  for (int i = 0; i < Diagnostics::kMaxShown + 5; ++i) {
    diags.error(DiagId::E0200, {f, 0, 1}, fmt::format("unknown name 'x{}'", i)).help = "ignored past the limit";
  }
  EXPECT_EQ(diags.all().size(), static_cast<size_t>(Diagnostics::kMaxShown));
  EXPECT_EQ(diags.error_count(), Diagnostics::kMaxShown + 5);
  const std::string text = render_text(diags, sources);
  EXPECT_NE(text.find("weldc: note: 5 more errors not shown\n105 errors\n"), std::string::npos);
}

TEST(Diagnostics, EveryIdIsListedOnce) {
  std::set<std::string> ids;
  for (const DiagInfo& i : all_diagnostics()) EXPECT_TRUE(ids.insert(i.id).second) << i.id;
  EXPECT_STREQ(info(DiagId::E0301).id, "E0301");
}

}  // namespace
}  // namespace weldc

namespace weldc {
namespace {

// docs/language.md explains every diagnostic: each id has a row in its table.
TEST(Diagnostics, EveryIdIsDocumented) {
  std::ifstream in(WELDC_SOURCE_DIR "/docs/language.md");
  std::stringstream text;
  text << in.rdbuf();
  for (const DiagInfo& i : all_diagnostics()) {
    if (i.lint) continue;  // docs/lint.md's
    EXPECT_NE(text.str().find(std::string("| ") + i.id + " |"), std::string::npos) << i.id << " is not in docs/language.md";
  }
}

// docs/lint.md catalogues every lint rule: a heading of its own, which SARIF links to.
TEST(Diagnostics, EveryLintRuleIsCatalogued) {
  std::ifstream in(WELDC_SOURCE_DIR "/docs/lint.md");
  std::stringstream text;
  text << in.rdbuf();
  int rules = 0;
  for (const DiagInfo& i : all_diagnostics()) {
    if (!i.lint) continue;
    ++rules;
    EXPECT_NE(text.str().find(std::string("\n### `") + i.id + "`\n"), std::string::npos) << i.id << " is not in docs/lint.md";
  }
  EXPECT_GE(rules, 9);
}

}  // namespace
}  // namespace weldc
