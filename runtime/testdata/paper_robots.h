// The robot of the seed paper, Table 1 as docs/kinematics.md reads it: the nominal model `mini6`
// and its calibrated system `cart01`. Reference data for tests, benchmarks and the Table 2
// example until the language loads robots from stdlib/robots/.
#pragma once

#include "weldc/runtime/robot_model.h"

namespace weldc {

// Nominal. Joint limits and speeds are assumed (the paper gives none).
RobotModel paper_mini6();

// mini6 with the calibrated values of Table 1.
RobotModel paper_cart01();

}  // namespace weldc
