#include "compiler/driver/import.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "compiler/driver/commands.h"
#include "tests/test_files.h"

namespace weldc {
namespace {

namespace fs = std::filesystem;
using testing_files::read;

// A job of the example block, imported as a pendant-taught vertical fillet program: the
// golden file is what weldc writes; once its weaving condition has a speed, it checks clean.
TEST(Import, MakesAStandardProgramOfAJobFile) {
  fs::current_path(WELDC_SOURCE_DIR);
  ImportOptions o;
  o.job = "tests/golden/compile/B21P/cart01/S45FG.job";
  o.section = "vertical_fillet";
  o.taught_on = "mini6";
  o.name = "vf_pendant";
  o.bind = {"T01=H1", "T02=H2", "T03=H3", "T04=H4"};
  o.common.stdlib = {"stdlib"};
  std::ostringstream out, err;
  ASSERT_EQ(run_import(o, out, err), 0) << err.str();
  const fs::path golden = "tests/golden/import/vf_pendant.weld";
  if (const char* bless = std::getenv("WELDC_BLESS"); bless && std::string(bless) == "1") {
    fs::create_directories(golden.parent_path());
    std::ofstream(golden, std::ios::binary) << out.str();
  }
  EXPECT_EQ(out.str(), read(golden));

  std::string text = out.str();
  const std::string bare = "condition c12 { file = 12 }";
  text.replace(text.find(bare), bare.size(), "condition c12 { file = 12, speed = 12 cm/min, weave_width = 5 mm }");
  const fs::path edited = fs::temp_directory_path() / ("weldc-import-" + std::to_string(getpid()) + ".weld");
  std::ofstream(edited) << text;
  std::ostringstream check_out, check_err;
  EXPECT_EQ(run_check({edited.string()}, o.common, check_out, check_err), 0) << check_err.str();
  fs::remove(edited);
}

TEST(Import, RefusesABindingToAnHPointTheRulesDoNotDefine) {
  fs::current_path(WELDC_SOURCE_DIR);
  ImportOptions o;
  o.job = "tests/golden/compile/B21P/cart01/S45FG.job";
  o.section = "vertical_fillet";
  o.taught_on = "mini6";
  o.name = "vf_pendant";
  o.bind = {"T01=H9"};
  o.common.stdlib = {"stdlib"};
  std::ostringstream out, err;
  EXPECT_EQ(run_import(o, out, err), 1);
  EXPECT_EQ(err.str(),
            "weldc: error: --bind T01=H9: the rules for 'vertical_fillet' define no H-point 'H9' [E0502]\n1 error\n");
}

}  // namespace
}  // namespace weldc
