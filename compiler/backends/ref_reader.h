// The reference job format read back: a job file as `weldc compile` writes
// it, or as a pendant exports a program taught by hand in that layout, into the lowered
// program and its teaching points (each instruction and point with its span in the file, for
// weldc lint's findings). Writing what is read gives the same text again.
#pragma once

#include <optional>
#include <vector>

#include "compiler/front/diagnostics.h"
#include "compiler/front/source.h"
#include "compiler/lower/job.h"

namespace weldc {

struct RefJob {
  job::Program program;             // conditions named c<number>; what the format does not say is unset
  // All fixed (the format does not say which were retargeted), their joints as the file holds
  // them: the controller's values.
  std::vector<job::Point> points;
};

// The job in `source`, or nothing after reporting every line it cannot read (file:line:col).
std::optional<RefJob> read_ref_job(const SourceManager& sources, int source, Diagnostics& diags);

}  // namespace weldc
