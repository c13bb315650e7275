// What weldc calibrate reports of a calibration: the JSON report (--report) and the summary it
// prints.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "compiler/calibrate/measurements.h"
#include "weldc/runtime/calibration.h"

namespace weldc {

// The report: the data's coverage, the residuals before and after, the condition number, every
// parameter's estimate and standard error or why it was fixed, the outliers, the warnings.
nlohmann::ordered_json calibration_report(const CalibrationResult& r, const std::vector<MeasuredTouch>& touches,
                                          const std::string& robot, const std::string& measurements);

// The summary: residuals before (on `nominal`) and after, what was estimated and fixed, the
// outliers set aside at their lines of `measurements`.
std::string calibration_summary(const CalibrationResult& r, const std::vector<MeasuredTouch>& touches,
                                const std::string& name, const std::string& measurements, const std::string& nominal,
                                bool not_a_calibration);

}  // namespace weldc
