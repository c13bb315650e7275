// The options every command of weldc shares, and which the phases below the driver take as
// they are: how a run reports, where the standard library is, whether a table's missing
// column is an error.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "compiler/front/workspace.h"

namespace weldc {

enum class OutputFormat { kText, kJson };

struct CommonOptions {
  OutputFormat format = OutputFormat::kText;
  std::vector<std::string> stdlib;  // --stdlib: searched before $WELDC_STDLIB and the built-in one
  bool verbose = false;             // --verbose (check): where the standard library is, every file read
  bool strict = false;              // --strict (check, compile): a table's missing parameter column is an error
};

// Where the standard library is for these options.
inline std::vector<std::filesystem::path> stdlib_of(const CommonOptions& options) {
  return stdlib_search_path(options.stdlib);
}

}  // namespace weldc
