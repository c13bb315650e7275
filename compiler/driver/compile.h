// weldc compile: every section of a block manifest into one job file per
// controller target, joint targets from its robot system's calibrated IK, written to
// OUT/<block>/<robot system>/ with OUT/<block>/index.json and a summary per robot.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "compiler/driver/options.h"
#include "compiler/driver/output.h"
#include "compiler/front/workspace.h"
#include "runtime/placement.h"
#include "runtime/robot_model.h"

namespace weldc {

struct CompileOptions {
  std::string out_dir = "out";
  int threads = 0;  // 0: one per core
  std::vector<std::string> targets = {"ref"};
  bool progress = false;  // a progress line on `err` (main sets it when that is a terminal)
  CommonOptions common;
  Disk* disk = nullptr;  // null: the real file system
  // The path simulation of every job (off with --no-simulate), the clearance every solid
  // keeps (--clearance), and the placement tolerance (--placement; none: each robot system's).
  bool simulate = true;
  double clearance_mm = 5;
  std::optional<Placement> placement;
  // The predicted tip error (mm RMS) above which a section is warned of (--accuracy-tolerance;
  // none: each robot system's, 0.1 mm unless it says).
  std::optional<double> accuracy_tolerance_mm;
  // --rebuild: every section compiled anew, none reused from the output folder's last build.
  bool rebuild = false;
  // weldc simulate: no job files, the simulation's report on `out` instead (of the one section
  // `section` names, if any).
  bool report_only = false;
  std::string section;
  // --view DIR: a page per block there that shows every section and its simulated job
  // (compiler/driver/view.h); empty: none.
  std::string view_dir;
};

// Compiles every block declared in `files` (the manifests; with a CSV manifest, also the
// .weld files its robots or section types are in). Exit code 0, 1 (a section refused, or
// errors in the input) or 2 (usage).
int run_compile(const std::vector<std::string>& files, const CompileOptions& options, std::ostream& out,
                std::ostream& err);

// The joints at every retargeted teaching point of every section of the blocks in
// `manifests` (sources of `ws`), compiled for `robot` in place of each section's own robot
// system, unsimulated: the postures it will weld the blocks in (weldc calibrate --plan). The
// sections that do not compile for it are named in `refused`; why is not reported.
struct WeldingPostures {
  std::vector<Joints> joints;
  int sections = 0;
  std::vector<std::string> refused;
};
WeldingPostures welding_postures(Workspace& ws, const std::vector<int>& manifests, const RobotModel& robot);

// weldc simulate: every job of the manifest (or the --section one) simulated along its path,
// the report alone (text or JSON), no file written. Exit codes as compile's.
int run_simulate(const std::vector<std::string>& files, CompileOptions options, std::ostream& out, std::ostream& err);

// weldc view: weldc simulate, its pages written to options.view_dir.
int run_view(const std::vector<std::string>& files, CompileOptions options, std::ostream& out, std::ostream& err);

}  // namespace weldc
