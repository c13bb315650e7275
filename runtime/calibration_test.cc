#include "runtime/calibration.h"

#include <map>

#include <gtest/gtest.h>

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

TEST(Calibration, TooFewTouchesKeepTheNominalModel) {
  const Kinematics truth(paper_cart01());
  const CalibrationResult r = calibrate(paper_mini6(), simulate_touches(truth, reference_jig(), 12, 0.05, 7));
  EXPECT_EQ(r.estimated, 0);
  EXPECT_EQ(r.identifiable, 27);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0], "12 touches cannot determine the model's 27 identifiable parameters: the nominal values are kept");
  EXPECT_EQ(parameters_of(r.model), parameters_of(paper_mini6()));
}

}  // namespace
}  // namespace weldc
