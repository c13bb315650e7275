#include "weldc/runtime/ik.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "runtime/halton.h"
#include "weldc/runtime/ideal_arm.h"

namespace weldc {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

Jacobian scaled_tip_jacobian(const Kinematics& kinematics, const Joints& q) {
  Jacobian J = kinematics.jacobian(q);
  J.topRows<3>() /= arm_length(kinematics.robot());
  return J;
}

// The smallest singular value of a scaled Jacobian: the square root of the smallest eigenvalue
// of J^T J, a third of the cost of an SVD, and accurate to ~1e-8 absolute, far below any
// threshold that matters here. An eigenvalue within rounding of zero (1e-15 of the largest) is
// zero: what is below that is the last bits of the arithmetic, which would print as a different
// tiny value for every build.
double smallest_singular_value_of(const Mat6& J) {
  const Eigen::SelfAdjointEigenSolver<Mat6> eigen(J.transpose() * J, Eigen::EigenvaluesOnly);
  const double smallest = eigen.eigenvalues()[0], largest = eigen.eigenvalues()[kAxes - 1];
  return smallest <= 1e-15 * largest ? 0 : std::sqrt(smallest);
}

bool all_finite(const Joints& q) { return q.allFinite(); }

bool all_finite(const Frame& f) { return f.R.allFinite() && f.p.allFinite(); }

// How far the current configuration is from the target.
struct Error {
  LinkAngles angles;      // of the configuration measured, to start the next one from
  JointAxes axes;         // of the configuration measured, for its Jacobians
  Vec3 flange_p;
  Vec3 tip_p;
  Vec6 scaled;            // flange: position / arm length, then rotation vector
  double merit = 0;       // |scaled|^2, what every accepted step must reduce
  double tip_position_mm = 0;
  double orientation_rad = 0;
};

// The target, restated for the flange, and the measures of error.
class Problem {
 public:
  Problem(const Kinematics& kinematics, const Frame& target, const IkOptions& options)
      : kinematics_(kinematics),
        options_(options),
        target_flange_(target * kinematics.tool().inverse()),
        scale_(1.0 / arm_length(kinematics.robot())) {}

  const Kinematics& kinematics() const { return kinematics_; }
  const IkOptions& options() const { return options_; }

  // The error at q, a seed: its angles advanced from the tabled grid, into *e.
  void measure(const Joints& q, Error* e, int* evaluations) const {
    e->angles = kinematics_.link_angles_from_grid(q);
    measure_angles(e, evaluations);
  }

  // The error at a configuration q near one already measured, reusing its link angles.
  void measure(const Joints& q, const Error& near, Error* e, int* evaluations) const {
    e->angles = kinematics_.link_angles(q, near.angles);
    measure_angles(e, evaluations);
  }

  // The Jacobian of the flange where `e` was measured, position rows scaled like
  // Error::scaled.
  Mat6 scaled_jacobian(const Error& e) const {
    return jacobian_of(e.axes, e.flange_p, scale_);
  }

  // The same for the torch tip: the Jacobian whose singular values say how singular q is.
  Mat6 scaled_tip_jacobian(const Error& e) const {
    return jacobian_of(e.axes, e.tip_p, scale_);
  }

  // Whether e, shrunk by `factor`, would be converged.
  bool converged_within(const Error& e, double factor) const {
    return e.tip_position_mm * factor <= options_.position_tolerance_mm &&
           e.orientation_rad * factor <= options_.orientation_tolerance_rad;
  }

  bool converged(const Error& e) const {
    return e.tip_position_mm <= options_.position_tolerance_mm &&
           e.orientation_rad <= options_.orientation_tolerance_rad;
  }

 private:
  // The rest of *e from its angles.
  void measure_angles(Error* e, int* evaluations) const {
    ++*evaluations;
    const Frame flange = kinematics_.flange(e->angles, &e->axes);
    const Vec3 dp = target_flange_.p - flange.p;
    const Vec3 dw = rotation_vector(target_flange_.R * flange.R.transpose());
    e->scaled << dp * scale_, dw;
    e->merit = e->scaled.squaredNorm();
    // The tip is the flange carried by the tool: its error adds the rotation's lever arm.
    const Vec3& tool_p = kinematics_.tool().p;
    e->tip_position_mm = (dp + (target_flange_.R - flange.R) * tool_p).norm();
    e->orientation_rad = dw.norm();
    e->flange_p = flange.p;
    e->tip_p = flange * tool_p;
  }

  const Kinematics& kinematics_;
  const IkOptions& options_;
  Frame target_flange_;
  double scale_;
};

// Gaussian elimination with partial pivoting of one 6x6 Jacobian, for the Newton step and
// the chord steps that reuse it. Written out for the fixed size, where Eigen's PartialPivLU
// keeps a general loop and a permutation object. A zero pivot gives infinite or NaN steps,
// which every caller checks for. The factors are written over the matrix given, as LAPACK's
// getrf does: with a copy of it (288 bytes, by `rep movsq`) a seeded solve took 1.58 us, without
// 1.44 us.
class Lu6 {
 public:
  // The loops fully unrolled: their bounds are known, and as loops the short inner ones
  // cost more in counting than in arithmetic.
  explicit Lu6(Mat6& J) : lu_(J) {
#pragma GCC unroll 6
    for (int k = 0; k < 6; ++k) {
      int pivot = k;
#pragma GCC unroll 6
      for (int i = k + 1; i < 6; ++i) {
        if (std::abs(lu_(i, k)) > std::abs(lu_(pivot, k))) pivot = i;
      }
      row_[k] = pivot;
      if (pivot != k) lu_.row(k).swap(lu_.row(pivot));
      const double inverse = 1.0 / lu_(k, k);
      inverse_pivot_[k] = inverse;
#pragma GCC unroll 6
      for (int i = k + 1; i < 6; ++i) {
        const double factor = lu_(i, k) * inverse;
        lu_(i, k) = factor;
#pragma GCC unroll 6
        for (int j = k + 1; j < 6; ++j) lu_(i, j) -= factor * lu_(k, j);
      }
    }
  }

  Vec6 solve(Vec6 b) const {
    // The rows were swapped whole, multipliers included: all swaps first, then L.
#pragma GCC unroll 6
    for (int k = 0; k < 6; ++k) std::swap(b[k], b[row_[k]]);
#pragma GCC unroll 6
    for (int k = 0; k < 6; ++k) {
#pragma GCC unroll 6
      for (int i = k + 1; i < 6; ++i) b[i] -= lu_(i, k) * b[k];
    }
#pragma GCC unroll 6
    for (int k = 5; k >= 0; --k) {
#pragma GCC unroll 6
      for (int j = k + 1; j < 6; ++j) b[k] -= lu_(k, j) * b[j];
      b[k] *= inverse_pivot_[k];
    }
    return b;
  }

 private:
  Mat6& lu_;  // J, factorised
  std::array<int, 6> row_{};  // row_[k]: the row swapped with row k at step k
  // 1 / U(k, k), which the factorisation forms anyway: the back substitution multiplies by it,
  // a division on its chain of dependent steps cost ~4 % of a solve.
  std::array<double, 6> inverse_pivot_{};
};

// `q` with every controller value clamped into its range (`limits` null: as it is).
Joints clamp_to(const RobotModel* limits, Joints q) {
  if (limits == nullptr) return q;
  Joints c = limits->controller.to_controller(q);
  for (int i = 0; i < kAxes; ++i) c[i] = std::clamp(c[i], limits->limits[i].min, limits->limits[i].max);
  return limits->controller.to_model(c);
}

// Scales a step down so that no joint moves more than the trust region allows.
Vec6 within_trust_region(Vec6 step, double max_step) {
  const double largest = step.cwiseAbs().maxCoeff();
  return largest > max_step ? Vec6(step * (max_step / largest)) : step;
}

struct LocalResult {
  Joints q;
  Error error;
  int iterations = 0;
  bool stalled = false;  // no step reduces the error any more: a local minimum
};

// Damped Newton from `q`: Newton steps, and a chord step where one is expected to finish,
// while they reduce the error; damped least squares where they do not. With `box`, every
// trial point is clamped into its joint ranges.
LocalResult local_solve(const Problem& problem, const Joints& q, const RobotModel* box, int* evaluations) {
  const IkOptions& options = problem.options();
  LocalResult out;
  // The error where the iteration stands and a trial's: an accepted trial becomes current
  // by swapping the two.
  Error measured[2];
  Error* current = &measured[0];
  Error* trial = &measured[1];
  // The start too: a seed beyond a limit that is already on the target would otherwise be
  // the answer as it is.
  problem.measure(clamp_to(box, q), current, evaluations);
  double damping = 0;  // 0: Newton; otherwise the Levenberg-Marquardt parameter

  auto try_step = [&](const Vec6& step) {
    problem.measure(clamp_to(box, current->angles.q + step), *current, trial, evaluations);
    if (!(trial->merit < current->merit)) return false;
    std::swap(current, trial);
    return true;
  };

  while (!problem.converged(*current) && out.iterations < options.max_iterations) {
    ++out.iterations;
    Mat6 J = problem.scaled_jacobian(*current);
    if (damping == 0) {
      const Lu6 lu(J);
      const double before = current->merit;
      const Vec6 newton = lu.solve(current->scaled);
      if (newton.allFinite() && newton.cwiseAbs().maxCoeff() <= options.max_step_rad &&
          try_step(newton)) {
        // A chord step, the same factorisation against the new error, shrinks the error
        // about by the ratio r the Newton step did, where a new Newton step would shrink it
        // by r^2. Each costs one measurement; the chord saves a Jacobian and a
        // factorisation, and is worth it where it is expected to finish the solve.
        constexpr double kChordMargin = 3;  // on its estimate: the fewest instructions
        const double ratio = kChordMargin * std::sqrt(current->merit / before);
        if (!problem.converged(*current) && problem.converged_within(*current, ratio)) {
          const Vec6 chord = lu.solve(current->scaled);
          if (chord.allFinite() && chord.cwiseAbs().maxCoeff() <= options.max_step_rad) {
            try_step(chord);
          }
        }
        continue;
      }
      // Near singular, or the full step overshoots: damp, starting small relative to J,
      // made again where its factors took its place (at the same point: no step was taken).
      J = problem.scaled_jacobian(*current);
      damping = 1e-6 * (J.transpose() * J).trace() / kAxes;
    }
    const Mat6 normal = J.transpose() * J;
    const Vec6 gradient = J.transpose() * current->scaled;
    bool accepted = false;
    // Ten times more damping each time: 12 tries span the useful range.
    for (int attempt = 0; attempt < 12 && !accepted; ++attempt) {
      const Mat6 damped = normal + damping * Mat6::Identity();
      const Vec6 step = within_trust_region(damped.llt().solve(gradient), options.max_step_rad);
      if (step.allFinite() && step.cwiseAbs().maxCoeff() < 1e-15) break;
      accepted = step.allFinite() && try_step(step);
      damping *= accepted ? 0.1 : 10.0;
    }
    if (!accepted) {
      out.stalled = true;
      break;
    }
    // Damping this small no longer changes the step: back to Newton.
    if (damping < 1e-12) damping = 0;
  }
  out.q = current->angles.q;
  out.error = *current;
  return out;
}


// Among q_i + 2*pi*k, the value whose controller value is within the joint's range closest to
// the seed; a joint with no such value keeps the equivalent closest to its range. Joint by
// joint in order, each with the ones before it chosen: exact where a controller value depends
// on its own joint and the ones before it (a coupling as FANUC's J3 on J2).
Joints nearest_equivalent(const RobotModel& robot, const Joints& q, const Joints& seed) {
  // The common case: within limits and within half a turn of the seed, where no other
  // turn can be nearer.
  if (!joint_outside_limits(robot, q) && ((q - seed).cwiseAbs().array() <= kPi).all()) return q;
  Joints out = q;
  for (int i = 0; i < kAxes; ++i) {
    const JointRange& range = robot.limits[i];
    double best = q[i];
    double best_cost = INFINITY;
    for (int k = -3; k <= 3; ++k) {
      out[i] = q[i] + 2 * kPi * k;
      const double c = robot.controller.controller_value(out, i);
      const double outside = std::max({0.0, range.min - c, c - range.max});
      // Being within range comes first, then nearness to the seed.
      const double cost = outside * 1e6 + std::abs(out[i] - seed[i]);
      if (cost < best_cost) {
        best_cost = cost;
        best = out[i];
      }
    }
    out[i] = best;
  }
  return out;
}

// The joint furthest beyond its range, and by how much (0 when all are within): of the
// controller's values.
std::pair<int, double> worst_limit_violation(const RobotModel& robot, const Joints& q) {
  const Joints c = robot.controller.to_controller(q);
  int joint = -1;
  double excess = 0;
  for (int i = 0; i < kAxes; ++i) {
    const JointRange& range = robot.limits[i];
    const double beyond = std::max(range.min - c[i], c[i] - range.max);
    if (beyond > excess) {
      excess = beyond;
      joint = i;
    }
  }
  return {joint, excess};
}

// How close the tip's position alone can get to the target's: damped least squares on the
// three position rows, from the best configuration the full solve found.
double reach_shortfall(const Kinematics& kinematics, const Frame& target, Joints q,
                       const IkOptions& options, int* evaluations) {
  Frame tip;
  Jacobian J;
  kinematics.tip_and_jacobian(q, &tip, &J);
  ++*evaluations;
  double distance = (target.p - tip.p).norm();
  double damping = 1.0;  // mm^2
  // A search of its own, not held to the solve's iteration cap: whether the position can be
  // reached at all must not depend on how long the pose was searched for.
  constexpr int kShortfallIterations = 100;
  for (int iteration = 0; iteration < kShortfallIterations; ++iteration) {
    if (distance <= options.position_tolerance_mm) break;
    const Eigen::Matrix<double, 3, kAxes> Jp = J.topRows<3>();
    const Vec3 dp = target.p - tip.p;
    bool accepted = false;
    for (int attempt = 0; attempt < 40 && !accepted; ++attempt) {
      const Eigen::Matrix3d damped = Jp * Jp.transpose() + damping * Eigen::Matrix3d::Identity();
      const Vec6 step = within_trust_region(Jp.transpose() * damped.ldlt().solve(dp),
                                            options.max_step_rad);
      const Joints trial = q + step;
      Frame trial_tip;
      Jacobian trial_J;
      kinematics.tip_and_jacobian(trial, &trial_tip, &trial_J);
      ++*evaluations;
      const double trial_distance = (target.p - trial_tip.p).norm();
      if (trial_distance < distance) {
        q = trial;
        tip = trial_tip;
        J = trial_J;
        distance = trial_distance;
        accepted = true;
        damping *= 0.1;
      } else {
        damping *= 10.0;
      }
    }
    if (!accepted) break;
  }
  return distance;
}

// Whether every singular value of J exceeds x: exactly when J^T J - x^2 I has a Cholesky
// factorisation, which this one, written out for the fixed size on the lower triangle, tries
// and abandons at the first pivot that is not positive. Eigen's LLT cost four times as much.
bool singular_values_exceed(const Mat6& J, double x) {
  double L[6][6];
#pragma GCC unroll 6
  for (int i = 0; i < 6; ++i) {
#pragma GCC unroll 6
    for (int j = 0; j <= i; ++j) L[i][j] = J.col(i).dot(J.col(j));
    L[i][i] -= x * x;
  }
#pragma GCC unroll 6
  for (int j = 0; j < 6; ++j) {
    double pivot = L[j][j];
#pragma GCC unroll 6
    for (int k = 0; k < j; ++k) pivot -= L[j][k] * L[j][k];
    if (!(pivot > 0)) return false;
    const double diagonal = std::sqrt(pivot);
#pragma GCC unroll 6
    for (int i = j + 1; i < 6; ++i) {
      double sum = L[i][j];
#pragma GCC unroll 6
      for (int k = 0; k < j; ++k) sum -= L[i][k] * L[j][k];
      L[i][j] = sum / diagonal;
    }
  }
  return true;
}

// Whether the configuration where `at` ended is singular by the options' threshold, and
// whether it is above the options' margin: one factorisation at the larger of the two
// decides both, and the exact smallest singular value is computed only for the
// configurations that fail it.
bool is_singular(const Problem& problem, const LocalResult& at, double* smallest, bool* above_margin) {
  const double threshold = problem.options().singular_threshold, margin = problem.options().margin;
  const Mat6 J = problem.scaled_tip_jacobian(at.error);
  if (singular_values_exceed(J, std::max(threshold, margin))) {
    *above_margin = margin > 0;
    return false;
  }
  *smallest = smallest_singular_value_of(J);
  *above_margin = margin > 0 && *smallest > margin;
  return *smallest < threshold;
}

IkResult result_from(const LocalResult& local, IkStatus status) {
  IkResult r;
  r.status = status;
  r.joints = local.q;
  r.iterations = local.iterations;
  r.position_error_mm = local.error.tip_position_mm;
  r.orientation_error_rad = local.error.orientation_rad;
  return r;
}

// One seed: the unconstrained path first (the branch the seed is on), then, if that lands
// beyond a limit, the same path kept inside the limits.
IkResult solve_from(const Problem& problem, const Frame& target, const Joints& seed) {
  const Kinematics& kinematics = problem.kinematics();
  const RobotModel& robot = kinematics.robot();
  const IkOptions& options = problem.options();
  int evaluations = 0;
  int iterations = 0;

  LocalResult free = local_solve(problem, seed, nullptr, &evaluations);
  iterations += free.iterations;
  IkResult r;
  if (problem.converged(free.error)) {
    free.q = nearest_equivalent(robot, free.q, seed);
    const auto [joint, excess] = worst_limit_violation(robot, free.q);
    LocalResult boxed;
    const LocalResult* answer = &free;
    if (joint < 0) {
      r = result_from(free, IkStatus::kConverged);
    } else {
      boxed = local_solve(problem, seed, &robot, &evaluations);
      iterations += boxed.iterations;
      if (problem.converged(boxed.error)) {
        boxed.q = nearest_equivalent(robot, boxed.q, seed);
        r = result_from(boxed, IkStatus::kConverged);
        answer = &boxed;
      } else {
        r = result_from(free, IkStatus::kJointLimit);
        r.joint = joint;
        r.limit_excess_rad = excess;
      }
    }
    if (r.status == IkStatus::kConverged &&
        is_singular(problem, *answer, &r.smallest_singular_value, &r.above_margin)) {
      r.status = IkStatus::kSingular;
    }
  } else {
    r = result_from(free, IkStatus::kNotConverged);
    r.reach_shortfall_mm = reach_shortfall(kinematics, target, free.q, options, &evaluations);
    double smallest = 0;
    bool above_margin = false;  // not an answer: not reported
    if (r.reach_shortfall_mm > options.position_tolerance_mm) {
      r.status = IkStatus::kUnreachable;
    } else if (is_singular(problem, free, &smallest, &above_margin)) {
      r.status = IkStatus::kSingularStop;
      r.smallest_singular_value = smallest;
    } else if (free.stalled) {
      // The position can be reached, but not with this orientation.
      r.status = IkStatus::kUnreachable;
    }
  }
  r.iterations = iterations;
  r.evaluations = evaluations;
  return r;
}

// The n-th point (from 1) of the six-dimensional Halton sequence, in [0, 1)^6: well
// spread, and the same on every run.
Joints halton_point(int n) {
  static constexpr int kBases[kAxes] = {2, 3, 5, 7, 11, 13};
  Joints u;
  for (int axis = 0; axis < kAxes; ++axis) u[axis] = radical_inverse(n, kBases[axis]);
  return u;
}

// Spread over the controller's ranges, then in the model's angles.
Joints restart_seed(const RobotModel& robot, int index) {
  const Joints u = index == 0 ? Joints::Constant(0.5) : halton_point(index);
  Joints c;
  for (int i = 0; i < kAxes; ++i) {
    const JointRange& range = robot.limits[i];
    // A joint that turns further than a full circle gains nothing from the extra range.
    const double span = std::min(range.max - range.min, 2 * kPi);
    const double mid = 0.5 * (range.min + range.max);
    c[i] = mid + (u[i] - 0.5) * span;
  }
  return robot.controller.to_model(c);
}

// The arm's other wrist configuration for the same hand pose: joint 4 half a turn on (toward
// the middle of its range), joint 5 mirrored, joint 6 half a turn on. Exact for a spherical
// wrist, and a start one or two Newton steps from the answer for a wrist with offsets.
Joints wrist_flipped(const RobotModel& robot, Joints q) {
  const Joints middle = middle_of_ranges(robot);
  for (int i : {3, 5}) q[i] += q[i] > middle[i] ? -kPi : kPi;
  q[4] = -q[4];
  return q;
}

// Near a singular surface the seed's own branch can fold away before it reaches the
// target, while the solution the user means lies just across the surface. Seeds spread
// around the given one find it; the answer closest to the seed wins.
IkResult solve_around_seed(const Problem& problem, const Frame& target, const Joints& seed) {
  constexpr int kSeeds = 16;
  constexpr double kSpread = 0.15;  // rad, each way
  IkResult best;
  double best_distance = INFINITY;
  int iterations = 0, evaluations = 0;
  for (int n = 1; n <= kSeeds; ++n) {
    const Joints nearby = seed + (2 * halton_point(n) - Joints::Ones()) * kSpread;
    const IkResult r = solve_from(problem, target, nearby);
    iterations += r.iterations;
    evaluations += r.evaluations;
    const double distance = (r.joints - seed).cwiseAbs().maxCoeff();
    if (r.ok() && distance < best_distance) {
      best = r;
      best_distance = distance;
    }
  }
  best.iterations = iterations;
  best.evaluations = evaluations;
  return best;
}

// A fallback that has not converged in this many iterations is on the wrong track.
constexpr int kFallbackIterations = 16;

// How far the ideal arm's tip may miss a target out of its reach for its configuration there
// to be a start. The calibrated and ideal arms of cart01 differ by up to 20 mm at the tip; of
// 0, 8, 20 and 50 mm, 8 kept the single shot's share (20 and 50 cost it 1.4 and 2.5 points)
// and found nearly as many seeds' own branches as the larger ones (docs/benchmarks.md).
constexpr double kIdealReachSlack_mm = 8;

// The ideal arm's solutions for the target (ideal_arm.h), each on its turns nearest the seed,
// those within limits first, then by their distance from the seed: where to start a solve
// whose branch is free. None for an arm outside the family.
std::vector<Joints> ideal_starts(const Kinematics& kinematics, const Frame& target,
                                 const Joints& seed) {
  const RobotModel& robot = kinematics.robot();
  const std::optional<IdealArm> arm = ideal_arm_of(robot);
  if (!arm) return {};
  std::vector<std::pair<double, Joints>> ranked;
  for (const Joints& q : ideal_solutions(*arm, target, kIdealReachSlack_mm)) {
    const Joints start = nearest_equivalent(robot, q, seed);
    const double outside = worst_limit_violation(robot, start).second;
    ranked.emplace_back((outside > 0 ? 1e6 : 0) + (start - seed).norm(), start);
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Joints> out;
  for (const auto& [rank, q] : ranked) out.push_back(q);
  return out;
}

// Of the walks from the seed and from each of the ideal arm's solutions, the answer within
// limits nearest the seed (on its turns nearest the seed), if any; every walk's iterations
// and evaluations counted into `iterations` and `evaluations`.
std::optional<IkResult> nearest_of_walks(const Problem& problem, const Frame& target, const Joints& seed,
                                         const std::vector<Joints>& ideal, int* iterations, int* evaluations) {
  const RobotModel& robot = problem.kinematics().robot();
  std::optional<IkResult> nearest;
  double nearest_distance = 0;
  const auto walk_from = [&](const Joints& start) {
    IkResult r = solve_from(problem, target, start);
    *iterations += r.iterations;
    *evaluations += r.evaluations;
    if (!r.ok()) return;
    r.joints = nearest_equivalent(robot, r.joints, seed);
    const double distance = (r.joints - seed).norm();
    if (!nearest || distance < nearest_distance) nearest = r, nearest_distance = distance;
  };
  walk_from(seed);
  for (const Joints& start : ideal) walk_from(start);
  return nearest;
}

// The seed first (or, with `ideal_first`, the ideal arm's solutions nearest it); then restart
// seeds from `first_restart` on, until one gives an answer.
IkResult solve_with_restarts(const Kinematics& kinematics, const Frame& target,
                             const Joints& seed, int first_restart, const IkOptions& options,
                             bool ideal_first = false) {
  if (!all_finite(target) || !all_finite(seed)) {
    IkResult r;
    r.status = IkStatus::kInvalidInput;
    return r;
  }
  const Problem problem(kinematics, target, options);
  // Starting points, each walked from in turn until one gives an answer: the ideal arm's
  // solutions, nearest the seed first, or else the seed and then the other wrist
  // configuration of where its walk led; after them the spread seeds. Without restarts only
  // the first is walked from.
  const std::vector<Joints> ideal =
      ideal_first ? ideal_starts(kinematics, target, seed) : std::vector<Joints>{};
  const bool from_ideal = !ideal.empty();
  int iterations = 0, evaluations = 0;
  if (from_ideal && options.keep_nearest) {
    if (std::optional<IkResult> nearest = nearest_of_walks(problem, target, seed, ideal, &iterations, &evaluations)) {
      nearest->iterations = iterations;
      nearest->evaluations = evaluations;
      return *nearest;
    }
  }
  IkResult best = solve_from(problem, target, from_ideal ? ideal[0] : seed);
  iterations += best.iterations;
  evaluations += best.evaluations;
  // A long step near a singularity can land on another branch: walk from the seed again
  // with shorter steps, then, if need be, from seeds around it.
  const bool keep_branch = options.restarts == 0 && !from_ideal;
  if (!best.ok() && best.status != IkStatus::kUnreachable && keep_branch) {
    IkOptions careful = options;
    careful.max_step_rad = options.max_step_rad / 4;
    careful.max_iterations = std::min(options.max_iterations, kFallbackIterations);
    const IkResult shorter = solve_from(Problem(kinematics, target, careful), target, seed);
    iterations += shorter.iterations;
    evaluations += shorter.evaluations;
    if (shorter.ok()) best = shorter;
  }
  if (!best.ok() && best.status != IkStatus::kUnreachable && keep_branch) {
    IkOptions brief = options;
    brief.max_iterations = std::min(options.max_iterations, kFallbackIterations);
    const IkResult around = solve_around_seed(Problem(kinematics, target, brief), target, seed);
    iterations += around.iterations;
    evaluations += around.evaluations;
    if (around.ok()) best = around;
  }
  // A seed whose branch ends beyond a limit or at the wrist singularity is most often met
  // within limits by the other wrist configuration: the first restart, before the spread ones
  // (the ideal arm's other solutions include it).
  const Joints flipped = wrist_flipped(kinematics.robot(), best.joints);
  const int before_spread = from_ideal ? static_cast<int>(ideal.size()) - 1 : 1;
  for (int i = 0; i < options.restarts && !best.ok(); ++i) {
    const Joints start = i >= before_spread ? restart_seed(kinematics.robot(), first_restart + i - before_spread)
                         : from_ideal       ? ideal[i + 1]
                                            : flipped;
    const IkResult again = solve_from(problem, target, start);
    iterations += again.iterations;
    evaluations += again.evaluations;
    if (again.ok()) best = again;
  }
  // Each walk keeps the turns nearest its own start: the answer, those nearest the seed.
  if (from_ideal && best.ok()) best.joints = nearest_equivalent(kinematics.robot(), best.joints, seed);
  best.iterations = iterations;
  best.evaluations = evaluations;
  return best;
}

}  // namespace

double smallest_singular_value(const Kinematics& kinematics, const Joints& q) {
  return smallest_singular_value_of(scaled_tip_jacobian(kinematics, q));
}

const char* to_string(IkStatus status) {
  switch (status) {
    case IkStatus::kConverged: return "converged";
    case IkStatus::kUnreachable: return "unreachable";
    case IkStatus::kJointLimit: return "joint limit";
    case IkStatus::kSingular: return "singular";
    case IkStatus::kSingularStop: return "stopped at a singularity";
    case IkStatus::kNotConverged: return "not converged";
    case IkStatus::kInvalidInput: return "invalid input";
  }
  return "?";
}

std::string IkResult::describe() const {
  switch (status) {
    case IkStatus::kConverged:
      return fmt::format("converged in {} iterations (position error {:.3g} mm, orientation "
                         "error {:.3g} rad)",
                         iterations, position_error_mm, orientation_error_rad);
    case IkStatus::kUnreachable:
      if (reach_shortfall_mm > 0 && position_error_mm > 0 &&
          reach_shortfall_mm >= 0.5 * position_error_mm) {
        return fmt::format("out of reach by {:.3f} mm", reach_shortfall_mm);
      }
      return fmt::format("the position is within reach but not with this orientation: the "
                         "closest pose found is {:.3f} mm and {:.3f} deg away",
                         position_error_mm, to_deg(orientation_error_rad));
    case IkStatus::kJointLimit:
      return fmt::format("the pose needs joint {} at {:.3f} deg, {:.3f} deg beyond its limit",
                         joint + 1, to_deg(joints[joint]), to_deg(limit_excess_rad));
    case IkStatus::kSingular:
      return fmt::format("the pose is met only at a singular configuration (smallest singular "
                         "value {:.3g})",
                         smallest_singular_value);
    case IkStatus::kSingularStop:
      return fmt::format("out of reach with this orientation: the closest configuration, {:.3f} mm and "
                         "{:.3f} deg away, is singular (smallest singular value {:.3g})",
                         position_error_mm, to_deg(orientation_error_rad), smallest_singular_value);
    case IkStatus::kInvalidInput:
      return "the target or the seed is not a finite number";
    case IkStatus::kNotConverged:
      return fmt::format("not converged after {} iterations (position error {:.3g} mm, "
                         "orientation error {:.3g} rad)",
                         iterations, position_error_mm, orientation_error_rad);
  }
  return "?";
}

IkResult solve_ik(const Kinematics& kinematics, const Frame& target, const Joints& seed,
                  const IkOptions& options) {
  return solve_with_restarts(kinematics, target, seed, 0, options);
}

IkResult solve_ik_nearest(const Kinematics& kinematics, const Frame& target, const Joints& seed,
                          const IkOptions& options) {
  return solve_with_restarts(kinematics, target, seed, 1, options, /*ideal_first=*/true);
}

IkResult solve_ik_seedless(const Kinematics& kinematics, const Frame& target,
                           const IkOptions& options) {
  IkOptions with_restarts = options;
  with_restarts.restarts = std::max(options.restarts, 64);
  return solve_with_restarts(kinematics, target, restart_seed(kinematics.robot(), 0), 1,
                             with_restarts);
}

}  // namespace weldc
