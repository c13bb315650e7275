// The standard library's vendor arms against their makers' published geometry and their
// controllers' conventions, tested by what physically moves rather than by the formulas.
//
// Each arm's URDF is written below from its ROS-Industrial support package (the numbers only:
// joint origins, axes), read by kdl_parser and moved by Orocos KDL: an implementation outside
// weldc. Joint values are the pendant's; the URDF's are what ROS-Industrial's driver for that
// controller turns them into (its own, published conversion).
#include <cmath>
#include <filesystem>
#include <functional>
#include <random>
#include <fstream>
#include <regex>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include <nlohmann/json.hpp>

#include "compiler/build/build.h"
#include "compiler/front/workspace.h"
#include "compiler/sema/robots.h"
#include "tests/kdl_frames.h"
#include "tests/test_files.h"
#include "tests/vendor_urdfs.h"
#include "weldc/runtime/kinematics.h"

namespace weldc {
namespace {


// ROS-Industrial's fanuc_driver: the URDF's J3 is the pendant's J3 plus J2 (the J2/J3
// interaction; fanuc_experimental#17: pendant J3 -33.342 deg read as URDF J3 - J2).
KDL::JntArray fanuc_urdf_joints(const Joints& pendant) {
  KDL::JntArray q(kAxes);
  for (int i = 0; i < kAxes; ++i) q(i) = pendant[i];
  q(2) = pendant[2] + pendant[1];
  return q;
}

RobotModel stdlib_robot(const std::string& name) {
  Diagnostics diags;
  Workspace ws(diags, {WELDC_SOURCE_DIR "/stdlib"});
  const std::optional<RobotModel> robot = robot_from_argument(ws, name);
  EXPECT_TRUE(robot) << name;
  return robot.value_or(RobotModel{});
}

// The arm alone: its flange frame in its base frame, neither placed nor holding a torch.
RobotModel bare(RobotModel robot) {
  robot.base = {};
  robot.tool = {};
  return robot;
}

KDL::Chain chain_of(const char* urdf, const std::string& tip) {
  KDL::Tree tree;
  EXPECT_TRUE(kdl_parser::treeFromString(urdf, tree));
  KDL::Chain chain;
  EXPECT_TRUE(tree.getChain("base_link", tip, chain));
  return chain;
}

// Pendant joint values spread over the arm's ranges.
Joints random_pendant_joints(const RobotModel& robot, std::mt19937_64& random) {
  Joints c;
  for (int i = 0; i < kAxes; ++i) {
    c[i] = std::uniform_real_distribution<double>(robot.limits[i].min, robot.limits[i].max)(random);
  }
  return c;
}

// The faceplate frame in tool0's: z out of the flange (tool0's x), x up with every joint at 0.
Eigen::Matrix3d faceplate_in_tool0() {
  Eigen::Matrix3d R;
  R << 0, 0, 1,  //
      0, -1, 0,  //
      1, 0, 0;
  return R;
}

// Over 10 000 pendant positions within the arm's ranges: KDL moving `urdf` (to link `tip`) by
// the URDF's joints for them (`urdf_joints`) puts the tip link, turned by `flange_in_tip`, where
// weldc puts frame 6: to 1e-9 m and 1e-12 in rotation.
void expect_flange_where_the_urdf_puts_it(const RobotModel& robot, const char* urdf, const std::string& tip,
                                          const std::function<KDL::JntArray(const Joints&)>& urdf_joints,
                                          const Eigen::Matrix3d& flange_in_tip, unsigned seed) {
  const Kinematics weldc(robot);
  const KDL::Chain chain = chain_of(urdf, tip);
  KDL::ChainFkSolverPos_recursive kdl(chain);
  std::mt19937_64 random(seed);
  double worst_mm = 0, worst_rotation = 0;
  for (int n = 0; n < 10000; ++n) {
    const Joints pendant = random_pendant_joints(robot, random);
    KDL::Frame at;
    ASSERT_GE(kdl.JntToCart(urdf_joints(pendant), at), 0);
    const Frame flange = weldc.tip(robot.controller.to_model(pendant));
    const Frame link = frame_of(at);
    worst_mm = std::max(worst_mm, (flange.p - link.p).norm());
    worst_rotation = std::max(worst_rotation, (flange.R - link.R * flange_in_tip).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst_mm, 1e-6);  // 1e-9 m
  EXPECT_LT(worst_rotation, 1e-12);
}

// The model's flange frame is FANUC's faceplate frame and its joints are the pendant's: KDL
// moving the URDF by the driver's joints puts tool0 where weldc puts frame 6, over 10 000
// pendant positions. tool0's x axis points out of the flange, the faceplate's z does; the
// faceplate's x points up with every joint at 0 (W, P, R = 180, -90, 0 deg on the pendant), so
// the faceplate is tool0 turned by a fixed rotation.
TEST(FanucM10ia, PendantJointsPutTheFlangeWhereTheRosIndustrialUrdfDoes) {
  expect_flange_where_the_urdf_puts_it(bare(stdlib_robot("fanuc_m10ia")), vendor_urdfs::kM10iaUrdf, "tool0",
                                       fanuc_urdf_joints, faceplate_in_tool0(), 186);
}

// The TP jobs of the second example block, read as the controller reads them: each position's
// J1..J6 are the pendant's; ROS-Industrial's driver turns them into the URDF's joints, KDL moves
// the URDF, and the faceplate, the robot's base in [W] and its tool put the torch tip there. It
// must be where weldc meant it (index.json's pose), within the tip tolerance: written in the
// model's J3 (as before this convention), the tip landed 0.65 to 1.16 m off. The arm is the
// nominal model, whose geometry is the URDF's.
TEST(FanucM10ia, TpJobsReadByTheControllerPutTheTipWhereWeldcMeantIt) {
  namespace fs = std::filesystem;
  const fs::path root = testing_files::scratch("weldc-vendor-arms");
  std::string block = testing_files::read(WELDC_SOURCE_DIR "/examples/blocks/B22P.weld");
  block = std::regex_replace(block, std::regex(R"(import "systems/m10ia01.weld")"), "import robots/fanuc_m10ia");
  block = std::regex_replace(block, std::regex(R"(import "systems/(ur10e01|ma1440_01).weld"\n)"), "");
  block = std::regex_replace(block, std::regex(R"(  section [^\n]* robot (ur10e01|ma1440_01)\n)"), "");
  block = std::regex_replace(block, std::regex("robot m10ia01"), "robot fanuc_m10ia");
  {
    std::ofstream file(root / "B22P.weld");
    file << block;
  }
  CompileOptions options;
  options.out_dir = (root / "out").string();
  options.common.stdlib = {WELDC_SOURCE_DIR "/stdlib"};
  options.targets = {"tp"};
  options.simulate = false;
  std::ostringstream out, err;
  run_compile({(root / "B22P.weld").string()}, options, out, err);
  const nlohmann::json index = nlohmann::json::parse(testing_files::read(root / "out/B22P/index.json"));

  const RobotModel robot = stdlib_robot("fanuc_m10ia");
  const Frame base = frame_from(robot.base), tool = frame_from(robot.tool);
  const KDL::Chain chain = chain_of(vendor_urdfs::kM10iaUrdf, "tool0");
  KDL::ChainFkSolverPos_recursive kdl(chain);
  const std::regex position(R"re(P\[\d+:"(T\d+)"\]\{[^}]*?J1=\s*(\S+) deg,\s*J2=\s*(\S+) deg,\s*J3=\s*(\S+) deg,\s*J4=\s*(\S+) deg,\s*J5=\s*(\S+) deg,\s*J6=\s*(\S+) deg)re");
  int points = 0;
  double worst_mm = 0, worst_rad = 0;
  for (const nlohmann::json& job : index["jobs"]) {
    std::map<std::string, XyzZyx> meant;
    for (const nlohmann::json& p : job["points"]) {
      const auto& v = p["pose"];
      meant[p["name"]] = {v[0], v[1], v[2], deg(v[3].get<double>()), deg(v[4].get<double>()), deg(v[5].get<double>())};
    }
    const std::string text = testing_files::read(root / "out/B22P" / job["files"][0].get<std::string>());
    for (auto it = std::sregex_iterator(text.begin(), text.end(), position); it != std::sregex_iterator(); ++it) {
      Joints pendant;
      for (int i = 0; i < kAxes; ++i) pendant[i] = deg(std::stod((*it)[i + 2]));
      KDL::Frame tool0;
      ASSERT_GE(kdl.JntToCart(fanuc_urdf_joints(pendant), tool0), 0);
      Frame flange = frame_of(tool0);
      flange.R = flange.R * faceplate_in_tool0();
      const Frame tip = base * flange * tool;
      const Frame target = frame_from(meant.at((*it)[1]));
      worst_mm = std::max(worst_mm, (tip.p - target.p).norm());
      worst_rad = std::max(worst_rad, Eigen::AngleAxisd(tip.R * target.R.transpose()).angle());
      ++points;
    }
  }
  EXPECT_EQ(index["jobs"].size(), 62u) << "every section of frames 53 and 54";
  EXPECT_GT(points, 400);
  EXPECT_LT(worst_mm, 0.05);
  EXPECT_LT(worst_rad, 1e-4);
  std::cout << fmt::format("{} positions of {} TP jobs: the tip within {:.4f} mm and {:.6f} deg of weldc's target\n", points,
                           index["jobs"].size(), worst_mm, to_deg(worst_rad));
}

// The forearm's elevation: the angle to the floor of the line from joint 3 to the wrist centre.
double forearm_elevation(const Kinematics& arm, const Joints& q) {
  const auto frames = arm.frames(q);
  const Vec3 forearm = frames[4].p - frames[3].p;  // along joint 4's axis, to the wrist centre
  return std::atan2(forearm.z(), std::hypot(forearm.x(), forearm.y()));
}

// FANUC's J2/J3 interaction, as a person at the pendant sees it: jogging J2 with J3 held leaves
// the forearm's angle to the floor as it was (the upper arm leans, the forearm stays level);
// jogging J3 raises the forearm by as much as J3 turns, J2 moves the wrist forward.
TEST(FanucM10ia, J2JoggedWithJ3HeldLeavesTheForearmsAngleToTheFloor) {
  const RobotModel robot = bare(stdlib_robot("fanuc_m10ia"));
  const Kinematics arm(robot);
  std::mt19937_64 random(290);
  for (int n = 0; n < 1000; ++n) {
    Joints pendant = random_pendant_joints(robot, random);
    pendant[1] = std::clamp(pendant[1], deg(-80), deg(150));
    pendant[2] = std::clamp(pendant[2], deg(-80), deg(80));
    const double before = forearm_elevation(arm, robot.controller.to_model(pendant));
    Joints j2 = pendant;
    j2[1] += deg(10);
    EXPECT_NEAR(forearm_elevation(arm, robot.controller.to_model(j2)), before, 1e-12) << n;
    Joints j3 = pendant;
    j3[2] += deg(5);
    EXPECT_NEAR(forearm_elevation(arm, robot.controller.to_model(j3)), before + deg(5), 1e-12) << n;
  }
  // With all joints at 0 the upper arm stands upright and the forearm points forward, level;
  // J2 positive leans the arm forward: the wrist centre moves away from the robot.
  const auto zero = arm.frames(robot.controller.to_model(Joints::Zero()));
  EXPECT_NEAR(zero[1].p.x(), 150, 1e-9);
  EXPECT_NEAR(zero[2].p.z(), 1050, 1e-9);
  EXPECT_NEAR(zero[4].p.x(), 790, 1e-9);
  EXPECT_NEAR(zero[4].p.z(), 1250, 1e-9);
  Joints forward = Joints::Zero();
  forward[1] = deg(10);
  EXPECT_GT(arm.frames(robot.controller.to_model(forward))[4].p.x(), zero[4].p.x() + 100);
}

// Universal Robots' DH table for the UR10e (m, rad), as its maker publishes it, built into a
// chain by KDL's own DH frames (Rotz(theta) Transz(d) Transx(a) Rotx(alpha)).
KDL::Chain ur10e_dh_chain() {
  const double a[kAxes] = {0, -0.6127, -0.57155, 0, 0, 0};
  const double d[kAxes] = {0.1807, 0, 0, 0.17415, 0.11985, 0.11655};
  const double alpha[kAxes] = {kPi / 2, 0, 0, kPi / 2, -kPi / 2, 0};
  KDL::Chain chain;
  for (int i = 0; i < kAxes; ++i) {
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(a[i], alpha[i], d[i], 0)));
  }
  return chain;
}

// The UR10e's joints are its controller's as the DH table counts them: KDL moving the maker's
// DH chain puts the flange where weldc does, over 10 000 joint vectors, orientation included.
TEST(Ur10e, JointsPutTheFlangeWhereUniversalRobotsDhTableDoes) {
  const RobotModel robot = bare(stdlib_robot("ur10e"));
  ASSERT_TRUE(robot.controller.identity());
  const Kinematics weldc(robot);
  const KDL::Chain chain = ur10e_dh_chain();
  KDL::ChainFkSolverPos_recursive kdl(chain);
  std::mt19937_64 random(265);
  double worst_mm = 0, worst_rotation = 0;
  for (int n = 0; n < 10000; ++n) {
    const Joints q = random_pendant_joints(robot, random);
    KDL::JntArray joints(kAxes);
    for (int i = 0; i < kAxes; ++i) joints(i) = q[i];
    KDL::Frame flange;
    ASSERT_GE(kdl.JntToCart(joints, flange), 0);
    const Frame mine = weldc.tip(q);
    for (int r = 0; r < 3; ++r) {
      worst_mm = std::max(worst_mm, std::abs(mine.p[r] - flange.p(r) * 1000));
      for (int c = 0; c < 3; ++c) worst_rotation = std::max(worst_rotation, std::abs(mine.R(r, c) - flange.M(r, c)));
    }
  }
  EXPECT_LT(worst_mm, 1e-6);
  EXPECT_LT(worst_rotation, 1e-12);
}

// The arm upright, as Universal Robots' manual shows it (shoulder and wrist 1 at -90 deg): the
// upper arm and the forearm stand in line above the shoulder, wrist 1's axis at d1 + |a2| + |a3|.
TEST(Ur10e, UprightPostureStandsTheArmAboveTheShoulder) {
  const RobotModel robot = bare(stdlib_robot("ur10e"));
  const auto frames = Kinematics(robot).frames(joints_deg(0, -90, 0, -90, 0, 0));
  EXPECT_NEAR(frames[3].p.z(), 180.7 + 612.7 + 571.55, 1e-9);
  EXPECT_NEAR(std::hypot(frames[3].p.x(), frames[3].p.y()), 0, 1e-9);
}

// The MA1440's frame 6 is its tool flange frame (z out of the flange, x up with every axis at 0):
// the URDF's link_t (z into the flange) turned half a turn about its x.
Eigen::Matrix3d flange_in_link_t() { return rot_x(kPi); }

// The model's joints are the URDF's (the controller's) and its flange frame link_t's turned: KDL
// moving the ROS-Industrial URDF puts link_t where weldc puts frame 6, over 10 000 positions.
TEST(YaskawaMa1440, PendantJointsPutTheFlangeWhereTheRosIndustrialUrdfDoes) {
  const RobotModel robot = bare(stdlib_robot("yaskawa_ma1440"));
  const Kinematics weldc(robot);
  // Its controller's values are the URDF's joints.
  auto as_urdf = [](const Joints& pendant) {
    KDL::JntArray q(kAxes);
    for (int i = 0; i < kAxes; ++i) q(i) = pendant[i];
    return q;
  };
  expect_flange_where_the_urdf_puts_it(robot, vendor_urdfs::kMa1440Urdf, "link_t", as_urdf, flange_in_link_t(), 1440);
  // With every axis at 0 the flange's z points forward, its x up.
  const Frame at_zero = weldc.tip(Joints::Zero());
  EXPECT_LT((at_zero.R.col(2) - Vec3::UnitX()).norm(), 1e-12);
  EXPECT_LT((at_zero.R.col(0) - Vec3::UnitZ()).norm(), 1e-12);
  // L positive leans the arm forward, U positive raises the upper arm, B positive lifts the wrist.
  const Kinematics arm(robot);
  const Vec3 zero = arm.frames(Joints::Zero())[4].p;
  EXPECT_GT(arm.frames(robot.controller.to_model(joints_deg(0, 20, 0, 0, 0, 0)))[4].p.x(), zero.x() + 100);
  EXPECT_GT(arm.frames(robot.controller.to_model(joints_deg(0, 0, 20, 0, 0, 0)))[4].p.z(), zero.z() + 100);
  EXPECT_GT(arm.tip(robot.controller.to_model(joints_deg(0, 0, 0, 0, 20, 0))).p.z(), arm.tip(Joints::Zero()).p.z() + 10);
}

// The INFORM jobs of the MA1440's sections, read as its controller reads them: each position's
// pulses, less the axis's zero and over its pulses per degree (signed), are the pendant's
// degrees; KDL moves the URDF by them, and the flange, the base and the tool put the torch tip
// where weldc meant it. The unit is the nominal arm with ma1440_01's encoders.
TEST(YaskawaMa1440, InformJobsReadByTheControllerPutTheTipWhereWeldcMeantIt) {
  namespace fs = std::filesystem;
  const fs::path root = testing_files::scratch("weldc-vendor-arms");
  std::string block = testing_files::read(WELDC_SOURCE_DIR "/examples/blocks/B22P.weld");
  block = std::regex_replace(block, std::regex(R"(import "systems/(m10ia01|ur10e01).weld"\n)"), "");
  block = std::regex_replace(block, std::regex(R"(  section [^\n]* robot (m10ia01|ur10e01)\n)"), "");
  block = std::regex_replace(block, std::regex(R"(import "systems/ma1440_01.weld")"), R"(import "nominal.weld")");
  block = std::regex_replace(block, std::regex("robot ma1440_01"), "robot ma1440_nominal");
  const double per_degree[kAxes] = {1341.54, 1341.54, -1341.54, 728.18, 728.18, 365.79};
  const double zero[kAxes] = {0, 1024, -2048, 0, 512, 0};
  std::string nominal = "import robots/yaskawa_ma1440\n\nsystem ma1440_nominal : yaskawa_ma1440 calibrated 2026-12-03 from \"test\" {\n";
  for (int i = 0; i < kAxes; ++i) {
    nominal += fmt::format("  joint {} {{ pulses_per_degree = {}, zero_pulse = {} }}\n", i + 1, per_degree[i], zero[i]);
  }
  nominal += "}\n";
  std::ofstream(root / "B22P.weld") << block;
  std::ofstream(root / "nominal.weld") << nominal;
  CompileOptions options;
  options.out_dir = (root / "out").string();
  options.common.stdlib = {WELDC_SOURCE_DIR "/stdlib"};
  options.targets = {"inform"};
  options.simulate = false;
  std::ostringstream out, err;
  run_compile({(root / "B22P.weld").string()}, options, out, err);
  const nlohmann::json index = nlohmann::json::parse(testing_files::read(root / "out/B22P/index.json"));
  EXPECT_EQ(index["jobs"].size(), 62u) << err.str();

  const RobotModel robot = stdlib_robot("yaskawa_ma1440");
  const Frame base = frame_from(robot.base), tool = frame_from(robot.tool);
  const KDL::Chain chain = chain_of(vendor_urdfs::kMa1440Urdf, "link_t");
  KDL::ChainFkSolverPos_recursive kdl(chain);
  const std::regex position(R"(\nC(\d{5})=(-?\d+),(-?\d+),(-?\d+),(-?\d+),(-?\d+),(-?\d+))");
  int points = 0;
  double worst_mm = 0;
  for (const nlohmann::json& job : index["jobs"]) {
    const std::string text = testing_files::read(root / "out/B22P" / job["files"][0].get<std::string>());
    for (auto it = std::sregex_iterator(text.begin(), text.end(), position); it != std::sregex_iterator(); ++it) {
      const auto& p = job["points"][std::stoi((*it)[1])]["pose"];
      KDL::JntArray q(kAxes);
      for (int i = 0; i < kAxes; ++i) q(i) = deg((std::stod((*it)[i + 2]) - zero[i]) / per_degree[i]);
      KDL::Frame link_t;
      ASSERT_GE(kdl.JntToCart(q, link_t), 0);
      Frame flange = frame_of(link_t);
      flange.R = flange.R * flange_in_link_t();
      const Vec3 tip = (base * flange * tool).p;
      worst_mm = std::max(worst_mm, (tip - Vec3(p[0], p[1], p[2])).norm());
      ++points;
    }
  }
  EXPECT_GT(points, 400);
  EXPECT_LT(worst_mm, 0.05);
  std::cout << fmt::format("{} positions of {} INFORM jobs: the tip within {:.4f} mm of weldc's target\n", points,
                           index["jobs"].size(), worst_mm);
}

}  // namespace
}  // namespace weldc
