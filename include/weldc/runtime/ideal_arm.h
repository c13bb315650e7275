// The arm as it was designed: a calibrated robot's links with their small calibration
// errors taken out where they spoil the geometry a closed-form inverse needs, and every
// configuration of that ideal arm that puts the torch tip at a pose.
//
// A calibrated model has no closed-form inverse (its axes are a fraction of a degree off
// parallel and perpendicular); its ideal arm has one up to a single angle. For cart01 its
// tip was within 20 mm and 1.2 degrees of the calibrated robot's at the same joints, over 2000
// random configurations, and its
// solution on a branch most often within a few degrees of the calibrated one (the median
// under 2): a start the calibrated IK finishes in a few Newton steps, whatever the seed.
// docs/kinematics.md describes the family of arms this covers.
#pragma once

#include <optional>
#include <vector>

#include "weldc/runtime/frame.h"
#include "weldc/runtime/kinematics.h"
#include "weldc/runtime/robot_model.h"

namespace weldc {

struct IdealArm {
  // The robot with joint 2's axis square to joint 1's (alpha_1 a quarter turn), joints 2 and 3
  // parallel (alpha_2 = 0, no Hayati twist beta), and joint 4's axis meeting joint 5's
  // (a_4 = 0); the rest as calibrated. Its tip() is what ideal_solutions inverts.
  Kinematics kinematics;
  Frame base;  // W_T_R
};

// The ideal arm of `robot`, or nothing when its geometry is not of the family: alpha_1 more
// than 5 degrees from a quarter turn, alpha_2 or a beta more than 5 degrees from zero, joint 4's
// axis more than 10 mm from joint 5's, or alpha_3 or alpha_4 less than 30 degrees from zero
// or a half turn.
std::optional<IdealArm> ideal_arm_of(const RobotModel& robot);

// The ideal arm's joints (each within [-pi, pi], before any joint limits) that put the torch
// tip at `target` (in [W]): up to 16, from each of the four arm configurations (shoulder front
// or back, elbow up or down) those of the wrist. The wrist is solved for joint 6's angle by
// bracketing on 64 samples of the turn: two solutions of one arm configuration closer than
// 1/64 turn in joint 6 can be missed, where the wrist is nearly singular.
//
// With a reach slack, also the near misses where the wrist centre is just out of the ideal
// arm's reach: the arm stretched (or folded) toward it, the orientation met and the position
// missed by no more than the slack. For a calibrated robot, whose reach differs from its
// ideal arm's by a few millimetres, they are where its solutions at the edge of reach lie.
std::vector<Joints> ideal_solutions(const IdealArm& arm, const Frame& target,
                                    double reach_slack_mm = 0);

}  // namespace weldc
