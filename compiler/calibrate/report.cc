#include "compiler/calibrate/report.h"

#include <cmath>

#include <fmt/format.h>

namespace weldc {
namespace {

using Json = nlohmann::ordered_json;

// A length in a summary line: to the micrometre, or, for a value no touch could have (a
// typing error of 1e308 in a table), in three digits with an exponent rather than three
// hundred digits.
std::string millimetres(double mm) {
  return std::abs(mm) < 1e9 ? fmt::format("{:.3f}", mm) : fmt::format("{:.3g}", mm);
}

double shown(const ParameterEstimate& p, double v) { return p.angle ? to_deg(v) : v; }

}  // namespace

Json calibration_report(const CalibrationResult& r, const std::vector<MeasuredTouch>& touches, const std::string& robot,
                 const std::string& measurements) {
  Json parameters = Json::array();
  for (const ParameterEstimate& p : r.parameters) {
    Json j{{"name", p.name},
           {"unit", p.angle ? "deg" : "mm"},
           {"nominal", shown(p, p.nominal)},
           {"estimate", shown(p, p.estimate)},
           {"status", p.status == ParameterStatus::kEstimated      ? "estimated"
                      : p.status == ParameterStatus::kFixedByModel ? "fixed: model"
                                                                   : "fixed: data"}};
    if (p.status == ParameterStatus::kEstimated) {
      j["standard_error"] = shown(p, p.standard_error);
    } else {
      j["reason"] = p.reason;
    }
    parameters.push_back(j);
  }
  Json outliers = Json::array();
  for (int k : r.outliers) {
    outliers.push_back({{"line", touches[k].line},
                        {"plane", std::string(1, "xyz"[touches[k].touch.axis])},
                        {"value_mm", touches[k].touch.value_mm},
                        {"residual_mm", r.residuals_after[k]}});
  }
  int coverage[3] = {0, 0, 0};
  for (const MeasuredTouch& t : touches) ++coverage[t.touch.axis];
  return Json{{"robot", robot},
              {"measurements", measurements},
              {"touches", touches.size()},
              {"coverage", {{"x", coverage[0]}, {"y", coverage[1]}, {"z", coverage[2]}}},
              {"residual_mm",
               {{"before", {{"rms", r.rms_before_mm}, {"max", r.max_before_mm}}},
                {"after", {{"rms", r.rms_after_mm}, {"max", r.max_after_mm}}}}},
              {"residual_sigma_mm", r.residual_sigma_mm},
              {"condition_number", r.condition_number},
              {"identifiable", r.identifiable},
              {"estimated", r.estimated},
              {"iterations", r.iterations},
              {"converged", r.converged},
              {"parameters", parameters},
              {"outliers", outliers},
              {"warnings", r.warnings}};
}

std::string calibration_summary(const CalibrationResult& r, const std::vector<MeasuredTouch>& touches,
                                const std::string& name, const std::string& measurements, const std::string& nominal,
                                bool not_a_calibration) {
  std::string text;
  text += fmt::format("calibrated '{}' from {} touches of {} ({} iterations{})\n", name, touches.size(), measurements,
             r.iterations, not_a_calibration ? ", NOT A CALIBRATION" : "");
  text += fmt::format("  residuals before: {} mm RMS, {} mm max (nominal '{}')\n", millimetres(r.rms_before_mm),
             millimetres(r.max_before_mm), nominal);
  text += fmt::format("  residuals after:  {} mm RMS, {} mm max\n", millimetres(r.rms_after_mm), millimetres(r.max_after_mm));
  text += fmt::format("  {} of {} identifiable parameters estimated, condition number {:.1f}\n", r.estimated, r.identifiable,
             r.condition_number);
  for (const ParameterEstimate& p : r.parameters) {
    if (p.status != ParameterStatus::kEstimated) text += fmt::format("  fixed {}: {}\n", p.name, p.reason);
  }
  for (int k : r.outliers) {
    const double off = r.residuals_after[k];
    text += fmt::format("  outlier: {}:{}: a touch on {} = {:g} mm is {}{} mm off the model: set aside\n", measurements,
               touches[k].line, "xyz"[touches[k].touch.axis], touches[k].touch.value_mm, off >= 0 ? "+" : "",
               millimetres(off));
  }
  return text;
}

}  // namespace weldc
