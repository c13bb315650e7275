// The tables of weldc calibrate: touch measurements (as a pendant records them, or as weldc
// simulates and plans them) and a jig's faces, read with every cell checked.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "compiler/front/diagnostics.h"
#include "compiler/front/source.h"
#include "weldc/runtime/calibration.h"
#include "weldc/runtime/robot_model.h"

namespace weldc {

// A touch as read from the table, with the line it came from.
struct MeasuredTouch {
  PlaneTouch touch;
  int line = 0;
};

// The table `plane,value_mm,j1,j2,j3,j4,j5,j6` (joints in degrees as `robot`'s controller
// counts them, as its pendant recorded them; columns in any order, each once, no others),
// every row checked: a plane x, y or z, finite numbers, joints within `robot`'s limits. The
// touches hold the model's joints. Empty after reporting, at file:line:column, every row that is not.
std::optional<std::vector<MeasuredTouch>> read_measurements(const SourceManager& sources, int source,
                                                            const RobotModel& robot, Diagnostics& diags);

// A jig's faces: `plane,value_mm,x_min,y_min,z_min,x_max,y_max,z_max,approach`, one face a
// row: the plane `plane` = value_mm in [W], its extent, and the direction the torch moves
// to touch it (+ or -).
std::optional<std::vector<JigFace>> read_jig(const SourceManager& sources, int source, Diagnostics& diags);

// Touches as the measurement table reads them: `plane,value_mm,j1,...,j6`, joints in degrees
// as `counted` (the robot's controller) counts them.
std::string measurement_table(const std::vector<PlaneTouch>& touches, const JointConvention& counted);

}  // namespace weldc
