#include "weldc/runtime/simulator.h"

#include <gtest/gtest.h>

#include "runtime/testdata/paper_robots.h"
#include "weldc/runtime/ik.h"
#include "weldc/runtime/placement.h"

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

// A box of `size` centred at `center`, its x and y axes along the unit vectors `x` and `y`.
Box plate_along(const Vec3& x, const Vec3& y, const Vec3& center, const Vec3& size) {
  Box box;
  box.pose.R.col(0) = x;
  box.pose.R.col(1) = y;
  box.pose.R.col(2) = x.cross(y);
  box.pose.p = center;
  box.size = size;
  return box;
}

// Across the torch's axis at `tip`, level.
Vec3 torch_side(const Frame& tip) { return tip.R.col(2).cross(Vec3::UnitZ()).normalized(); }

// A plate along the torch at `tip`, on torch_side's side, 9 mm from it (its radius 10).
Obstacle plate_beside_torch(const Frame& tip) {
  const Vec3 axis = tip.R.col(2), across = torch_side(tip);
  return {"web", plate_along(across.cross(axis), across, tip.p + 25 * across - 150 * axis, Vec3(200, 12, 300))};
}

// One move from `start` on the whole path among `plates`, and the ends it kept for a displaced
// run to compare with.
template <typename Move>
std::pair<MoveReport, std::vector<MoveEnd>> whole_path_of(const Kinematics& robot, std::vector<Obstacle> plates,
                                                         const Joints& start, Move move) {
  std::vector<MoveEnd> ends;
  PathSimulator whole(robot, std::move(plates));
  whole.keep_ends(&ends);
  whole.place(start);
  const MoveReport report = move(whole);
  return {report, std::move(ends)};
}

// robot_with_solids with a capsule on every link: what the motion bounds are held to.
RobotModel robot_with_every_link_solid() {
  RobotModel model = robot_with_solids();
  model.volume.links[0] = {{{0, 0, -200}, {0, 0, 0}, 60}};
  model.volume.links[2] = {{{0, 0, 0}, {0, 0, 80}, 40}};
  model.volume.links[4] = {{{0, 0, -30}, {0, 0, 30}, 20}};
  model.volume.links[5] = {{{0, 0, 0}, {0, 0, 40}, 15}};
  return model;
}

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
  EXPECT_LT(r.fault->value, 5);
  EXPECT_GT(r.fault->value, 5 - 0.01) << "found where it first comes nearer than the clearance";
}

// A line down to the floor: it stops where the torch first comes nearer than the clearance, not
// where a measure happens to find it, whatever the sampling: a millimetre's travel earlier the
// torch is clear.
TEST(Simulator, ALineIsRefusedWhereItFirstComesTooNear) {
  const Kinematics robot(robot_with_solids());
  const Frame from = robot.tip(kStart);
  const double below = from.p.z() - 100;
  const Obstacle floor{"floor", box_between(Vec3(-3000, -3000, below - 20), Vec3(3000, 3000, below))};
  std::vector<double> fractions;
  for (const double step_mm : {2.0, 8.0, 30.0}) {
    SimulationLimits limits;
    limits.step_mm = step_mm;
    PathSimulator sim(robot, {floor}, limits);
    sim.place(kStart);
    const MoveReport r = sim.linear_move({from.R, from.p - Vec3(0, 0, 200)}, 50, std::nullopt, false);
    ASSERT_FALSE(r.ok()) << step_mm;
    ASSERT_EQ(r.fault->kind, PathFaultKind::kCollision);
    EXPECT_LT(r.fault->value, 5);
    EXPECT_GT(r.fault->value, 5 - 0.01) << step_mm << ": " << r.fault->describe();
    EXPECT_NEAR(r.fault->tip.z(), from.p.z() - 200 * r.fault->fraction, 1e-6);
    fractions.push_back(r.fault->fraction);
  }
  EXPECT_NEAR(fractions[1], fractions[0], 1e-3);
  EXPECT_NEAR(fractions[2], fractions[0], 1e-3);
  const double earlier = fractions[0] - 1.0 / 200;
  const IkResult there = solve_ik(robot, {from.R, from.p - Vec3(0, 0, 200 * earlier)}, kStart);
  ASSERT_TRUE(there.ok());
  EXPECT_GT(split_clearance(robot, there.joints, {floor}, false).nearest.mm, 5) << "the torch, outside its tip zone";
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

// A line is sampled by the tip's travel where the joints follow it slowly, and by the joints
// where they turn faster (near the wrist's singularity): never more than 8 mm of travel or 2 deg
// of a joint between two samples.
TEST(Simulator, ALineIsSampledByItsTravelOrByItsJoints) {
  const Kinematics robot(paper_mini6());
  const Joints from = joints_deg(0, -20, 40, 0, 25, 0);
  Frame to = robot.tip(from);
  to.p += to.R * Vec3(0, 40, 0);  // across the wrist, near its singularity
  to.p += Vec3(200, 0, 0);
  std::vector<PathSample> trace;
  PathSimulator sim(robot, {});
  sim.record(&trace);
  sim.place(from);
  ASSERT_TRUE(sim.linear_move(to, 20, std::nullopt, false).ok());
  double longest_mm = 0, widest_rad = 0;
  for (size_t k = 1; k < trace.size(); ++k) {
    longest_mm = std::max(longest_mm, (trace[k].tip.p - trace[k - 1].tip.p).norm());
    widest_rad = std::max(widest_rad, (trace[k].joints - trace[k - 1].joints).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(longest_mm, 8 + 1e-9);
  EXPECT_GT(longest_mm, 4) << "where the joints allow, long steps of the tip";
  EXPECT_LE(widest_rad, deg(2));
  EXPECT_GT(trace.size(), (to.p - robot.tip(from).p).norm() / 8 + 10) << "more samples where the wrist turns fast";
}

// Where the joints run straight, far from a singularity, a line's samples are up to four joint
// steps and four tip steps apart; the joints between two samples keep to their chord by what
// the samples' straightness test promises.
TEST(Simulator, ALineWhoseJointsRunStraightIsSampledByLongerSteps) {
  const Kinematics robot(paper_mini6());
  const Joints from = joints_deg(30, 0, 20, 30, 70, 0);
  for (const Vec3& along : {Vec3(0, 300, 0), Vec3(300, 0, 0), Vec3(0, 0, -200)}) {
    Frame to = robot.tip(from);
    to.p += along;
    std::vector<PathSample> trace;
    PathSimulator sim(robot, {});
    sim.record(&trace);
    sim.place(from);
    ASSERT_TRUE(sim.linear_move(to, 20, std::nullopt, false).ok());
    double longest_mm = 0;
    for (size_t k = 1; k < trace.size(); ++k) {
      const Joints& a = trace[k - 1].joints;
      const Joints& b = trace[k].joints;
      longest_mm = std::max(longest_mm, (trace[k].tip.p - trace[k - 1].tip.p).norm());
      // The joints where the tip is halfway between the two samples, from their chord's middle.
      Frame middle{trace[k - 1].tip.R, 0.5 * (trace[k - 1].tip.p + trace[k].tip.p)};
      middle.R = Eigen::Quaterniond(trace[k - 1].tip.R).slerp(0.5, Eigen::Quaterniond(trace[k].tip.R)).toRotationMatrix();
      const IkResult mid = solve_ik(robot, middle, 0.5 * (a + b));
      ASSERT_TRUE(mid.ok());
      const double turn = (b - a).cwiseAbs().maxCoeff();
      EXPECT_LE((mid.joints - 0.5 * (a + b)).cwiseAbs().maxCoeff(), 0.05 * turn + 1e-5) << along.transpose() << " " << k;
    }
    EXPECT_GT(longest_mm, 16) << along.transpose();
    EXPECT_LE(longest_mm, 32 + 1e-9) << along.transpose();
  }
}

// A fault on a line sampled by longer steps is found where sampling it finely finds it: a
// singularity, and a joint limit halfway along.
TEST(Simulator, ALineSampledByLongerStepsFindsItsFaultsWhereFineSamplingDoes) {
  RobotModel model = paper_mini6();
  SimulationLimits fine;
  fine.step_mm = 0.5;
  fine.joint_step_rad = deg(0.05);
  const auto fault_on = [&](const RobotModel& m, const Joints& from, const Vec3& along, const SimulationLimits& limits) {
    const Kinematics robot(m);
    Frame to = robot.tip(from);
    to.p += along;
    PathSimulator sim(robot, {}, limits);
    sim.place(from);
    return sim.linear_move(to, 20, std::nullopt, false).fault;
  };
  // Toward the wrist's singularity, from a pose far from it.
  const Joints toward_wrist = joints_deg(0, -20, 40, 0, 60, 0);
  const std::optional<PathFault> singular = fault_on(model, toward_wrist, Vec3(0, 300, 0), {});
  const std::optional<PathFault> singular_fine = fault_on(model, toward_wrist, Vec3(0, 300, 0), fine);
  ASSERT_TRUE(singular && singular_fine);
  EXPECT_EQ(singular->kind, PathFaultKind::kSingular);
  EXPECT_EQ(singular_fine->kind, PathFaultKind::kSingular);
  EXPECT_NEAR(singular->fraction, singular_fine->fraction, 0.002);
  // Joint 3 held to where it is halfway along a line it runs straight on.
  const Joints from = joints_deg(30, 0, 20, 30, 70, 0);
  const Kinematics free(model);
  Frame half = free.tip(from);
  half.p += Vec3(150, 0, 0);
  const IkResult at_half = solve_ik(free, half, from);
  ASSERT_TRUE(at_half.ok());
  const double j3 = model.controller.to_controller(at_half.joints)[2];
  const double start_j3 = model.controller.to_controller(from)[2];
  if (j3 > start_j3) {
    model.limits[2].max = j3;
  } else {
    model.limits[2].min = j3;
  }
  const std::optional<PathFault> limit = fault_on(model, from, Vec3(300, 0, 0), {});
  const std::optional<PathFault> limit_fine = fault_on(model, from, Vec3(300, 0, 0), fine);
  ASSERT_TRUE(limit && limit_fine);
  EXPECT_EQ(limit->kind, PathFaultKind::kJointLimit);
  EXPECT_EQ(limit->joint, 2);
  EXPECT_NEAR(limit->fraction, 0.5, 0.002);
  EXPECT_NEAR(limit->fraction, limit_fine->fraction, 0.002);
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

// The bound the simulator steps by, taken where the arm is: every point of a link's solids
// (link 6's: and the torch's) moves no farther relative to an inner link than it says.
TEST(Simulator, TheLeveredBoundCoversEveryPointOfTheSolids) {
  const Kinematics robot(robot_with_every_link_solid());
  const auto a = robot.frames(kStart);
  const Levers levers = levers_at(robot, a, kAllGroups);
  const ArmVolume& volume = robot.robot().volume;
  int checked = 0;
  for (const Joints& dq : {joints_deg(3, -2, 4, 5, -3, 6), joints_deg(-8, 6, -7, 9, 8, -10)}) {
    for (int link = 1; link <= kAxes; ++link) {
      std::vector<std::pair<int, Capsule>> solids;  // in frames[index]
      for (const Capsule& c : volume.links[link - 1]) solids.push_back({link, c});
      if (link == kAxes) {
        for (const Capsule& c : volume.torch) solids.push_back({kAxes + 1, c});
      }
      for (int from = 0; from < link; ++from) {
        // Relative to link `from`: the joints before it as they were.
        Joints q = kStart + dq;
        for (int i = 0; i < from; ++i) q[i] = kStart[i];
        const auto moved = robot.frames(q);
        const double bound = levered_motion(levers[link - 1], dq.cwiseAbs(), from, link);
        for (const auto& [frame, c] : solids) {
          for (const Vec3& p : {c.a, c.b}) {
            EXPECT_LE((moved[frame] * p - a[frame] * p).norm(), bound) << link << " " << from;
            ++checked;
          }
        }
      }
    }
  }
  EXPECT_EQ(checked, 2 * 2 * (1 + 2 + 3 + 4 + 5 + 6 * 2));
}

// The same from the torch's side: a point of a link's solids moves in [W] no farther than the
// tip's motion, the torch's turn times the point's distance from the tip, and the joints beyond
// the link levered from it; where the wrist turns and the arm hardly does, far less than the
// bound from the base.
TEST(Simulator, TheBoundFromTheTipCoversEveryPointOfTheSolids) {
  const Kinematics robot(robot_with_every_link_solid());
  const auto a = robot.frames(kStart);
  Joints from_tip;
  const Levers levers = levers_at(robot, a, kAllGroups, nullptr, &from_tip);
  const ArmVolume& volume = robot.robot().volume;
  // A turn of every joint, and a line's 5 mm step with the torch kept as it is.
  const IkResult step = solve_ik(robot, {a[kAxes + 1].R, a[kAxes + 1].p + Vec3(3, 4, 0)}, kStart);
  ASSERT_TRUE(step.ok());
  int checked = 0;
  std::vector<int> tighter;
  for (const Joints& dq : {joints_deg(0.2, -0.1, 0.3, 5, -3, 6), Joints(step.joints - kStart)}) {
    const auto b = robot.frames(kStart + dq);
    const double tip_mm = (b[kAxes + 1].p - a[kAxes + 1].p).norm();
    const double turn = Eigen::AngleAxisd(a[kAxes + 1].R.transpose() * b[kAxes + 1].R).angle();
    for (int link = 1; link <= kAxes; ++link) {
      std::vector<std::pair<int, Capsule>> solids;  // in frames[index]
      for (const Capsule& c : volume.links[link - 1]) solids.push_back({link, c});
      if (link == kAxes) {
        for (const Capsule& c : volume.torch) solids.push_back({kAxes + 1, c});
      }
      const double bound = motion_from_tip(levers[link - 1], from_tip[link - 1], dq.cwiseAbs(), link, tip_mm, turn);
      for (const auto& [frame, c] : solids) {
        for (const Vec3& p : {c.a, c.b}) {
          EXPECT_LE((b[frame] * p - a[frame] * p).norm(), bound) << link;
          ++checked;
        }
      }
      if (bound < levered_motion(levers[link - 1], dq.cwiseAbs(), 0, link)) tighter.push_back(link);
    }
  }
  EXPECT_EQ(checked, 2 * (2 * kAxes + 2));
  EXPECT_EQ(tighter, (std::vector<int>{5, 6})) << "along the line, the wrist's links";
}

// The placement check's runs compare their moves' ends with the whole path's: where the
// displaced cart brings the torch nearer than the clearance, the end is measured and refused
// as it would be measured alone; where it keeps far, the same verdict without a measure.
TEST(Simulator, ADisplacedRunComparedWithTheWholePathFindsWhatItWouldAlone) {
  const RobotModel model = robot_with_solids();
  const Kinematics robot(model);
  // A joint move, as to a teaching point (the displaced cart takes the arm with it), to where
  // the arm already is: its start and end measured.
  const Joints from = kStart, to = kStart;
  const Frame tip = robot.tip(to);
  const Vec3 across = torch_side(tip);
  const Obstacle plate = plate_beside_torch(tip);
  const auto whole = whole_path_of(robot, {plate}, from, [&](PathSimulator& s) { return s.joint_move(to, 0.2); });
  const MoveReport& nominal = whole.first;
  const std::vector<MoveEnd>& ends = whole.second;
  ASSERT_TRUE(nominal.ok()) << nominal.fault->describe();
  ASSERT_EQ(ends.size(), 2u) << "the move's start and end";
  ASSERT_NEAR(nominal.nearest.mm, 9, 0.01) << nominal.nearest.part;
  SimulationLimits limits;
  limits.whole_path = false;
  for (const double toward : {0.0, 6.0, -6.0}) {
    Displacement d;
    d.offset_mm = toward * across;
    const Kinematics moved(displaced(model, d));
    auto run = [&](bool compared) {
      PathSimulator sim(moved, {plate}, limits);
      if (compared) sim.compare_to(&ends);
      sim.place(from);
      return sim.joint_move(to, 0.2);
    };
    const MoveReport alone = run(false), compared = run(true);
    EXPECT_EQ(alone.ok(), toward <= 0) << toward;
    ASSERT_EQ(compared.ok(), alone.ok()) << toward;
    if (!alone.ok()) {
      EXPECT_EQ(compared.fault->describe(), alone.fault->describe());
    }
  }
}

// A displaced run's line to a teaching point ends at the point's joints, as the controller
// ends it, with no solve; near a plate the verdict is the one a solve there gives.
TEST(Simulator, ADisplacedLineToATeachingPointEndsAtItsJoints) {
  const RobotModel model = robot_with_solids();
  const Kinematics robot(model);
  // The line runs 40 mm toward a plate along the torch, and ends 9 mm from it.
  const Frame start = robot.tip(kStart);
  const Vec3 across = torch_side(start);
  const IkResult point = solve_ik(robot, {start.R, start.p + 40 * across}, kStart);
  ASSERT_TRUE(point.ok());
  const Joints& taught = point.joints;
  const Frame end = robot.tip(taught);
  const Obstacle plate = plate_beside_torch(end);
  const auto whole = whole_path_of(robot, {plate}, kStart, [&](PathSimulator& s) {
    return s.linear_move(end, 20, std::nullopt, false, &taught);
  });
  const MoveReport& nominal = whole.first;
  const std::vector<MoveEnd>& ends = whole.second;
  ASSERT_TRUE(nominal.ok()) << nominal.fault->describe();
  ASSERT_NEAR(nominal.nearest.mm, 9, 0.01) << nominal.nearest.part;
  SimulationLimits limits;
  limits.whole_path = false;
  for (const double toward : {0.0, 6.0, -6.0}) {
    Displacement d;
    d.offset_mm = toward * across;
    const Kinematics moved(displaced(model, d));
    PathSimulator alone(moved, {plate}, limits), compared(moved, {plate}, limits);
    compared.compare_to(&ends);
    alone.place(kStart);
    compared.place(kStart);
    const MoveReport solved = alone.linear_move(moved.tip(taught), 20, std::nullopt, false);
    const MoveReport at_joints = compared.linear_move(moved.tip(taught), 20, std::nullopt, false, &taught);
    EXPECT_EQ(solved.ok(), toward <= 0) << toward;
    ASSERT_EQ(at_joints.ok(), solved.ok()) << toward;
    if (solved.ok()) {
      EXPECT_EQ(compared.joints(), taught) << toward;
    } else {
      EXPECT_EQ(solved.fault->fraction, 1) << "where the line ends";
      EXPECT_EQ(at_joints.fault->describe(), solved.fault->describe());
    }
  }
}

// The same where a line brings the tip back where the whole path had it, as after a touch: the
// displaced cart's joints differ, and the forearm, not the torch, comes nearer the plate beside
// it. The compared run bounds the forearm's motion by the tip's and the joints' beyond it.
TEST(Simulator, ADisplacedRunThatBringsTheTipBackFindsTheForearmAsItWouldAlone) {
  const RobotModel model = robot_with_every_link_solid();
  const Kinematics robot(model);
  const Frame from = robot.tip(kStart);
  Frame to = from;
  to.p += Vec3(0, 40, 0);
  const auto frames = robot.frames(solve_ik(robot, to, kStart).joints);
  // A plate beside the forearm's outer half (link 4's capsule), 6 mm from its side.
  const Vec3 a = frames[4] * Vec3(0, -290, 0), b = frames[4] * Vec3(0, -40, 0);
  const Vec3 axis = (b - a).normalized(), out = axis.cross(Vec3::UnitZ()).normalized();
  const Obstacle plate{"web", plate_along(axis, out, a + 0.75 * (b - a) + (25 + 6 + 6) * out, Vec3(100, 12, 100))};
  const auto whole = whole_path_of(robot, {plate}, kStart, [&](PathSimulator& s) {
    return s.linear_move(to, 20, std::nullopt, false);
  });
  const MoveReport& nominal = whole.first;
  const std::vector<MoveEnd>& ends = whole.second;
  ASSERT_TRUE(nominal.ok()) << nominal.fault->describe();
  ASSERT_EQ(nominal.nearest.part, "link 4");
  ASSERT_NEAR(nominal.nearest.mm, 6, 0.01);
  SimulationLimits limits;
  limits.whole_path = false;
  int refused = 0;
  for (const Displacement& d : placement_samples(Placement{})) {
    const Kinematics moved(displaced(model, d));
    // Touched: the displaced arm starts with its tip where the whole path's did.
    const Joints start = solve_ik(moved, from, kStart).joints;
    auto run = [&](bool compared) {
      PathSimulator sim(moved, {plate}, limits);
      if (compared) sim.compare_to(&ends);
      sim.place(start);
      return sim.linear_move(to, 20, std::nullopt, false);
    };
    const MoveReport alone = run(false), compared = run(true);
    ASSERT_EQ(compared.ok(), alone.ok()) << d.offset_mm.transpose() << ", " << d.turn_rad;
    if (alone.ok()) continue;
    ++refused;
    EXPECT_EQ(alone.fault->contact.part, "link 4");
    EXPECT_EQ(compared.fault->describe(), alone.fault->describe());
  }
  EXPECT_EQ(refused, 9) << "of the 24 displacements, the ones that bring the forearm within 5 mm";
}

// A weave is sampled where its offset and its rate peak: the tip reaches each side of the
// seam, and a joint too fast for the weave is found at the rate it turns at its crossing.
TEST(Simulator, AWeaveIsSampledAtItsExtremesAndItsRateAtItsCrossings) {
  RobotModel model = paper_mini6();
  const Kinematics free(model);
  const Joints from_q = joints_deg(0, -20, 40, 0, 30, 0);
  const Frame from = free.tip(from_q);
  Frame to = from;
  to.p += Vec3(0, 30, 0);
  const Weave weave{6, 3};
  const double speed = 5;
  // The path as the controller runs it, and the joints there by the IK, to differentiate.
  const double duration = 30 / speed;
  const Vec3 along = Vec3::UnitY(), side = along.cross(from.R.col(2)).normalized();
  auto pose = [&](double t) {
    Frame f = from;
    f.p += speed * t * along + 0.5 * weave.width_mm * std::sin(2 * kPi * weave.frequency_hz * t) * side;
    return f;
  };
  std::vector<PathSample> trace;
  PathSimulator sim(free, {});
  sim.record(&trace);
  sim.place(from_q);
  ASSERT_TRUE(sim.linear_move(to, speed, weave, true).ok());
  double widest = 0;
  for (const PathSample& s : trace) widest = std::max(widest, std::abs((s.tip.p - from.p).dot(side)));
  EXPECT_NEAR(widest, 3, 1e-9) << "a sample at the weave's extreme";
  // The peak rate of each joint over the move, by central differences of the IK every 1/200 s.
  Joints peak = Joints::Zero();
  Joints seed = from_q;
  for (double t = 0.005; t < duration - 0.005; t += 0.005) {
    const IkResult before = solve_ik(free, pose(t - 1e-4), seed), after = solve_ik(free, pose(t + 1e-4), seed);
    ASSERT_TRUE(before.ok() && after.ok());
    peak = peak.cwiseMax(((after.joints - before.joints) / 2e-4).cwiseAbs());
    seed = after.joints;
  }
  const int joint = [&] {
    Eigen::Index i;
    peak.maxCoeff(&i);
    return static_cast<int>(i);
  }();
  // Held just under that peak, the joint is too fast, at the rate it peaks at.
  model.max_speed[joint] = 0.98 * peak[joint];
  const Kinematics limited(model);
  PathSimulator slow(limited, {});
  slow.place(from_q);
  const MoveReport r = slow.linear_move(to, speed, weave, true);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.fault->kind, PathFaultKind::kJointSpeed);
  EXPECT_EQ(r.fault->joint, joint);
  EXPECT_NEAR(r.fault->value, peak[joint], 0.005 * peak[joint]);
  // At a crossing of the seam.
  const double quarters = r.fault->fraction * duration * 4 * weave.frequency_hz;
  EXPECT_NEAR(quarters, 2 * std::round(quarters / 2), 1e-6);
}

TEST(Simulator, AWeaveOfMorePeriodsThanTheSimulationFollowsIsRefusedBeforeItsFirst) {
  const Kinematics robot(paper_mini6());
  Frame to = robot.tip(kStart);
  to.p += Vec3(0, 30, 0);
  // 30 mm at 0.001 mm/s: 30 000 s, a 2 Hz weave's 60 000 periods.
  PathSimulator sim(robot, {});
  sim.place(kStart);
  const MoveReport r = sim.linear_move(to, 0.001, Weave{4, 2}, true);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.fault->describe(), "the weave swings 60000 times in the move, more than the 10000 the simulation follows");
  EXPECT_EQ(r.fault->fraction, 0);
  EXPECT_EQ(r.samples, 0) << "no sample taken";
  // Held to 50 periods: 30 mm at 1 mm/s swings 60 times, refused; at 2 mm/s 30, followed.
  SimulationLimits limits;
  limits.most_weave_periods = 50;
  PathSimulator held(robot, {}, limits);
  held.place(kStart);
  EXPECT_EQ(held.linear_move(to, 1, Weave{4, 2}, true).fault->kind, PathFaultKind::kWeaveTooLong);
  EXPECT_TRUE(held.linear_move(to, 2, Weave{4, 2}, true).ok());
}

TEST(Simulator, AWeaveFarFromAFaultIsSampledAPeriodAStepAndNearOneEveryPeriod) {
  RobotModel model = paper_mini6();
  const Kinematics free(model);
  // Across the arm's reach, 40 mm, the wrist nearest the base's axis halfway: the shoulder and
  // the elbow turn one way and back, their extremes within the move.
  Frame from = free.tip(kStart), to = from;
  const auto frames = free.frames(kStart);
  const Vec3 radial = frames[5].p - frames[0].p;  // from the base's axis to the wrist
  const Vec3 along = Vec3(-radial.y(), radial.x(), 0).normalized();
  from.p -= 20 * along;
  to.p += 20 * along;
  const IkResult start = solve_ik(free, from, kStart);
  ASSERT_TRUE(start.ok());
  const Weave weave{4, 2};
  const double speed = 2;  // 20 s: 40 periods, 160 quarters
  PathSimulator sim(free, {});
  sim.place(start.joints);
  const MoveReport r = sim.linear_move(to, speed, weave, true);
  ASSERT_TRUE(r.ok()) << r.fault->describe();
  EXPECT_LT(r.samples, 120) << "periods jumped over: 160 quarters";
  // The joints at every quarter, as the controller passes them.
  const double duration = 40 / speed;
  const Vec3 side = along.cross(from.R.col(2)).normalized();
  std::vector<Joints> quarters;
  Joints seed = start.joints;
  for (int k = 1; k <= 160; ++k) {
    const double t = k * duration / 160;
    Frame f = from;
    f.p += speed * t * along + 0.5 * weave.width_mm * std::sin(2 * kPi * weave.frequency_hz * t) * side;
    const IkResult ik = solve_ik(free, f, seed);
    ASSERT_TRUE(ik.ok());
    quarters.push_back(seed = ik.joints);
  }
  // A joint whose highest or lowest is in the middle half of the move, held to a limit just
  // inside it: a jump over that period would pass it unsampled.
  int joint = -1, extreme_at = -1;
  double sign = 1;  // +1: its highest, -1: its lowest
  for (int i = 0; i < kAxes && joint < 0; ++i) {
    for (double direction : {1.0, -1.0}) {
      int at = 0;
      for (int k = 0; k < 160; ++k) {
        if (direction * quarters[k][i] > direction * quarters[at][i]) at = k;
      }
      if (at >= 40 && at < 120 && joint < 0) {
        joint = i;
        extreme_at = at;
        sign = direction;
      }
    }
  }
  ASSERT_GE(joint, 0);
  const double limit = quarters[extreme_at][joint] - sign * deg(0.001);
  (sign > 0 ? model.limits[joint].max : model.limits[joint].min) = limit;
  int first_beyond = 0;
  while (sign * quarters[first_beyond][joint] <= sign * limit) ++first_beyond;
  const Kinematics limited(model);
  PathSimulator held(limited, {});
  held.place(start.joints);
  const MoveReport beyond = held.linear_move(to, speed, weave, true);
  ASSERT_FALSE(beyond.ok());
  EXPECT_EQ(beyond.fault->kind, PathFaultKind::kJointLimit);
  EXPECT_EQ(beyond.fault->joint, joint);
  // Where it first goes beyond: within the quarter before the first one found beyond.
  EXPECT_LE(beyond.fault->fraction, (first_beyond + 1) / 160.0 + 1e-9);
  EXPECT_GE(beyond.fault->fraction, first_beyond / 160.0);
}

// A weave's jumps keep the clearance: posts beside the seam halfway along, which only the
// weave's extremes there come nearer than the clearance to (its crossings keep clear of them),
// stop it there.
TEST(Simulator, AWeaveJumpsNoPeriodThatComesTooNear) {
  RobotModel model = paper_mini6();
  model.volume.torch = {{{0, 0, 0}, {0, 0, -300}, 10}};
  const Kinematics robot(model);
  const Frame from = robot.tip(kStart);
  // Across the torch's axis, in the arm's plane (its joints turn little along it).
  const Vec3 z = from.R.col(2), along = Vec3::UnitX().cross(z).normalized(), side = along.cross(z).normalized();
  Frame to = from;
  to.p += 40 * along;
  const Weave weave{4, 2};  // 40 periods at 2 mm/s; the torch swings 2 mm to each side
  PathSimulator free(robot, {});
  free.place(kStart);
  const MoveReport clear = free.linear_move(to, 2, weave, false);
  ASSERT_TRUE(clear.ok()) << clear.fault->describe();
  ASSERT_LT(clear.samples, 80) << "periods jumped over";
  // Each post's face 16.5 mm off the seam, 1 mm along it (19.5 to 20.5 mm), along the torch 40
  // to 80 mm from the tip: 6.5 mm from the torch (10 mm of radius) at the crossings, 4.5 mm at
  // the extremes.
  std::vector<Obstacle> posts;
  for (double sign : {-1.0, 1.0}) {
    Frame pose;
    pose.R.col(0) = side;
    pose.R.col(1) = along;
    pose.R.col(2) = z;
    pose.p = from.p + 20 * along - 60 * z + sign * 17 * side;
    posts.push_back({sign < 0 ? "post A" : "post B", Box{pose, Vec3(1, 1, 40)}});
  }
  PathSimulator sim(robot, posts);
  sim.place(kStart);
  const MoveReport r = sim.linear_move(to, 2, weave, false);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.fault->kind, PathFaultKind::kCollision);
  EXPECT_EQ(r.fault->contact.part, "torch");
  // Where an extreme first comes within 5 mm: the torch's round side 14.5 mm off the post's face
  // laterally, 3.84 mm before it along the seam (15.7 mm of the 40), the period's extreme after.
  EXPECT_GT(r.fault->fraction, 15.6 / 40) << r.fault->describe();
  EXPECT_LT(r.fault->fraction, 16.7 / 40) << r.fault->describe();
  EXPECT_LT(r.fault->value, 5);
  EXPECT_GT(r.fault->value, 5 - 0.02) << "found where it first comes nearer than the clearance";
}

}  // namespace
}  // namespace weldc
