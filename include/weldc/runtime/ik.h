// Calibrated inverse kinematics: the joints that put the torch tip at a pose
// in [W], for a robot whose calibrated model has no closed-form inverse.
//
// The solver iterates on the flange pose, as the paper does (eq. 20). Each iteration takes
// one Newton step from the Jacobian, and a chord step that reuses its factorisation where
// that is expected to finish the solve, inside a trust region on the joint change, and falls
// back to damped least squares (Levenberg-Marquardt) where the Jacobian is near singular or
// a step would not reduce the error. docs/kinematics.md explains it and what it guarantees.
#pragma once

#include <string>

#include "weldc/runtime/frame.h"
#include "weldc/runtime/kinematics.h"
#include "weldc/runtime/thresholds.h"

namespace weldc {

enum class IkStatus {
  kConverged,     // the pose is met within tolerance, joints within limits
  kUnreachable,   // no configuration gets the tip there: reach_shortfall_mm says by how much
  kJointLimit,    // the pose is met only beyond a joint limit: joint, limit_excess_rad
  kSingular,      // the pose is met only at a singular configuration: joints not determined
  kSingularStop,  // the solver stopped at a singular configuration short of the pose: the edge
                  // of what the arm reaches with this orientation (errors say how far)
  kNotConverged,  // the iteration cap was hit while still making progress
  kInvalidInput,  // the target or the seed holds a NaN or an infinity
};

const char* to_string(IkStatus status);

struct IkOptions {
  double position_tolerance_mm = thresholds::kIkPosition_mm;        // of the torch tip
  double orientation_tolerance_rad = thresholds::kIkOrientation_rad;  // of the torch
  int max_iterations = 64;
  // Trust region: the largest change of any one joint in one update.
  double max_step_rad = 0.5;
  // Below this smallest singular value of the scaled Jacobian (positions divided by the
  // arm's length, so both halves are dimensionless) a configuration counts as singular.
  double singular_threshold = thresholds::kSingular;
  // Also say whether the answer keeps every singular value above this margin
  // (IkResult::above_margin), from the Jacobian the solve ends with: a caller's own margin
  // check at no further cost. 0 asks nothing.
  double margin = 0;
  // Further starting points tried, in a fixed order, when the seed does not lead to an
  // answer within limits: first the other wrist configuration of where the seed led (for
  // solve_ik_nearest, the ideal arm's other solutions, nearest the seed first), then points
  // spread over the joint ranges. 0 keeps the answer on the seed's branch or refuses, and
  // then a failed seed is tried again with shorter steps and from points around it, to stay
  // on its branch near a singularity; with restarts, where any branch will do, the restarts
  // come at once instead.
  int restarts = 0;
  // solve_ik_nearest only: walk from the seed and from every one of the ideal arm's solutions
  // (up to 17 walks), and answer with the solution within limits nearest the seed, not the
  // first one found; the spread seeds only where none of those walks gives one.
  bool keep_nearest = false;
};

struct IkResult {
  IkStatus status = IkStatus::kNotConverged;
  Joints joints = Joints::Zero();  // the answer, or the best configuration found
  int iterations = 0;   // Newton updates, each one Jacobian and one factorisation
  int evaluations = 0;  // forward-kinematics evaluations, trial steps included
  double position_error_mm = 0;
  double orientation_error_rad = 0;
  // kSingular, kSingularStop, and a converged answer not above_margin: of the scaled
  // Jacobian at `joints`
  double smallest_singular_value = 0;
  bool above_margin = false;      // converged, with IkOptions::margin: every singular value above it
  int joint = -1;                 // kJointLimit: the joint (0-based) beyond its range
  double limit_excess_rad = 0;    // kJointLimit: by how much
  double reach_shortfall_mm = 0;  // kUnreachable: closest tip position to the target

  bool ok() const { return status == IkStatus::kConverged; }
  // One line for a person: "converged in 4 iterations", "out of reach by 12.300 mm", ...
  std::string describe() const;
};

// The smallest singular value of the Jacobian at q, positions scaled by the arm's length:
// 0 at a singularity, of the order of 1 far from one.
double smallest_singular_value(const Kinematics& kinematics, const Joints& q);

// The solution continuous with `seed`: the one the damped Newton path from the seed
// reaches, among its 2*pi-equivalents within limits the one closest to the seed.
IkResult solve_ik(const Kinematics& kinematics, const Frame& target, const Joints& seed,
                  const IkOptions& options = {});

// For a target whose configuration is free (the seed a rough guess, or drawn at random): the
// solve starts from the ideal arm's solution nearest the seed (ideal_arm.h: the robot's links
// with the calibration's small twists taken out, whose solutions are found in closed form up
// to one angle), within limits, and finishes on the calibrated model. With restarts, the
// ideal arm's other solutions follow, nearest first, then the spread seeds; with
// options.keep_nearest, the nearest answer of all the walks instead of the first. For an arm
// the ideal arm does not cover, as solve_ik. Deterministic.
IkResult solve_ik_nearest(const Kinematics& kinematics, const Frame& target, const Joints& seed,
                          const IkOptions& options = {});

// For a target without a taught configuration: solve_ik_nearest from the middle of the joint
// ranges, with options.restarts (at least 64) further starts. Returns the first answer within
// limits. Deterministic.
IkResult solve_ik_seedless(const Kinematics& kinematics, const Frame& target,
                           const IkOptions& options = {});

}  // namespace weldc
