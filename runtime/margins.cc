#include "weldc/runtime/margins.h"

#include <algorithm>
#include <cmath>

#include <limits>

namespace weldc {
double reach_margin_mm(const Kinematics& kinematics, const Joints& q) {
  // The wrist centre (the origin after link 4, on joint 5's axis) turns with joint 3 on a
  // circle about joint 3's axis; what it is measured from is joint 2's axis.
  const auto frames = kinematics.frames(q);
  const Vec3 shoulder = frames[1].p, shoulder_axis = frames[1].R.col(2);
  const Vec3 elbow = frames[2].p, elbow_axis = frames[2].R.col(2);
  const Vec3 wrist = frames[4].p;
  const Vec3 centre = elbow + elbow_axis * (wrist - elbow).dot(elbow_axis);
  const Vec3 u = wrist - centre, v = elbow_axis.cross(u);
  auto distance = [&](double q3) {
    const Vec3 d = centre + std::cos(q3 - q[2]) * u + std::sin(q3 - q[2]) * v - shoulder;
    return std::sqrt(std::max(0.0, d.squaredNorm() - std::pow(d.dot(shoulder_axis), 2)));
  };
  // Its extremes over joint 3's range (the others held: its controller value may depend on
  // them): a sweep, each extreme then narrowed to 1e-9 rad between its neighbours (the
  // distance has one peak and one dip per turn).
  const JointRange range = model_range(kinematics.robot(), q, 2);
  const int steps = std::max(2, static_cast<int>(std::ceil((range.max - range.min) / deg(0.5))));
  const double step = (range.max - range.min) / steps;
  auto narrowed = [&](int k, double sign) {
    double lo = range.min + std::max(0, k - 1) * step, hi = range.min + std::min(steps, k + 1) * step;
    while (hi - lo > 1e-9) {
      const double a = lo + (hi - lo) / 3, b = hi - (hi - lo) / 3;
      if (sign * distance(a) < sign * distance(b)) lo = a;
      else hi = b;
    }
    return distance(0.5 * (lo + hi));
  };
  int farthest = 0, nearest = 0;
  for (int k = 1; k <= steps; ++k) {
    const double d = distance(range.min + k * step);
    if (d > distance(range.min + farthest * step)) farthest = k;
    if (d < distance(range.min + nearest * step)) nearest = k;
  }
  const double here = distance(q[2]);
  return std::min(narrowed(farthest, 1) - here, here - narrowed(nearest, -1));
}

LimitMargin limit_margin(const RobotModel& robot, const Joints& q) {
  LimitMargin least{0, std::numeric_limits<double>::infinity()};
  const Joints c = robot.controller.to_controller(q);
  for (int i = 0; i < kAxes; ++i) {
    const double room = std::min(c[i] - robot.limits[i].min, robot.limits[i].max - c[i]);
    if (room < least.rad) least = {i, room};
  }
  return least;
}

}  // namespace weldc
