#include "compiler/driver/calibrate.h"
#include "compiler/calibrate/measurements.h"
#include "compiler/calibrate/system_file.h"
#include "compiler/calibrate/touch_plan.h"

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "compiler/build/build.h"
#include "tests/test_files.h"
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

// An arm whose controller counts its joints otherwise than its model (FANUC's J3 against the
// floor): the simulated table holds the pendant's values, within the controller's ranges, where
// the robot's tip touches each face; calibrating the model from it finds the system again.
TEST(Calibrate, TouchesAreTheControllersJointsAndCalibrateFromThem) {
  const fs::path dir = scratch();
  const std::string truth_file = WELDC_SOURCE_DIR "/examples/blocks/systems/m10ia01.weld";
  CalibrateOptions simulate;
  simulate.simulate = truth_file;
  simulate.touches = 90;
  simulate.seed = 3;
  simulate.output = (dir / "touches.csv").string();
  const CalibrateRun made = run(simulate);
  ASSERT_EQ(made.code, 0) << made.err;

  Diagnostics diags;
  Workspace ws(diags, {WELDC_SOURCE_DIR "/stdlib"});
  const auto truth = robot_from_argument(ws, truth_file);
  ASSERT_TRUE(truth) << render_text(diags, ws.sources());
  ASSERT_FALSE(truth->controller.identity());
  const Kinematics arm(*truth);
  std::istringstream table(read(simulate.output));
  std::string line;
  std::getline(table, line);
  ASSERT_EQ(line, "plane,value_mm,j1,j2,j3,j4,j5,j6");
  int rows = 0;
  while (std::getline(table, line)) {
    std::vector<double> v;
    std::istringstream cells(line.substr(2));
    for (std::string cell; std::getline(cells, cell, ',');) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 7u) << line;
    Joints pendant;
    for (int i = 0; i < kAxes; ++i) pendant[i] = deg(v[i + 1]);
    EXPECT_FALSE(joint_outside_limits(*truth, truth->controller.to_model(pendant))) << line;
    for (int i = 0; i < kAxes; ++i) EXPECT_TRUE(truth->limits[i].contains(pendant[i])) << line;
    const int axis = line[0] - 'x';
    EXPECT_NEAR(arm.tip(truth->controller.to_model(pendant)).p[axis], v[0], 0.3) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 90);

  CalibrateOptions o;
  o.robot = "fanuc_m10ia";
  o.measurements = simulate.output;
  o.output = (dir / "m10ia09.weld").string();
  const CalibrateRun r = run(o);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto system = robot_from_argument(ws, o.output);
  ASSERT_TRUE(system) << render_text(diags, ws.sources());
  const TipError e = tip_error(arm, Kinematics(*system), 300, 5);
  EXPECT_LT(e.rms_mm, 0.2) << "max " << e.max_mm;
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

// A simulation whose calibration would be none is refused, and no table is written: its
// figures would be nonsense printed as a plan. Here the system is no calibration of its model:
// its base is turned 90 deg from mini6's, more than an identification from the nominal finds.
TEST(Calibrate, SimulationRefusesWhatWouldBeNoCalibration) {
  const fs::path dir = scratch();
  const fs::path odd = dir / "odd.weld";
  std::ofstream(odd) << "import robots/mini6\n\nsystem odd : mini6 calibrated 2026-11-02 from \"not a mini6\" {\n"
                        "  base = pose(430 mm, 810 mm, 340 mm, 0 deg, 0 deg, 0 deg)\n}\n";
  CalibrateOptions o;
  o.simulate = odd.string();
  o.touches = 30;
  o.output = (dir / "odd.csv").string();
  const CalibrateRun r = run(o);
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err,
            "weldc: error: a calibration of 'mini6' from 30 simulated touches of 'odd' would not be one: the identification "
            "did not converge in the 100 iterations a fit may take (--max-iterations; 200 in all) [E0712]\n"
            "  = note: no measurement table was written to " + o.output + "\n"
            "  = help: check that the system is a calibration of the model, and that the jig's faces are where the robot "
            "reaches\n"
            "1 error\n");
  EXPECT_FALSE(fs::exists(o.output));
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

// The example block's first `count` sections, welded by `system` (a file beside it): a
// manifest in `dir`.
fs::path manifest_for(const fs::path& dir, const std::string& system, int count) {
  const std::string import = system == "cart01" ? "import robots/cart01" : "import \"" + system + ".weld\"";
  std::istringstream example(read(WELDC_SOURCE_DIR "/examples/blocks/B21P.weld"));
  std::string text, line;
  int sections = 0;
  while (std::getline(example, line)) {
    if (line.starts_with("import robots/") || line.starts_with("import \"systems/")) continue;
    if (line.starts_with("block ")) text += import + "\n\n";
    if (line.find("  section ") == 0) {
      if (++sections > count) continue;
      line = line.substr(0, line.rfind(" robot ")) + " robot " + system;
    }
    text += line + "\n";
  }
  const fs::path path = dir / "block.weld";
  std::ofstream(path) << text;
  return path;
}

struct Compiled {
  int code;
  nlohmann::json index;
  std::string err;
};

Compiled compile(const fs::path& manifest, const fs::path& out) {
  CompileOptions o;
  o.out_dir = out.string();
  o.simulate = false;
  o.common.stdlib = {WELDC_SOURCE_DIR "/stdlib"};
  std::ostringstream stdout_text, stderr_text;
  const int code = run_compile({manifest.string()}, o, stdout_text, stderr_text);
  return {code, nlohmann::json::parse(read(out / "B21P" / "index.json")), stderr_text.str()};
}

// What a calibration tells of its accuracy goes into its system file and comes back the same,
// and compile reports the tip error it predicts for every job.
TEST(Calibrate, WritesWhatTheTouchesTellOfItsAccuracy) {
  const fs::path dir = scratch();
  CalibrateOptions o;
  o.robot = "mini6";
  o.measurements = simulated(dir).string();
  o.output = (dir / "cart09.weld").string();
  o.report = (dir / "cart09.json").string();
  ASSERT_EQ(run(o).code, 0);
  Diagnostics diags;
  Workspace ws(diags, {WELDC_SOURCE_DIR "/stdlib"});
  const int source = ws.load(o.output);
  ASSERT_GE(source, 0);
  const auto system = robot_system(ws, *ws.robot("cart09").decl);
  ASSERT_TRUE(system && system->uncertainty) << render_text(diags, ws.sources());
  const ModelUncertainty& u = *system->uncertainty;
  // As the calibration found it, to the file's seven digits.
  Diagnostics table_diags;
  SourceManager sources;
  const auto measured = read_measurements(sources, sources.add(o.measurements, read(o.measurements)), paper_mini6(), table_diags);
  ASSERT_TRUE(measured);
  std::vector<PlaneTouch> touches;
  for (const MeasuredTouch& t : *measured) touches.push_back(t.touch);
  const CalibrationResult r = calibrate(paper_mini6(), touches);
  EXPECT_EQ(u.parameters, r.uncertainty.parameters);
  ASSERT_EQ(u.covariance.rows(), r.uncertainty.covariance.rows());
  EXPECT_LT((u.covariance - r.uncertainty.covariance).cwiseAbs().maxCoeff(), 1e-6 * r.uncertainty.covariance.cwiseAbs().maxCoeff());
  std::vector<Joints> postures;
  for (const PlaneTouch& t : touches) postures.push_back(t.joints);
  EXPECT_NEAR(predicted_tip_error(Kinematics(system->model), u, postures) /
                  predicted_tip_error(Kinematics(r.model), r.uncertainty, postures), 1, 1e-4);
  const auto report = nlohmann::json::parse(read(o.report));
  EXPECT_EQ(report["estimated"].get<int>(), std::count_if(r.parameters.begin(), r.parameters.end(), [](const auto& p) {
              return p.status == ParameterStatus::kEstimated;
            }));
  // The touched ranges are the table's.
  std::array<double, kAxes> low, high;
  low.fill(1e9);
  high.fill(-1e9);
  for (const PlaneTouch& t : touches) {
    for (int i = 0; i < kAxes; ++i) {
      low[i] = std::min(low[i], to_deg(t.joints[i]));
      high[i] = std::max(high[i], to_deg(t.joints[i]));
    }
  }
  for (int i = 0; i < kAxes; ++i) {
    EXPECT_NEAR(to_deg(u.touched[i].min), low[i], 1e-3) << "joint " << i + 1;
    EXPECT_NEAR(to_deg(u.touched[i].max), high[i], 1e-3) << "joint " << i + 1;
  }

  const Compiled calibrated = compile(manifest_for(dir, "cart09", 6), dir / "out");
  ASSERT_EQ(calibrated.code, 0) << calibrated.err;
  ASSERT_EQ(calibrated.index["jobs"].size(), 6u);
  for (const auto& job : calibrated.index["jobs"]) {
    const double predicted = job["predicted_tip_error_mm"].get<double>();
    EXPECT_GT(predicted, 0.02) << job["section"];
    EXPECT_LT(predicted, 0.3) << job["section"];
  }
  // A system without a calibration's covariance says so.
  const Compiled example = compile(manifest_for(dir, "cart01", 2), dir / "example");
  ASSERT_EQ(example.code, 0) << example.err;
  EXPECT_TRUE(example.index["jobs"][0]["predicted_tip_error_mm"].is_null());
}

// A system file of `mini6` calibrated from `touches` of cart01 (0.05 mm noise), in `dir`.
void write_system(const fs::path& dir, const std::string& name, const std::vector<PlaneTouch>& touches) {
  const CalibrationResult r = calibrate(paper_mini6(), touches);
  ASSERT_TRUE(r.converged);
  std::ofstream(dir / (name + ".weld")) << system_file(r.model, r.uncertainty, name, "mini6", "2026-12-17", name + ".csv");
}

class CalibratePlan : public ::testing::Test {
 protected:
  // One plan for the tests, as `weldc calibrate --plan` makes it.
  static void SetUpTestSuite() {
    diags_ = new Diagnostics;
    ws_ = new Workspace(*diags_, {WELDC_SOURCE_DIR "/stdlib"});
    manifest_ = ws_->load(WELDC_SOURCE_DIR "/examples/blocks/B21P.weld");
    plan_ = new TouchPlanReport(*plan_calibration(*ws_, {manifest_}, paper_mini6(), reference_jig(), 60, 0.05, 1));
  }
  static void TearDownTestSuite() {
    delete plan_;
    delete ws_;
    delete diags_;
  }
  static std::vector<Joints> postures(const RobotModel& robot) { return welding_postures(*ws_, {manifest_}, robot).joints; }

  static Diagnostics* diags_;
  static Workspace* ws_;
  static int manifest_;
  static TouchPlanReport* plan_;
};
Diagnostics* CalibratePlan::diags_ = nullptr;
Workspace* CalibratePlan::ws_ = nullptr;
int CalibratePlan::manifest_ = -1;
TouchPlanReport* CalibratePlan::plan_ = nullptr;

TEST_F(CalibratePlan, EveryTouchCanBeMadeByTheNominalAndTheTrueRobot) {
  ASSERT_EQ(plan_->touches.size(), 60u);
  EXPECT_EQ(plan_->sections, 248);
  EXPECT_TRUE(plan_->refused.empty());
  const std::vector<JigFace> jig = reference_jig();
  for (const RobotModel& robot : {paper_mini6(), paper_cart01()}) {
    const std::vector<PlaneTouch> made = touch_as_planned(Kinematics(robot), plan_->touches, 0.05, 2);
    ASSERT_EQ(made.size(), plan_->touches.size()) << robot.name;
    for (size_t k = 0; k < made.size(); ++k) {
      EXPECT_FALSE(joint_outside_limits(robot, made[k].joints)) << robot.name << ", touch " << k;
      // It touches the face itself, not the plane beyond its edge.
      const Vec3 tip = Kinematics(robot).tip(made[k].joints).p;
      const auto face = std::find_if(jig.begin(), jig.end(), [&](const JigFace& f) {
        return f.axis == made[k].axis && f.value_mm == made[k].value_mm;
      });
      ASSERT_NE(face, jig.end());
      for (int a = 0; a < 3; ++a) {
        if (a == face->axis) continue;
        EXPECT_GE(tip[a], face->lo[a]) << robot.name << ", touch " << k << ", " << "xyz"[a];
        EXPECT_LE(tip[a], face->hi[a]) << robot.name << ", touch " << k << ", " << "xyz"[a];
      }
    }
  }
}

TEST_F(CalibratePlan, IsTheSameForTheSameSeed) {
  const auto again = plan_calibration(*ws_, {manifest_}, paper_mini6(), reference_jig(), 60, 0.05, 1);
  ASSERT_TRUE(again);
  ASSERT_EQ(again->touches.size(), plan_->touches.size());
  for (size_t k = 0; k < again->touches.size(); ++k) {
    EXPECT_EQ(again->touches[k].joints, plan_->touches[k].joints) << k;
    EXPECT_EQ(again->touches[k].axis, plan_->touches[k].axis) << k;
  }
  EXPECT_EQ(again->predicted_mm, plan_->predicted_mm);
}

// 60 planned touches against 90 at random on the reference jig, at the example block's points:
// predicted, and simulated (the touches made by the true robot, calibrated from, its true tip
// error there; over 20 noise draws each).
TEST_F(CalibratePlan, SixtyPlannedTouchesBeatNinetyAtRandom) {
  const Kinematics truth(paper_cart01()), nominal(paper_mini6());
  const std::vector<Joints> points = postures(paper_mini6());
  const double random_predicted =
      predicted_tip_error(nominal, expected_uncertainty(paper_mini6(), simulate_touches(nominal, reference_jig(), 90, 0, 1), 0.05), points);
  double planned_square = 0, random_square = 0;
  for (int seed = 1; seed <= 20; ++seed) {
    auto true_error = [&](const std::vector<PlaneTouch>& touches) {
      const Kinematics model(calibrate(paper_mini6(), touches).model);
      double sum = 0;
      for (const Joints& q : points) sum += (truth.tip(q).p - model.tip(q).p).squaredNorm();
      return sum / static_cast<double>(points.size());
    };
    planned_square += true_error(touch_as_planned(truth, plan_->touches, 0.05, seed)) / 20;
    random_square += true_error(simulate_touches(truth, reference_jig(), 90, 0.05, seed)) / 20;
  }
  std::cout << "at the " << points.size() << " points of B21P: 60 planned touches predict " << plan_->predicted_mm
            << " mm, give " << std::sqrt(planned_square) << " mm; 90 at random predict " << random_predicted << " mm, give "
            << std::sqrt(random_square) << " mm; 60 chosen for O1 predict " << plan_->observability_mm << " mm\n";
  // What is predicted is what the true robot shows there, within the factor the issue asks.
  for (const auto& [predicted, simulated] : {std::pair{plan_->predicted_mm, std::sqrt(planned_square)},
                                             std::pair{random_predicted, std::sqrt(random_square)}}) {
    EXPECT_LT(std::max(predicted / simulated, simulated / predicted), 1.5) << predicted << " against " << simulated;
  }
  EXPECT_LT(plan_->predicted_mm, random_predicted);
  EXPECT_LT(std::sqrt(planned_square), std::sqrt(random_square));
  EXPECT_LT(plan_->predicted_mm, plan_->observability_mm) << "the plan minimises the error at the points, O1 does not";
}

// A system touched with the wrist the other way up from how it welds is warned of; one
// calibrated from a plan for the block is not.
TEST_F(CalibratePlan, CompileWarnsOfAFarTouchedSystemOnly) {
  const fs::path dir = scratch();
  const Kinematics truth(paper_cart01());
  std::vector<PlaneTouch> far;
  for (const PlaneTouch& t : candidate_touches(truth, reference_jig(), {}, 400, 5)) {
    if (t.joints[4] > 0 && far.size() < 90) far.push_back(t);
  }
  ASSERT_EQ(far.size(), 90u);
  write_system(dir, "far", touch_as_planned(truth, far, 0.05, 5));
  const auto near90 = plan_calibration(*ws_, {manifest_}, paper_mini6(), reference_jig(), 90, 0.05, 1);
  ASSERT_TRUE(near90);
  write_system(dir, "near", touch_as_planned(truth, near90->touches, 0.05, 5));

  const Compiled far_compiled = compile(manifest_for(dir, "far", 12), dir / "far_out");
  EXPECT_EQ(far_compiled.code, 0);
  EXPECT_NE(far_compiled.err.find("warning: section 'S45FG': its calibration predicts a tip error of "), std::string::npos)
      << far_compiled.err;
  EXPECT_NE(far_compiled.err.find("note: joint 5 welds at "), std::string::npos) << far_compiled.err;
  EXPECT_NE(far_compiled.err.find("12 warnings"), std::string::npos) << far_compiled.err;

  const Compiled near_compiled = compile(manifest_for(dir, "near", 12), dir / "near_out");
  EXPECT_EQ(near_compiled.code, 0);
  EXPECT_EQ(near_compiled.err.find("W0702"), std::string::npos) << near_compiled.err;
  for (const auto& job : near_compiled.index["jobs"]) EXPECT_LT(job["predicted_tip_error_mm"].get<double>(), 0.1);
}

TEST(Calibrate, PlanWritesAMeasurementTableAndSaysWhatItPredicts) {
  const fs::path dir = scratch();
  CalibrateOptions o;
  o.plan = WELDC_SOURCE_DIR "/examples/blocks/B21P.weld";
  o.robot = "mini6";
  o.touches = 30;
  o.output = (dir / "plan.csv").string();
  const CalibrateRun r = run(o);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')),
            "planned 30 touches of 'mini6' on the reference jig for the 248 sections of " + o.plan +
                " (1680 points), from 2500 candidates");
  EXPECT_NE(r.out.find("  predicted tip error at those points: "), std::string::npos) << r.out;
  // The plan is a measurement table a calibration reads.
  Diagnostics diags;
  SourceManager sources;
  const auto touches = read_measurements(sources, sources.add(o.output, read(o.output)), paper_mini6(), diags);
  ASSERT_TRUE(touches) << render_text(diags, sources);
  EXPECT_EQ(touches->size(), 30u);

  CalibrateOptions wrong = o;
  wrong.system = "cart01";
  wrong.robot = "cart01";
  wrong.output = (dir / "other.csv").string();
  const CalibrateRun refused = run(wrong);
  EXPECT_EQ(refused.code, 1);
  EXPECT_EQ(refused.err.substr(0, refused.err.find('\n')),
            "weldc: error: --system 'cart01' is a calibration of 'mini6', not of 'cart01' [E0900]");
  EXPECT_FALSE(fs::exists(wrong.output));
  CalibrateOptions no_robot = o;
  no_robot.robot.clear();
  EXPECT_EQ(run(no_robot).code, 2);
}

}  // namespace
}  // namespace weldc
