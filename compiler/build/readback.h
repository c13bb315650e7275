// The joints as a back-end wrote them, checked: read back from the files' text and driven
// through the section's robot system, so that what the controller will get is what weldc
// proved, to the format's rounding (docs/compile.md).
#pragma once

#include <optional>
#include <vector>

#include "compiler/backends/backend.h"
#include "compiler/front/diagnostics.h"
#include "compiler/lower/job.h"
#include "weldc/runtime/kinematics.h"

namespace weldc {

// How far the joints as `target` wrote them in `files` put the tip from where the job wants
// it: the worst over the job's points, mm. Warns (W0701) beyond the robot system's tolerance;
// reports (E0711) and gives nothing if the files do not read back to every point.
std::optional<double> written_deviation(const job::Job& job, const Backend& target, const std::vector<OutputFile>& files,
                                        const Kinematics& robot, Diagnostics& diags, Span where);

}  // namespace weldc
