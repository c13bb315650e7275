// The rules that read one standard program on its own: its instructions, its teaching
// points as taught, its conditions, and the robot it was taught on.
#pragma once

#include "compiler/front/ast.h"
#include "compiler/front/diagnostics.h"
#include "compiler/lint/lint.h"
#include "compiler/lower/job.h"
#include "weldc/runtime/clearance.h"
#include "compiler/sema/robots.h"
#include "compiler/sema/scope.h"

namespace weldc {

// What the rules know of a program: a standard program, or a job read from the reference
// format (weldc import reads the same), which says neither which points were bound to
// H-points nor its conditions' welding values.
struct ProgramFacts {
  const ast::Program* source;   // the program as written; none for a reference job
  const job::Program& program;  // lowered: targets resolved, speeds in mm/s, the arc tracked
  const RobotSystem& taught_on;
  const Scope* hpoints = nullptr;  // at the standard member; null: it binds no point
  std::vector<Obstacle> plates;    // of the standard member, where it has H-points
};

void lint_unused_points(const ProgramFacts& facts, Diagnostics& findings);
void lint_unused_conditions(const ProgramFacts& facts, Diagnostics& findings);
void lint_untaught(const ProgramFacts& facts, double tolerance_mm, Diagnostics& findings);
void lint_arc_on_air_moves(const ProgramFacts& facts, Diagnostics& findings);
void lint_weld_without_touch(const ProgramFacts& facts, Diagnostics& findings);
void lint_degenerate_arcs(const ProgramFacts& facts, Diagnostics& findings);
void lint_speeds(const ProgramFacts& facts, Diagnostics& findings);
void lint_wrist_swings(const ProgramFacts& facts, double max_rad, Diagnostics& findings);

}  // namespace weldc
