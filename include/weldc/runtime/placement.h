// The placement tolerance of a cart set by crane: how far it may stand from where its job
// assumes it, and the displacements a job is checked at within that tolerance.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "weldc/runtime/robot_model.h"

namespace weldc {

// Along each axis of [W], and turned about the vertical through the robot's base. The seed
// paper: a cart set by crane is within about 5 mm; the overall error after calibration
// reached 8 mm, which the touches correct.
struct Placement {
  double offset_mm = 8;
  double turn_rad = deg(1);
};

struct Displacement {
  Vec3 offset_mm = Vec3::Zero();
  double turn_rad = 0;
};

// The displacements the check tries, in a fixed order: the 16 corners of the tolerance (the
// x, y, z offsets and the turn, each at its bound), then each of the four alone.
std::vector<Displacement> placement_samples(const Placement& tolerance);

// The robot's base with its cart displaced: W_T_R moved by the offset and turned about the
// vertical through its origin; and the robot with that base.
XyzZyx displaced_base(const RobotModel& robot, const Displacement& d);
RobotModel displaced(const RobotModel& robot, const Displacement& d);

// The displaced runs' answers where the moves end, and from them the next run's seeds: to
// first order the joints change linearly with the displacement, so a run displaced by a
// combination of the displacements run before it (from the fifth of the tolerance's samples
// on, every one) starts each solve from the same combination of their changes, about a
// millimetre from its answer instead of the 10 to 30 mm the cart was moved by. Where the runs
// before also span its displacement's products two at a time (ten of the 24 samples), the
// combination that matches those too is exact to second order, and most solves need one Newton
// step. The first runs, whose displacement the ones before do not span, start from the whole
// path's joints.
class DisplacedSeeds {
 public:
  // Each end's joints on the whole path, numbered as PathSimulator::keep_ends keeps them, and
  // the runs' displacements in the order they run (how each combines the ones before it
  // depends only on them: made once a thread for the same runs).
  DisplacedSeeds(std::vector<Joints> whole_path, const std::vector<Displacement>& runs);

  // The run numbered `run` begins (after the ones before it).
  void begin(size_t run);
  // Its seed for the end numbered `end`, where the runs before it predict one.
  std::optional<Joints> seed(size_t end) const;
  // What it solved the end numbered `end` to.
  void answer(size_t end, const Joints& q);

 private:
  std::vector<Joints> whole_path_;
  // How each run's displacement combines the ones before it (empty: it does not).
  std::shared_ptr<const std::vector<std::vector<double>>> combinations_;
  // Each run's answers so far, and the current run's combination.
  std::vector<std::vector<std::optional<Joints>>> answers_;
  const std::vector<double>* weights_ = nullptr;
};

}  // namespace weldc
