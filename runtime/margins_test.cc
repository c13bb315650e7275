#include "weldc/runtime/margins.h"

#include <cmath>

#include <gtest/gtest.h>

#include "runtime/testdata/paper_robots.h"

namespace weldc {
namespace {

// The reach margin by brute force: joint 3 swept through its range in small steps.
double swept_reach_margin(const Kinematics& k, const Joints& q) {
  auto distance = [&](double q3) {
    Joints at = q;
    at[2] = q3;
    const auto frames = k.frames(at);
    const Vec3 axis = frames[1].R.col(2), d = frames[4].p - frames[1].p;
    return std::sqrt(d.squaredNorm() - std::pow(d.dot(axis), 2));
  };
  const JointRange& range = k.robot().limits[2];
  double nearest = INFINITY, farthest = 0;
  for (double t = range.min; t <= range.max; t += 1e-4) {
    nearest = std::min(nearest, distance(t));
    farthest = std::max(farthest, distance(t));
  }
  return std::min(farthest - distance(q[2]), distance(q[2]) - nearest);
}

TEST(ReachMargin, AgreesWithJointThreeSweptThroughItsRange) {
  for (const RobotModel& model : {paper_mini6(), paper_cart01()}) {
    const Kinematics k(model);
    for (const Joints& q : {joints_deg(10, -20, 30, -40, 50, -60), joints_deg(-35, 15, -5, 20, -70, 10),
                            joints_deg(0, 40, 80, 0, 30, 0)}) {
      EXPECT_NEAR(reach_margin_mm(k, q), swept_reach_margin(k, q), 0.05) << model.name << " at " << q.transpose();
    }
  }
}

TEST(ReachMargin, IsNoneWithTheArmStretchedStraight) {
  const Kinematics k(paper_mini6());
  // Joint 3 where the wrist centre is farthest from joint 2's axis: found by the sweep.
  Joints q = joints_deg(0, 10, 0, 0, 40, 0);
  double best = 0, farthest = 0;
  for (double t = k.robot().limits[2].min; t <= k.robot().limits[2].max; t += 1e-4) {
    q[2] = t;
    const auto frames = k.frames(q);
    const Vec3 axis = frames[1].R.col(2), d = frames[4].p - frames[1].p;
    const double r = std::sqrt(d.squaredNorm() - std::pow(d.dot(axis), 2));
    if (r > farthest) farthest = r, best = t;
  }
  q[2] = best;
  EXPECT_NEAR(reach_margin_mm(k, q), 0, 0.01);
  q[2] = best - deg(20);
  EXPECT_GT(reach_margin_mm(k, q), 10);
}

TEST(LimitMargin, IsTheJointNearestItsRangesEnd) {
  const RobotModel model = paper_mini6();
  Joints q = Joints::Zero();
  q[4] = model.limits[4].max - deg(3);
  const LimitMargin m = limit_margin(model, q);
  EXPECT_EQ(m.joint, 4);
  EXPECT_NEAR(m.rad, deg(3), 1e-12);
  q[4] = model.limits[4].max + deg(1);
  EXPECT_NEAR(limit_margin(model, q).rad, -deg(1), 1e-12);
}

}  // namespace
}  // namespace weldc
