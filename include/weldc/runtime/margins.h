// How far a configuration is from what would stop the arm: the edge of its reach and its
// joint limits. Where a program passes, these say by how much (weldc lint reports the least
// over a section type's range); the third margin, from a singularity, is the smallest
// singular value (runtime/ik.h).
#pragma once

#include "weldc/runtime/kinematics.h"

namespace weldc {

// How far the wrist centre may move nearer to or farther from joint 2's axis, square to it,
// before joint 3 (the elbow) can follow it no more: stretched straight, folded, or at its
// limit. A target moved by that much with the torch as it is moves the wrist centre by as
// much, so this is the reach left to the target in the arm's own plane (mm).
double reach_margin_mm(const Kinematics& kinematics, const Joints& q);

// The joint nearest to a limit of its range, and how near (rad of its controller value;
// negative beyond it).
struct LimitMargin {
  int joint = 0;  // 0-based
  double rad = 0;
};
LimitMargin limit_margin(const RobotModel& robot, const Joints& q);

}  // namespace weldc
