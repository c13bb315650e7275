#include "weldc/runtime/placement.h"

namespace weldc {

std::vector<Displacement> placement_samples(const Placement& t) {
  std::vector<Displacement> out;
  for (int corner = 0; corner < 16; ++corner) {
    auto sign = [&](int bit) { return (corner >> bit & 1) ? 1.0 : -1.0; };
    out.push_back({Vec3(sign(0), sign(1), sign(2)) * t.offset_mm, sign(3) * t.turn_rad});
  }
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {-1.0, 1.0}) {
      Displacement d;
      d.offset_mm[axis] = sign * t.offset_mm;
      out.push_back(d);
    }
  }
  for (double sign : {-1.0, 1.0}) out.push_back({Vec3::Zero(), sign * t.turn_rad});
  return out;
}

RobotModel displaced(const RobotModel& robot, const Displacement& d) {
  RobotModel out = robot;
  const Frame base = frame_from(robot.base);
  const Frame moved{rot_z(d.turn_rad) * base.R, base.p + d.offset_mm};
  out.base = xyz_zyx_of(moved);
  return out;
}

}  // namespace weldc
