#include "weldc/runtime/placement.h"

#include <algorithm>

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

// Each run's least combination of the runs before it whose terms are its own: to second order
// where they span it, else to first order, else none (empty).
std::vector<std::vector<double>> combinations_of(const std::vector<Displacement>& runs) {
  std::vector<Eigen::Vector4d> displacements;
  for (const Displacement& d : runs) displacements.emplace_back(d.offset_mm.x(), d.offset_mm.y(), d.offset_mm.z(), d.turn_rad * 1000);
  std::vector<std::vector<double>> out(runs.size());
  for (size_t run = 1; run < runs.size(); ++run) {
    const auto before_count = static_cast<Eigen::Index>(run);
    for (const bool second_order : {true, false}) {
      const Eigen::VectorXd want = terms_of(displacements[run], second_order);
      Eigen::MatrixXd before(want.size(), before_count);
      for (Eigen::Index j = 0; j < before_count; ++j) before.col(j) = terms_of(displacements[j], second_order);
      const Eigen::VectorXd w = before.completeOrthogonalDecomposition().solve(want);
      if ((before * w - want).norm() <= 1e-9 * want.norm()) {
        out[run].assign(w.data(), w.data() + w.size());
        break;
      }
    }
  }
  return out;
}

bool same_runs(const std::vector<Displacement>& a, const std::vector<Displacement>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const Displacement& x, const Displacement& y) {
    return x.offset_mm == y.offset_mm && x.turn_rad == y.turn_rad;
  });
}

DisplacedSeeds::DisplacedSeeds(std::vector<Joints> whole_path, const std::vector<Displacement>& runs)
    : whole_path_(std::move(whole_path)) {
  // The same for every job checked with the same tolerance: made once a thread.
  thread_local std::vector<Displacement> last_runs;
  thread_local std::shared_ptr<const std::vector<std::vector<double>>> last_combinations;
  if (!last_combinations || !same_runs(last_runs, runs)) {
    last_runs = runs;
    last_combinations = std::make_shared<const std::vector<std::vector<double>>>(combinations_of(runs));
  }
  combinations_ = last_combinations;
}

void DisplacedSeeds::begin(size_t run) {
  weights_ = run < combinations_->size() ? &(*combinations_)[run] : nullptr;
  answers_.resize(run + 1);
  answers_[run].assign(whole_path_.size(), std::nullopt);
}

std::optional<Joints> DisplacedSeeds::seed(size_t end) const {
  if (weights_ == nullptr || weights_->empty() || end >= whole_path_.size()) return std::nullopt;
  const std::vector<double>& weights = *weights_;
  Joints q = whole_path_[end];
  for (size_t j = 0; j < weights.size(); ++j) {
    if (std::abs(weights[j]) < 1e-9) continue;
    const std::optional<Joints>& a = answers_[j][end];
    if (!a) return std::nullopt;
    q += weights[j] * (*a - whole_path_[end]);
  }
  return q;
}

void DisplacedSeeds::answer(size_t end, const Joints& q) {
  if (!answers_.empty() && end < whole_path_.size()) answers_.back()[end] = q;
}

}  // namespace weldc
