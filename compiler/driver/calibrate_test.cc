#include "compiler/driver/calibrate.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "compiler/driver/test_files.h"
#include "compiler/sema/robots.h"
#include "runtime/testdata/paper_robots.h"

namespace weldc {
namespace {

namespace fs = std::filesystem;
using testing_files::read;

fs::path scratch() { return testing_files::scratch("weldc-calibrate"); }

struct CalibrateRun {
  int code;
  std::string out, err;
};

CalibrateRun run(CalibrateOptions o) {
  o.common.stdlib = {WELDC_SOURCE_DIR "/stdlib"};
  if (o.date.empty()) o.date = "2026-12-14";
  std::ostringstream out, err;
  const int code = run_calibrate(o, out, err);
  return {code, out.str(), err.str()};
}

fs::path simulated(const fs::path& dir, int touches = 90) {
  CalibrateOptions o;
  o.simulate = "cart01";
  o.touches = touches;
  o.seed = 3;
  o.output = (dir / "touches.csv").string();
  const CalibrateRun r = run(o);
  EXPECT_EQ(r.code, 0) << r.err;
  return o.output;
}

TEST(Calibrate, WritesASystemThatMatchesTheRobotTouched) {
  const fs::path dir = scratch();
  CalibrateOptions o;
  o.robot = "mini6";
  o.measurements = simulated(dir).string();
  o.output = (dir / "cart09.weld").string();
  o.report = (dir / "cart09.json").string();
  const CalibrateRun r = run(o);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("calibrated 'cart09' from 90 touches"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("fixed link 2 d: axes 2 and 3 are parallel"), std::string::npos) << r.out;

  // The file is a robot system in the language: it checks, and loads as a robot.
  Diagnostics diags;
  Workspace ws(diags, {WELDC_SOURCE_DIR "/stdlib"});
  const auto system = robot_from_argument(ws, o.output);
  ASSERT_TRUE(system) << render_text(diags, ws.sources());
  EXPECT_EQ(system->name, "cart09");
  EXPECT_NE(read(o.output).find("system cart09 : mini6 calibrated 2026-12-14 from \"" + o.measurements + "\" {"),
            std::string::npos);
  const TipError e = tip_error(Kinematics(paper_cart01()), Kinematics(*system), 300, 5);
  EXPECT_LT(e.rms_mm, 0.1) << "max " << e.max_mm;

  const auto report = nlohmann::json::parse(read(o.report));
  EXPECT_EQ(report["touches"], 90);
  EXPECT_LT(report["residual_mm"]["after"]["rms"].get<double>(), 0.1);
  EXPECT_GT(report["residual_mm"]["before"]["rms"].get<double>(), 1);
  EXPECT_LT(report["condition_number"].get<double>(), 100);
  ASSERT_EQ(report["parameters"].size(), static_cast<size_t>(kCalibrationParameters));
  EXPECT_EQ(report["parameters"][5]["name"], "link 2 dtheta");
  EXPECT_EQ(report["parameters"][5]["unit"], "deg");
  EXPECT_EQ(report["parameters"][5]["status"], "estimated");
  EXPECT_GT(report["parameters"][5]["standard_error"].get<double>(), 0);
  EXPECT_EQ(report["parameters"][7]["name"], "link 2 d");
  EXPECT_EQ(report["parameters"][7]["status"], "fixed: model");
  EXPECT_EQ(report["outliers"].size(), 0u);
}

// The system file is written only with its report: when the report cannot be written there
// is no .weld either, and no leftover of either.
TEST(Calibrate, NoSystemFileWhenItsReportCannotBeWritten) {
  const fs::path dir = scratch();
  CalibrateOptions o;
  o.robot = "mini6";
  o.measurements = simulated(dir).string();
  o.output = (dir / "cart09.weld").string();
  o.report = (dir / "no-such-folder" / "cart09.json").string();
  const CalibrateRun r = run(o);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("cannot write '" + (dir / "no-such-folder").string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("No such file or directory"), std::string::npos) << r.err;
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().filename(), "touches.csv");
}

TEST(Calibrate, NamesTheCsvLinesOfMissedTouches) {
  const fs::path dir = scratch();
  const fs::path csv = simulated(dir);
  // Lines 12 and 40 (rows 11 and 39): the sensor fired 3 mm early, a touch on the wrong face.
  std::istringstream in(read(csv));
  std::string text, line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (n == 12 || n == 40) {
      const size_t comma = line.find(',', 2);
      const double value = std::stod(line.substr(2, comma - 2)) + (n == 12 ? 3.0 : -2.0);
      line = line.substr(0, 2) + std::to_string(value) + line.substr(comma);
    }
    text += line + "\n";
  }
  std::ofstream(csv) << text;
  CalibrateOptions o;
  o.robot = "mini6";
  o.measurements = csv.string();
  o.output = (dir / "cart09.weld").string();
  const CalibrateRun r = run(o);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("outlier: " + csv.string() + ":12: a touch on"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("outlier: " + csv.string() + ":40: a touch on"), std::string::npos) << r.out;
  EXPECT_LT(r.out.find("residuals after:  0.0"), std::string::npos) << r.out;
}

// Each bad table: its text, and the first line of what weldc says. No file is written.
struct BadTable {
  const char* text;
  const char* message;
};

class CalibrateRefuses : public testing::TestWithParam<BadTable> {};

TEST_P(CalibrateRefuses, WithALocatedErrorAndNoOutput) {
  const fs::path dir = scratch();
  const fs::path csv = dir / "touches.csv";
  std::ofstream(csv) << GetParam().text;
  CalibrateOptions o;
  o.robot = "mini6";
  o.measurements = csv.string();
  o.output = (dir / "cart09.weld").string();
  const CalibrateRun r = run(o);
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')), csv.string() + GetParam().message);
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path(), csv) << "nothing written but the table";
}

INSTANTIATE_TEST_SUITE_P(
    Tables, CalibrateRefuses,
    testing::Values(
        BadTable{"plane,value_mm,j1,j2,j3,j4,j5\nz,-200,1,2,3,4,5\n",
                 ":1:1: error: the header has no 'j6' column [E0601]"},
        BadTable{"plane,value_mm,j1,j2,j3,j4,j5,j6,operator\nz,-200,1,2,3,4,5,6,kim\n",
                 ":1:34: error: 'operator' is not a column of this table [E0600]"},
        BadTable{"plane,value_mm,j1,j2,j3,j4,j5,j6\nz,-200,1,2,3,4,5,6\nw,-200,1,2,3,4,5,6\n",
                 ":3:1: error: the plane must be x, y or z, not 'w' [E0602]"},
        BadTable{"plane,value_mm,j1,j2,j3,j4,j5,j6\nz,-200,1,2,3,4,5,6\nz,-2o0,1,2,3,4,5,6\n",
                 ":3:3: error: '-2o0' is not a number (value_mm) [E0602]"},
        BadTable{"plane,value_mm,j1,j2,j3,j4,j5,j6\nz,-200,1,2,3,4,5\n",
                 ":2:1: error: this row has 7 fields; the header has 8 [E0600]"},
        BadTable{"plane,value_mm,j1,j2,j3,j4,j5,j6\nx,300,1,2,3,4,140,6\n",
                 ":2:15: error: joint 5 at 140 deg is outside the range of 'mini6', -135 .. 135 deg [E0303]"},
        BadTable{"plane,value_mm,j1,j2,j3,j4,j5,j6\nz,-200,1,2,3,4,5,6\nz,-200,1,2,3,4,5,7\n",
                 ":1:1: error: 2 touches are fewer than the 27 parameters the model leaves to identify [E0710]"},
        BadTable{"", ":1:1: error: the table is empty: it needs the header plane,value_mm,j1,j2,j3,j4,j5,j6 [E0601]"}));

TEST(Calibrate, SimulationSaysWhatTheTouchesWouldGive) {
  const fs::path dir = scratch();
  CalibrateOptions o;
  o.simulate = "cart01";
  o.touches = 60;
  o.output = (dir / "plan.csv").string();
  const CalibrateRun r = run(o);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')),
            "wrote 60 simulated touches of 'cart01' on the reference jig (noise 0.05 mm) to " + o.output);
  EXPECT_NE(r.out.find("calibrating 'mini6' from them: tip error over the working region "), std::string::npos)
      << r.out;
  // 60 touches for 25 parameters: the plan says it is thin.
  EXPECT_EQ(r.err,
            "weldc: warning: 60 touches for 25 parameters: three times as many or more make the estimates and their "
            "errors trustworthy [W0711]\n"
            "1 warning\n");
  const std::string table = read(o.output);
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 61);
}

TEST(Calibrate, SimulatesTouchesOnAJigDescribedInATable) {
  const fs::path dir = scratch();
  CalibrateOptions o;
  o.simulate = "cart01";
  o.jig = WELDC_SOURCE_DIR "/examples/calibration/reference_jig.csv";
  o.output = (dir / "a.csv").string();
  ASSERT_EQ(run(o).code, 0);
  CalibrateOptions builtin = o;
  builtin.jig.clear();
  builtin.output = (dir / "b.csv").string();
  ASSERT_EQ(run(builtin).code, 0);
  EXPECT_EQ(read(o.output), read(builtin.output)) << "the file describes the built-in reference jig";

  const fs::path bad = dir / "jig.csv";
  std::ofstream(bad) << "plane,value_mm,x_min,y_min,z_min,x_max,y_max,z_max,approach\nz,-200,300,380,0,600,650,0,down\n";
  o.jig = bad.string();
  o.output = (dir / "c.csv").string();
  const CalibrateRun r = run(o);
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')), bad.string() + ":2:28: error: the approach must be + or -, not 'down' [E0602]");
  EXPECT_FALSE(fs::exists(o.output));
}

}  // namespace
}  // namespace weldc
