// The numbers weldc decides by, each in one place with its unit and why. The IK, the block
// compiler and the calibration take their defaults from here; docs/kinematics.md and
// docs/compile.md explain them.
#pragma once

#include "weldc/runtime/frame.h"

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
// A robot not yet calibrated puts its tip 20 to 30 mm from where its nominal model says (a
// tool's length, a cart's placement). A planned touch allows for that much and more: its
// posture stays clear of singularities and this far inside every joint's range with the tip
// anywhere within kTouchSearch_mm of the face along its normal, and it aims
// kTouchEdgeMargin_mm inside the face's edges (a face narrower than twice that is not planned
// on), so that the robot itself, not quite the model, makes it on the face.
inline constexpr double kTouchLimitMargin_rad = 3 * kPi / 180;
inline constexpr double kTouchSearch_mm = 30;
// ... turning no joint more than this over that search: nearer a singularity than the margin
// says, the search would swing the wrist or the elbow.
inline constexpr double kTouchSearchTurn_rad = 10 * kPi / 180;
inline constexpr double kTouchEdgeMargin_mm = 40;

// Largest change of one joint from its taught value in retargeting: beyond it the answer is
// taken for another configuration of the arm, not the taught one moved along.
inline constexpr double kMaxJointChange_rad = kPi / 2;

}  // namespace weldc::thresholds
