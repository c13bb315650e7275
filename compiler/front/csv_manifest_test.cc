#include "compiler/front/csv_manifest.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "compiler/driver/commands.h"

namespace weldc {
namespace {

namespace fs = std::filesystem;

// `weldc check corner_v.weld TABLE.csv` on a table written to a temporary file named
// `name`; the diagnostics, with the table's path shortened to its name.
std::string check_table(const std::string& name, const std::string& table, int expected_code) {
  // A folder of the test's own: ctest runs tests in parallel processes.
  const fs::path dir = fs::temp_directory_path() /
                       fmt::format("weldc-csv-{}-{}", testing::UnitTest::GetInstance()->current_test_info()->name(), ::getpid());
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream(path, std::ios::binary) << table;
  CommonOptions options;
  options.stdlib = {WELDC_SOURCE_DIR "/stdlib"};
  std::ostringstream out, err;
  const int code = run_check({WELDC_SOURCE_DIR "/tests/cases/imports/lib/corner_v.weld", path.string()}, options, out, err);
  EXPECT_EQ(code, expected_code) << err.str();
  std::string text = err.str();
  for (size_t at; (at = text.find(path.string())) != std::string::npos;) text.replace(at, path.string().size(), name);
  fs::remove_all(dir);
  return text;
}

TEST(CsvManifest, GoodTableChecksClean) {
  EXPECT_EQ(check_table("B21P.csv",
                        "section,type,robot,program,height [mm],floor_t [mm],girder_t\n"
                        "S001,corner_v,cart01,,640,13,12 mm\n"
                        "\n"
                        "\"S002\",corner_v,cart01,corner_v_std,820,,\"12 mm\"\n",
                        0),
            "");
}

TEST(CsvManifest, ValueOutOfRangePointsAtTheCell) {
  EXPECT_EQ(check_table("B21P.csv",
                        "section,type,robot,height [mm],floor_t [mm],girder_t [mm]\n"
                        "S001,corner_v,cart01,640,12,12\n"
                        "S002,corner_v,cart01,1200,12,12\n",
                        1),
            "B21P.csv:3:22: error: 'height' = 1200 mm is outside the range of section type 'corner_v': 400 mm .. 900 mm [E0303]\n"
            "3 | S002,corner_v,cart01,1200,12,12\n"
            "  |                      ^^^^\n"
            "  --> " WELDC_SOURCE_DIR "/tests/cases/imports/lib/corner_v.weld:5:28\n"
            "5 |   param height : length in 400 mm .. 900 mm = 600 mm \"floor height at the section\"\n"
            "  |                            ---------------- the range\n"
            "1 error\n");
}

TEST(CsvManifest, MissingAndExtraColumnsAreLocated) {
  EXPECT_EQ(check_table("B.csv",
                        "section,type,height [mm]\n"
                        "S001,corner_v,640\n",
                        1),
            "B.csv:1:1: error: the header has no 'robot' column [E0601]\n"
            "1 | section,type,height [mm]\n"
            "  | ^^^^^^^^^^^^^^^^^^^^^^^^\n"
            "  = help: the header names section, type, robot, optionally program and cell, then the parameters\n"
            "1 error\n");
  EXPECT_EQ(check_table("B.csv",
                        "section,type,robot,height [mm]\n"
                        "S001,corner_v,cart01,640,12\n",
                        1),
            "B.csv:2:26: error: this row has 5 fields, the header 4 [E0600]\n"
            "2 | S001,corner_v,cart01,640,12\n"
            "  |                          ^^\n"
            "1 error\n");
}

TEST(CsvManifest, NotANumberAndUnknownParameter) {
  EXPECT_EQ(check_table("B.csv",
                        "section,type,robot,height [mm],floor_thick\n"
                        "S001,corner_v,cart01,six hundred,12 mm\n",
                        1),
            "B.csv:2:22: error: 'six hundred' is not a number [E0602]\n"
            "2 | S001,corner_v,cart01,six hundred,12 mm\n"
            "  |                      ^^^^^^^^^^^\n"
            "1 error\n");
  EXPECT_EQ(check_table("B.csv",
                        "section,type,robot,floor_thick\n"
                        "S001,corner_v,cart01,12 mm\n",
                        1),
            "B.csv:1:1: warning: the table has no column for 'height', 'floor_t', 'girder_t' of section type 'corner_v': "
            "its 1 row would take the defaults [W0600]\n"
            "1 | section,type,robot,floor_thick\n"
            "  | ^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^ this header\n"
            "  = note: a CAD export that drops a column is a wrong block, not a default one\n"
            "  = help: add the columns; --strict makes this an error\n"
            "B.csv:1:20: error: section type 'corner_v' has no parameter 'floor_thick' [E0400]\n"
            "1 | section,type,robot,floor_thick\n"
            "  |                    ^^^^^^^^^^^\n"
            "  = note: its parameters are 'floor_t', 'girder_t', 'height'\n"
            "1 error, 1 warning\n");
}

TEST(CsvManifest, UnclosedQuote) {
  EXPECT_EQ(check_table("B.csv", "section,type,robot\n\"S001,corner_v,cart01\n", 1),
            "B.csv:2:1: error: this quoted field is not closed on its line [E0600]\n"
            "2 | \"S001,corner_v,cart01\n"
            "  | ^\n"
            "1 error\n");
}

}  // namespace
}  // namespace weldc
