#include "compiler/front/parse.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "compiler/front/format.h"

namespace weldc {
namespace {

struct Parsed {
  SourceManager sources;
  Diagnostics diags;
  std::optional<ast::File> file;
  std::string errors() const { return render_text(diags, sources); }
};

std::unique_ptr<Parsed> parse_text(std::string text, int threads = 1) {
  auto p = std::make_unique<Parsed>();
  const int f = p->sources.add("test.weld", std::move(text));
  p->file = parse(p->sources, f, p->diags, threads);
  return p;
}

TEST(Parse, RobotWithLinksJointsAndProperties) {
  const auto p = parse_text(R"(robot mini6 "the paper's robot" {
  link 2 { dtheta = 0 deg, a = 350 mm, d = 0 mm, alpha = 0 deg, beta = 0 deg }
  joint 2 assumed { range = -120 deg .. 100 deg, speed = 180 deg/s }
  base = pose(430 mm, 810 mm, 340 mm, -90 deg, 0 deg, 0 deg)
})");
  ASSERT_TRUE(p->file) << p->errors();
  const auto& robot = std::get<ast::Robot>(p->file->declarations.at(0));
  EXPECT_EQ(robot.name.text, "mini6");
  EXPECT_EQ(robot.description, "the paper's robot");
  ASSERT_EQ(robot.links.size(), 1u);
  EXPECT_EQ(robot.links[0].number, 2);
  ASSERT_EQ(robot.links[0].fields.items.size(), 5u);
  const ast::Field& a = robot.links[0].fields.items[1];
  EXPECT_EQ(a.key.text, "a");
  const auto& number = std::get<ast::Number>(a.value->node);
  EXPECT_EQ(number.value, 350);
  EXPECT_EQ(number.unit, "mm");
  ASSERT_EQ(robot.joints.size(), 1u);
  EXPECT_TRUE(robot.joints[0].assumed);
  EXPECT_TRUE(robot.joints[0].fields.items[0].high);
  const auto& base = std::get<ast::Call>(robot.properties.at(0).value->node);
  EXPECT_EQ(base.function.text, "pose");
  EXPECT_EQ(base.args.size(), 6u);
}

TEST(Parse, ExpressionsKeepPrecedenceAndSpans) {
  const auto p = parse_text("rules for s {\n  let x = 1 mm + 2 mm * 3 - y.z\n}\n");
  ASSERT_TRUE(p->file) << p->errors();
  const auto& rules = std::get<ast::Rules>(p->file->declarations.at(0));
  const auto& let = std::get<ast::Let>(rules.items.at(0));
  // ((1 mm + (2 mm * 3)) - y.z)
  const auto& minus = std::get<ast::Binary>(let.value->node);
  EXPECT_EQ(minus.op, "-");
  EXPECT_TRUE(std::holds_alternative<ast::Member>(minus.rhs->node));
  const auto& plus = std::get<ast::Binary>(minus.lhs->node);
  EXPECT_EQ(plus.op, "+");
  EXPECT_EQ(std::get<ast::Binary>(plus.rhs->node).op, "*");
  const std::string& text = p->sources.file(0).text();
  EXPECT_EQ(text.substr(let.value->span.begin, let.value->span.end - let.value->span.begin),
            "1 mm + 2 mm * 3 - y.z");
}

TEST(Parse, ListWithAUnit) {
  const auto p = parse_text("program p for s { do { imov (0, -10, 0) mm speed 30 mm/s } }");
  ASSERT_TRUE(p->file) << p->errors();
  const auto& program = std::get<ast::Program>(p->file->declarations.at(0));
  const auto& imov = std::get<ast::IMov>(program.body.at(0).op);
  const auto& list = std::get<ast::List>(imov.offset->node);
  EXPECT_EQ(list.items.size(), 3u);
  EXPECT_EQ(list.unit, "mm");
  EXPECT_EQ(std::get<ast::Number>(imov.speed->node).unit, "mm/s");
}

TEST(Parse, SyntaxErrorIsLocated) {
  const auto p = parse_text("robot r {\n  link 1 { a = 1 mm b = 2 mm }\n}\n");
  EXPECT_FALSE(p->file);
  EXPECT_EQ(p->errors(),
            "test.weld:2:21: error: expected ',' or '}' [E0100]\n"
            "2 |   link 1 { a = 1 mm b = 2 mm }\n"
            "  |                     ^\n"
            "1 error\n");
}

TEST(Parse, HugeNumberIsOutOfRange) {
  const auto p = parse_text("rules for s { let x = 1e999 mm }");
  EXPECT_FALSE(p->file);
  EXPECT_EQ(p->errors(),
            "test.weld:1:23: error: '1e999' is larger than a number weldc holds (about 1.8e308) [E0102]\n"
            "1 | rules for s { let x = 1e999 mm }\n"
            "  |                       ^^^^^\n"
            "1 error\n");
}

TEST(Parse, DeepNestingIsRefusedNotOverflowed) {
  const auto p = parse_text("rules for s { let x = " + std::string(100000, '(') + "1");
  EXPECT_FALSE(p->file);
  ASSERT_EQ(p->diags.all().size(), 1u);
  EXPECT_EQ(p->diags.all()[0].id, DiagId::E0101);
}

// A manifest of some 3 MB, large enough to be parsed in stretches: 200 blocks of 150
// sections, comments and empty lines between and inside them.
std::string large_manifest() {
  std::string text = "// a ship\nimport robots/cart01\n\n";
  for (int b = 0; b < 200; ++b) {
    text += fmt::format("// block {}\nblock B{:03} \"frames {}\" {{\n", b, b, b);
    for (int s = 0; s < 150; ++s) {
      if (s % 40 == 0) text += "\n  // a row of floors\n";
      text += fmt::format("  section S{:03} : corner_v {{ height = {} mm, floor_t = {}.5 mm, girder_t = (1 + {}) mm }} robot cart01\n",
                          s, 560 + s, 9 + s % 4, s % 7);
    }
    text += "}\n\n";
  }
  return text;
}

// What the tree says of where everything is: every block's, section's, field's and value's
// span, and the trivia.
std::string places(const ast::File& file) {
  std::string out;
  for (const ast::Declaration& d : file.declarations) {
    const auto& block = std::get<ast::Block>(d);
    out += fmt::format("block {} {}-{}\n", block.name.text, block.span.begin, block.span.end);
    for (const ast::BlockSection& s : block.sections) {
      out += fmt::format("{} {}-{} {}-{}", s.id.text, s.span.begin, s.span.end, s.robot.span.begin, s.robot.span.end);
      for (const ast::Field& f : s.values.items) {
        out += fmt::format(" {}@{}={}-{}", f.key.text, f.key.span.begin, f.value->span.begin, f.value->span.end);
      }
      out += "\n";
    }
  }
  for (const ast::Trivia& t : file.trivia) out += fmt::format("trivia {}-{} {}\n", t.span.begin, t.span.end, t.text);
  return out;
}

TEST(Parse, ALargeFileIsTheSameTreeOnAnyThreadCount) {
  const std::string text = large_manifest();
  ASSERT_GT(text.size(), size_t{2} << 20) << "large enough to be cut";
  const auto one = parse_text(text, 1);
  const auto four = parse_text(text, 4);
  ASSERT_TRUE(one->file) << one->errors();
  ASSERT_TRUE(four->file) << four->errors();
  EXPECT_EQ(four->file->imports.size(), 1u);
  EXPECT_EQ(four->file->declarations.size(), 200u);
  EXPECT_EQ(places(*four->file), places(*one->file));
  EXPECT_EQ(format(*four->file, four->sources.file(0)), format(*one->file, one->sources.file(0)));
}

TEST(Parse, ALargeFileHasTheSameMessagesOnAnyThreadCount) {
  std::string syntax = large_manifest();
  syntax.insert(syntax.find("section S010", syntax.size() / 2), "sectoin S999 ");
  std::string number = large_manifest();
  number.replace(number.find("height = ", number.size() / 3), 9, "height = 1e999");
  for (const std::string& text : {syntax, number}) {
    const auto one = parse_text(text, 1);
    const auto four = parse_text(text, 4);
    EXPECT_FALSE(one->file);
    EXPECT_FALSE(four->file);
    EXPECT_EQ(four->errors(), one->errors());
    EXPECT_EQ(one->diags.error_count(), 1);
  }
}

// Blocks as the text alone shows them are the parser's blocks, to the byte, whatever their
// strings and comments hold; a block the text does not close is not one.
TEST(Parse, BlockExtentsAreTheParsersBlocks) {
  const std::string text =
      "import programs/vertical_fillet\n"
      "block A \"first\" {\n"
      "  section S0 : vertical_fillet { depth = 300 mm } robot cart01 // { in a comment\n"
      "}\n"
      "robot r \"between two blocks\" {\n}\n"
      "block B \"a brace } and a \\\" in its text\" {\n"
      "  section S0 : vertical_fillet { depth = 310 mm } robot cart01\n"
      "}   // after it\n"
      "block C {\n}\n";
  const auto p = parse_text(text);
  ASSERT_TRUE(p->file) << p->errors();
  std::vector<std::string> parsed, found;
  for (const ast::Declaration& d : p->file->declarations) {
    if (const auto* b = std::get_if<ast::Block>(&d)) parsed.push_back(fmt::format("{} {}-{}", b->name.text, b->span.begin, b->span.end));
  }
  for (const BlockExtent& b : block_extents(text)) found.push_back(fmt::format("{} {}-{}", b.name, b.begin, b.end));
  EXPECT_EQ(found, parsed);
  EXPECT_EQ(found.size(), 3u);
  EXPECT_TRUE(block_extents("block A {\n  section S0 : t { } robot r\nblock B {\n}\n").size() == 1u)
      << "A is not closed before B begins: only B is a block";
}

// The file parsed around blocks left out is the whole file's tree less those blocks; a file
// whose other stretches do not parse is parsed whole, with its messages.
TEST(Parse, LeavingOutBlocksParsesTheRest) {
  const std::string text = large_manifest();
  std::vector<BlockExtent> extents = block_extents(text);
  ASSERT_EQ(extents.size(), 200u);
  std::vector<BlockExtent> leave_out;
  for (size_t i = 0; i < extents.size(); ++i) {
    if (i != 7 && i != 150) leave_out.push_back(extents[i]);
  }
  SourceManager sources;
  Diagnostics diags;
  const int f = sources.add("test.weld", text);
  bool left_out = false;
  const std::optional<ast::File> some = parse_leaving_out(sources, f, diags, 2, leave_out, &left_out);
  ASSERT_TRUE(some);
  EXPECT_TRUE(left_out);
  ASSERT_EQ(some->declarations.size(), 2u);
  const auto whole = parse_text(text);
  ASSERT_TRUE(whole->file);
  ast::File expected;
  for (const size_t i : {size_t{7}, size_t{150}}) expected.declarations.push_back(std::move(whole->file->declarations[i]));
  const auto lines = [](const std::string& places) { return places.substr(0, places.find("trivia")); };
  EXPECT_EQ(lines(places(*some)), lines(places(expected)));

  std::string broken = text;
  broken.insert(extents[7].begin, "sectoin S999\n");
  const int g = sources.add("broken.weld", broken);
  const std::vector<BlockExtent> shifted = block_extents(broken);
  const std::optional<ast::File> none =
      parse_leaving_out(sources, g, diags, 2, std::vector<BlockExtent>(shifted.begin() + 8, shifted.end()), &left_out);
  EXPECT_FALSE(none);
  EXPECT_FALSE(left_out);
  EXPECT_EQ(diags.error_count(), 1);
  EXPECT_NE(render_text(diags, sources).find("broken.weld:"), std::string::npos) << render_text(diags, sources);
}

}  // namespace
}  // namespace weldc
