// weldc plan: which robot system welds which section of a block, the order each takes its
// cells in, and when the block is done (docs/plan.md).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "compiler/front/options.h"
#include "compiler/plan/schedule.h"

namespace weldc {

struct PlanOptions {
  CommonOptions common;
  std::vector<std::string> systems;  // the candidates (default: those the block's sections name)
  std::string output;                // -o: the manifest as planned (none: the report alone)
  std::string svg;                   // --svg: the plan's chart (none: no picture)
  int threads = 0;                   // 0: one per core
  double time_limit_s = 10;  // the most CBC may take to prove the bound
};

// Exit status: 0 every section planned, 1 some cannot be (each said; the rest planned, the
// manifest written) or the input has errors (nothing written), 2 usage.
int run_plan(const std::vector<std::string>& files, const PlanOptions& options, std::ostream& out, std::ostream& err);

}  // namespace weldc
