// The range rules: a standard program compiled at samples of its section type's parameter box
// (every corner where the requirements hold, and points inside it), on each robot system; where
// one fails, the sub-range that fails is found by bisection along each parameter and said as a
// sentence a designer can act on.
#pragma once

#include <string>
#include <vector>

#include "compiler/front/workspace.h"
#include "compiler/lower/job.h"

namespace weldc {

struct RangeOptions {
  int interior = 8;     // samples inside the box, besides its corners
  int bisections = 12;  // steps of each bisection: the range / 4096
  int max_corners_parameters = 10;  // beyond this many ranged parameters, their corners are not all tried
  int threads = 0;      // 0: every core
  bool margins = false;  // a range-margin note for each program and system: its least margins where it passes
};

// Reports range-reach, range-limit, range-singular, range-touch and range-path findings of `program` on the
// robot systems named in `systems`, at the program's name. Returns how many sections it
// compiled (samples and bisection steps).
int lint_ranges(Workspace& ws, const ast::Program& ast, const job::Program& program,
                 const std::vector<std::string>& systems, const RangeOptions& options, Diagnostics& findings);

}  // namespace weldc
