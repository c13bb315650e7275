// weldc calibrate: touch measurements in, a robot system file and a report out;
// or, with --simulate, touches of a known system written as such a table, to plan how many
// touches give what accuracy. docs/calibration.md describes the jig, the data and the report.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "compiler/build/disk.h"
#include "compiler/driver/options.h"
#include "compiler/front/workspace.h"
#include "weldc/runtime/robot_model.h"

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

// The command's modes but the identification, in calibrate_plan.cc: --simulate SYSTEM alone
// (simulated touches written as a measurement table), and --plan MANIFEST.
int run_calibrate_simulate(const CalibrateOptions& o, Workspace& ws, Disk& disk, std::ostream& out, std::ostream& err);
int run_calibrate_plan(const CalibrateOptions& o, Workspace& ws, Disk& disk, std::ostream& out, std::ostream& err);

// The robot the command line names, and the model a system of it is declared on.
struct CalibrationStart {
  RobotModel robot;
  std::string model;
};
std::optional<CalibrationStart> start_robot(Workspace& ws, const std::string& argument);

}  // namespace weldc
