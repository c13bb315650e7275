// weldc compile: every section of a block manifest into one job file per
// controller target, joint targets from its robot system's calibrated IK, written to
// OUT/<block>/<robot system>/ with OUT/<block>/index.json and a summary per robot.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "compiler/build/options.h"
#include "compiler/front/workspace.h"
#include "weldc/runtime/robot_model.h"

namespace weldc {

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
