#include "weldc/runtime/robot_model.h"

namespace weldc {

Joints joints_deg(double j1, double j2, double j3, double j4, double j5, double j6) {
  Joints q;
  q << deg(j1), deg(j2), deg(j3), deg(j4), deg(j5), deg(j6);
  return q;
}

std::optional<int> joint_outside_limits(const RobotModel& robot, const Joints& q) {
  for (int i = 0; i < kAxes; ++i) {
    if (!robot.limits[i].contains(q[i])) return i;
  }
  return std::nullopt;
}

}  // namespace weldc
