#include "compiler/lower/pendant.h"

#include <cmath>

#include <Eigen/Geometry>
#include <fmt/format.h>

namespace weldc {

IkResult jog(const Kinematics& kinematics, const std::optional<Joints>& from, const Frame& target) {
  if (!from) return solve_ik_seedless(kinematics, target);
  constexpr int kSteps = 50;
  const Frame start = kinematics.tip(*from);
  const Eigen::Vector3d turn = rotation_vector(start.R.transpose() * target.R);
  IkResult r;
  r.joints = *from;
  for (int k = 1; k <= kSteps; ++k) {
    const double s = static_cast<double>(k) / kSteps;
    Frame step;
    step.p = start.p + s * (target.p - start.p);
    step.R = start.R * Eigen::AngleAxisd(s * turn.norm(), turn.normalized()).toRotationMatrix();
    if (turn.norm() == 0) step.R = start.R;
    r = solve_ik(kinematics, step, r.joints);
    if (!r.ok()) return r;
  }
  return r;
}

Joints round_as_pendant(const Joints& controller) {
  Joints shown;
  for (int i = 0; i < kAxes; ++i) shown[i] = deg(std::round(to_deg(controller[i]) * 100) / 100);
  return shown;
}

std::string joints_text(const Joints& q) {
  std::string joints;
  for (int i = 0; i < kAxes; ++i) joints += fmt::format("{}{:.2f}", i ? ", " : "", to_deg(q[i]) + 0.0);
  return fmt::format("joints({}) deg", joints);
}

}  // namespace weldc
