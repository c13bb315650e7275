// The numbers weldc decides by, each in one place with its unit and why. The IK, the block
// compiler and the calibration take their defaults from here; docs/kinematics.md and
// docs/compile.md explain them.
#pragma once

#include "runtime/frame.h"

namespace weldc::thresholds {

// A pose is met when the tip is this close to the target, and the torch this close to its
// orientation: far below what any controller, encoder or touch sensor resolves.
inline constexpr double kIkPosition_mm = 1e-6;
inline constexpr double kIkOrientation_rad = 1e-9;

// Singularity is measured by the smallest singular value of the tip's Jacobian with its
// position rows divided by the arm's length (arm_length in kinematics.h), so that it has no
// unit. Below this the IK calls a configuration singular: the joints are not determined.
inline constexpr double kSingular = 1e-4;
// Below this weldc compile refuses a retargeted point: near it, some torch direction needs
// joint speeds without bound (50 times kSingular's margin keeps them within a few times the
// path speed over the arm's length).
inline constexpr double kRetargetMargin = 0.02;
// Below this a simulated touch posture is not used for planning a calibration: a technician
// would not touch the jig with the wrist that close to a singularity.
inline constexpr double kTouchPostureMargin = 0.05;

// Largest change of one joint from its taught value in retargeting: beyond it the answer is
// taken for another configuration of the arm, not the taught one moved along.
inline constexpr double kMaxJointChange_rad = kPi / 2;

}  // namespace weldc::thresholds
