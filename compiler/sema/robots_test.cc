#include "compiler/sema/robots.h"

#include <gtest/gtest.h>

#include "runtime/testdata/paper_robots.h"

namespace weldc {
namespace {

void expect_same(const RobotModel& a, const RobotModel& b) {
  EXPECT_EQ(a.name, b.name);
  for (int i = 0; i < kAxes; ++i) {
    EXPECT_EQ(a.links[i].dtheta, b.links[i].dtheta) << "link " << i + 1;
    EXPECT_EQ(a.links[i].a, b.links[i].a) << "link " << i + 1;
    EXPECT_EQ(a.links[i].d, b.links[i].d) << "link " << i + 1;
    EXPECT_EQ(a.links[i].alpha, b.links[i].alpha) << "link " << i + 1;
    EXPECT_EQ(a.links[i].beta, b.links[i].beta) << "link " << i + 1;
    EXPECT_EQ(a.limits[i].min, b.limits[i].min) << "joint " << i + 1;
    EXPECT_EQ(a.limits[i].max, b.limits[i].max) << "joint " << i + 1;
    EXPECT_EQ(a.max_speed[i], b.max_speed[i]) << "joint " << i + 1;
  }
  for (const auto& [p, q] : {std::pair{a.base, b.base}, std::pair{a.tool, b.tool}}) {
    EXPECT_EQ(p.x, q.x);
    EXPECT_EQ(p.y, q.y);
    EXPECT_EQ(p.z, q.z);
    EXPECT_EQ(p.rz, q.rz);
    EXPECT_EQ(p.ry, q.ry);
    EXPECT_EQ(p.rx, q.rx);
  }
}

// A case file of tests/cases/robots loaded with the standard library, its robots checked one by
// one; what the checks said, as printed.
struct RobotCase {
  explicit RobotCase(const std::string& file) : ws(diags, stdlib_search_path()) {
    ws.load(WELDC_SOURCE_DIR "/tests/cases/robots/" + file);
  }
  std::optional<RobotSystem> system(const std::string& name) { return robot_system(ws, *ws.robot(name).decl); }
  std::string shown() const { return render_text(diags, ws.sources()); }

  Diagnostics diags;
  Workspace ws;
};

// The stdlib files say, bit for bit, what the paper's Table 1 says (runtime/testdata/paper_robots.cc).
TEST(StdlibRobots, Mini6IsTheNominalModel) {
  Diagnostics diags;
  Workspace ws(diags, stdlib_search_path());
  const auto mini6 = robot_from_argument(ws, "mini6");
  ASSERT_TRUE(mini6) << render_text(diags, ws.sources());
  expect_same(*mini6, paper_mini6());
}

TEST(StdlibRobots, Cart01IsTheCalibratedSystem) {
  Diagnostics diags;
  Workspace ws(diags, stdlib_search_path());
  const auto cart01 = robot_from_argument(ws, "cart01");
  ASSERT_TRUE(cart01) << render_text(diags, ws.sources());
  expect_same(*cart01, paper_cart01());
}

TEST(StdlibRobots, UnknownNameIsAnImportError) {
  Diagnostics diags;
  Workspace ws(diags, {"/nonexistent"});
  EXPECT_FALSE(robot_from_argument(ws, "cart99"));
  EXPECT_EQ(render_text(diags, ws.sources()),
            "weldc: error: no 'robots/cart99' in the standard library (searched /nonexistent) [E0202]\n"
            "1 error\n");
}

// The solids of a robot file reach the runtime's model as written: each link's capsules in
// its frame, the torch's, its tip zone, the cart's boxes; a system's replace its model's.
TEST(RobotVolume, IsLoadedIntoTheModel) {
  Diagnostics diags;
  Workspace ws(diags, stdlib_search_path());
  const auto robot = robot_from_argument(ws, WELDC_SOURCE_DIR "/tests/cases/robots/ok_volume.weld");
  ASSERT_TRUE(robot) << render_text(diags, ws.sources());
  const ArmVolume& v = robot->volume;
  ASSERT_EQ(v.links[1].size(), 1u);
  EXPECT_EQ(v.links[1][0].a, Vec3(-350, 0, 0));
  EXPECT_EQ(v.links[1][0].b, Vec3(0, 0, 0));
  EXPECT_EQ(v.links[1][0].radius, 50);
  EXPECT_EQ(v.links[3].size(), 1u);
  for (int i : {0, 2, 4, 5}) EXPECT_TRUE(v.links[i].empty()) << "link " << i + 1;
  ASSERT_EQ(v.torch.size(), 2u);
  EXPECT_EQ(v.torch[1].b, Vec3(-126.7, 0, -389.9));
  EXPECT_EQ(v.tip_zone_mm, 15);
  ASSERT_EQ(v.cart.size(), 1u);
  EXPECT_EQ(v.cart[0].pose.p, Vec3(135, 0, 310));
  EXPECT_EQ(v.cart[0].size, Vec3(850, 600, 100));
  const auto mini6 = robot_from_argument(ws, "mini6");
  ASSERT_TRUE(mini6);
  EXPECT_EQ(mini6->volume.torch.size(), 4u) << "the stdlib's mini6 gives its solids";
  EXPECT_EQ(mini6->volume.tip_zone_mm, 30);
  for (int i = 0; i < kAxes; ++i) EXPECT_EQ(mini6->volume.links[i].size(), 1u) << "link " << i + 1;
}

TEST(RobotHome, ASystemKeepsItsModelsHomesAndMayChangeThem) {
  Diagnostics diags;
  Workspace ws(diags, stdlib_search_path());
  const auto cart01 = robot_from_argument(ws, "cart01");
  ASSERT_TRUE(cart01) << render_text(diags, ws.sources());
  ASSERT_EQ(cart01->homes.count(1), 1u) << "mini6's home 1";
  EXPECT_NEAR(cart01->homes.at(1)[1], deg(-28.84), 1e-12);
  const auto robot = robot_from_argument(ws, WELDC_SOURCE_DIR "/tests/cases/robots/ok_home.weld");
  ASSERT_TRUE(robot) << render_text(diags, ws.sources());
  ASSERT_EQ(robot->homes.size(), 2u);
  EXPECT_NEAR(robot->homes.at(1)[2], deg(80), 1e-12) << "its own home 1";
  EXPECT_NEAR(robot->homes.at(2)[0], deg(90), 1e-12);
}

// How fast a system's programs may move: its own limits, else the defaults (docs/language.md).
TEST(RobotMotion, ASystemGivesItsSpeedLimits) {
  RobotCase robots("ok_motion_limits.weld");
  const auto quick = robots.system("quick");
  ASSERT_TRUE(quick) << robots.shown();
  EXPECT_EQ(quick->motion.max_tip_speed_mm_s, 1500);
  EXPECT_EQ(quick->motion.max_touch_speed_mm_s, 30);
  const auto mini6 = robots.system("mini6");
  ASSERT_TRUE(mini6);
  EXPECT_EQ(mini6->motion.max_tip_speed_mm_s, 1000);
  EXPECT_EQ(mini6->motion.max_touch_speed_mm_s, 50);
}

// The controller's frame numbers a system's jobs use (its own, else tool 1 and user frame 1),
// and the names of the cell's functions it gives and their I/O.
TEST(RobotFrames, ASystemGivesItsToolAndUserFrame) {
  RobotCase robots("ok_frames.weld");
  const auto framed = robots.system("framed");
  ASSERT_TRUE(framed) << robots.shown();
  EXPECT_EQ(framed->controller.tool_frame, 3);
  EXPECT_EQ(framed->controller.user_frame, 5);
  const auto mini6 = robots.system("mini6");
  ASSERT_TRUE(mini6);
  EXPECT_EQ(mini6->controller.tool_frame, 1);
  EXPECT_EQ(mini6->controller.user_frame, 1);
  EXPECT_TRUE(mini6->controller.calls.empty()) << "the back-ends' defaults";
  const auto called = robots.system("called");
  ASSERT_TRUE(called);
  EXPECT_EQ(called->controller.calls, (std::map<std::string, std::string>{{"arc_on", "arc_start"}, {"touch", "smart_touch"}}));
  EXPECT_TRUE(called->controller.io.empty()) << "the functions know their I/O";
  const auto wired = robots.system("wired");
  ASSERT_TRUE(wired);
  EXPECT_EQ(wired->controller.io, (std::map<std::string, int>{{"arc_output", 2}, {"touch_input", 6}}));
}

// The meshes weldc view draws a system with: where each file is as written, the folder a
// relative one starts from, and where its vertices go in the link's frame. A model gives none.
TEST(RobotMeshes, ASystemNamesTheMeshesItIsDrawnWith) {
  RobotCase robots("ok_meshes.weld");
  const auto meshed = robots.system("meshed");
  ASSERT_TRUE(meshed) << robots.shown();
  ASSERT_EQ(meshed->meshes.size(), 2u);
  const RobotMesh& link2 = meshed->meshes[0];
  EXPECT_EQ(link2.link, 2);
  EXPECT_EQ(link2.file, "package://mini6_support/meshes/link_2.stl");
  EXPECT_EQ(link2.written_in, WELDC_SOURCE_DIR "/tests/cases/robots");
  EXPECT_EQ(link2.pose.z, 10);
  EXPECT_NEAR(link2.pose.rz, deg(90), 1e-15);
  EXPECT_EQ(link2.scale, Vec3(1000, 1000, 1000));
  const RobotMesh& base = meshed->meshes[1];
  EXPECT_EQ(base.link, 0) << "the base";
  EXPECT_EQ(base.file, "meshes/base.stl");
  EXPECT_EQ(base.scale, Vec3::Ones()) << "the file in millimetres";
  EXPECT_EQ(frame_from(base.pose).p, Vec3::Zero());
  const auto mini6 = robots.system("mini6");
  ASSERT_TRUE(mini6);
  EXPECT_TRUE(mini6->meshes.empty());
}

// How the controller counts the joints: each `controller` an affine function of the model's
// joints, the ranges and the home given in the controller's values, pulses that count down from
// a zero pulse; the other joints counted as the model counts them.
TEST(RobotConvention, IsLoadedAsTheControllerCountsTheJoints) {
  RobotCase robots("ok_convention.weld");
  const auto system = robots.system("cart09");
  ASSERT_TRUE(system) << robots.shown();
  const RobotModel& robot = system->model;
  const Joints q = joints_deg(10, -20, 30, -40, 50, -60);
  const Joints c = robot.controller.to_controller(q);
  const Joints expected = joints_deg(-10, 70, 10, -40, 50, -60);
  for (int i = 0; i < kAxes; ++i) EXPECT_NEAR(c[i], expected[i], 1e-15) << "joint " << i + 1;
  EXPECT_LT((robot.controller.to_model(c) - q).norm(), 1e-15);
  EXPECT_EQ(robot.limits[1].min, deg(-30));
  EXPECT_EQ(robot.limits[1].max, deg(190));
  // home 2 = joints(10, 60, 30, 0, -90, 0) deg on the pendant: the model's -10, -30, 60.
  const Joints home = robot.homes.at(2);
  const Joints home_expected = joints_deg(-10, -30, 60, 0, -90, 0);
  for (int i = 0; i < kAxes; ++i) EXPECT_NEAR(home[i], home_expected[i], 1e-15) << "joint " << i + 1;
  EXPECT_EQ(system->controller.pulses_per_degree[4], -682.67);
  EXPECT_EQ(system->controller.zero_pulse[4], 8192);
  // The model it calibrates counts as its model does.
  const auto mini6 = robots.system("mini6");
  ASSERT_TRUE(mini6);
  EXPECT_TRUE(mini6->model.controller.identity());
}

}  // namespace
}  // namespace weldc
