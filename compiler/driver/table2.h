// `weldc table2`: the paper's Table 2 reproduced on the standard library's cart01.
#pragma once

#include <filesystem>
#include <ostream>
#include <vector>

namespace weldc {

// Prints both examples; returns the process exit code (0 when both reach the exact
// solution within the paper's update counts).
int run_table2(const std::vector<std::filesystem::path>& stdlib, std::ostream& out, std::ostream& err);

}  // namespace weldc
