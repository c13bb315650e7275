// `weldc table2`: the paper's Table 2 reproduced on cart01, the example run until the
// block compiler takes over as the main job.
#pragma once

#include <ostream>

namespace weldc {

// Prints both examples; returns the process exit code (0 when both reach the exact
// solution within the paper's update counts).
int run_table2(std::ostream& out);

}  // namespace weldc
