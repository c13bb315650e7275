// Which robot systems can weld which sections of a block: each section compiled (its path
// simulated) on each candidate system, in parallel, each failure with its reason.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "compiler/build/resources.h"
#include "compiler/front/ast.h"

namespace weldc::plan {

struct Candidate {
  std::optional<double> weld_s;  // the simulated cycle on the system; none: it cannot weld it
  std::string reason;            // why not: the compile's first error
};

// of[i][k]: the block's section i on systems[k]. Resolving is serial (it fills the shared
// caches, as the build's does), compiling on `threads`: the same result on any count.
std::vector<std::vector<Candidate>> feasibility(Resources& resources, const ast::Block& block,
                                                const std::vector<std::string>& systems, int threads);

}  // namespace weldc::plan
