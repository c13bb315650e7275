// Whether an identification is a calibration to write: weldc calibrate refuses one that did
// not converge, has an estimate that is not a finite number, or whose residuals are far above
// the touches' noise (the model does not fit them).
#pragma once

#include <optional>
#include <string>

#include "weldc/runtime/calibration.h"

namespace weldc {

// Why an identification is no calibration, and whether it is that the model does not fit.
struct NotACalibration {
  std::string why;
  bool misfit = false;
};

// Why `r` is not a calibration to write, or none when it is one.
std::optional<NotACalibration> not_a_calibration(const CalibrationResult& r, double noise_mm);

}  // namespace weldc
