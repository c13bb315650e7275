// Which robot systems can weld which sections of a block: each section compiled (its path
// simulated) on each candidate system, in parallel, each failure with its reason; what an
// earlier plan found of a section on a system, with the same inputs, remembered.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "compiler/build/options.h"
#include "compiler/build/resources.h"
#include "compiler/front/ast.h"
#include "compiler/front/workspace.h"

namespace weldc::plan {

struct Candidate {
  std::optional<double> weld_s;  // the simulated cycle on the system; none: it cannot weld it
  std::string reason;            // why not: the compile's first error
};

struct Feasibility {
  std::vector<std::vector<Candidate>> of;  // of[i][k]: the block's section i on systems[k]
  size_t compiled = 0, remembered = 0;     // pairs compiled now, and taken from the last plan's
  size_t twins = 0;  // pairs taken from an identical section's on the same system, compiled now
};

// Resolving is serial (it fills the shared caches, as the build's does), compiling on
// `threads`: the same result on any count. What the last plan of the block found is kept in the
// user's cache folder (weldc/plan/, sealed with their key, as the build's lists are): a pair
// whose every input is as it was then (weldc, the options, every file but the manifest, the
// section's type, values and program, the system) is not compiled again. Without a key, every
// pair is compiled. Sections that differ only in their ids (the same type, values and program)
// are compiled once a system, their twins given the same verdict.
Feasibility feasibility(Resources& resources, const Workspace& ws, const std::vector<int>& manifests,
                        const CompileOptions& options, const ast::Block& block, const std::vector<std::string>& systems,
                        int threads);

}  // namespace weldc::plan
