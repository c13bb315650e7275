// The placement tolerance of a cart set by crane: how far it may stand from where its job
// assumes it, and the displacements a job is checked at within that tolerance.
#pragma once

#include <vector>

#include "weldc/runtime/robot_model.h"

namespace weldc {

// Along each axis of [W], and turned about the vertical through the robot's base. The seed
// paper: a cart set by crane is within about 5 mm; the overall error after calibration
// reached 8 mm, which the touches correct.
struct Placement {
  double offset_mm = 8;
  double turn_rad = deg(1);
};

struct Displacement {
  Vec3 offset_mm = Vec3::Zero();
  double turn_rad = 0;
};

// The displacements the check tries, in a fixed order: the 16 corners of the tolerance (the
// x, y, z offsets and the turn, each at its bound), then each of the four alone.
std::vector<Displacement> placement_samples(const Placement& tolerance);

// The robot with its cart displaced: W_T_R moved by the offset and turned about the
// vertical through its origin.
RobotModel displaced(const RobotModel& robot, const Displacement& d);

}  // namespace weldc
