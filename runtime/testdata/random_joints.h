// Configurations drawn at random within a robot's joint limits: what the runtime's tests and
// the benchmarks sample targets and seeds from.
#pragma once

#include <random>

#include "weldc/runtime/robot_model.h"

namespace weldc {

// Each joint uniform within its range, `margin_rad` inside either end.
inline Joints random_joints(const RobotModel& robot, std::mt19937_64& random, double margin_rad = 0) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Joints q;
  for (int i = 0; i < kAxes; ++i) {
    const JointRange& r = robot.limits[i];
    q[i] = r.min + margin_rad + unit(random) * (r.max - r.min - 2 * margin_rad);
  }
  return q;
}

}  // namespace weldc
