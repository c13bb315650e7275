// Controller back-ends (SPEC §5): a job in, its files out. Each back-end owns its format's
// limits and refuses, with a diagnostic, a job its controller would refuse. They share this
// interface so that the vendor formats plug in beside the reference one.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/diagnostics.h"
#include "compiler/job.h"

namespace weldc {

struct OutputFile {
  std::string name;  // a file name, no folder: the compiler puts it in the robot's folder
  std::string contents;
};

class Backend {
 public:
  virtual ~Backend() = default;
  // The name `--target` takes: ref, inform, ...
  virtual std::string_view name() const = 0;
  // The job's files, or nothing after reporting at `where` (the section's manifest line)
  // what the format cannot hold.
  virtual std::optional<std::vector<OutputFile>> emit(const job::Job& job, Diagnostics& diags, Span where) const = 0;
};

// The back-end called `name`, or null.
const Backend* backend_named(std::string_view name);
std::vector<std::string> backend_names();

// A file name made of a user's name (a section or block id): letters, digits, '-', '_'
// and '.' kept, anything else '_', never starting with '.', so a name cannot leave its
// folder or hide in it.
std::string file_stem(std::string_view name);

// A controller-language name made of a section id: letters and digits kept (in capitals
// with `upper`), anything else '_', and "S_" before a name that does not start with a letter.
std::string controller_name(std::string_view section, bool upper);

// `v` with `decimals` decimals, never "-0.000".
std::string fixed(double v, int decimals);

}  // namespace weldc
