// weldc fmt FILE... [--check] [--diff]: each weld file (a folder: the .weld files in it, at any
// depth) rewritten in its canonical layout (docs/fmt.md), all at once so that a file is never
// half written; `--check` writes nothing, lists the files that would change and exits 1 if
// there is one; `--diff` writes nothing and prints what would change as a unified diff.
// A file with a syntax error is reported and left as it is; the others are formatted.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "compiler/driver/options.h"
#include "compiler/build/disk.h"

namespace weldc {

struct FmtOptions {
  bool check = false;
  bool diff = false;
};
int run_fmt(const std::vector<std::string>& files, const FmtOptions& fmt_options, const CommonOptions& options,
            Disk& disk, std::ostream& out, std::ostream& err);

// `before` and `after` as a unified diff of their lines (three lines of context), both named `path`.
std::string unified_diff(const std::string& path, const std::string& before, const std::string& after);

}  // namespace weldc
