// weldc compile, simulate and view on the command line: their options, checked, handed to the
// block build (compiler/build/build.h), which does the work.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "compiler/driver/options.h"

namespace weldc {

// A subcommand added to the command line: run once the arguments are parsed, with the options
// every command shares.
using RunCommand = std::function<int(const CommonOptions& common, std::ostream& out, std::ostream& err)>;
struct Subcommand {
  CLI::App* app = nullptr;
  RunCommand run;
};

// --format=text|json and --stdlib DIR, as the subcommands that read weld files take them.
void add_common(CLI::App* command, std::string* format, std::vector<std::string>* stdlib);

// The three commands of the block build, their options bound in `app`. `terminal`: stderr is a
// terminal (compile's progress line). `strict`: where --strict goes (check's too).
std::vector<Subcommand> add_build_commands(CLI::App& app, std::string* format, std::vector<std::string>* stdlib,
                                           bool* strict, bool terminal);

}  // namespace weldc
