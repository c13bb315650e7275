#include "weldc/runtime/clearance.h"

#include <gtest/gtest.h>

#include "runtime/testdata/paper_robots.h"

namespace weldc {
namespace {

// mini6 with a torch of one capsule from the tip back 300 mm along the tool's z axis, its
// last 10 mm the tip zone, and one capsule on link 2.
RobotModel robot_with_a_torch() {
  RobotModel r = paper_mini6();
  r.volume.torch = {{{0, 0, 0}, {0, 0, -300}, 10}};
  r.volume.tip_zone_mm = 10;
  r.volume.links[1] = {{{0, 0, 0}, {-350, 0, 0}, 50}};
  return r;
}

// mini6 with the wire (15 mm of stick-out, 1 mm of radius) and then the nozzle, 10 mm of radius,
// its last `tip_zone_mm` the tip zone.
RobotModel robot_with_wire_and_nozzle(double tip_zone_mm) {
  RobotModel r = paper_mini6();
  r.volume.torch = {{{0, 0, 0}, {0, 0, -15}, 1}, {{0, 0, -15}, {0, 0, -300}, 10}};
  r.volume.tip_zone_mm = tip_zone_mm;
  return r;
}

TEST(Clearance, IsTheNearestPartAndObstacle) {
  const Kinematics robot(robot_with_a_torch());
  const Joints q = joints_deg(10, -20, 30, -40, 50, -60);
  const Vec3 tip = robot.tip(q).p;
  // A plate 100 mm under the tip, as wide as the cell.
  const Obstacle floor{"floor", box_between(tip - Vec3(2000, 2000, 110), tip + Vec3(2000, 2000, -100))};
  const Clearance c = clearance(robot, q, {floor}, false);
  ASSERT_TRUE(c.measured());
  EXPECT_EQ(c.part, "torch tip");
  EXPECT_EQ(c.other, "floor");
  EXPECT_NEAR(c.mm, 100 - 10, 1e-3) << "the torch's lowest point is its tip, 10 mm of radius around it";
}

TEST(Clearance, TheTipZoneMayTouchOnlyWhenAsked) {
  const Kinematics robot(robot_with_wire_and_nozzle(15));  // the wire its tip zone
  const Joints q = joints_deg(10, -20, 30, -40, 50, -60);
  // A plate square to the torch that the wire's end is 0.5 mm into.
  Box box;
  box.pose = robot.tip(q) * Frame{Eigen::Matrix3d::Identity(), Vec3(0, 0, 5 - 0.5)};
  box.size = {200, 200, 10};
  const Obstacle plate{"plate", box};
  const Clearance moving = clearance(robot, q, {plate}, false);
  EXPECT_LE(moving.mm, 0) << "moving, the torch may not touch";
  EXPECT_EQ(moving.part, "torch tip");
  // Split, the tip zone is a pair of its own (the simulator holds it to a clearance of its own).
  const SplitClearance split = split_clearance(robot, q, {plate}, false);
  EXPECT_NEAR(split.tip_zone.mm, -1.5, 1e-3) << "the wire (1 mm of radius) 0.5 mm into the plate";
  EXPECT_NEAR(split.nearest.mm, 15 - 0.5 - 10, 1e-3) << split.nearest.part;
  const Clearance welding = clearance(robot, q, {plate}, true);
  EXPECT_NEAR(welding.mm, 15 - 0.5 - 10, 1e-3) << "welding, the nozzle keeps its distance: " << welding.part;
}

// What the simulator steps by: bounds within a micrometre of the distances, FCL's measure only
// where asked; and the torch's parts each with how far it reaches from the tip.
TEST(Clearance, SplitGivesBoundsWhereNoMeasureIsAsked) {
  const Kinematics robot(robot_with_wire_and_nozzle(20));  // the wire wholly inside
  const Joints q = joints_deg(10, -20, 30, -40, 50, -60);
  Box box;
  box.pose = robot.tip(q) * Frame{Eigen::Matrix3d::Identity(), Vec3(0, 40, 0)};
  box.size = {200, 20, 200};  // beside the torch, 30 mm from its axis
  const std::vector<Obstacle> plates = {{"plate", box}};
  const SplitClearance measured = split_clearance(robot, q, plates, true);
  ASSERT_TRUE(measured.nearest.measured());
  EXPECT_FALSE(measured.nearest.bound);
  EXPECT_NEAR(measured.nearest.mm, 30 - 10, 1e-3) << measured.nearest.part;
  const SplitClearance bounded = split_clearance(robot, q, plates, true, SplitClearance::kNone, {0, 0});
  EXPECT_TRUE(bounded.nearest.bound);
  EXPECT_LE(bounded.nearest.mm, measured.nearest.mm);
  EXPECT_GT(bounded.nearest.mm, measured.nearest.mm - 2e-3);
  // Asked to measure below 25 mm: the nearest, at 20, is measured.
  EXPECT_FALSE(split_clearance(robot, q, plates, true, SplitClearance::kNone, {25, 0}).nearest.bound);
  // The torch beyond its tip zone is one part, 300 mm and its radius from the tip at most.
  EXPECT_NEAR(measured.torch[0].reach_mm, 310, 1e-9);
  EXPECT_NEAR(measured.torch[0].mm, 20, 2e-3);
  EXPECT_EQ(measured.torch[1].mm, SplitClearance::kNone) << "no second part";
}

// What the path simulator measures again when a budget runs out: only some groups, each as the
// whole measure has it, the others as if they had no pairs.
TEST(Clearance, AMeasureOfSomeGroupsGivesWhatTheWholeGivesForThem) {
  RobotModel model = robot_with_wire_and_nozzle(10);
  model.volume.links[1] = {{{-350, 0, 0}, {0, 0, 0}, 30}};
  model.volume.links[3] = {{{0, -290, 0}, {0, -40, 0}, 25}};
  const Kinematics robot(model);
  const Joints q = joints_deg(10, -20, 30, -40, 50, -60);
  const Vec3 tip = robot.tip(q).p;
  const std::vector<Obstacle> plates = {{"floor", box_between(tip - Vec3(400, 400, 30), tip - Vec3(-400, -400, 20))},
                                        {"web", box_between(tip + Vec3(15, -400, -30), tip + Vec3(27, 400, 300))}};
  namespace cg = clearance_groups;
  const SplitClearance whole = split_clearance(robot, q, plates, false);
  const GroupSet torch = (GroupSet{1} << cg::torch(0)) | (GroupSet{1} << cg::torch(1)) | (GroupSet{1} << cg::kTipZone);
  const GroupSet elbow = GroupSet{1} << cg::joints(2, 4);
  const SplitClearance some = split_clearance(robot, robot.frames(q), plates, false, SplitClearance::kNone, {}, torch | elbow);
  EXPECT_EQ(some.torch[0].mm, whole.torch[0].mm);
  EXPECT_EQ(some.torch[1].mm, whole.torch[1].mm);
  EXPECT_EQ(some.tip_zone.mm, whole.tip_zone.mm);
  EXPECT_EQ(some.by_joints_mm[2][4], whole.by_joints_mm[2][4]);
  EXPECT_LT(whole.by_joints_mm[2][4], SplitClearance::kNone) << "the upper arm and the forearm are a pair";
  EXPECT_LT(whole.by_joints_mm[0][4], SplitClearance::kNone) << "the forearm and the plates are a pair";
  EXPECT_EQ(some.by_joints_mm[0][4], SplitClearance::kNone) << "not asked for";
  EXPECT_EQ(some.nearest.mm, std::min({whole.torch[0].mm, whole.torch[1].mm, whole.by_joints_mm[2][4]}));
}

// The torch's facings: a plane between each of its solids and each plate, so that moved by t the
// solid keeps at least the facing's distance less t's part toward the plate (a far pair: less
// all of t). A plate across which the torch moves keeps its distance.
TEST(Clearance, TheTorchKeepsItsFacingsDistanceLessItsMotionTowardThePlate) {
  const Kinematics robot(robot_with_wire_and_nozzle(10));
  const Joints q = joints_deg(10, -20, 30, -40, 50, -60);
  // A floor 20 mm beyond the tip across the torch, a web 30 mm to its side along it, and a plate
  // far away; each by its centre and size in the tool's frame.
  const Frame tool = robot.tip(q);
  const auto plates_moved_by = [&](const Vec3& t) {  // the plates moved by -t: the torch by t
    auto plate = [&](const char* name, const Vec3& centre, const Vec3& size) {
      return Obstacle{name, Box{{tool.R, tool * centre - t}, size}};
    };
    return std::vector<Obstacle>{plate("floor", {0, 0, 25}, {800, 800, 10}), plate("web", {36, 0, -150}, {12, 800, 400}),
                                 plate("far", {900, 900, 0}, {10, 10, 10})};
  };
  namespace cg = clearance_groups;
  const SplitClearance at = split_clearance(robot, robot.frames(q), plates_moved_by(Vec3::Zero()), false,
                                            SplitClearance::kNone, {}, kAllGroups, true);
  ASSERT_FALSE(at.facings.empty());
  int planes = 0, far = 0;
  for (const SplitClearance::Facing& f : at.facings) (f.normal.isZero() ? far : planes) += 1;
  EXPECT_EQ(planes, 3 * 2) << "the torch's two parts outside its tip zone and the tip zone, against the floor and the web";
  EXPECT_EQ(far, 3) << "the far plate, once for each group";
  std::srand(3);
  auto random = [](double r) { return r * (2.0 * std::rand() / RAND_MAX - 1); };
  for (int k = 0; k < 200; ++k) {
    const Vec3 t(random(15), random(15), random(15));
    const SplitClearance moved = split_clearance(robot, q, plates_moved_by(t), false);
    std::array<double, cg::kCount> least;
    least.fill(SplitClearance::kNone);
    for (const SplitClearance::Facing& f : at.facings) {
      least[f.group] = std::min(least[f.group], f.mm - (f.normal.isZero() ? t.norm() : f.normal.dot(t)));
    }
    for (int part = 0; part < SplitClearance::kTorchParts; ++part) {
      if (least[cg::torch(part)] > 0) {
        EXPECT_GE(moved.torch[part].mm, least[cg::torch(part)] - 1e-6) << k;
      }
    }
    if (least[cg::kTipZone] > 0) {
      EXPECT_GE(moved.tip_zone.mm, least[cg::kTipZone] - 1e-6) << k;
    }
  }
  // Along the seam, between the floor and the web, the torch keeps its distance from both.
  const Vec3 along = tool.R * Vec3(0, 100, 0);
  double least_along = SplitClearance::kNone;
  for (const SplitClearance::Facing& f : at.facings) {
    if (!f.normal.isZero()) least_along = std::min(least_along, f.mm - f.normal.dot(along));
  }
  EXPECT_NEAR(least_along, std::min({at.torch[0].mm, at.torch[1].mm, at.tip_zone.mm}), 2e-3);
}

TEST(Clearance, ARobotWithoutSolidsMeasuresNothing) {
  const Kinematics robot(paper_mini6());
  EXPECT_FALSE(clearance(robot, Joints::Zero(), {{"floor", box_between({0, 0, 0}, {1, 1, 1})}}, false).measured());
}

TEST(Clearance, TheTipZoneIsCutFromTheTorch) {
  const std::vector<Capsule> torch = {{{0, 0, 0}, {0, 0, -300}, 10}, {{0, 0, 0}, {0, 0, -5}, 1}};
  const std::vector<Capsule> cut = torch_outside_tip_zone(torch, 10);
  ASSERT_EQ(cut.size(), 1u) << "the short one is wholly in the zone";
  EXPECT_LT((cut[0].a - Vec3(0, 0, -10)).norm(), 1e-12);
  EXPECT_LT((cut[0].b - Vec3(0, 0, -300)).norm(), 1e-12);
  const std::vector<Capsule> zone = torch_inside_tip_zone(torch, 10);
  ASSERT_EQ(zone.size(), 2u) << "what is cut off, and the short one whole";
  EXPECT_LT((zone[0].a - Vec3(0, 0, 0)).norm(), 1e-12);
  EXPECT_LT((zone[0].b - Vec3(0, 0, -10)).norm(), 1e-12);
  EXPECT_LT((zone[1].b - Vec3(0, 0, -5)).norm(), 1e-12);
}

}  // namespace
}  // namespace weldc
