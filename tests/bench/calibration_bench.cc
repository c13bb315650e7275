// Calibration: weldc's identification (runtime/calibration.h) against Ceres' Levenberg-
// Marquardt solving the same problem: the same simulated touches of cart01 (reference jig,
// 0.05 mm noise), the same parameters estimated (those weldc's identifiability analysis
// keeps), the same analytic identification Jacobian, from mini6's nominal values. Reports the
// time per calibration and, as counters, both results' tip error against cart01 over the
// same validation poses.
#include <map>

#include <benchmark/benchmark.h>
#include <ceres/ceres.h>

#include "weldc/runtime/calibration.h"
#include "runtime/testdata/paper_robots.h"

namespace {

using namespace weldc;

struct Problem {
  std::vector<PlaneTouch> touches;
  std::vector<int> estimated;  // indices of the parameters weldc estimates
};

const Problem& problem(int touches) {
  static std::map<int, Problem> cache;
  auto [it, inserted] = cache.try_emplace(touches);
  if (inserted) {
    it->second.touches = simulate_touches(Kinematics(paper_cart01()), reference_jig(), touches, 0.05, 1);
    const CalibrationResult r = calibrate(paper_mini6(), it->second.touches);
    for (int j = 0; j < kCalibrationParameters; ++j) {
      if (r.parameters[j].status == ParameterStatus::kEstimated) it->second.estimated.push_back(j);
    }
  }
  return it->second;
}

double validation_rms(const RobotModel& model) {
  return tip_error(Kinematics(paper_cart01()), Kinematics(model), 300, 99).rms_mm;
}

// All the touches' residuals as one block, as weldc evaluates them: one model per evaluation,
// the tip and the Jacobian from one pass, the joints' sines and cosines computed once.
class TouchResiduals : public ceres::CostFunction {
 public:
  TouchResiduals(const Problem& p, const ParameterVector& start) : p_(p), start_(start) {
    for (const PlaneTouch& t : p.touches) sines_.push_back(joint_sines(t.joints));
    set_num_residuals(static_cast<int>(p.touches.size()));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(p.estimated.size()));
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const Kinematics robot(with_parameters(paper_mini6(), full(parameters[0])));
    const int n = static_cast<int>(p_.estimated.size());
    for (size_t k = 0; k < p_.touches.size(); ++k) {
      const PlaneTouch& t = p_.touches[k];
      Eigen::Vector3d tip;
      if (jacobians && jacobians[0]) {
        const auto J = identification_row(robot, sines_[k], t.axis, &tip);
        for (int c = 0; c < n; ++c) jacobians[0][k * n + c] = J[p_.estimated[c]];
      } else {
        tip = robot.frames(robot.link_angles(sines_[k]))[kAxes + 1].p;
      }
      residuals[k] = tip[t.axis] - t.value_mm;
    }
    return true;
  }
  ParameterVector full(const double* x) const {
    ParameterVector v = start_;
    for (size_t c = 0; c < p_.estimated.size(); ++c) v[p_.estimated[c]] = x[c];
    return v;
  }

 private:
  const Problem& p_;
  ParameterVector start_;
  std::vector<JointSines> sines_;  // of each touch's joints, as weldc's calibrate keeps them
};

void BM_WeldcCalibrate(benchmark::State& state) {
  const Problem& p = problem(static_cast<int>(state.range(0)));
  CalibrationResult r;
  for (auto _ : state) {
    r = calibrate(paper_mini6(), p.touches);
    benchmark::DoNotOptimize(r.rms_after_mm);
  }
  state.counters["tip_rms_mm"] = validation_rms(r.model);
  state.counters["iterations"] = r.iterations;
}
BENCHMARK(BM_WeldcCalibrate)->Arg(90)->Arg(300)->Unit(benchmark::kMillisecond);

void BM_CeresLevenbergMarquardt(benchmark::State& state) {
  const Problem& p = problem(static_cast<int>(state.range(0)));
  const ParameterVector start = parameters_of(paper_mini6());
  std::vector<double> x;
  int iterations = 0;
  for (auto _ : state) {
    x.clear();
    for (int j : p.estimated) x.push_back(start[j]);
    ceres::Problem problem;
    auto* cost = new TouchResiduals(p, start);
    problem.AddResidualBlock(cost, nullptr, x.data());
    ceres::Solver::Options options;
    options.linear_solver_type = ceres::DENSE_QR;
    options.max_num_iterations = 100;
    options.function_tolerance = 1e-12;
    options.parameter_tolerance = 1e-12;
    options.gradient_tolerance = 1e-14;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    iterations = static_cast<int>(summary.iterations.size());
    benchmark::DoNotOptimize(summary.final_cost);
  }
  const TouchResiduals cost(p, start);
  state.counters["tip_rms_mm"] = validation_rms(with_parameters(paper_mini6(), cost.full(x.data())));
  state.counters["iterations"] = iterations;
}
BENCHMARK(BM_CeresLevenbergMarquardt)->Arg(90)->Arg(300)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
