// weldc import: a program taught on a pendant and exported in the reference job format
// becomes a standard program in the weld language (docs/backends.md, "Reading back").
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "compiler/driver/options.h"

namespace weldc {

struct ImportOptions {
  std::string job;         // the .job file
  std::string section;     // the section type it welds
  std::string taught_on;   // the robot it was taught on
  std::string name;        // the program's name
  std::vector<std::string> bind;  // T01=H1: teaching points bound to H-points (the rest fixed)
  std::vector<std::string> files; // .weld files with the section type and its rules, if not the stdlib's
  std::string output;      // the .weld file to write; empty: standard output
  CommonOptions common;
};

int run_import(const ImportOptions& options, std::ostream& out, std::ostream& err);

}  // namespace weldc
