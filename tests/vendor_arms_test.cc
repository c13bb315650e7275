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
  std::cout << fmt::format("{}: over 10 000 positions the flange within {:.1e} mm and {:.1e} in rotation of KDL's\n",
                           robot.name, worst_mm, worst_rotation);
}

// The model's flange frame is FANUC's faceplate frame and its joints are the pendant's: KDL
// moving the URDF by the driver's joints puts tool0 where weldc puts frame 6, over 10 000
// pendant positions. tool0's x axis points out of the flange, the faceplate's z does; the
// faceplate's x points up with every joint at 0 (W, P, R = 180, -90, 0 deg on the pendant), so
// the faceplate is tool0 turned by a fixed rotation.
TEST(FanucM10ia, PendantJointsPutTheFlangeWhereTheRosIndustrialUrdfDoes) {
  expect_flange_where_the_urdf_puts_it(bare(stdlib_robot("fanuc_m10ia")), vendor_urdfs::m10ia_urdf().c_str(), "tool0",
                                       fanuc_urdf_joints, faceplate_in_tool0(), 186);
}

// B22P with only the sections `system` welds, its import replaced by `import_line` and its name
// by `robot` (a nominal arm, whose geometry is the URDF's), compiled to `target` under `root`:
// the block's index.json.
nlohmann::json compile_one_arm(const std::filesystem::path& root, const std::string& system, const std::string& import_line,
                               const std::string& robot, const std::string& target) {
  std::istringstream in(testing_files::read(WELDC_SOURCE_DIR "/examples/blocks/B22P.weld"));
  const std::regex import_of(R"(import "systems/(\w+)\.weld")"), section_of(R"(  section .* robot (\w+)( cell \w+)?)");
  std::string block, line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_match(line, m, import_of)) {
      if (m[1] == system) block += import_line + "\n";
      continue;
    }
    if (std::regex_match(line, m, section_of)) {
      if (m[1] != system) continue;
      line = line.substr(0, m.position(1)) + robot + m[2].str();
    }
    block += line + "\n";
  }
  std::ofstream(root / "B22P.weld") << block;
  CompileOptions options;
  options.out_dir = (root / "out").string();
  options.common.stdlib = {WELDC_SOURCE_DIR "/stdlib"};
  options.targets = {target};
  options.simulate = false;
  std::ostringstream out, err;
  run_compile({(root / "B22P.weld").string()}, options, out, err);
  const nlohmann::json index = nlohmann::json::parse(testing_files::read(root / "out/B22P/index.json"));
  EXPECT_EQ(index["jobs"].size(), 62u) << "every section of the arm's two frames\n" << err.str();
  return index;
}

// How a controller reads a job's file: each position's point name and the joints it moves to,
// as its pendant shows them.
using PositionsOf = std::function<std::vector<std::pair<std::string, Joints>>(const std::string& text, const nlohmann::json& job)>;

// A position of every match of `position` in a file: the point's name in group 1, the pendant's
// six joints in degrees in groups 2 to 7.
PositionsOf positions_in_degrees(const std::string& position) {
  return [position = std::regex(position)](const std::string& text, const nlohmann::json&) {
    std::vector<std::pair<std::string, Joints>> found;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), position); it != std::sregex_iterator(); ++it) {
      Joints pendant;
      for (int i = 0; i < kAxes; ++i) pendant[i] = deg(std::stod((*it)[i + 2]));
      found.emplace_back((*it)[1], pendant);
    }
    return found;
  };
}

// Every job of `index` read as `arm`'s controller reads it: each position's pendant joints turned
// into the URDF's by `urdf_joints`, KDL moving `urdf` to link `tip`, turned by `flange_in_tip`,
// placed by the robot's base and tool. The torch tip must be where weldc meant it (index.json's
// pose) within the tip tolerance. Written in the model's joints where the controller's differ,
// the FANUC's tip landed 0.65 to 1.16 m off.
void expect_the_controller_puts_the_tip_where_weldc_meant(const nlohmann::json& index, const std::filesystem::path& folder,
                                                         const std::string& arm, const PositionsOf& positions_of,
                                                         const char* urdf, const std::string& tip,
                                                         const std::function<KDL::JntArray(const Joints&)>& urdf_joints,
                                                         const Eigen::Matrix3d& flange_in_tip) {
  const RobotModel robot = stdlib_robot(arm);
  const Frame base = frame_from(robot.base), tool = frame_from(robot.tool);
  const KDL::Chain chain = chain_of(urdf, tip);  // the solver keeps a reference to it
  KDL::ChainFkSolverPos_recursive kdl(chain);
  int points = 0;
  double worst_mm = 0, worst_rad = 0;
  for (const nlohmann::json& job : index["jobs"]) {
    std::map<std::string, XyzZyx> meant;
    for (const nlohmann::json& p : job["points"]) {
      const auto& v = p["pose"];
      meant[p["name"]] = {v[0], v[1], v[2], deg(v[3].get<double>()), deg(v[4].get<double>()), deg(v[5].get<double>())};
    }
    for (const auto& [name, pendant] : positions_of(testing_files::read(folder / job["files"][0].get<std::string>()), job)) {
      KDL::Frame at;
      ASSERT_GE(kdl.JntToCart(urdf_joints(pendant), at), 0);
      Frame flange = frame_of(at);
      flange.R = flange.R * flange_in_tip;
      const Frame reached = base * flange * tool;
      const Frame target = frame_from(meant.at(name));
      worst_mm = std::max(worst_mm, (reached.p - target.p).norm());
      worst_rad = std::max(worst_rad, Eigen::AngleAxisd(reached.R * target.R.transpose()).angle());
      ++points;
    }
  }
  EXPECT_GT(points, 400);
  EXPECT_LT(worst_mm, 0.05);
  EXPECT_LT(worst_rad, 1e-4);
  std::cout << fmt::format("{}: {} positions of {} jobs: the tip within {:.4f} mm and {:.6f} deg of weldc's target\n", arm,
                           points, index["jobs"].size(), worst_mm, to_deg(worst_rad));
}

// The URDF's joints are the pendant's, as they stand.
KDL::JntArray as_they_stand(const Joints& pendant) {
  KDL::JntArray q(kAxes);
  for (int i = 0; i < kAxes; ++i) q(i) = pendant[i];
  return q;
}

// The TP jobs of the second example block's FANUC sections, read as the controller reads them:
// each position's J1..J6 are the pendant's; ROS-Industrial's driver turns them into the URDF's
// joints (J3 + J2), the faceplate is tool0 turned.
TEST(FanucM10ia, TpJobsReadByTheControllerPutTheTipWhereWeldcMeantIt) {
  const std::filesystem::path root = testing_files::scratch("weldc-vendor-arms");
  const nlohmann::json index = compile_one_arm(root, "m10ia01", "import robots/fanuc_m10ia", "fanuc_m10ia", "tp");
  expect_the_controller_puts_the_tip_where_weldc_meant(
      index, root / "out/B22P", "fanuc_m10ia",
      positions_in_degrees(R"re(P\[\d+:"(T\d+)"\]\{[^}]*?J1=\s*(\S+) deg,\s*J2=\s*(\S+) deg,\s*J3=\s*(\S+) deg,\s*J4=\s*(\S+) deg,\s*J5=\s*(\S+) deg,\s*J6=\s*(\S+) deg)re"),
      vendor_urdfs::m10ia_urdf().c_str(), "tool0", fanuc_urdf_joints, faceplate_in_tool0());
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
  expect_flange_where_the_urdf_puts_it(robot, vendor_urdfs::ma1440_urdf().c_str(), "link_t", as_they_stand, flange_in_link_t(), 1440);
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
// degrees, which are the URDF's joints. The unit is the nominal arm with ma1440_01's encoders.
TEST(YaskawaMa1440, InformJobsReadByTheControllerPutTheTipWhereWeldcMeantIt) {
  const std::filesystem::path root = testing_files::scratch("weldc-vendor-arms");
  const double per_degree[kAxes] = {1341.54, 1341.54, -1341.54, 728.18, 728.18, 365.79};
  const double zero[kAxes] = {0, 1024, -2048, 0, 512, 0};
  std::string nominal = "import robots/yaskawa_ma1440\n\nsystem ma1440_nominal : yaskawa_ma1440 calibrated 2026-12-03 from \"test\" {\n";
  for (int i = 0; i < kAxes; ++i) {
    nominal += fmt::format("  joint {} {{ pulses_per_degree = {}, zero_pulse = {} }}\n", i + 1, per_degree[i], zero[i]);
  }
  nominal += "}\n";
  std::ofstream(root / "nominal.weld") << nominal;
  const nlohmann::json index = compile_one_arm(root, "ma1440_01", R"(import "nominal.weld")", "ma1440_nominal", "inform");
  const std::regex position(R"(\nC(\d{5})=(-?\d+),(-?\d+),(-?\d+),(-?\d+),(-?\d+),(-?\d+))");
  auto pulses = [&](const std::string& text, const nlohmann::json& job) {
    std::vector<std::pair<std::string, Joints>> found;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), position); it != std::sregex_iterator(); ++it) {
      Joints pendant;
      for (int i = 0; i < kAxes; ++i) pendant[i] = deg((std::stod((*it)[i + 2]) - zero[i]) / per_degree[i]);
      found.emplace_back(job["points"][std::stoi((*it)[1])]["name"], pendant);
    }
    return found;
  };
  expect_the_controller_puts_the_tip_where_weldc_meant(index, root / "out/B22P", "yaskawa_ma1440", pulses,
                                                       vendor_urdfs::ma1440_urdf().c_str(), "link_t", as_they_stand,
                                                       flange_in_link_t());
}

// KUKA's $FLANGE is the URDF's tool0 and its axes are the URDF's joints: KDL moving the
// ROS-Industrial URDF by the pendant's A1..A6 puts tool0 where weldc puts the flange frame, over
// 10 000 positions.
TEST(KukaKr5Arc, PendantJointsPutTheFlangeWhereTheRosIndustrialUrdfDoes) {
  expect_flange_where_the_urdf_puts_it(bare(stdlib_robot("kuka_kr5_arc")), vendor_urdfs::kr5_arc_urdf().c_str(), "tool0",
                                       as_they_stand, Eigen::Matrix3d::Identity(), 5);
}

// KUKA's axis diagrams: A1 positive turns the arm clockwise seen from above (the robot-forum's
// "KUKA vs UR" thread: KUKA's A1 follows the left-hand rule about the vertical, on the controller
// as in simulation). HOME (A1 0, A2 -90, A3 90, A4 0, A5 0, A6 0, KSS's $H_POS) stands the upper
// arm upright and the forearm level, pointing forward; A2 positive from there leans the arm
// forward and down, A3 positive lowers the forearm.
TEST(KukaKr5Arc, A1PositiveTurnsTheArmClockwiseSeenFromAbove) {
  const RobotModel robot = bare(stdlib_robot("kuka_kr5_arc"));
  const Kinematics arm(robot);
  auto wrist = [&](double a1, double a2, double a3) {
    return arm.frames(robot.controller.to_model(joints_deg(a1, a2, a3, 0, 0, 0)))[4].p;
  };
  const Vec3 home = wrist(0, -90, 90);
  const auto frames = arm.frames(robot.controller.to_model(joints_deg(0, -90, 90, 0, 0, 0)));
  EXPECT_NEAR(frames[2].p.x(), frames[1].p.x(), 1e-9) << "the upper arm upright";
  EXPECT_NEAR(frames[2].p.z() - frames[1].p.z(), 600, 1e-9);
  EXPECT_NEAR(home.z(), frames[2].p.z() + 120, 1e-9) << "the forearm level, 120 mm above the elbow";
  EXPECT_NEAR(home.x(), 180 + 620, 1e-9) << "pointing forward";
  EXPECT_NEAR(home.y(), 0, 1e-9);
  for (double a1 : {10.0, 45.0, 90.0}) {
    const Vec3 turned = wrist(a1, -90, 90);
    // Clockwise seen from above: from +x toward -y.
    EXPECT_NEAR(std::atan2(turned.y(), turned.x()), -deg(a1), 1e-12) << a1;
  }
  EXPECT_GT(wrist(0, -80, 90).x(), home.x() + 50);
  EXPECT_LT(wrist(0, -80, 90).z(), home.z());
  EXPECT_LT(wrist(0, -90, 100).z(), home.z() - 50);
}

// The KRL jobs of B22P's KUKA sections, read as the controller reads them: the E6AXIS A1..A6 of
// each teaching point are the pendant's, the URDF's joints as they stand.
TEST(KukaKr5Arc, KrlJobsReadByTheControllerPutTheTipWhereWeldcMeantIt) {
  const std::filesystem::path root = testing_files::scratch("weldc-vendor-arms");
  const nlohmann::json index = compile_one_arm(root, "kr5arc01", "import robots/kuka_kr5_arc", "kuka_kr5_arc", "krl");
  // The .dat file holds the points: the job's second file.
  nlohmann::json dat_first = index;
  for (nlohmann::json& job : dat_first["jobs"]) {
    for (const nlohmann::json& f : job["files"]) {
      if (f.get<std::string>().ends_with(".dat")) job["files"] = nlohmann::json::array({f});
    }
  }
  expect_the_controller_puts_the_tip_where_weldc_meant(
      dat_first, root / "out/B22P", "kuka_kr5_arc",
      positions_in_degrees(R"(DECL E6AXIS X(T\d+)=\{A1 (\S+),A2 (\S+),A3 (\S+),A4 (\S+),A5 (\S+),A6 ([^,]+),)"),
      vendor_urdfs::kr5_arc_urdf().c_str(), "tool0", as_they_stand, Eigen::Matrix3d::Identity());
}

// RAPID's tool0 is the URDF's tool0 and the axes are the URDF's joints: KDL moving the
// ROS-Industrial URDF puts tool0 where weldc puts the flange frame, over 10 000 positions. With
// every axis at 0 (the calibration position) tool0 points forward with its x down (a robtarget's
// orientation [0.70711, 0, 0.70711, 0] there); axis 2 positive leans the arm forward, axis 3
// positive lowers the forearm.
TEST(AbbIrb1600, JointsPutTheFlangeWhereTheRosIndustrialUrdfDoes) {
  const RobotModel robot = bare(stdlib_robot("abb_irb1600"));
  expect_flange_where_the_urdf_puts_it(robot, vendor_urdfs::irb1600_urdf().c_str(), "tool0", as_they_stand,
                                       Eigen::Matrix3d::Identity(), 1600);
  const Kinematics arm(robot);
  const Frame zero = arm.tip(robot.controller.to_model(Joints::Zero()));
  EXPECT_LT((zero.R.col(2) - Vec3::UnitX()).norm(), 1e-12);
  EXPECT_LT((zero.R.col(0) + Vec3::UnitZ()).norm(), 1e-12);
  const Eigen::Quaterniond q(zero.R);
  EXPECT_NEAR(q.w(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(q.y(), std::sqrt(0.5), 1e-12);
  const Vec3 wrist = arm.frames(Joints::Zero())[4].p;
  EXPECT_NEAR(wrist.x(), 150 + 600, 1e-9);
  EXPECT_NEAR(wrist.z(), 486.5 + 700, 1e-9);
  EXPECT_GT(arm.frames(robot.controller.to_model(joints_deg(0, 20, 0, 0, 0, 0)))[4].p.x(), wrist.x() + 100);
  EXPECT_LT(arm.frames(robot.controller.to_model(joints_deg(0, 0, 20, 0, 0, 0)))[4].p.z(), wrist.z() - 100);
}

// The RAPID modules of B22P's ABB sections, read as the controller reads them: each jointtarget's
// robax are the pendant's degrees, the URDF's joints as they stand.
TEST(AbbIrb1600, RapidJobsReadByTheControllerPutTheTipWhereWeldcMeantIt) {
  const std::filesystem::path root = testing_files::scratch("weldc-vendor-arms");
  const nlohmann::json index = compile_one_arm(root, "irb1600_01", "import robots/abb_irb1600", "abb_irb1600", "rapid");
  expect_the_controller_puts_the_tip_where_weldc_meant(
      index, root / "out/B22P", "abb_irb1600",
      positions_in_degrees(R"(jointtarget j(T\d+) := \[\[([^,]+),([^,]+),([^,]+),([^,]+),([^,]+),([^\]]+)\])"),
      vendor_urdfs::irb1600_urdf().c_str(), "tool0", as_they_stand, Eigen::Matrix3d::Identity());
}

}  // namespace
}  // namespace weldc
