// weldc calibrate: touch measurements in, a robot system file and a report out;
// or, with --simulate, touches of a known system written as such a table, to plan how many
// touches give what accuracy. docs/calibration.md describes the jig, the data and the report.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "compiler/driver/options.h"
#include "compiler/front/diagnostics.h"
#include "compiler/front/workspace.h"
#include "runtime/calibration.h"

namespace weldc {

struct CalibrateOptions {
  std::string robot;         // the model (or a system) to start from: its nominal values
  std::string measurements;  // the CSV of touches
  std::string output;        // the robot system file to write
  std::string report;        // the JSON report to write, if set
  std::string name;          // the system's name; default: the output file's stem
  std::string date;          // calibrated on; default: today (UTC)
  // --simulate SYSTEM: write `touches` simulated touches of SYSTEM to `output` (CSV).
  std::string simulate;
  std::string jig;  // the jig's faces (CSV); default: the reference jig
  // --plan MANIFEST: choose `touches` touches for `robot` (or `system`, an earlier calibration
  // of it) that predict the least tip error where it welds the manifest's blocks, written to
  // `output` as a measurement table; with `simulate` as well, made by that system and
  // calibrated from, to show what the plan gives.
  std::string plan;
  std::string system;
  int touches = 90;
  double noise_mm = 0.05;
  uint64_t seed = 1;
  int max_iterations = 100;  // of the identification
  bool force = false;        // write the system file even if the identification did not converge
  CommonOptions common;
};

int run_calibrate(const CalibrateOptions& options, std::ostream& out, std::ostream& err);

// A touch as read from the table, with the line it came from.
struct MeasuredTouch {
  PlaneTouch touch;
  int line = 0;
};

// The table `plane,value_mm,j1,j2,j3,j4,j5,j6` (joints in degrees; columns in any order,
// each once, no others), every row checked: a plane x, y or z, finite numbers, joints within
// `robot`'s limits. Empty after reporting, at file:line:column, every row that is not.
std::optional<std::vector<MeasuredTouch>> read_measurements(const SourceManager& sources, int source,
                                                            const RobotModel& robot, Diagnostics& diags);

// A jig's faces: `plane,value_mm,x_min,y_min,z_min,x_max,y_max,z_max,approach`, one face a
// row: the plane `plane` = value_mm in [W], its extent, and the direction the torch moves
// to touch it (+ or -).
std::optional<std::vector<JigFace>> read_jig(const SourceManager& sources, int source, Diagnostics& diags);

// The plan of weldc calibrate --plan, and what it predicts.
struct TouchPlanReport {
  std::vector<PlaneTouch> touches;  // in the order of the jig's faces
  int sections = 0, postures = 0;
  std::vector<std::string> refused;  // sections that do not compile for the robot
  int candidates = 0;
  // The predicted RMS tip error (1 sigma, mm) at the postures: of the plan, of as many touches
  // drawn at random on the jig, and of as many chosen for the observability index O1.
  double predicted_mm = 0, random_mm = 0, observability_mm = 0;
};

// Plans `count` touches of `robot` on `jig` for the postures it welds the blocks of
// `manifests` in (sources of `ws`). Nothing, after reporting why, when no section compiles for
// it. Deterministic for a seed.
std::optional<TouchPlanReport> plan_calibration(Workspace& ws, const std::vector<int>& manifests, const RobotModel& robot,
                                                const std::vector<JigFace>& jig, int count, double noise_mm,
                                                uint64_t seed);

// The robot system file of a calibration: `system NAME : MODEL calibrated DATE from "DATA"`,
// every link's five values, base and tool, and what the touches tell of its accuracy (the
// touched joint ranges and the estimates' covariance) when anything was estimated.
std::string system_file(const RobotModel& calibrated, const ModelUncertainty& uncertainty, const std::string& name,
                        const std::string& model, const std::string& date, const std::string& data);

}  // namespace weldc
