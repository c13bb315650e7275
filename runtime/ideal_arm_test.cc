#include "weldc/runtime/ideal_arm.h"

#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "weldc/runtime/ik.h"
#include "weldc/runtime/kinematics.h"
#include "runtime/testdata/paper_robots.h"
#include "runtime/testdata/random_joints.h"

namespace weldc {
namespace {

// Configurations anywhere within the limits, away from singularities (where the wrist's
// two solutions meet and either may stand for both).
std::vector<Joints> configurations(const Kinematics& k, int count) {
  std::mt19937_64 random(14);
  std::vector<Joints> out;
  while (static_cast<int>(out.size()) < count) {
    const Joints q = random_joints(k.robot(), random);
    if (smallest_singular_value(k, q) >= 1e-2) out.push_back(q);
  }
  return out;
}

// The largest joint difference, each joint's turns aside.
double distance(const Joints& a, const Joints& b) {
  double most = 0;
  for (int i = 0; i < kAxes; ++i) most = std::max(most, std::abs(std::remainder(a[i] - b[i], 2 * kPi)));
  return most;
}

double nearest(const std::vector<Joints>& solutions, const Joints& q) {
  double best = INFINITY;
  for (const Joints& s : solutions) best = std::min(best, distance(s, q));
  return best;
}

TEST(IdealArm, OfTheNominalRobotIsTheRobot) {
  const Kinematics mini6(paper_mini6());
  const std::optional<IdealArm> arm = ideal_arm_of(mini6.robot());
  ASSERT_TRUE(arm);
  for (const Joints& q : configurations(mini6, 50)) {
    const Frame a = arm->kinematics.tip(q), b = mini6.tip(q);
    EXPECT_LT((a.p - b.p).norm(), 1e-9);
    EXPECT_LT(rotation_vector(a.R * b.R.transpose()).norm(), 1e-12);
  }
}

// Every solution meets the pose, and the configuration the pose came from is among them.
TEST(IdealArm, FindsTheConfigurationAPoseCameFrom) {
  const Kinematics mini6(paper_mini6());
  const IdealArm arm = *ideal_arm_of(mini6.robot());
  int most = 0;
  for (const Joints& q : configurations(mini6, 2000)) {
    const Frame target = mini6.tip(q);
    const std::vector<Joints> solutions = ideal_solutions(arm, target);
    ASSERT_LT(nearest(solutions, q), 1e-7) << q.transpose();
    for (const Joints& s : solutions) {
      const Frame tip = mini6.tip(s);
      EXPECT_LT((tip.p - target.p).norm(), 1e-6);
      EXPECT_LT(rotation_vector(tip.R * target.R.transpose()).norm(), 1e-9);
    }
    most = std::max(most, static_cast<int>(solutions.size()));
  }
  EXPECT_LE(most, 16);
  EXPECT_GE(most, 4);
}

// For the calibrated robot the ideal arm's solution on the same branch is a few degrees
// away at most poses (ik_test.cc: close enough for the calibrated IK to finish from); at the
// edge of reach the ideal arm, its axes straightened, may reach no solution at all.
TEST(IdealArm, OfTheCalibratedRobotIsAFewDegreesFromIt) {
  const Kinematics cart01(paper_cart01());
  const IdealArm arm = *ideal_arm_of(cart01.robot());
  const std::vector<Joints> poses = configurations(cart01, 2000);
  std::vector<double> distances;
  for (const Joints& q : poses) distances.push_back(nearest(ideal_solutions(arm, cart01.tip(q)), q));
  std::sort(distances.begin(), distances.end());
  EXPECT_GT(distances[poses.size() / 2], deg(0.1));  // the calibration's errors: not the same arm
  EXPECT_LT(distances[poses.size() / 2], deg(2));
  EXPECT_LT(distances[poses.size() * 9 / 10], deg(10));
  EXPECT_LT(distances[poses.size() * 99 / 100], INFINITY);  // a solution for all but 1 %
}

TEST(IdealArm, OtherDesignsAreNotOfTheFamily) {
  RobotModel robot = paper_mini6();
  robot.links[1].alpha = deg(30);  // joints 2 and 3 not parallel
  EXPECT_FALSE(ideal_arm_of(robot));
  robot = paper_mini6();
  robot.links[3].a = 40;  // joint 4's axis does not meet joint 5's
  EXPECT_FALSE(ideal_arm_of(robot));
  robot = paper_mini6();
  robot.links[0].alpha = deg(45);
  EXPECT_FALSE(ideal_arm_of(robot));
}

}  // namespace
}  // namespace weldc
