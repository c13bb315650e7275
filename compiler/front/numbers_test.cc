#include "compiler/front/numbers.h"

#include <gtest/gtest.h>

namespace weldc {
namespace {

TEST(ReadNumber, TakesWhatADoubleHoldsAndSaysWhyNotOtherwise) {
  std::string why;
  EXPECT_EQ(read_number("+12.5", &why), 12.5);
  EXPECT_EQ(read_number("-1e-300", &why), -1e-300);
  // 1e-400 is a number, only too small: said so (it was "not a number"), and 1e400 too large.
  EXPECT_FALSE(read_number("1e-400", &why));
  EXPECT_EQ(why, "'1e-400' is nearer to zero than a number weldc holds (about 2.2e-308): write 0");
  EXPECT_FALSE(read_number("-1e400", &why));
  EXPECT_EQ(why, "'-1e400' is larger than a number weldc holds (about 1.8e308)");
  EXPECT_FALSE(read_number("12mm", &why));
  EXPECT_EQ(why, "'12mm' is not a number");
  EXPECT_FALSE(read_number("", &why));
  EXPECT_EQ(why, "'' is not a number");
  EXPECT_FALSE(read_number("nan", &why));
  EXPECT_EQ(why, "'nan' is not a number");
  const auto prefix = read_number_prefix("12.5 mm", &why);
  ASSERT_TRUE(prefix);
  EXPECT_EQ(prefix->value, 12.5);
  EXPECT_EQ(prefix->length, 4u);
}

}  // namespace
}  // namespace weldc
