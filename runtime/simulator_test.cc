#include "weldc/runtime/simulator.h"

#include <gtest/gtest.h>

#include "runtime/testdata/paper_robots.h"

namespace weldc {
namespace {

// mini6 with a torch 300 mm long, 10 mm of radius (its last 10 mm the tip zone), and its
// upper arm and forearm as capsules.
RobotModel robot_with_solids() {
  RobotModel r = paper_mini6();
  r.volume.torch = {{{0, 0, 0}, {0, 0, -300}, 10}};
  r.volume.tip_zone_mm = 10;
  r.volume.links[1] = {{{-350, 0, 0}, {0, 0, 0}, 30}};
  r.volume.links[3] = {{{0, -290, 0}, {0, -40, 0}, 25}};
  return r;
}

const Joints kStart = joints_deg(0, -20, 40, 0, 30, 0);

TEST(Simulator, TheTipFollowsTheLineAndItsWeaveAsForwardKinematicsSays) {
  const Kinematics robot(paper_mini6());
  PathSimulator sim(robot, {});
  std::vector<PathSample> trace;
  sim.record(&trace);
  sim.place(kStart);
  const Frame from = robot.tip(kStart);
  Frame to = from;
  to.p += Vec3(60, 20, -30);
  const MoveReport r = sim.linear_move(to, 5, Weave{4, 2}, true);
  ASSERT_TRUE(r.ok()) << r.fault->describe();
  ASSERT_GT(trace.size(), 100u);
  double widest = 0;
  for (const PathSample& s : trace) {
    const Frame fk = robot.tip(s.joints);
    EXPECT_LT((fk.p - s.tip.p).norm(), 1e-5);
    EXPECT_LT(rotation_vector(fk.R.transpose() * s.tip.R).norm(), 1e-8);
    // Off the seam by the weave: never more than half its width.
    const Vec3 along = (to.p - from.p).normalized();
    const Vec3 off = (s.tip.p - from.p) - (s.tip.p - from.p).dot(along) * along;
    widest = std::max(widest, off.norm());
  }
  EXPECT_LE(widest, 2 + 1e-9);
  EXPECT_GT(widest, 1.9) << "the weave swings the tip to its side";
  EXPECT_LT((robot.tip(sim.joints()).p - to.p).norm(), 1e-5) << "the weave ends on the seam";
  EXPECT_NEAR(r.seconds, (to.p - from.p).norm() / 5, 1e-9);
}

TEST(Simulator, TheCirclePassesItsThreePoints) {
  const Kinematics robot(paper_mini6());
  PathSimulator sim(robot, {});
  std::vector<PathSample> trace;
  sim.record(&trace);
  sim.place(kStart);
  const Frame from = robot.tip(kStart);
  // A half circle of radius 40 mm in a plane tilted to [W].
  const Vec3 center = from.p + Vec3(0, 40, 0), normal = Vec3(1, 0, 1).normalized();
  const Vec3 x = (from.p - center) / 40, y = normal.cross(x);
  const Vec3 via = center + 40 * (std::cos(1.0) * x + std::sin(1.0) * y);
  Frame to = from;
  to.p = center - 40 * x;
  const MoveReport r = sim.circular_move(via, to, 20, std::nullopt, false);
  ASSERT_TRUE(r.ok()) << r.fault->describe();
  double nearest_via = 1e9;
  for (const PathSample& s : trace) {
    EXPECT_NEAR((s.tip.p - center).norm(), 40, 1e-9);
    EXPECT_NEAR((s.tip.p - center).dot(normal), 0, 1e-9);
    EXPECT_LT((robot.tip(s.joints).p - s.tip.p).norm(), 1e-5);
    nearest_via = std::min(nearest_via, (s.tip.p - via).norm());
  }
  EXPECT_LT(nearest_via, 1.0) << "samples are 2 mm apart at most";
  EXPECT_LT((trace.front().tip.p - from.p).norm(), 1e-9);
  EXPECT_LT((trace.back().tip.p - to.p).norm(), 1e-9);
  EXPECT_NEAR(r.seconds, kPi * 40 / 20, 1e-9);
}

TEST(Simulator, AThinPlateBetweenFixedStepsIsHit) {
  // A torch as thin as a wire, 1 mm of radius, swung by joint 1.
  RobotModel model = paper_mini6();
  model.volume.torch = {{{0, 0, 0}, {0, 0, -300}, 1}};
  const Kinematics robot(model);
  const Joints from = kStart, to = joints_deg(60, -20, 40, 0, 30, 0);
  // Sampled every 10 mm of the tip's travel...
  const double travel = (robot.tip(to).p - robot.tip(from).p).norm();
  const int steps = static_cast<int>(std::ceil(travel / 10));
  auto at = [&](double k) { return Joints(from + (to - from) * k / steps); };
  // ... a plate 2 mm thick across the tip's path, half-way between two samples,
  const Vec3 mid = robot.tip(at(steps / 2 + 0.5)).p;
  const Vec3 along = (robot.tip(at(steps / 2 + 0.51)).p - robot.tip(at(steps / 2 + 0.49)).p).normalized();
  Frame pose;
  pose.R.col(1) = along;
  pose.R.col(0) = along.cross(Vec3::UnitZ()).normalized();
  pose.R.col(2) = pose.R.col(0).cross(along);
  pose.p = mid;
  const Obstacle plate{"fin", Box{pose, Vec3(40, 2, 40)}};
  // ... is never found.
  for (int k = 0; k <= steps; ++k) {
    EXPECT_GT(clearance(robot, at(k), {plate}, false).mm, 0) << "the fixed-step sample " << k;
  }
  PathSimulator sim(robot, {plate});
  sim.place(from);
  const MoveReport r = sim.joint_move(to, 0.2);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.fault->kind, PathFaultKind::kCollision);
  EXPECT_EQ(r.fault->contact.part, "torch");
  EXPECT_EQ(r.fault->contact.other, "fin");
  EXPECT_GT(r.fault->fraction, 0.3);
  EXPECT_LT(r.fault->fraction, 0.7);
  EXPECT_GT(r.fault->value, 5 - 0.5 - 1e-9) << "found before it comes nearer than the tolerance";
}

TEST(Simulator, AJointMoveThroughTheFloorIsRefusedWithItsPart) {
  const Kinematics robot(robot_with_solids());
  // Joints 2 and 3 lower the torch 240 mm, as if the floor were not 100 mm under it.
  const Joints from = kStart, to = joints_deg(0, 20, 0, 0, 30, 0);
  ASSERT_LT(robot.tip(to).p.z(), robot.tip(from).p.z() - 200);
  const double lowest = robot.tip(from).p.z() - 10;
  const Obstacle floor{"floor", box_between(Vec3(-3000, -3000, lowest - 120), Vec3(3000, 3000, lowest - 100))};
  PathSimulator sim(robot, {floor});
  sim.place(from);
  const MoveReport r = sim.joint_move(to, 0.2);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.fault->kind, PathFaultKind::kCollision);
  EXPECT_EQ(r.fault->contact.other, "floor") << r.fault->describe() << " at " << r.fault->fraction;
  EXPECT_EQ(r.fault->describe().find(r.fault->contact.part + " comes "), 0u) << r.fault->describe();
  EXPECT_LT(sim.joints()[1], deg(20)) << "the arm stops before the floor";
}

TEST(Simulator, ALineThroughTheWristSingularityIsRefused) {
  const Kinematics robot(paper_mini6());
  PathSimulator sim(robot, {});
  sim.place(joints_deg(0, -20, 40, 0, 15, 0));
  const MoveReport r = sim.linear_move(robot.tip(joints_deg(0, -20, 40, 0, -15, 0)), 50, std::nullopt, false);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.fault->kind, PathFaultKind::kSingular);
  EXPECT_LT(r.fault->value, thresholds::kRetargetMargin);
  EXPECT_GT(r.fault->fraction, 0);
  EXPECT_LT(r.fault->fraction, 0.5);
}

TEST(Simulator, AJointTooFastSaysHowSlowTheMoveMustRun) {
  const Kinematics robot(paper_mini6());
  const Joints from = joints_deg(0, -20, 40, 0, 25, 0);
  Frame to = robot.tip(from);
  to.p += to.R * Vec3(0, 40, 0);  // across the wrist, near its singularity
  PathSimulator fast(robot, {});
  fast.place(from);
  const MoveReport r = fast.linear_move(to, 500, std::nullopt, false);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.fault->kind, PathFaultKind::kJointSpeed);
  EXPECT_EQ(r.fault->joint, 3);
  EXPECT_GT(r.fault->value, deg(360));
  EXPECT_LT(r.fault->slower_mm_s, 500);
  PathSimulator slower(robot, {});
  slower.place(from);
  const MoveReport ok = slower.linear_move(to, 0.999 * r.fault->slower_mm_s, std::nullopt, false);
  EXPECT_TRUE(ok.ok()) << ok.fault->describe();
}

TEST(Simulator, ATouchStopsAtThePlateOrFailsBeyondItsSearch) {
  const Kinematics robot(paper_mini6());
  const Vec3 tip = robot.tip(kStart).p;
  const Obstacle plate{"bottom", box_between(tip - Vec3(500, 500, 50), tip + Vec3(500, 500, -30))};
  PathSimulator sim(robot, {plate});
  sim.place(kStart);
  const MoveReport found = sim.touch(-Vec3::UnitZ(), 10, 50);
  ASSERT_TRUE(found.ok()) << found.fault->describe();
  EXPECT_NEAR(found.touch_travel_mm, 30, 1e-9);
  EXPECT_NEAR(found.seconds, 3, 1e-9);
  EXPECT_LT((sim.tip().p - (tip - Vec3(0, 0, 30))).norm(), 1e-5);

  PathSimulator short_search(robot, {plate});
  short_search.place(kStart);
  const MoveReport missed = short_search.touch(-Vec3::UnitZ(), 10, 25);
  ASSERT_FALSE(missed.ok());
  EXPECT_EQ(missed.fault->describe(), "the touch finds no plate within 25 mm: the nearest, 'bottom', is 30.0 mm away");
  const MoveReport away = short_search.touch(Vec3::UnitZ(), 10, 25);
  EXPECT_EQ(away.fault->describe(), "the touch finds no plate in its direction");
}

TEST(Simulator, TheMotionBoundCoversEveryPointOfTheSolids) {
  RobotModel model = robot_with_solids();
  model.volume.links[0] = {{{0, 0, -200}, {0, 0, 0}, 60}};
  model.volume.links[2] = {{{0, 0, 0}, {0, 0, 80}, 40}};
  model.volume.links[4] = {{{0, 0, -30}, {0, 0, 30}, 20}};
  model.volume.links[5] = {{{0, 0, 0}, {0, 0, 40}, 15}};
  const Kinematics robot(model);
  const SolidReach reach = solid_reach(robot.robot());
  // Any point of a link's solids or the torch moves no farther than the bound for a small
  // joint change, from the base and from every link before it.
  const Joints dq = joints_deg(0.3, -0.2, 0.4, 0.5, -0.3, 0.6);
  const auto a = robot.frames(kStart), b = robot.frames(kStart + dq);
  const ArmVolume& volume = robot.robot().volume;
  int checked = 0;
  for (int link = 1; link <= kAxes; ++link) {
    const bool torch = link == kAxes;
    for (const Capsule& c : volume.links[link - 1]) {
      for (int from = 0; from < link; ++from) {
        // Relative to link `from`: both placed by its frame, the joints before it taken as they were.
        Joints q = kStart + dq;
        for (int i = 0; i < from; ++i) q[i] = kStart[i];
        const auto moved = robot.frames(q);
        for (const Vec3& p : {c.a, c.b}) {
          EXPECT_LE((moved[link] * p - a[link] * p).norm(), motion_bound(reach, dq, from, link)) << link << " " << from;
          ++checked;
        }
      }
    }
    if (!torch) continue;
    for (const Capsule& c : volume.torch) {
      for (const Vec3& p : {c.a, c.b}) {
        EXPECT_LE(((b[7] * p) - (a[7] * p)).norm(), motion_bound(reach, dq, 0, kAxes));
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 2 * (1 + 2 + 3 + 4 + 5 + 6) + 2);
  // Tighter than one bound for every solid: link 2 moves far less than the torch.
  EXPECT_LT(motion_bound(reach, dq, 0, 2), 0.5 * motion_bound(reach, dq, 0, kAxes));
}

}  // namespace
}  // namespace weldc
