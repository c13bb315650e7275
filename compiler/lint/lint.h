// weldc lint: what a reviewer of standard programs looks for, found before a robot runs them.
// Each rule has an id (compiler/front/lint_rules.def) and an entry in docs/lint.md; a finding
// is a diagnostic named by its rule, and `// lint: allow RULE "why"` on the line before it
// silences it (allow.h).
#pragma once

#include <string>
#include <vector>

#include "compiler/front/workspace.h"
#include "compiler/lint/range.h"
#include "compiler/lower/job.h"
#include "weldc/runtime/kinematics.h"

namespace weldc {

struct LintOptions {
  // --rule: only the findings of these rules (ids); empty: every rule.
  std::vector<std::string> rules;
  // untaught: how far a bound point's taught joints may put the tip from its H-point.
  double untaught_mm = 1;
  // wrist-swing: how much more than the torch itself a wrist joint may turn on a linear move
  // between two teaching points. Joints 4 and 6 turned against each other leave the torch
  // as it was: beyond a quarter turn more than the torch needs, the wrist spins round.
  double wrist_swing_rad = deg(90);
  // The range rules: the robot systems they try (empty: every system loaded), their sampling.
  std::vector<std::string> robots;
  RangeOptions range;
  // The range rules at all: they compile every program over its type's ranges, which takes
  // seconds; weldc lsp, answering as a user types, leaves them out.
  bool ranges = true;
  // Only the programs of this source (a workspace's index); -1: every program loaded.
  int source = -1;
};

// Lints every standard program the workspace has loaded (the files given and all they
// import) that checks clean; a program that does not check is reported by the checker's
// diagnostics instead. Findings go to the workspace's diagnostics, the allows applied.
// Returns how many sections the range rules compiled.
int lint_programs(Workspace& workspace, const LintOptions& options);

// Lints a job read from the reference format (compiler/backends/ref_reader.h), as a pendant
// exports one or `weldc compile` writes it, on `robot`, the robot system that runs it (a name
// the workspace knows). The rules that need no section type apply: unused-point,
// arc-on-air-move, weld-without-touch, degenerate-arc, speed (the robot's and touch sensing's;
// a job holds no welding values), wrist-swing. Findings go to the workspace's diagnostics.
void lint_job(Workspace& workspace, job::Program job, const std::string& robot, const LintOptions& options);

}  // namespace weldc
