#include "compiler/front/json_read.h"

#include <gtest/gtest.h>

namespace weldc {
namespace {

std::string nested(int depth) { return std::string(static_cast<size_t>(depth), '[') + std::string(static_cast<size_t>(depth), ']'); }

TEST(ReadJson, TakesAValueAsDeepAsTheBound) {
  std::string error;
  const auto value = read_json<nlohmann::ordered_json>("{\"a\": [1, {\"b\": [2]}]}", 4, &error);
  ASSERT_TRUE(value) << error;
  EXPECT_EQ(value->dump(), "{\"a\":[1,{\"b\":[2]}]}");
  EXPECT_TRUE(read_json<nlohmann::ordered_json>(nested(4), 4, &error));
}

TEST(ReadJson, RefusesOneLevelDeeperSayingSo) {
  std::string error;
  EXPECT_FALSE(read_json<nlohmann::ordered_json>(nested(5), 4, &error));
  EXPECT_EQ(error, "nested more than 4 deep");
}

// 200 000 deep, as an attack wrote into an output folder's list: refused, not a crash.
TEST(ReadJson, RefusesAValueNestedTwoHundredThousandDeep) {
  std::string error;
  EXPECT_FALSE(read_json<nlohmann::ordered_json>(nested(200000), 64, &error));
  EXPECT_EQ(error, "nested more than 64 deep");
  EXPECT_FALSE(read_json<nlohmann::ordered_json>("{\"a\": " + nested(200000) + "}", 64, &error));
  EXPECT_EQ(error, "nested more than 64 deep");
}

TEST(ReadJson, RefusesWhatIsNotJson) {
  std::string error;
  EXPECT_FALSE(read_json<nlohmann::ordered_json>("{\"a\": ", 64, &error));
  EXPECT_EQ(error, "not JSON");
}

}  // namespace
}  // namespace weldc
