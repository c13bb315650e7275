#include "compiler/calibrate/acceptance.h"

#include <cmath>

#include <fmt/format.h>

namespace weldc {

namespace {

// How far above the touches' stated noise the fitted residuals may be and the model still be
// said to fit: with the tens of degrees of freedom a calibration has, the residuals' standard
// deviation comes within a few tens of percent of the noise when the model fits.
constexpr double kResidualsOverNoise = 3;

}  // namespace

std::optional<NotACalibration> not_a_calibration(const CalibrationResult& r, double noise_mm) {
  for (const ParameterEstimate& p : r.parameters) {
    if (!std::isfinite(p.estimate)) return NotACalibration{fmt::format("the estimate of {} is not a finite number", p.name)};
  }
  if (!std::isfinite(r.rms_after_mm)) return NotACalibration{"the residuals are not finite numbers"};
  if (!r.converged) {
    // The limit is a fit's: the robust fit and each refit without the outliers have as many.
    return NotACalibration{fmt::format("the identification did not converge in the {} iteration{} a fit may take "
                                       "(--max-iterations; {} in all)",
                                       r.iteration_limit, r.iteration_limit == 1 ? "" : "s", r.iterations)};
  }
  if (r.residual_sigma_mm > kResidualsOverNoise * noise_mm) {
    return NotACalibration{fmt::format("the residuals' standard deviation, {:.3f} mm, is more than {:g} times the "
                                       "touches' noise of {:g} mm (the model does not fit these touches)",
                                       r.residual_sigma_mm, kResidualsOverNoise, noise_mm),
                           true};
  }
  return std::nullopt;
}

}  // namespace weldc
