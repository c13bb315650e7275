#include "weldc/runtime/kinematics.h"

#include <random>

#include <gtest/gtest.h>

#include "runtime/testdata/paper_robots.h"

namespace weldc {
namespace {

void expect_position(const Frame& f, double x, double y, double z) {
  EXPECT_NEAR(f.p.x(), x, 1e-9);
  EXPECT_NEAR(f.p.y(), y, 1e-9);
  EXPECT_NEAR(f.p.z(), z, 1e-9);
}

// mini6 at zero: the upper arm along the base's x, the forearm straight down, the torch
// down below the flange. In [R] the tip is at (350, 0, -760); the base turns that by -90
// about z and sets it at (430, 810, 340) in [W].
TEST(Kinematics, Mini6AtZeroByHand) {
  const Kinematics mini6(paper_mini6());
  expect_position(mini6.tip(Joints::Zero()), 430, 460, -420);
  expect_position(mini6.flange(Joints::Zero()), 430, 460, -10);
  // The flange looks straight down [W]'s -z; the torch leans 18 deg about the flange's y.
  const Frame tip = mini6.tip(Joints::Zero());
  EXPECT_TRUE((tip.R * Vec3::UnitZ())
                  .isApprox(mini6.flange(Joints::Zero()).R * rot_y(deg(-18)) * Vec3::UnitZ(),
                            1e-15));
  EXPECT_NEAR((tip.R * Vec3::UnitZ()).z(), -std::cos(deg(18)), 1e-15);
}

TEST(Kinematics, Mini6FirstJointTurnsTheWholeArm) {
  const Kinematics mini6(paper_mini6());
  // In [R] the tip goes to (0, 350, -760).
  expect_position(mini6.tip(joints_deg(90, 0, 0, 0, 0, 0)), 780, 810, -420);
}

TEST(Kinematics, Mini6SecondJointLiftsTheArm) {
  const Kinematics mini6(paper_mini6());
  // A quarter turn about [R]'s y: (350, 0, -760) goes to (-760, 0, -350).
  expect_position(mini6.tip(joints_deg(0, 90, 0, 0, 0, 0)), 430, 1570, -10);
}

// A cart set elsewhere: the same arm with its base moved is the arm of a model given that base.
TEST(Kinematics, ABaseSetElsewhereIsTheModelWithThatBase) {
  RobotModel model = paper_cart01();
  Kinematics moved(model);
  model.base.x += 8;
  model.base.z -= 3;
  model.base.rz += deg(1);
  moved.set_base(model.base);
  const Kinematics fresh(model);
  const Joints q = joints_deg(10, -20, 30, -40, 50, -60);
  EXPECT_TRUE(moved.base().p.isApprox(fresh.base().p, 1e-15));
  EXPECT_TRUE(moved.base().R.isApprox(fresh.base().R, 1e-15));
  EXPECT_TRUE(moved.tip(q).p.isApprox(fresh.tip(q).p, 1e-15));
  EXPECT_TRUE(moved.tip(q).R.isApprox(fresh.tip(q).R, 1e-15));
  EXPECT_GT((moved.tip(q).p - Kinematics(paper_cart01()).tip(q).p).norm(), 8) << "and not where it was";
}

TEST(Kinematics, Cart01Example1AsSpecified) {
  // The paper's robot: FK of Table 2's example 1 on cart01.
  const Kinematics cart01(paper_cart01());
  const Frame tip = cart01.tip(joints_deg(10, -20, 30, -40, 50, -60));
  EXPECT_NEAR(tip.p.x(), 262.23, 0.005);
  EXPECT_NEAR(tip.p.y(), 750.87, 0.005);
  EXPECT_NEAR(tip.p.z(), -128.89, 0.005);
}

TEST(Kinematics, FramesEndAtTheTip) {
  const Kinematics cart01(paper_cart01());
  const Joints q = joints_deg(5, -30, 60, 20, -40, 90);
  const auto frames = cart01.frames(q);
  EXPECT_TRUE(frames[0].p.isApprox(frame_from(cart01.robot().base).p));
  EXPECT_TRUE(frames[6].p.isApprox(cart01.flange(q).p, 1e-12));
  EXPECT_TRUE(frames[7].p.isApprox(cart01.tip(q).p, 1e-12));
  EXPECT_TRUE(frames[7].R.isApprox(cart01.tip(q).R, 1e-12));
}

// Central differences of the tip's position and orientation against the analytic Jacobian.
TEST(Kinematics, JacobianMatchesFiniteDifferences) {
  const Kinematics cart01(paper_cart01());
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> angle(-2.5, 2.5);
  const double h = 1e-6;
  for (int trial = 0; trial < 200; ++trial) {
    Joints q;
    for (int i = 0; i < kAxes; ++i) q[i] = angle(random);
    const Jacobian J = cart01.jacobian(q);
    for (int i = 0; i < kAxes; ++i) {
      Joints plus = q, minus = q;
      plus[i] += h;
      minus[i] -= h;
      const Frame a = cart01.tip(plus), b = cart01.tip(minus);
      const Vec3 linear = (a.p - b.p) / (2 * h);
      const Vec3 angular = rotation_vector(a.R * b.R.transpose()) / (2 * h);
      EXPECT_LT((J.col(i).head<3>() - linear).norm(), 1e-5) << "trial " << trial << " joint " << i;
      EXPECT_LT((J.col(i).tail<3>() - angular).norm(), 1e-8) << "trial " << trial << " joint " << i;
    }
  }
}

TEST(Kinematics, FlangeJacobianIsTheTipJacobianMovedToTheFlange) {
  const Kinematics cart01(paper_cart01());
  const Joints q = joints_deg(10, -20, 30, -40, 50, -60);
  Frame tip, flange;
  Jacobian Jt, Jf;
  cart01.tip_and_jacobian(q, &tip, &Jt);
  cart01.flange_and_jacobian(q, &flange, &Jf);
  for (int i = 0; i < kAxes; ++i) {
    const Vec3 w = Jt.col(i).tail<3>();
    const Vec3 moved = Jt.col(i).head<3>() + w.cross(flange.p - tip.p);
    EXPECT_LT((Jf.col(i).head<3>() - moved).norm(), 1e-10) << "joint " << i;
  }
}

// Advancing a configuration's sines and cosines by a step, with as many terms of the step's
// series as its largest joint step needs, meets the fresh sines and cosines to rounding: at
// both sides of each bound where fewer terms are taken, and for random steps of every size.
TEST(Kinematics, LinkAnglesAdvancedByASeriesMeetTheFreshOnes) {
  const Kinematics cart01(paper_cart01());
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> angle(-3, 3), unit(-1, 1);
  std::vector<double> largest = {0x1p-12, 0x1p-6, Kinematics::kAdvanceLimit_rad};
  for (double bound : std::vector<double>(largest)) largest.push_back(std::nextafter(bound, 1.0));
  for (double exponent = -20; exponent <= -1; exponent += 0.25) largest.push_back(std::exp2(exponent));
  for (const double step : largest) {
    for (int trial = 0; trial < 200; ++trial) {
      Joints from, q;
      for (int i = 0; i < kAxes; ++i) from[i] = angle(random);
      for (int i = 0; i < kAxes; ++i) q[i] = from[i] + step * unit(random);
      q[trial % kAxes] = from[trial % kAxes] + step;  // the largest step is `step`
      const LinkAngles advanced = cart01.link_angles(q, cart01.link_angles(from));
      const LinkAngles fresh = cart01.link_angles(q);
      for (int i = 0; i < kAxes; ++i) {
        ASSERT_NEAR(advanced.cos[i], fresh.cos[i], 1e-15) << "step " << step << ", joint " << i;
        ASSERT_NEAR(advanced.sin[i], fresh.sin[i], 1e-15) << "step " << step << ", joint " << i;
      }
    }
  }
}

// The seed's angles from the table of multiples of pi / 128 meet the library's within a unit
// in the last place of 1 (2.2e-16), at the grid's points, half-way between them and anywhere
// within a few turns; beyond a thousand turns, or not a number, they are the library's.
TEST(Kinematics, LinkAnglesFromTheGridMeetTheFreshOnes) {
  const Kinematics cart01(paper_cart01());
  std::vector<double> angles;
  for (int k = -1100; k <= 1100; ++k) {
    angles.push_back(k * kPi / 128);
    angles.push_back((k + 0.5) * kPi / 128);
  }
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> anywhere(-30, 30);
  for (int n = 0; n < 60000; ++n) angles.push_back(anywhere(random));
  angles.push_back(1999 * kPi);
  while (angles.size() % kAxes != 0) angles.push_back(anywhere(random));
  double worst = 0;
  for (size_t n = 0; n + kAxes <= angles.size(); n += kAxes) {
    Joints q;
    for (int i = 0; i < kAxes; ++i) q[i] = angles[n + i] - cart01.robot().links[i].dtheta;
    const LinkAngles grid = cart01.link_angles_from_grid(q);
    const LinkAngles fresh = cart01.link_angles(q);
    ASSERT_EQ(grid.q, q);
    for (int i = 0; i < kAxes; ++i) {
      worst = std::max({worst, std::abs(grid.cos[i] - fresh.cos[i]),
                        std::abs(grid.sin[i] - fresh.sin[i])});
    }
  }
  EXPECT_LE(worst, 0x1p-52);
  for (const double beyond : {2000 * kPi + 1, -2000 * kPi - 1, 1e9, double(NAN)}) {
    Joints q = Joints::Constant(0.25);
    q[2] = beyond;
    const LinkAngles grid = cart01.link_angles_from_grid(q);
    const LinkAngles fresh = cart01.link_angles(q);
    for (int i = 0; i < kAxes; ++i) {
      if (std::isnan(beyond) && i == 2) {
        EXPECT_TRUE(std::isnan(grid.cos[i]) && std::isnan(grid.sin[i]));
      } else {
        EXPECT_EQ(grid.cos[i], fresh.cos[i]) << beyond << ", joint " << i;
        EXPECT_EQ(grid.sin[i], fresh.sin[i]) << beyond << ", joint " << i;
      }
    }
  }
}

// A step beyond what the series is made for takes fresh sines and cosines for every joint.
TEST(Kinematics, LinkAnglesBeyondTheAdvanceLimitAreFresh) {
  const Kinematics cart01(paper_cart01());
  const Joints from = joints_deg(10, -20, 30, -40, 50, -60);
  Joints q = from;
  q[0] += std::nextafter(Kinematics::kAdvanceLimit_rad, 1.0);
  q[3] += 1e-3;
  const LinkAngles advanced = cart01.link_angles(q, cart01.link_angles(from));
  const LinkAngles fresh = cart01.link_angles(q);
  EXPECT_EQ(advanced.cos, fresh.cos);
  EXPECT_EQ(advanced.sin, fresh.sin);
}

}  // namespace
}  // namespace weldc
