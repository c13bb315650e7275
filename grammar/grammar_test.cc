#include <tao/pegtl/contrib/analyze.hpp>

#include <gtest/gtest.h>

#include "grammar/weld.h"
#include "grammar/weld_errors.h"

namespace weldc::grammar {
namespace {

// No rule can loop without consuming input, and no left recursion: PEGTL's own check.
TEST(Grammar, Analyzes) { EXPECT_EQ(pegtl::analyze<file>(1), 0u); }

bool parses(std::string_view text) {
  pegtl::memory_input in(text.data(), text.size(), "test");
  try {
    return pegtl::parse<file, pegtl::nothing, control>(in);
  } catch (const pegtl::parse_error&) {
    return false;
  }
}

std::string error_of(std::string_view text) {
  pegtl::memory_input in(text.data(), text.size(), "test");
  try {
    pegtl::parse<file, pegtl::nothing, control>(in);
  } catch (const pegtl::parse_error& e) {
    const auto& p = e.positions().front();
    return std::to_string(p.line) + ":" + std::to_string(p.column) + ": " + std::string(e.message());
  }
  return "";
}

// Whether `text`, all of it, is a name.
bool is_name(std::string_view text) {
  pegtl::memory_input in(text.data(), text.size(), "test");
  return pegtl::parse<seq<name, eof>>(in);
}

TEST(Grammar, KeywordsAreNotNamesButMayStartThem) {
  EXPECT_FALSE(is_name("import"));
  EXPECT_FALSE(is_name("calibrated"));
  EXPECT_FALSE(is_name("covariance"));
  EXPECT_FALSE(is_name("in"));
  EXPECT_TRUE(is_name("imports"));
  EXPECT_TRUE(is_name("in_2"));
  EXPECT_TRUE(is_name("calibratedX"));
  EXPECT_TRUE(is_name("covariance_of_the_whole_robot"));
  EXPECT_TRUE(is_name("Import"));  // keywords are lowercase
  EXPECT_TRUE(is_name("mm"));
  EXPECT_TRUE(is_name("i"));
}

TEST(Grammar, EmptyFileAndComments) {
  EXPECT_TRUE(parses(""));
  EXPECT_TRUE(parses("// only a comment"));
}

TEST(Grammar, Robot) {
  EXPECT_TRUE(parses(R"(robot mini6 "desc" {
    link 1 { dtheta = 0 deg, a = 0 mm, d = 0 mm, alpha = -90 deg, beta = 0 deg }
    joint 1 assumed { range = -170 deg .. 170 deg, speed = 180 deg/s }
    base = pose(430 mm, 810 mm, 340 mm, -90 deg, 0 deg, 0 deg)
  })"));
}

TEST(Grammar, UnclosedStringSaysSo) {
  EXPECT_EQ(error_of("import \"robots"), "1:15: unterminated string: expected '\"' before the end of the line");
}

TEST(Grammar, MissingBraceSaysSo) {
  EXPECT_EQ(error_of("robot r {\n  link 1 { a = 1 mm }\n"),
            "3:1: expected link, joint, volume, mesh, home, covariance, a property (name = value) or '}'");
}

}  // namespace
}  // namespace weldc::grammar
