#include "weldc/runtime/robot_model.h"

#include <algorithm>
#include <limits>
#include <utility>

#include <Eigen/LU>

namespace weldc {

Joints joints_deg(double j1, double j2, double j3, double j4, double j5, double j6) {
  Joints q;
  q << deg(j1), deg(j2), deg(j3), deg(j4), deg(j5), deg(j6);
  return q;
}

std::optional<JointConvention> JointConvention::make(const Gain& gain, const Joints& offset) {
  const Eigen::FullPivLU<Gain> lu(gain);
  if (!lu.isInvertible()) return std::nullopt;
  JointConvention out;
  out.gain_ = gain;
  out.inverse_ = lu.inverse();
  out.offset_ = offset;
  out.identity_ = gain == Gain::Identity() && offset.isZero(0);
  return out;
}

std::optional<int> joint_outside_limits(const RobotModel& robot, const Joints& q) {
  const Joints c = robot.controller.to_controller(q);
  for (int i = 0; i < kAxes; ++i) {
    if (!robot.limits[i].contains(c[i])) return i;
  }
  return std::nullopt;
}

Joints middle_of_ranges(const RobotModel& robot) {
  Joints c;
  for (int i = 0; i < kAxes; ++i) c[i] = 0.5 * (robot.limits[i].min + robot.limits[i].max);
  return robot.controller.to_model(c);
}

JointRange model_range(const RobotModel& robot, const Joints& q, int i) {
  if (robot.controller.identity()) return robot.limits[i];
  JointRange out{-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  const JointConvention::Gain& gain = robot.controller.gain();
  for (int j = 0; j < kAxes; ++j) {
    const double g = gain(j, i);
    if (g == 0) continue;
    // c_j = g * q_i + rest, within [min_j, max_j].
    const double rest = robot.controller.controller_value(q, j) - g * q[i];
    double low = (robot.limits[j].min - rest) / g, high = (robot.limits[j].max - rest) / g;
    if (g < 0) std::swap(low, high);
    out.min = std::max(out.min, low);
    out.max = std::min(out.max, high);
  }
  return out;
}

}  // namespace weldc
