// The command line of weldc, as a function, so that tests run it in-process.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace weldc {

// Runs `weldc ARGS...` (without the program's name): output to `out`, messages to `err`;
// `terminal` when stderr is a terminal (progress lines). Returns the exit code: 0 success,
// 1 errors in the input, 2 usage error.
int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err, bool terminal);

}  // namespace weldc
