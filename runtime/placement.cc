#include "weldc/runtime/placement.h"

#include <Eigen/QR>

namespace weldc {

std::vector<Displacement> placement_samples(const Placement& t) {
  std::vector<Displacement> out;
  for (int corner = 0; corner < 16; ++corner) {
    auto sign = [&](int bit) { return (corner >> bit & 1) ? 1.0 : -1.0; };
    out.push_back({Vec3(sign(0), sign(1), sign(2)) * t.offset_mm, sign(3) * t.turn_rad});
  }
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {-1.0, 1.0}) {
      Displacement d;
      d.offset_mm[axis] = sign * t.offset_mm;
      out.push_back(d);
    }
  }
  for (double sign : {-1.0, 1.0}) out.push_back({Vec3::Zero(), sign * t.turn_rad});
  return out;
}

XyzZyx displaced_base(const RobotModel& robot, const Displacement& d) {
  const Frame base = frame_from(robot.base);
  return xyz_zyx_of(Frame{rot_z(d.turn_rad) * base.R, base.p + d.offset_mm});
}

RobotModel displaced(const RobotModel& robot, const Displacement& d) {
  RobotModel out = robot;
  out.base = displaced_base(robot, d);
  return out;
}

namespace {

// A displacement's terms: the offset (mm) and the turn times a metre's reach, then, for the
// second-order seeds, their products two at a time.
Eigen::VectorXd terms_of(const Eigen::Vector4d& d, bool second_order) {
  Eigen::VectorXd out(second_order ? 14 : 4);
  out.head<4>() = d;
  if (second_order) {
    int k = 4;
    for (int i = 0; i < 4; ++i) {
      for (int j = i; j < 4; ++j) out[k++] = d[i] * d[j];
    }
  }
  return out;
}

}  // namespace

void DisplacedSeeds::begin(const Displacement& d) {
  const Eigen::Vector4d now(d.offset_mm.x(), d.offset_mm.y(), d.offset_mm.z(), d.turn_rad * 1000);
  const auto runs = static_cast<Eigen::Index>(displacements_.size());
  weights_.clear();
  // The least combination of the runs before whose terms are this run's: to second order where
  // they span it, else to first order.
  for (const bool second_order : {true, false}) {
    if (runs == 0 || !weights_.empty()) break;
    const Eigen::VectorXd want = terms_of(now, second_order);
    Eigen::MatrixXd before(want.size(), runs);
    for (Eigen::Index j = 0; j < runs; ++j) before.col(j) = terms_of(displacements_[j], second_order);
    const Eigen::VectorXd w = before.completeOrthogonalDecomposition().solve(want);
    if ((before * w - want).norm() <= 1e-9 * want.norm()) weights_.assign(w.data(), w.data() + w.size());
  }
  displacements_.push_back(now);
  answers_.emplace_back(whole_path_.size());
}

std::optional<Joints> DisplacedSeeds::seed(size_t end) const {
  if (weights_.empty() || end >= whole_path_.size()) return std::nullopt;
  Joints q = whole_path_[end];
  for (size_t j = 0; j < weights_.size(); ++j) {
    if (std::abs(weights_[j]) < 1e-9) continue;
    const std::optional<Joints>& a = answers_[j][end];
    if (!a) return std::nullopt;
    q += weights_[j] * (*a - whole_path_[end]);
  }
  return q;
}

void DisplacedSeeds::answer(size_t end, const Joints& q) {
  if (!answers_.empty() && end < whole_path_.size()) answers_.back()[end] = q;
}

}  // namespace weldc
