#include "weldc/runtime/calibration.h"

#include <map>
#include <random>

#include <gtest/gtest.h>

#include "weldc/runtime/ik.h"

#include "runtime/testdata/paper_robots.h"

namespace weldc {
namespace {

// The identification Jacobian against central differences of the tip, every column.
TEST(IdentificationJacobian, MatchesFiniteDifferences) {
  const RobotModel robot = paper_cart01();
  const Joints q = joints_deg(10, -20, 30, -40, 50, -60);
  const auto J = identification_jacobian(Kinematics(robot), q);
  const ParameterVector p = parameters_of(robot);
  for (int j = 0; j < kCalibrationParameters; ++j) {
    const double h = parameter_is_angle(j) ? 1e-7 : 1e-5;
    ParameterVector plus = p, minus = p;
    plus[j] += h;
    minus[j] -= h;
    const Vec3 d = (Kinematics(with_parameters(robot, plus)).tip(q).p - Kinematics(with_parameters(robot, minus)).tip(q).p) / (2 * h);
    EXPECT_LT((d - J.col(j)).norm(), 1e-5 * std::max(1.0, d.norm())) << parameter_name(j);
  }
}

// A touch's row, computed alone, is the full Jacobian's row of its axis, and so is its tip.
TEST(IdentificationJacobian, OneRowIsTheFullJacobiansRow) {
  const Kinematics robot(paper_cart01());
  const JointSines q = joint_sines(joints_deg(10, -20, 30, -40, 50, -60));
  Vec3 tip, row_tip;
  const auto J = identification_jacobian(robot, q, &tip);
  for (int axis = 0; axis < 3; ++axis) {
    const auto row = identification_row(robot, q, axis, &row_tip);
    EXPECT_EQ(row_tip, tip);
    for (int j = 0; j < kCalibrationParameters; ++j) {
      EXPECT_NEAR(row[j], J(axis, j), 1e-12 * std::max(1.0, std::abs(J(axis, j)))) << "xyz"[axis] << " " << parameter_name(j);
    }
  }
}

TEST(Calibration, RecoversCart01FromSimulatedTouches) {
  const Kinematics truth(paper_cart01());
  const std::vector<PlaneTouch> touches = simulate_touches(truth, reference_jig(), 90, 0.05, 7);
  ASSERT_EQ(touches.size(), 90u);
  const CalibrationResult r = calibrate(paper_mini6(), touches);
  EXPECT_TRUE(r.converged);
  EXPECT_TRUE(r.outliers.empty());
  const TipError before = tip_error(truth, Kinematics(paper_mini6()), 200, 11);
  const TipError after = tip_error(truth, Kinematics(r.model), 200, 11);
  std::cout << "before " << before.rms_mm << " mm rms; after " << after.rms_mm << " rms, " << after.max_mm
            << " max; residual rms " << r.rms_after_mm << "; condition " << r.condition_number << "; estimated "
            << r.estimated << "\n";
  for (const auto& p : r.parameters) {
    if (p.status != ParameterStatus::kEstimated) std::cout << "  fixed " << p.name << ": " << p.reason << "\n";
  }
  EXPECT_LT(after.rms_mm, 0.1);
  EXPECT_LT(r.condition_number, 100);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
}

// The parameters that tip-position data cannot separate are reported fixed, with why.
TEST(Calibration, ReportsTheKnownUnidentifiableParameters) {
  const Kinematics truth(paper_cart01());
  const CalibrationResult r = calibrate(paper_mini6(), simulate_touches(truth, reference_jig(), 90, 0.05, 7));
  std::map<std::string, const ParameterEstimate*> by_name;
  for (const ParameterEstimate& p : r.parameters) by_name[p.name] = &p;
  for (const char* name : {"link 1 dtheta", "link 1 d", "link 2 d", "link 1 beta", "link 3 beta", "link 6 dtheta",
                           "link 6 a", "link 6 d", "link 6 alpha", "link 6 beta"}) {
    EXPECT_EQ(by_name.at(name)->status, ParameterStatus::kFixedByModel) << name;
    EXPECT_FALSE(by_name.at(name)->reason.empty()) << name;
  }
  EXPECT_EQ(by_name.at("link 2 d")->reason,
            "axes 2 and 3 are parallel: d is not separable from link 3's d (beta takes their misalignment)");
  EXPECT_EQ(by_name.at("link 6 d")->reason, "the tool's position takes the last link's offsets");
  for (const char* name : {"link 2 beta", "link 2 a", "link 4 d", "base x", "base rz", "tool x", "tool z"}) {
    EXPECT_EQ(by_name.at(name)->status, ParameterStatus::kEstimated) << name;
    EXPECT_GT(by_name.at(name)->standard_error, 0) << name;
  }
  // Estimates within a few standard errors of the truth.
  const ParameterVector true_values = parameters_of(paper_cart01());
  for (int j = 0; j < kCalibrationParameters; ++j) {
    const ParameterEstimate& p = r.parameters[j];
    if (p.status != ParameterStatus::kEstimated || j >= kCalibrationParameters - 3) continue;  // tool: absorbs link 6
    if (p.name.starts_with("link 5") || p.name == "link 4 dtheta") continue;
    EXPECT_LT(std::abs(p.estimate - true_values[j]), 6 * p.standard_error + 1e-9) << p.name;
  }
}

TEST(Calibration, SetsAsideTwoMissedTouches) {
  const Kinematics truth(paper_cart01());
  std::vector<PlaneTouch> touches = simulate_touches(truth, reference_jig(), 90, 0.05, 7);
  touches[17].value_mm += 4.0;   // the sensor fired on spatter
  touches[63].value_mm -= 2.5;   // a touch on the wrong face
  const CalibrationResult r = calibrate(paper_mini6(), touches);
  EXPECT_EQ(r.outliers, (std::vector<int>{17, 63}));
  EXPECT_LT(tip_error(truth, Kinematics(r.model), 200, 11).rms_mm, 0.1);
  EXPECT_LT(r.rms_after_mm, 0.1);
}

// A value no sensor gives (a typing error in a table) is set aside like any outlier, and
// the fit is what the other touches make it: nothing non-finite reaches the model.
TEST(Calibration, SetsAsideAnAbsurdValue) {
  const Kinematics truth(paper_cart01());
  std::vector<PlaneTouch> touches = simulate_touches(truth, reference_jig(), 90, 0.05, 7);
  touches[5].value_mm = 1e308;
  const CalibrationResult r = calibrate(paper_mini6(), touches);
  EXPECT_EQ(r.outliers, (std::vector<int>{5}));
  EXPECT_TRUE(r.converged);
  EXPECT_TRUE(parameters_of(r.model).allFinite());
  EXPECT_LT(tip_error(truth, Kinematics(r.model), 200, 11).rms_mm, 0.1);
  EXPECT_LT(r.rms_after_mm, 0.1);
}

TEST(Calibration, TooFewTouchesKeepTheNominalModel) {
  const Kinematics truth(paper_cart01());
  const CalibrationResult r = calibrate(paper_mini6(), simulate_touches(truth, reference_jig(), 12, 0.05, 7));
  EXPECT_EQ(r.estimated, 0);
  EXPECT_EQ(r.identifiable, 27);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0], "12 touches cannot determine the model's 27 identifiable parameters: the nominal values are kept");
  EXPECT_EQ(parameters_of(r.model), parameters_of(paper_mini6()));
}

// Welding postures of cart01 in the working region, the torch down and the wrist below
// (joint 5 negative, as the stdlib's programs weld): what a block's jobs look like.
std::vector<Joints> welding_postures(const Kinematics& robot, int count) {
  std::vector<Joints> out;
  const Joints seed = joints_deg(60, -20, 40, 0, -70, 0);
  for (int k = 0; static_cast<int>(out.size()) < count && k < 20 * count; ++k) {
    const double x = 200 + 550 * ((k * 37) % 101) / 100.0, y = 300 + 800 * ((k * 53) % 97) / 96.0;
    const double z = -350 + 250 * ((k * 71) % 89) / 88.0;
    const Frame target{rot_x(deg(180)) * rot_y(deg(20 * std::sin(k))), Vec3(x, y, z)};
    const IkResult r = solve_ik(robot, target, seed);
    if (r.ok() && r.joints[4] < 0) out.push_back(r.joints);
  }
  return out;
}

// Root mean square of |truth - model| tip positions over the postures.
double true_tip_error(const Kinematics& truth, const Kinematics& model, const std::vector<Joints>& postures) {
  double sum = 0;
  for (const Joints& q : postures) sum += (truth.tip(q).p - model.tip(q).p).squaredNorm();
  return std::sqrt(sum / static_cast<double>(postures.size()));
}

// Touches on the reference jig with the wrist on one side, joint 5 below zero (as the
// welding postures) or above: `count` of a pool of candidates, drawn by `seed` from each face
// in turn, made by the true robot with 0.05 mm noise.
std::vector<PlaneTouch> touches_with_wrist(const Kinematics& truth, const std::vector<PlaneTouch>& pool, bool below,
                                           int count, uint64_t seed) {
  std::map<std::pair<int, double>, std::vector<PlaneTouch>> by_face;
  for (const PlaneTouch& t : pool) {
    if ((t.joints[4] < 0) == below) by_face[{t.axis, t.value_mm}].push_back(t);
  }
  std::mt19937_64 random(seed);
  std::vector<PlaneTouch> planned;
  while (static_cast<int>(planned.size()) < count) {
    for (const auto& [face, touches] : by_face) {
      if (static_cast<int>(planned.size()) < count) planned.push_back(touches[random() % touches.size()]);
    }
  }
  return touch_as_planned(truth, planned, 0.05, seed);
}

// The covariance a calibration reports against the spread of its estimates over many sets of
// touches at the same postures with fresh noise. The robot is the same in every set, so what
// the noise does is compared: the covariance without the priors of the parameters held at
// their nominal values.
TEST(Uncertainty, CovarianceMatchesMonteCarlo) {
  const Kinematics truth(paper_cart01());
  const std::vector<PlaneTouch> plan = candidate_touches(truth, reference_jig(), {}, 60, 3);
  const std::vector<Joints> postures = welding_postures(truth, 40);
  CalibrationOptions noise_only;
  noise_only.prior_link_mm = noise_only.prior_link_rad = noise_only.prior_placement_mm = noise_only.prior_placement_rad = 0;
  const int trials = 400;
  // Which of two parameters that trade almost exactly (link 5's dtheta and a) is fixed can
  // differ between two sets of touches, and the estimates of the others with it: the spread
  // is taken over the calibrations that estimated the same parameters as most did.
  std::map<std::vector<int>, std::vector<CalibrationResult>> by_estimated;
  double tip_square = 0, predicted_square = 0;
  for (int trial = 0; trial < trials; ++trial) {
    CalibrationResult r = calibrate(paper_mini6(), touch_as_planned(truth, plan, 0.05, 100 + trial), noise_only);
    const Kinematics model(r.model);
    tip_square += std::pow(true_tip_error(truth, model, postures), 2) / trials;
    predicted_square += std::pow(predicted_tip_error(model, r.uncertainty, postures), 2) / trials;
    std::vector<int> estimated;
    for (int j = 0; j < kCalibrationParameters; ++j) {
      if (r.parameters[j].status == ParameterStatus::kEstimated) estimated.push_back(j);
    }
    by_estimated[estimated].push_back(std::move(r));
  }
  const auto most = std::max_element(by_estimated.begin(), by_estimated.end(),
                                     [](const auto& a, const auto& b) { return a.second.size() < b.second.size(); });
  const std::vector<CalibrationResult>& alike = most->second;
  ASSERT_GE(alike.size(), 100u);
  for (const int j : most->first) {
    double mean = 0, spread = 0, reported = 0;
    const double count = static_cast<double>(alike.size());
    for (const CalibrationResult& r : alike) mean += r.parameters[j].estimate / count;
    for (const CalibrationResult& r : alike) {
      spread += std::pow(r.parameters[j].estimate - mean, 2) / (count - 1);
      reported += std::pow(r.parameters[j].standard_error, 2) / count;
    }
    // 100 samples or more: a sample variance has a standard error of 14 % or less; 25 of them
    // are compared, so within three and more of it.
    EXPECT_NEAR(spread / reported, 1, 0.45) << parameter_name(j) << ", over " << alike.size() << " calibrations";
  }
  const double predicted = std::sqrt(predicted_square), simulated = std::sqrt(tip_square);
  std::cout << "tip error at the welding postures: predicted " << predicted << " mm, Monte Carlo " << simulated << " mm\n";
  EXPECT_NEAR(predicted / simulated, 1, 0.1);
}

// The predicted RMS tip error at welding postures against what the true robot shows there, over
// 20 calibrations each from touches near the postures (the wrist below, as it welds) and far
// from them (the wrist above).
TEST(Uncertainty, PredictionAgreesWithTheTrueRobot) {
  const Kinematics truth(paper_cart01());
  const std::vector<Joints> postures = welding_postures(truth, 60);
  const std::vector<PlaneTouch> pool = candidate_touches(truth, reference_jig(), {}, 600, 1);
  double pooled[2] = {0, 0};
  for (const bool near : {true, false}) {
    double true_square = 0, predicted_square = 0;
    for (int seed = 1; seed <= 20; ++seed) {
      const CalibrationResult r = calibrate(paper_mini6(), touches_with_wrist(truth, pool, near, 90, seed));
      const Kinematics model(r.model);
      const double t = true_tip_error(truth, model, postures), p = predicted_tip_error(model, r.uncertainty, postures);
      true_square += t * t;
      predicted_square += p * p;
    }
    // One calibration's error is one draw of its parameters' errors, mostly along a few
    // directions: it scatters by a factor of 2 or more about the prediction, the mean of 20 much
    // less.
    const double t = std::sqrt(true_square / 20), p = std::sqrt(predicted_square / 20);
    std::cout << (near ? "near" : "far") << ": true " << t << " mm RMS, predicted " << p << " mm\n";
    EXPECT_LT(std::max(t / p, p / t), 1.5) << (near ? "near" : "far") << ": true " << t << ", predicted " << p;
    pooled[near] = p;
  }
  EXPECT_GT(pooled[false], 2 * pooled[true]) << "touches far from the welding postures predict a worse model there";
}

}  // namespace
}  // namespace weldc
