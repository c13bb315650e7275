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
#include "runtime/placement.h"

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

// weldc simulate: every job of the manifest (or the --section one) simulated along its path,
// the report alone (text or JSON), no file written. Exit codes as compile's.
int run_simulate(const std::vector<std::string>& files, CompileOptions options, std::ostream& out, std::ostream& err);

// weldc view: weldc simulate, its pages written to options.view_dir.
int run_view(const std::vector<std::string>& files, CompileOptions options, std::ostream& out, std::ostream& err);

}  // namespace weldc
