#include "compiler/front/json_text.h"

#include <cmath>
#include <limits>
#include <random>

#include <fmt/format.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>


namespace weldc {
namespace {

using Json = nlohmann::ordered_json;

// Writes `doc` through JsonText, member by member, as a caller would.
void write(JsonText& out, const Json& doc) {
  if (doc.is_object()) {
    out.begin_object();
    for (const auto& [key, value] : doc.items()) {
      out.key(key);
      write(out, value);
    }
    out.end_object();
  } else if (doc.is_array()) {
    out.begin_array();
    for (const Json& value : doc) write(out, value);
    out.end_array();
  } else if (doc.is_string()) {
    out.value(doc.get<std::string>());
  } else if (doc.is_null()) {
    out.null();
  } else {
    out.value(doc.get<double>());
  }
}

const Json kDocument = {
    {"section", "S45FG"},
    {"quoted \"name\"", "a\\b\ttab\nline \x01 ünïcode"},
    {"files", Json::array({"cart01/S45FG.job"})},
    {"none", Json::array()},
    {"nothing", Json::object()},
    {"nulls", {nullptr, nullptr}},
    {"numbers", {125.8, 100.0, 0.1, -0.0, 1e-7, 1e21, 433.09199003534394, -28.840000000000003, 0.017169,
                 std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}},
    {"points", {{{"name", "T00"}, {"pose", {1.5, 2.0}}}, {{"name", "T01"}, {"pose", Json::array()}}}},
};

TEST(JsonText, LaysOutADocumentAsDumpTwoDoes) {
  JsonText out;
  write(out, kDocument);
  EXPECT_EQ(out.text(), kDocument.dump(2));
}

TEST(JsonText, CompactAsDumpDoes) {
  JsonText out = JsonText::compact();
  write(out, kDocument);
  EXPECT_EQ(out.text(), kDocument.dump());
  JsonText flags = JsonText::compact();
  flags.begin_array();
  flags.boolean(true);
  flags.boolean(false);
  flags.count(712);
  flags.dumped(R"({"a":[1,2]})");
  flags.end_array();
  EXPECT_EQ(flags.text(), R"([true,false,712,{"a":[1,2]}])");
}

// Every double as dump() writes it: whole numbers (written from their integer) of every size
// up to and past 10^15 where dump() turns to an exponent, and fractions of every magnitude.
TEST(JsonText, NumbersAsDumpWritesThem) {
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> exponent(-12, 22), unit(-1, 1);
  std::vector<double> numbers = {0.0, -0.0, 1.0, -1.0, 550.0, -214.0, 1e15 - 1, 1e15, -1e15, 1e15 + 2, 123456789012345.0,
                                 9007199254740992.0, 0.5, -28.840000000000003};
  for (int n = 0; n < 200000; ++n) {
    const double v = unit(random) * std::pow(10.0, exponent(random));
    numbers.push_back(v);
    numbers.push_back(std::trunc(v));
    numbers.push_back(std::round(v * 1000) / 1000);
  }
  for (const double v : numbers) {
    JsonText out = JsonText::compact();
    out.value(v);
    ASSERT_EQ(out.text(), Json(v).dump()) << fmt::format("{:.17g}", v);
  }
}

TEST(JsonText, NestedAtADepthAsIndexJsonHasItsEntries) {
  JsonText out(2);
  write(out, kDocument);
  std::string nested = kDocument.dump(2);  // its lines after the first four spaces in
  for (size_t at = nested.find('\n'); at != std::string::npos; at = nested.find('\n', at + 1)) nested.insert(at + 1, "    ");
  EXPECT_EQ(out.text(), nested) << "an entry of index.json, four spaces in";
}

// Nested deeper than the indentation written in one copy (32 levels), and out again.
TEST(JsonText, DeeperThanOneCopyOfIndentation) {
  Json doc = Json::array({1.5, "deepest"});
  for (int depth = 0; depth < 40; ++depth) doc = Json::array({doc, depth + 0.5});
  JsonText out;
  write(out, doc);
  EXPECT_EQ(out.text(), doc.dump(2));
}

TEST(JsonText, EmptyContainersAndLoneValues) {
  for (const Json& doc : {Json::array(), Json::object(), Json("text"), Json(2.5), Json(nullptr)}) {
    JsonText out;
    write(out, doc);
    EXPECT_EQ(out.text(), doc.dump(2)) << doc.dump();
  }
}

}  // namespace
}  // namespace weldc
