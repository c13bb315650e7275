// weldc: the command line (SPEC §9). Each subcommand lives in its own file.
#include <iostream>

#include <CLI/CLI.hpp>

#include "compiler/table2.h"

int main(int argc, char** argv) {
  CLI::App app{"weldc: compiles arc-welding robot programs for ship blocks"};
  app.require_subcommand(1);

  CLI::App* table2 = app.add_subcommand(
      "table2", "reproduce the paper's Table 2: calibrated IK of cart01 from the paper's start");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 reports --help as a "success" error: exit 0 there, 2 for real usage errors.
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (*table2) return weldc::run_table2(std::cout);
  return 2;
}
