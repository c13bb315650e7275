// Robot models and robot systems (SPEC §3): checked, and turned into the runtime's
// RobotModel. A model gives all six links and joints, base and tool; a system names its
// model and overrides what its calibration measured.
#pragma once

#include <optional>
#include <string>

#include "compiler/workspace.h"
#include "runtime/robot_model.h"

namespace weldc {

// The robot or system `name` as a RobotModel; diagnostics say why there is none.
std::optional<RobotModel> robot_model(Workspace& workspace, const std::string& name, Span from = {});

// Checks one robot or system declaration (what `weldc check` runs on it).
std::optional<RobotModel> robot_model(Workspace& workspace, const ast::Robot& robot);

// A robot by the command line's --robot: a stdlib name (mini6, cart01) or a .weld file
// declaring one robot or system.
std::optional<RobotModel> robot_from_argument(Workspace& workspace, const std::string& argument);

}  // namespace weldc
