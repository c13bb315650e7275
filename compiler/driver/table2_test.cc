#include "compiler/driver/table2.h"

#include <sstream>

#include <gtest/gtest.h>

namespace weldc {
namespace {

TEST(Table2Command, BothExamplesReachTheExactSolution) {
  std::ostringstream out, err;
  EXPECT_EQ(run_table2({WELDC_SOURCE_DIR "/stdlib"}, out, err), 0) << err.str();
  const std::string text = out.str();
  EXPECT_NE(text.find("example 1\n"
                      "  target tip [W]  262.2317 750.8658 -128.8888 mm\n"
                      "  start            20.0000  -10.0000   40.0000  -30.0000   60.0000  -50.0000\n"
                      "  exact            10.0000  -20.0000   30.0000  -40.0000   50.0000  -60.0000\n"
                      "  solved           10.0000  -20.0000   30.0000  -40.0000   50.0000  -60.0000\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("  updates        4 (paper: 4)"), std::string::npos) << text;
  EXPECT_NE(text.find("  updates        6 (paper: 6)"), std::string::npos) << text;
  EXPECT_EQ(text.find("FAILED"), std::string::npos) << text;
}

}  // namespace
}  // namespace weldc
