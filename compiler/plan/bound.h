// A tighter lower bound on a block's finish time, by CBC: the cells assigned to the systems
// with each cell's move taken at its setup alone (an unrelated-machines makespan problem, as a
// mixed-integer program). Whatever CBC proves of it within its limits bounds every plan.
#pragma once

#include <vector>

#include "compiler/plan/schedule.h"

namespace weldc::plan {

struct AssignmentBound {
  double bound_s = 0;     // no plan finishes sooner
  bool optimal = false;   // CBC solved the assignment problem to the end within its limits
  // CBC's best assignment (a system for each cell, -1 where none can weld it): a start for the
  // search. Empty where CBC found none.
  std::vector<int> system_of_cell;
};

// `node_limit` bounds CBC's search (deterministic, unlike a time), `time_limit_s` is a cap on it
// for a machine that is slow; a bound cut short by either is still a bound.
AssignmentBound assignment_bound(const Problem& problem, int node_limit, double time_limit_s);

}  // namespace weldc::plan
