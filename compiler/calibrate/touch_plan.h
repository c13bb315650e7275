// weldc calibrate --plan: the touches that predict the least tip error where a robot welds a
// manifest's blocks.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "compiler/front/workspace.h"
#include "weldc/runtime/calibration.h"
#include "weldc/runtime/robot_model.h"

namespace weldc {

// The plan of weldc calibrate --plan, and what it predicts.
struct TouchPlanReport {
  std::vector<PlaneTouch> touches;  // in the order of the jig's faces
  int sections = 0, postures = 0;
  std::vector<std::string> refused;  // sections that do not compile for the robot
  int candidates = 0;
  // The predicted RMS tip error (1 sigma, mm) at the postures: of the plan, of as many touches
  // drawn at random on the jig, and of as many chosen for the observability index O1.
  double predicted_mm = 0, random_mm = 0, observability_mm = 0;
};

// Plans `count` touches of `robot` on `jig` for the postures it welds the blocks of
// `manifests` in (sources of `ws`). Nothing, after reporting why, when no section compiles for
// it. Deterministic for a seed.
std::optional<TouchPlanReport> plan_calibration(Workspace& ws, const std::vector<int>& manifests, const RobotModel& robot,
                                                const std::vector<JigFace>& jig, int count, double noise_mm,
                                                uint64_t seed);

}  // namespace weldc
