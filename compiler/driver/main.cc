// weldc: the command line (compiler/driver/cli.h does the work).
#include <iostream>

#include <unistd.h>

#include "compiler/driver/cli.h"

int main(int argc, char** argv) {
  return weldc::run_cli(std::vector<std::string>(argv + 1, argv + argc), std::cout, std::cerr, isatty(STDERR_FILENO) != 0);
}
