#include "compiler/build/names.h"

#include <gtest/gtest.h>

namespace weldc {
namespace {

TEST(FileStem, KeepsNamesInsideTheirFolder) {
  EXPECT_EQ(file_stem("S45FL1H"), "S45FL1H");
  EXPECT_EQ(file_stem("../../etc/passwd"), "_.._.._etc_passwd");
  EXPECT_EQ(file_stem(".."), "_..");
  EXPECT_EQ(file_stem(".hidden"), "_.hidden");
  EXPECT_EQ(file_stem(""), "_");
  EXPECT_EQ(file_stem("B 21/P"), "B_21_P");
}

TEST(Shortened, KeepsTheStartAndTheExtensionOfALongName) {
  EXPECT_EQ(shortened("S45FG.job"), "S45FG.job");
  EXPECT_EQ(shortened(std::string(50, 'a') + ".job"), std::string(24, 'a') + "..." + "aaaa.job");
}

}  // namespace
}  // namespace weldc
