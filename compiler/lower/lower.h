// A checked standard program lowered to a job::Program: speeds, offsets and conditions as
// plain numbers, and every teaching point's torch pose from the forward kinematics of its
// taught joints on the robot it was taught on. Done once per program, before the sections.
#pragma once

#include <optional>

#include "compiler/front/workspace.h"
#include "compiler/lower/job.h"

namespace weldc {

// The program, or nothing after reporting why (its errors, or its taught-on robot's).
std::optional<job::Program> lower_program(Workspace& workspace, const ast::Program& program);

}  // namespace weldc
