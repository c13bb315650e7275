// The options of a block build: what weldc compile, simulate and view are asked to do.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "compiler/build/disk.h"
#include "compiler/front/options.h"
#include "weldc/runtime/placement.h"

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
  // (compiler/build/view.h); empty: none.
  std::string view_dir;
  // Where a robot's `package://` meshes are looked for, in order (--package-path, then
  // $ROS_PACKAGE_PATH): the view draws the links with them.
  std::vector<std::string> package_paths;
};

}  // namespace weldc
