// The robot system file a calibration writes, in the language.
#pragma once

#include <string>

#include "weldc/runtime/calibration.h"
#include "weldc/runtime/robot_model.h"

namespace weldc {

// The robot system file of a calibration: `system NAME : MODEL calibrated DATE from "DATA"`,
// every link's five values, base and tool, and what the touches tell of its accuracy (the
// touched joint ranges and the estimates' covariance) when anything was estimated.
std::string system_file(const RobotModel& calibrated, const ModelUncertainty& uncertainty, const std::string& name,
                        const std::string& model, const std::string& date, const std::string& data);

}  // namespace weldc
