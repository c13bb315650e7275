// weldc import-urdf and export-urdf against an implementation outside weldc: the URDF read by
// kdl_parser and moved by Orocos KDL. An imported robot moves as its URDF does, to 1e-9 m, for
// a published arm and for chains made at random; an export moves as the robot it was made of;
// the OPW parameters published for an arm give its flange where the import puts it.
#include "compiler/urdf/urdf.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include "compiler/driver/urdf.h"
#include "compiler/front/file_reader.h"
#include "compiler/front/workspace.h"
#include "compiler/sema/robots.h"
#include "tests/kdl_frames.h"
#include "tests/stl_files.h"
#include "tests/test_files.h"
#include "tests/vendor_urdfs.h"
#include "weldc/runtime/kinematics.h"

namespace weldc {
namespace {

namespace fs = std::filesystem;

// The robot weldc import-urdf makes of `urdf`, read back as the language reads it.
RobotModel imported(const std::string& urdf, const UrdfImportOptions& options = {}) {
  Diagnostics diags;
  SourceManager sources;
  const int source = sources.add("arm.urdf", urdf);
  const std::optional<std::string> text = import_urdf(sources, source, options, diags);
  EXPECT_TRUE(text) << render_text(diags, sources);
  MemoryFileReader reader;
  reader.files["arm.weld"] = text.value_or("");
  Diagnostics read;
  Workspace ws(read, {WELDC_SOURCE_DIR "/stdlib"}, &reader);
  const std::optional<RobotModel> robot = robot_from_argument(ws, "arm.weld");
  EXPECT_TRUE(robot) << render_text(read, ws.sources()) << text.value_or("");
  return robot.value_or(RobotModel{});
}

KDL::Chain chain_of(const std::string& urdf, const std::string& base, const std::string& tip) {
  KDL::Tree tree;
  EXPECT_TRUE(kdl_parser::treeFromString(urdf, tree));
  KDL::Chain chain;
  EXPECT_TRUE(tree.getChain(base, tip, chain));
  return chain;
}

struct Worst {
  double mm = 0, rotation = 0;
  void add(const Frame& a, const Frame& b) {
    mm = std::max(mm, (a.p - b.p).norm());
    rotation = std::max(rotation, (a.R - b.R).cwiseAbs().maxCoeff());
  }
};

// weldc's tip and KDL's over `n` joint vectors within the robot's ranges (the URDF's joints:
// the controller's values of the import).
Worst compare(const RobotModel& robot, const KDL::Chain& chain, int n, std::mt19937_64& random) {
  const Kinematics weldc(robot);
  KDL::ChainFkSolverPos_recursive kdl(chain);
  Worst worst;
  for (int k = 0; k < n; ++k) {
    Joints c;
    KDL::JntArray q(kAxes);
    for (int i = 0; i < kAxes; ++i) {
      c[i] = std::uniform_real_distribution<double>(std::max(robot.limits[i].min, -kPi), std::min(robot.limits[i].max, kPi))(random);
      q(i) = c[i];
    }
    KDL::Frame tip;
    EXPECT_GE(kdl.JntToCart(q, tip), 0);
    worst.add(weldc.tip(robot.controller.to_model(c)), frame_of(tip));
  }
  return worst;
}

// The vendor arms' URDFs as ROS-Industrial publishes them (tests/vendor_urdfs.h), each to its
// tip link.
struct PublishedUrdf {
  const char* arm;
  const char* urdf;
  const char* tip;
};
class PublishedArm : public testing::TestWithParam<PublishedUrdf> {};
INSTANTIATE_TEST_SUITE_P(Vendors, PublishedArm,
                         testing::Values(PublishedUrdf{"m10ia", vendor_urdfs::m10ia_urdf().c_str(), "tool0"},
                                         PublishedUrdf{"ma1440", vendor_urdfs::ma1440_urdf().c_str(), "link_t"},
                                         PublishedUrdf{"kr5_arc", vendor_urdfs::kr5_arc_urdf().c_str(), "tool0"},
                                         PublishedUrdf{"irb1600", vendor_urdfs::irb1600_urdf().c_str(), "tool0"}),
                         [](const auto& info) { return std::string(info.param.arm); });

TEST_P(PublishedArm, MovesAsKdlMovesItsUrdf) {
  UrdfImportOptions options;
  options.tip = GetParam().tip;
  const RobotModel robot = imported(GetParam().urdf, options);
  std::mt19937_64 random(1);
  const Worst worst = compare(robot, chain_of(GetParam().urdf, "base_link", GetParam().tip), 10000, random);
  EXPECT_LT(worst.mm, 1e-6);  // 1e-9 m
  EXPECT_LT(worst.rotation, 1e-12);
}

TEST(ImportUrdf, TheM10iasOpposedAxesStayParallel) {
  const RobotModel robot = imported(vendor_urdfs::m10ia_urdf().c_str());
  // Joints 2 and 3 turn about opposite axes in the URDF: the model keeps them parallel
  // (alpha 0, the ideal arm the IK starts from) and the controller counts joint 3 as the URDF.
  EXPECT_NEAR(robot.links[1].alpha, 0, 1e-15);
  EXPECT_EQ(robot.controller.gain()(2, 2), -1);
}

// The KR 5 arc turns A1 about the base's -z (the URDF flips its first joint frame): frame 0 is
// mounted upside down on the foot, and the joints stay the URDF's.
TEST(ImportUrdf, TheKr5ArcsFirstAxisPointsDown) {
  const RobotModel robot = imported(vendor_urdfs::kr5_arc_urdf().c_str());
  EXPECT_LT((frame_from(robot.mount).R.col(2) + Vec3::UnitZ()).norm(), 1e-12);
  EXPECT_TRUE(robot.controller.identity());
}

// A URDF of six revolute joints at random: origins within 0.4 m, any rpy, axes of any
// direction and either sign, fixed joints between some of them and after the last.
std::string random_urdf(std::mt19937_64& random, int n) {
  std::uniform_real_distribution<double> offset(-0.4, 0.4), angle(-kPi, kPi), unit(-1, 1), coin(0, 1);
  auto origin = [&] {
    return fmt::format(R"(<origin xyz="{} {} {}" rpy="{} {} {}"/>)", offset(random), offset(random), offset(random),
                       angle(random), angle(random), angle(random));
  };
  std::string out = fmt::format("<?xml version=\"1.0\"?>\n<robot name=\"random_{}\">\n  <link name=\"l0\"/>\n", n);
  int link = 0;
  for (int j = 1; j <= kAxes; ++j) {
    if (coin(random) < 0.3) {
      out += fmt::format("  <link name=\"l{}\"/><joint name=\"f{}\" type=\"fixed\"><parent link=\"l{}\"/><child link=\"l{}\"/>{}</joint>\n",
                         link + 1, link + 1, link, link + 1, origin());
      ++link;
    }
    Vec3 axis(unit(random), unit(random), unit(random));
    if (j % 3 == 0) axis = Vec3::UnitZ() * (coin(random) < 0.5 ? -1 : 1);  // some exactly along an axis
    out += fmt::format(
        "  <link name=\"l{}\"/><joint name=\"j{}\" type=\"revolute\"><parent link=\"l{}\"/><child link=\"l{}\"/>{}"
        "<axis xyz=\"{} {} {}\"/><limit lower=\"-3.2\" upper=\"3.2\" effort=\"0\" velocity=\"2\"/></joint>\n",
        link + 1, j, link, link + 1, origin(), axis.x(), axis.y(), axis.z());
    ++link;
  }
  out += fmt::format("  <link name=\"tip\"/><joint name=\"ftip\" type=\"fixed\"><parent link=\"l{}\"/><child link=\"tip\"/>{}</joint>\n",
                     link, origin());
  return out + "</robot>\n";
}

TEST(ImportUrdf, ChainsMadeAtRandomMoveAsKdlMovesThem) {
  std::mt19937_64 random(290);
  Worst worst;
  for (int n = 0; n < 20; ++n) {
    const std::string urdf = random_urdf(random, n);
    const Worst w = compare(imported(urdf), chain_of(urdf, "l0", "tip"), 500, random);
    EXPECT_LT(w.mm, 1e-6) << urdf;
    worst.mm = std::max(worst.mm, w.mm);
    worst.rotation = std::max(worst.rotation, w.rotation);
  }
  EXPECT_LT(worst.mm, 1e-6);
  EXPECT_LT(worst.rotation, 1e-12);
  std::cout << fmt::format("20 random chains, 10 000 joint vectors: worst {:.3g} mm, {:.3g} in rotation\n", worst.mm,
                           worst.rotation);
}

// A robot exported and imported again is the same robot, to 1e-12 m; KDL moving the export puts
// the torch tip where weldc puts a calibrated system's, its base and tool included.
TEST(ExportUrdf, ReadsBackAsTheRobotItWasMadeOf) {
  std::mt19937_64 random(12);
  const RobotModel first = imported(vendor_urdfs::m10ia_urdf().c_str());
  const std::string exported = export_urdf(first);
  UrdfImportOptions whole_chain;
  whole_chain.base = "world";
  whole_chain.tip = "tcp";
  const RobotModel again = imported(exported, whole_chain);
  // The export's joints are the model's.
  const Kinematics a(first), b(again);
  Worst worst;
  for (int k = 0; k < 10000; ++k) {
    Joints q;
    for (int i = 0; i < kAxes; ++i) q[i] = std::uniform_real_distribution<double>(-kPi, kPi)(random);
    worst.add(a.tip(q), b.tip(again.controller.to_model(q)));
  }
  EXPECT_LT(worst.mm, 1e-9);  // 1e-12 m

  Diagnostics diags;
  Workspace ws(diags, {WELDC_SOURCE_DIR "/stdlib"});
  const auto system = robot_from_argument(ws, WELDC_SOURCE_DIR "/examples/blocks/systems/m10ia01.weld");
  ASSERT_TRUE(system) << render_text(diags, ws.sources());
  const std::string urdf = export_urdf(*system);
  const KDL::Chain chain = chain_of(urdf, "world", "tcp");
  KDL::ChainFkSolverPos_recursive kdl(chain);
  const Kinematics weldc(*system);
  Worst calibrated;
  for (int k = 0; k < 10000; ++k) {
    Joints q;
    KDL::JntArray joints(kAxes);
    for (int i = 0; i < kAxes; ++i) joints(i) = q[i] = std::uniform_real_distribution<double>(-kPi, kPi)(random);
    KDL::Frame tip;
    ASSERT_GE(kdl.JntToCart(joints, tip), 0);
    calibrated.add(weldc.tip(q), frame_of(tip));
  }
  EXPECT_LT(calibrated.mm, 1e-6);
  EXPECT_LT(calibrated.rotation, 1e-12);
}

// ROS-Industrial's opw_parameters_m10ia.yaml (a1 0.15, a2 -0.20, b 0, c1 0.45, c2 0.60, c3 0.64,
// c4 0.10 m; joint offsets 0, 0, -pi/2, 0, 0, pi; signs 1, 1, -1, -1, -1, -1), moved by the
// ortho-parallel arm's own forward kinematics (Brandstoetter, Angerer, Hofbaur 2014): the flange
// where the imported URDF puts it, to 1e-6 m.
// An arm's ortho-parallel (OPW) parameters as ROS-Industrial publishes them
// (config/opw_parameters_*.yaml), in mm, with its joint offsets and sign corrections: the OPW
// arm's joint t = sign x joint - offset.
struct PublishedOpw {
  const char* arm;
  const char* urdf;
  const char* tip;
  double a1, a2, b, c1, c2, c3, c4;
  std::array<double, kAxes> offset, sign;
};
class PublishedOpwArm : public testing::TestWithParam<PublishedOpw> {};
INSTANTIATE_TEST_SUITE_P(
    Vendors, PublishedOpwArm,
    testing::Values(
        // fanuc_m10ia_support/config/opw_parameters_m10ia.yaml
        PublishedOpw{"m10ia", vendor_urdfs::m10ia_urdf().c_str(), "tool0", 150, -200, 0, 450, 600, 640, 100,
                     {0, 0, -kPi / 2, 0, 0, kPi}, {1, 1, -1, -1, -1, -1}},
        // kuka_kr5_support/config/opw_kinematics_kr5.yaml
        PublishedOpw{"kr5_arc", vendor_urdfs::kr5_arc_urdf().c_str(), "tool0", 180, -120, 0, 400, 600, 620, 115,
                     {0, -kPi / 2, 0, 0, 0, 0}, {-1, 1, 1, -1, 1, -1}},
        // abb_irb1600_support/config/opw_parameters_irb1600_8_145.yaml
        PublishedOpw{"irb1600", vendor_urdfs::irb1600_urdf().c_str(), "tool0", 150, 0, 0, 486.5, 700, 600, 65,
                     {0, 0, -kPi / 2, 0, 0, 0}, {1, 1, 1, 1, 1, 1}}),
    [](const auto& info) { return std::string(info.param.arm); });

// The import of the URDF puts the flange where the published OPW arm's own forward kinematics
// does, to 1e-6 m: two outside descriptions of one arm agree through weldc.
TEST_P(PublishedOpwArm, IsTheImportOfItsUrdf) {
  const PublishedOpw& p = GetParam();
  UrdfImportOptions options;
  options.tip = p.tip;
  const RobotModel robot = imported(p.urdf, options);
  const Kinematics weldc(robot);
  std::mt19937_64 random(2014);
  double worst = 0;
  for (int k = 0; k < 10000; ++k) {
    Joints c, t;
    for (int i = 0; i < kAxes; ++i) {
      c[i] = std::uniform_real_distribution<double>(-kPi, kPi)(random);
      t[i] = c[i] * p.sign[i] - p.offset[i];
    }
    // The wrist centre: the arm in its plane (joints 2 and 3), turned by joint 1.
    const double k_forearm = std::hypot(p.a2, p.c3), psi3 = std::atan2(p.a2, p.c3);
    const double reach = p.c2 * std::sin(t[1]) + k_forearm * std::sin(t[1] + t[2] + psi3) + p.a1;
    const double height = p.c2 * std::cos(t[1]) + k_forearm * std::cos(t[1] + t[2] + psi3) + p.c1;
    const Vec3 wrist(reach * std::cos(t[0]) - p.b * std::sin(t[0]), reach * std::sin(t[0]) + p.b * std::cos(t[0]), height);
    // The flange c4 along joint 6's axis, which joints 1..5 point: Rz(t1) Ry(t2 + t3) Rz(t4) Ry(t5) z.
    const Mat3 R = rot_z(t[0]) * rot_y(t[1] + t[2]) * rot_z(t[3]) * rot_y(t[4]);
    const Vec3 flange = wrist + p.c4 * R.col(2);
    worst = std::max(worst, (weldc.tip(robot.controller.to_model(c)).p - flange).norm());
  }
  EXPECT_LT(worst, 1e-3);  // 1e-6 m
}

// The M-10iA's URDF with `collision` as link_3's collision element.
std::string with_link_3_collision(const std::string& collision) {
  std::string urdf = vendor_urdfs::m10ia_urdf();
  urdf.replace(urdf.find("<link name=\"link_3\"/>"), 21, "<link name=\"link_3\"><collision>" + collision + "</collision></link>");
  return urdf;
}

// The import of `urdf` (as "arm.urdf") with `options`: the .weld text, or nothing; `shown` the
// diagnostics as printed.
std::optional<std::string> import_text(const std::string& urdf, const UrdfImportOptions& options, std::string& shown) {
  Diagnostics diags;
  SourceManager sources;
  const int source = sources.add("arm.urdf", urdf);
  const std::optional<std::string> text = import_urdf(sources, source, options, diags);
  shown = render_text(diags, sources);
  return text;
}

// Collision cylinders become capsules of their link, in its Hayati frame; a mesh that is not
// found is left out, and said so with where it was looked for.
TEST(ImportUrdf, CollisionCylindersAreCapsulesMeshesNotFoundAreLeftOut) {
  std::string urdf = with_link_3_collision(R"(<geometry><mesh filename="package://arm/link_3.stl"/></geometry>)");
  urdf.replace(urdf.find("<link name=\"link_2\"/>"), 21,
               "<link name=\"link_2\"><collision><origin xyz=\"0 0 0.3\" rpy=\"0 0 0\"/>"
               "<geometry><cylinder radius=\"0.08\" length=\"0.6\"/></geometry></collision></link>");
  UrdfImportOptions options;
  options.package_paths = {"/nonexistent/ws/src"};
  std::string shown;
  const std::optional<std::string> text = import_text(urdf, options, shown);
  ASSERT_TRUE(text) << shown;
  // The upper arm, 600 mm from joint 2's axis to joint 3's, in frame 2 (joint 3's axis at its
  // origin, its z along the axis: the URDF's link_2 sits 40 mm along it).
  EXPECT_NE(text->find("volume link 2 { from = (-600, 0, -40) mm, to = (0, 0, -40) mm, radius = 80 mm }  // 'link_2'"),
            std::string::npos)
      << *text;
  EXPECT_EQ(shown,
            "arm.urdf:3:207: warning: the collision meshes of 'link_3' (link_3.stl: not found) are left out [W0810]\n"
            "3 | ...\"0.6\"/></geometry></collision></link> <link name=\"link_3\"><collision><geometry><mesh filename=\"packa...\n"
            "  |                                                      ^^^^^^\n"
            "  = note: those links have no volume: their clearance is not checked\n"
            "  = note: looked for at /nonexistent/ws/src/arm/link_3.stl\n"
            "  = help: give --package-path DIR (or $ROS_PACKAGE_PATH) for package:// meshes, or each link's capsules: "
            "volume link N { from = (x, y, z) mm, to = (x, y, z) mm, radius = R }\n"
            "1 warning\n");
}

// An STL collision mesh found through the package path becomes the capsule that holds every
// vertex, in its link's frame: moved by KDL along the URDF (the collision origin and the mesh's
// scale applied), every vertex is inside the capsule weldc moves to the same joints. The file
// says how much larger than the mesh's convex hull the capsule is, and names the mesh to draw
// the link with, placed where KDL puts it.
TEST(ImportUrdf, AnStlMeshIsTheCapsuleThatHoldsEveryVertex) {
  namespace fs = std::filesystem;
  const fs::path packages = testing_files::scratch("weldc-urdf-mesh");
  fs::create_directories(packages / "arm_support/meshes");
  // A forearm of 300 x 120 x 100 mm, in millimetres (scale 0.001), turned and moved in its link.
  const std::vector<stl_files::Triangle> forearm = stl_files::box(Vec3(300, 120, 100));
  std::ofstream(packages / "arm_support/meshes/link_3.stl", std::ios::binary) << stl_files::binary_stl(forearm);
  const std::string origin = R"(<origin xyz="0.05 -0.06 0.15" rpy="0.3 -0.2 0.7"/>)";
  const std::string urdf = with_link_3_collision(
      origin + R"(<geometry><mesh filename="package://arm_support/meshes/link_3.stl" scale="0.001 0.001 0.001"/></geometry>)");
  UrdfImportOptions options;
  options.package_paths = {"/nonexistent", packages.string()};
  std::string shown;
  const std::optional<std::string> text = import_text(urdf, options, shown);
  ASSERT_TRUE(text) << shown;
  EXPECT_EQ(shown, "");
  EXPECT_NE(text->find("// 'link_3': link_3.stl, 12 triangles"), std::string::npos) << *text;
  EXPECT_NE(text->find(" times its convex hull ("), std::string::npos) << *text;
  EXPECT_NE(text->find(" of 3.6 l)"), std::string::npos) << "the box's 3.6 litres\n" << *text;

  // The same mesh draws link 3 in weldc view: its `mesh` item.
  EXPECT_NE(text->find("  mesh link 3 { file = \"package://arm_support/meshes/link_3.stl\", pose = pose("), std::string::npos)
      << *text;
  MemoryFileReader reader;
  reader.files["arm.weld"] = *text;
  Diagnostics read;
  Workspace ws(read, {WELDC_SOURCE_DIR "/stdlib"}, &reader);
  ws.load("arm.weld");
  const std::optional<RobotSystem> system = robot_system(ws, *ws.robot("fanuc_m10ia").decl);
  ASSERT_TRUE(system) << render_text(read, ws.sources());
  ASSERT_EQ(system->meshes.size(), 1u);
  const RobotMesh& mesh = system->meshes[0];
  EXPECT_EQ(mesh.link, 3);
  EXPECT_EQ(mesh.scale, Vec3(1, 1, 1)) << "the URDF's 0.001 of a metre: the file is in millimetres";

  const RobotModel& robot = system->model;
  const std::vector<Capsule>& capsules = robot.volume.links[2];
  ASSERT_FALSE(capsules.empty());
  const Kinematics weldc(robot);
  KDL::Tree tree;
  ASSERT_TRUE(kdl_parser::treeFromString(urdf, tree));
  KDL::Chain to_link_3;
  ASSERT_TRUE(tree.getChain("base_link", "link_3", to_link_3));
  KDL::ChainFkSolverPos_recursive kdl(to_link_3);
  const Frame collision = frame_from({50, -60, 150, 0.7, -0.2, 0.3});
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> angle(-1.5, 1.5);
  double least_margin = 1e9, farthest_drawn = 0;
  for (int n = 0; n < 200; ++n) {
    Joints q = Joints::Zero();
    KDL::JntArray k(3);
    for (int i = 0; i < 3; ++i) k(i) = q[i] = angle(random);
    KDL::Frame link_3;
    ASSERT_GE(kdl.JntToCart(k, link_3), 0);
    const Frame frame_3 = weldc.frames(robot.controller.to_model(q))[3];
    const Frame drawn = frame_3 * frame_from(mesh.pose);
    for (const stl_files::Triangle& t : forearm) {
      for (const Vec3& v : t) {
        const Vec3 at = frame_of(link_3) * (collision * v);
        double margin = -1e9;  // inside the capsule it is deepest in
        for (const Capsule& c : capsules) {
          const Vec3 a = frame_3 * c.a, d = frame_3 * c.b - a;
          const double s = d.squaredNorm() > 0 ? std::clamp((at - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
          margin = std::max(margin, c.radius - (at - (a + s * d)).norm());
        }
        least_margin = std::min(least_margin, margin);
        farthest_drawn = std::max(farthest_drawn, (drawn * v.cwiseProduct(mesh.scale) - at).norm());
      }
    }
  }
  EXPECT_GE(least_margin, 0) << "every vertex inside";
  EXPECT_LT(least_margin, 0.01) << "and the capsule touching the farthest";
  EXPECT_LT(farthest_drawn, 1e-6) << "mm: the drawn mesh where KDL puts the URDF's";
}

// A mesh in another format is left out (weldc reads STL); an STL file that does not read is an
// error at the mesh's line, and nothing is written.
TEST(ImportUrdf, AMeshThatIsNotStlIsLeftOutOneThatDoesNotReadIsAnError) {
  namespace fs = std::filesystem;
  const fs::path folder = testing_files::scratch("weldc-urdf-mesh");
  std::ofstream(folder / "broken.stl") << "solid x\nvertex 1 2\n";
  std::string shown;
  ASSERT_TRUE(import_text(with_link_3_collision(R"(<geometry><mesh filename="package://arm/link_3.dae"/></geometry>)"), {},
                          shown));
  EXPECT_EQ(shown.substr(0, shown.find('\n')),
            "arm.urdf:3:84: warning: the collision meshes of 'link_3' (link_3.dae: weldc reads STL meshes) are left out [W0810]");
  const std::string mesh = (folder / "broken.stl").string();
  EXPECT_FALSE(import_text(with_link_3_collision(R"(<geometry><mesh filename=")" + mesh + R"("/></geometry>)"), {}, shown));
  EXPECT_EQ(shown.substr(0, shown.find('\n')), "arm.urdf:3:129: error: the collision mesh 'broken.stl' does not read as STL [E0814]");
  EXPECT_NE(shown.find(fmt::format("  = note: {}: line 2: 'vertex' needs three finite numbers\n1 error\n", mesh)),
            std::string::npos)
      << shown;
}

// What import-urdf cannot make a robot of: a diagnostic at the file's line, exit 1, no file.
struct BadUrdf {
  const char* what;
  std::string urdf;
  std::string message;  // the diagnostic's first line, after the file name
};

class ImportUrdfRefuses : public testing::TestWithParam<BadUrdf> {};

TEST_P(ImportUrdfRefuses, WithItsLineAndNoFile) {
  const fs::path dir = testing_files::scratch("weldc-urdf");
  const fs::path urdf = dir / "arm.urdf", out = dir / "arm.weld";
  std::ofstream(urdf) << GetParam().urdf;
  ImportUrdfOptions o;
  o.urdf = urdf.string();
  o.output = out.string();
  std::ostringstream stdout_text, stderr_text;
  EXPECT_EQ(run_import_urdf(o, stdout_text, stderr_text), 1);
  EXPECT_FALSE(fs::exists(out));
  const std::string err = stderr_text.str();
  EXPECT_EQ(err.substr(0, err.find('\n')), urdf.string() + ":" + GetParam().message) << err;
}

std::string with_joint(const std::string& joint) {
  std::string urdf = vendor_urdfs::m10ia_urdf();
  const size_t at = urdf.find("  <joint name=\"joint_2\"");
  const size_t end = urdf.find("</joint>", at) + 8;
  return urdf.substr(0, at) + joint + urdf.substr(end);
}

INSTANTIATE_TEST_SUITE_P(
    Inputs, ImportUrdfRefuses,
    testing::Values(
        BadUrdf{"NotXml", "<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n",
                "2:1: error: not XML: mismatched element [E0810]"},
        BadUrdf{"NotUrdf", "<?xml version=\"1.0\"?>\n<sdf version=\"1.6\"/>\n", "2:1: error: not URDF: its root element is not <robot> [E0810]"},
        BadUrdf{"Prismatic",
                with_joint("  <joint name=\"slide\" type=\"prismatic\"><origin xyz=\"0.15 0 0.45\" rpy=\"0 0 0\"/><parent link=\"link_1\"/>"
                           "<child link=\"link_2\"/><axis xyz=\"0 1 0\"/><limit lower=\"0\" upper=\"1\" effort=\"0\" velocity=\"1\"/></joint>"),
                "7:16: error: joint 'slide' is prismatic: weldc's arms have six revolute joints [E0812]"},
        BadUrdf{"ZeroAxis",
                with_joint("  <joint name=\"joint_2\" type=\"revolute\"><origin xyz=\"0.15 0 0.45\" rpy=\"0 0 0\"/><parent link=\"link_1\"/>"
                           "<child link=\"link_2\"/><axis xyz=\"0 0 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"0\" velocity=\"1\"/></joint>"),
                "7:16: error: joint 'joint_2' has no axis: (0, 0, 0) [E0813]"},
        BadUrdf{"Branch",
                std::string(vendor_urdfs::m10ia_urdf()).replace(vendor_urdfs::m10ia_urdf().find("</robot>"), 8,
                                                             "<link name=\"camera\"/><joint name=\"cam\" type=\"fixed\">"
                                                             "<parent link=\"link_3\"/><child link=\"camera\"/></joint>\n</robot>"),
                "3:84: error: link 'link_3' branches: to 'camera', 'link_4' [E0811]"}),
    [](const testing::TestParamInfo<BadUrdf>& info) { return info.param.what; });

// The joint of `name` in the M-10iA's URDF, as `edit` changes its element's text.
std::string edited_joint(const std::string& name, const std::function<std::string(std::string)>& edit) {
  std::string urdf = vendor_urdfs::m10ia_urdf();
  const size_t at = urdf.find("<joint name=\"" + name + "\"");
  const size_t end = urdf.find("</joint>", at) + 8;
  return urdf.substr(0, at) + edit(urdf.substr(at, end - at)) + urdf.substr(end);
}

INSTANTIATE_TEST_SUITE_P(
    Joints, ImportUrdfRefuses,
    testing::Values(
        BadUrdf{"FiveRevolute",
                edited_joint("joint_6", [](std::string j) { return j.replace(j.find("revolute"), 8, "fixed"); }),
                "4:81: error: the chain from 'base_link' to 'tool0' has 5 revolute joints, not six [E0811]"},
        BadUrdf{"Mimic",
                edited_joint("joint_6", [](std::string j) { return j.replace(j.find("</joint>"), 8, "<mimic joint=\"joint_5\"/></joint>"); }),
                "15:16: error: joint 'joint_6' mimics joint 'joint_5': weldc's arms have six joints that each turn on their own [E0812]"},
        BadUrdf{"NotANumber",
                edited_joint("joint_4", [](std::string j) { return j.replace(j.find("0.1805"), 6, "nan"); }),
                "11:16: error: urdfdom does not read it: unable to parse component [nan] to a double (while parsing a vector "
                "value) [E0810]"}),
    [](const testing::TestParamInfo<BadUrdf>& info) { return info.param.what; });

}  // namespace
}  // namespace weldc
