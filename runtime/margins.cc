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
  // How far it is from that axis with joint 3 turned by phi from q[2], given cos and sin of phi.
  auto distance_at = [&](double c, double s) {
    const Vec3 d = centre + c * u + s * v - shoulder;
    return std::sqrt(std::max(0.0, d.squaredNorm() - std::pow(d.dot(shoulder_axis), 2)));
  };
  auto distance = [&](double q3) { return distance_at(std::cos(q3 - q[2]), std::sin(q3 - q[2])); };
  // Its extremes over joint 3's range (the others held: its controller value may depend on
  // them): a sweep, each extreme then narrowed to 1e-9 rad between its neighbours (the
  // distance has one peak and one dip per turn). The sweep turns by a rotation a step, not a
  // sine and cosine each: its rounding (1e-13 over a turn) only says where to narrow.
  const JointRange range = model_range(kinematics.robot(), q, 2);
  const int steps = std::max(2, static_cast<int>(std::ceil((range.max - range.min) / deg(0.5))));
  const double step = (range.max - range.min) / steps;
  auto narrowed = [&](int k, double sign) {
    // Golden-section search: one new evaluation a step.
    constexpr double kInverseGolden = 0.6180339887498949;
    double lo = range.min + std::max(0, k - 1) * step, hi = range.min + std::min(steps, k + 1) * step;
    double a = hi - kInverseGolden * (hi - lo), b = lo + kInverseGolden * (hi - lo);
    double fa = sign * distance(a), fb = sign * distance(b);
    while (hi - lo > 1e-9) {
      if (fa < fb) {
        lo = a;
        a = b;
        fa = fb;
        b = lo + kInverseGolden * (hi - lo);
        fb = sign * distance(b);
      } else {
        hi = b;
        b = a;
        fb = fa;
        a = hi - kInverseGolden * (hi - lo);
        fa = sign * distance(a);
      }
    }
    return distance(0.5 * (lo + hi));
  };
  const double step_cos = std::cos(step), step_sin = std::sin(step);
  double c = std::cos(range.min - q[2]), s = std::sin(range.min - q[2]);
  int farthest = 0, nearest = 0;
  double most = distance_at(c, s), least = most;
  for (int k = 1; k <= steps; ++k) {
    const double turned_c = c * step_cos - s * step_sin;
    s = s * step_cos + c * step_sin;
    c = turned_c;
    const double d = distance_at(c, s);
    if (d > most) {
      most = d;
      farthest = k;
    }
    if (d < least) {
      least = d;
      nearest = k;
    }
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
