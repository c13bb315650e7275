#include "compiler/calibrate/system_file.h"

#include <cmath>

#include <fmt/format.h>

#include "compiler/front/format.h"

namespace weldc {

std::string system_file(const RobotModel& r, const ModelUncertainty& uncertainty, const std::string& name,
                        const std::string& model, const std::string& date, const std::string& data) {
  std::string text = fmt::format(
      "// {}: a {} calibrated by weldc calibrate from the touches in \"{}\".\n\nimport robots/{}\n\n"
      "system {} : {} calibrated {} from \"{}\" {{\n",
      name, model, data, model, name, model, date, data);
  for (int i = 0; i < kAxes; ++i) {
    const HayatiLink& l = r.links[i];
    text += fmt::format("  link {} {{ dtheta = {:.6f} deg, a = {:.6f} mm, d = {:.6f} mm, alpha = {:.6f} deg, beta = {:.6f} deg }}\n",
                        i + 1, to_deg(l.dtheta), l.a, l.d, to_deg(l.alpha), to_deg(l.beta));
  }
  auto pose = [](const XyzZyx& p) {
    return fmt::format("pose({:.6f} mm, {:.6f} mm, {:.6f} mm, {:.6f} deg, {:.6f} deg, {:.6f} deg)", p.x, p.y, p.z,
                       to_deg(p.rz), to_deg(p.ry), to_deg(p.rx));
  };
  text += "\n  base = " + pose(r.base) + "\n";
  text += "  tool = " + pose(r.tool) + "\n";
  if (!uncertainty.parameters.empty()) {
    auto joints = [](const auto& end) {
      std::string list;
      for (int i = 0; i < kAxes; ++i) list += fmt::format("{}{:.3f}", i ? ", " : "", to_deg(end(i)));
      return "joints(" + list + ") deg";
    };
    text += "\n  // What the touches tell of these values, for weldc compile to predict each job's tip error\n"
            "  // (docs/calibration.md): the joints' ranges over the touches, and the covariance of the\n"
            "  // estimates, a row each with its covariances with the rows before it, in mm and deg.\n";
    text += "  touched = " + joints([&](int i) { return uncertainty.touched[i].min; }) + " .. " +
            joints([&](int i) { return uncertainty.touched[i].max; }) + "\n";
    const int n = static_cast<int>(uncertainty.parameters.size());
    for (int row = 0; row < n; ++row) {
      std::string values;
      for (int c = 0; c <= row; ++c) {
        const double in_degrees = (parameter_is_angle(uncertainty.parameters[row]) ? 180 / kPi : 1) *
                                  (parameter_is_angle(uncertainty.parameters[c]) ? 180 / kPi : 1);
        values += fmt::format("{}{:.6e}", c ? ", " : "", uncertainty.covariance(row, c) * in_degrees);
      }
      text += fmt::format("  covariance {} = ({})\n", parameter_key(uncertainty.parameters[row]), values);
    }
  }
  return text + "}\n";
}

}  // namespace weldc
