#include "compiler/backends/backend.h"

#include <cmath>
#include <random>

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace weldc {
namespace {

const Backend& backend(std::string_view name) { return *backend_named(name); }

// Instructions with the arc state lowering gives them: on from `arc on` to `arc off`.
std::vector<job::Instruction> instructions(const std::vector<job::Op>& ops) {
  std::vector<job::Instruction> out;
  std::optional<int> arc;
  for (const job::Op& op : ops) {
    if (const job::ArcOn* on = std::get_if<job::ArcOn>(&op)) arc = on->condition;
    out.push_back({op, arc, {}});
    if (std::holds_alternative<job::ArcOff>(op)) arc.reset();
  }
  return out;
}

constexpr job::TeachRef kT00{0}, kT01{1};

// A two-point program: every instruction kind of the reference format once.
job::Program program() {
  job::Program p;
  p.name = "demo_std";
  p.section_type = "demo";
  p.taught_on = "mini6";
  job::Condition c;
  c.name = "vup";
  c.number = 12;
  c.speed_mm_s = 2;
  c.weave_width_mm = 5;
  p.conditions = {c};
  p.teach = {{"T00", "", Joints::Zero(), {}, 0, {}, {}}, {"T01", "H1", Joints::Zero(), {}, 0, {}, {}}};
  p.body = instructions({job::Home{1, {0.2, true}},
                         job::MoveJ{kT00, {0.2, true}, 0},
                         job::MoveL{kT01, job::Speed{50, false}, false, 0},
                         job::Touch{1, -1, {10, false}, 50, job::Variable{30}},
                         job::IMov{Eigen::Vector3d(0, 10, -2.5), {30, false}},
                         job::GetP{job::Variable{1}},
                         job::ArcOn{0},
                         job::MoveL{job::Variable{30}, {2, false}, true, 0},
                         job::MoveC{job::Variable{1}, kT01, {2, false}, true},
                         job::ArcOff{2}});
  return p;
}

job::Job one_job(const job::Program& p) {
  job::Job j;
  j.section = "S/01";
  j.file_stem = "S_01";
  j.robot = "cart01";
  j.controller.pulses_per_degree = {1365.33, 1365.33, 1137.78, 682.67, 682.67, 455.11};
  j.controller.max_speed = {deg(180), deg(180), deg(180), deg(360), deg(360), deg(360)};
  j.controller.calls = {{"weave", "weld_weave"}};
  j.program = &p;
  j.points = {{"T00", false, {}, Joints::Zero()},
              {"T01", true, {}, (Joints() << -0.00001, 0.12345, -1.5, 3.14159, 0.5, -0.25).finished()}};
  return j;
}

TEST(RefBackend, WritesTheTable3Layout) {
  const job::Program p = program();
  Diagnostics diags;
  const auto files = backend("ref").emit(one_job(p), diags, {});
  ASSERT_TRUE(files) << diags.all().size();
  ASSERT_EQ(files->size(), 1u);
  EXPECT_EQ((*files)[0].name, "S_01.job");
  EXPECT_EQ((*files)[0].contents,
            "001 HOME V=20.0% HF=1\n"
            "002 MOVJ T00 V=20.0% PL=0\n"
            "003 MOVL T01 V=50.0 PL=0 D0\n"
            "004 TOUCH V=10.0 X0 Y-1 Z0 L50 P30\n"
            "005 IMOV V=30.0 x=0 y=10 z=-2.5\n"
            "006 GETP P01\n"
            "007 WSET MAIN=12 SENSOR=1\n"
            "008 ARCON\n"
            "009 WEAVE P30 POS WD0 AD0 WVF12\n"
            "010 MOVC P01 T01 V=2.0\n"
            "011 ARCOF END=2\n"
            ";\n"
            "T00 = 0.0000 0.0000 0.0000 0.0000 0.0000 0.0000\n"
            "T01 = 0.0000 0.1235 -1.5000 3.1416 0.5000 -0.2500\n"
            ";\n");
}

// Speeds and offsets that are not whole numbers keep the format's rounding: 6.25 mm/s is
// "6.2" (the double is 6.25 exactly, and printf rounds it to even), an offset of 1234.5678 mm
// six significant digits, and -0.0001 mm rounds to 0 with no sign.
TEST(RefBackend, WritesFractionsAsPrintfDoes) {
  job::Program p = program();
  p.body = instructions({job::Home{1, job::Speed{0.0025, true}}, job::MoveL{kT01, job::Speed{6.25, false}, false, 0},
                         job::IMov{Eigen::Vector3d(1234.5678, -0.0001, -7), job::Speed{30, false}}});
  Diagnostics diags;
  const auto files = backend("ref").emit(one_job(p), diags, {});
  ASSERT_TRUE(files) << diags.all().size();
  EXPECT_EQ((*files)[0].contents.substr(0, (*files)[0].contents.find(';')),
            "001 HOME V=0.2% HF=1\n"
            "002 MOVL T01 V=6.2 PL=0 D0\n"
            "003 IMOV V=30.0 x=1234.57 y=0 z=-7\n");
}

// fixed() writes the digits of the rounded value from an integer: the same text as printf
// of it, for every size a job's numbers come in, and never "-0.0000".
TEST(Fixed, IsPrintfOfTheRoundedValue) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> exponent(-8, 16), unit(-1, 1);
  for (int n = 0; n < 20000; ++n) {
    const double v = unit(random) * std::pow(10.0, exponent(random));
    for (const int decimals : {0, 1, 3, 4, 5}) {
      const double scale = std::pow(10.0, decimals);
      const double rounded = std::round(v * scale) / scale;
      ASSERT_EQ(fixed(v, decimals), fmt::format("{:.{}f}", rounded == 0 ? 0.0 : rounded, decimals)) << v << " " << decimals;
    }
  }
  EXPECT_EQ(fixed(-0.00004, 4), "0.0000");
  EXPECT_EQ(fixed(-0.00005, 4), "-0.0001");
  EXPECT_EQ(fixed(0.5, 0), "1");
  EXPECT_EQ(fixed(-2.5, 0), "-3");
  EXPECT_EQ(fixed(1e300, 4), fmt::format("{:.4f}", 1e300));
}

// round_for_tip picks, of the 64 ways to round each joint down or up onto the grid, one
// within the limits whose tip moves least: checked against all 64 tried one by one, for
// random points, Jacobians, grids and limits that cut through the grid cell.
TEST(RoundForTip, MovesTheTipLeastOfTheRoundingsWithinLimits) {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> angle(-3, 3), column(-800, 800), coin(0, 1);
  const std::array<double, kAxes> steps = {1e-4, 1e-4, 1e-4, 2e-4, 2e-4, 5e-4};
  for (int n = 0; n < 2000; ++n) {
    job::Point p;
    for (int i = 0; i < kAxes; ++i) p.joints[i] = angle(random);
    for (int i = 0; i < 3 * kAxes; ++i) p.tip_jacobian(i % 3, i / 3) = column(random);
    job::Controller controller;
    std::array<JointRange, kAxes>& limits = controller.limits;  // unknown: every rounding allowed
    for (int i = 0; i < kAxes; ++i) {
      // Now and then a limit between the two grid values, on one side or the other.
      if (coin(random) < 0.2) limits[i] = {p.joints[i] - 1e-6 * steps[i], 3.5};
      else if (coin(random) < 0.2) limits[i] = {-3.5, p.joints[i] + 1e-6 * steps[i]};
    }
    const Joints q = round_for_tip(p, steps, controller);
    auto moved = [&](const Joints& r) { return (p.tip_jacobian * (r - p.joints)).norm(); };
    double least = INFINITY;
    for (int ups = 0; ups < 1 << kAxes; ++ups) {
      Joints r;
      bool inside = true;
      for (int i = 0; i < kAxes; ++i) {
        const double t = p.joints[i] / steps[i];
        r[i] = ((ups >> i) & 1 ? std::ceil(t) : std::floor(t)) * steps[i];
        inside = inside && (limits[i].max <= limits[i].min || limits[i].contains(r[i]));
      }
      if (inside) least = std::min(least, moved(r));
    }
    for (int i = 0; i < kAxes; ++i) {
      const double t = p.joints[i] / steps[i];
      ASSERT_TRUE(q[i] == std::floor(t) * steps[i] || q[i] == std::ceil(t) * steps[i]) << n << " joint " << i;
    }
    if (std::isfinite(least)) {
      for (int i = 0; i < kAxes; ++i) {
        ASSERT_TRUE(limits[i].max <= limits[i].min || limits[i].contains(q[i])) << n << " joint " << i;
      }
      ASSERT_LE(moved(q), least * (1 + 1e-12) + 1e-12) << n;
    }
  }
  // Joints already rounded stay as they are: a job's joints read back and written again
  // do not move.
  job::Point p;
  p.joints << 0.12344, -1.49996, 0.00003, 2.00021, 0.5, -0.25004;
  p.tip_jacobian.setConstant(300);
  job::Point rounded = p;
  rounded.joints = round_for_tip(p, steps, {});
  EXPECT_NE(rounded.joints, p.joints);
  EXPECT_EQ(round_for_tip(rounded, steps, {}), rounded.joints);
}

TEST(RefBackend, RefusesANameTheFormatCannotWrite) {
  const job::Program p = program();
  job::Job j = one_job(p);
  j.points[1].name = "T100";
  Diagnostics diags;
  EXPECT_FALSE(backend("ref").emit(j, diags, {}));
  ASSERT_EQ(diags.all().size(), 1u);
  EXPECT_EQ(diags.all()[0].message,
            "section 'S/01': teaching point 'T100' is not named T00 .. T99, as the reference format needs");
}

TEST(RefBackend, RefusesMoreLinesThanItNumbers) {
  job::Program p = program();
  p.body = instructions(std::vector<job::Op>(1000, job::GetP{job::Variable{1}}));
  Diagnostics diags;
  EXPECT_FALSE(backend("ref").emit(one_job(p), diags, {}));
  ASSERT_EQ(diags.all().size(), 1u);
  EXPECT_EQ(diags.all()[0].message,
            "section 'S/01': the job has 1000 lines; the reference format numbers at most 999");
}

// What the controllers would reject, each back-end refuses with the reason.
TEST(VendorBackends, RefuseWhatTheirControllersWouldReject) {
  const job::Program p = program();
  job::Job j = one_job(p);
  j.section = "S45FL1H_PORT";  // 12 characters
  Diagnostics diags;
  EXPECT_FALSE(backend("inform").emit(j, diags, {}));
  ASSERT_EQ(diags.all().size(), 1u);
  EXPECT_EQ(diags.all()[0].message,
            "section 'S45FL1H_PORT': the job name 'S45FL1H_PORT' is longer than the 8 characters of //NAME on older "
            "controllers");

  j.section = "S45FG";
  j.controller.pulses_per_degree[2] = 0;
  Diagnostics no_pulses;
  EXPECT_FALSE(backend("inform").emit(j, no_pulses, {}));
  ASSERT_GE(no_pulses.all().size(), 1u);
  EXPECT_EQ(no_pulses.all()[0].message,
            "section 'S45FG': 'cart01' gives no pulses_per_degree for joint 3: INFORM writes joint targets in encoder pulses");

  job::Program registers = program();
  registers.body.push_back({job::GetP{job::Variable{0}}, std::nullopt, {}});
  job::Job k = one_job(registers);
  k.section = "S1";
  Diagnostics no_register;
  EXPECT_FALSE(backend("tp").emit(k, no_register, {}));
  ASSERT_EQ(no_register.all().size(), 1u);
  EXPECT_EQ(no_register.all()[0].message,
            "section 'S1': 'P00' needs position register PR[0]; a FANUC controller has PR[1] .. PR[100]");
  Diagnostics fine;
  EXPECT_TRUE(backend("tp").emit(one_job(p), fine, {}));  // P01, P30: within PR[1..100]
  registers.body.back().op = job::GetP{job::Variable{90}};
  Diagnostics reserved;
  EXPECT_FALSE(backend("inform").emit(k, reserved, {}));
  ASSERT_EQ(reserved.all().size(), 1u);
  EXPECT_EQ(reserved.all()[0].message, "section 'S1': 'P90' is P090, which the INFORM back-end sets for incremental moves");
}

TEST(VendorBackends, RefuseNamesLongerThanTheirLanguagesTake) {
  const job::Program p = program();
  job::Job j = one_job(p);
  j.section = "S45FL1H_PORT_SIDE_OF_THE_CENTRE_GIRDER";  // 38 characters
  Diagnostics krl, rapid, tp;
  EXPECT_FALSE(backend("krl").emit(j, krl, {}));
  EXPECT_EQ(krl.all().at(0).message,
            "section 'S45FL1H_PORT_SIDE_OF_THE_CENTRE_GIRDER': the program name 'S45FL1H_PORT_SIDE_OF_THE_CENTRE_GIRDER' "
            "is longer than the 24 characters of a KRL name");
  EXPECT_FALSE(backend("rapid").emit(j, rapid, {}));
  EXPECT_EQ(rapid.all().at(0).message,
            "section 'S45FL1H_PORT_SIDE_OF_THE_CENTRE_GIRDER': the module name 'S45FL1H_PORT_SIDE_OF_THE_CENTRE_GIRDER' "
            "is longer than the 32 characters of a RAPID identifier");
  EXPECT_FALSE(backend("tp").emit(j, tp, {}));
  EXPECT_EQ(tp.all().at(0).message,
            "section 'S45FL1H_PORT_SIDE_OF_THE_CENTRE_GIRDER': the program name 'S45FL1H_PORT_SIDE_OF_THE_CENTRE_GIRDER' "
            "is longer than the 36 characters a FANUC controller takes");
}

// The lines of `text` that contain `what`, trimmed.
std::vector<std::string> lines_with(const std::string& text, std::string_view what) {
  std::vector<std::string> out;
  for (size_t begin = 0; begin < text.size();) {
    size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(begin, end - begin);
    if (line.find(what) != std::string::npos) out.push_back(line.substr(line.find_first_not_of(" 0123456789:")));
    begin = end + 1;
  }
  return out;
}

// The refusal of `target` for a job of `ops` on one_job's points: its whole message.
std::string refusal(const char* target, const std::vector<job::Op>& ops) {
  job::Program p = program();
  p.body = instructions(ops);
  job::Job j = one_job(p);
  j.section = "S1";
  Diagnostics diags;
  EXPECT_FALSE(backend(target).emit(j, diags, {})) << target;
  EXPECT_EQ(diags.error_count(), 1) << target;
  return diags.all().empty() ? "" : diags.all()[0].message;
}

// Every refusal of every format, from the job that makes it.
TEST(VendorBackends, EachRefusesWhatItsFormatCannotHold) {
  EXPECT_EQ(refusal("ref", {job::GetP{job::Variable{100}}}),
            "section 'S1': 'P100' is beyond P99, the last position variable of the reference format");
  EXPECT_EQ(refusal("inform", {job::GetP{job::Variable{128}}}),
            "section 'S1': 'P128' needs position variable P128; a controller has P000 .. P127");
  EXPECT_EQ(refusal("inform", {job::Touch{0, 1, {10, false}, 50, job::Variable{2}}, job::MoveC{kT00, kT01, {5, false}, false}}),
            "section 'S1': a circular move must follow a move to a point: INFORM's MOVC needs its start point");
  EXPECT_EQ(refusal("krl", {job::MoveJ{kT01, {100, false}, 0}}),
            "section 'S1': a joint move to 'T01' at a path speed: a KRL PTP takes a percentage");
  EXPECT_EQ(refusal("rapid", {job::MoveJ{job::Variable{30}, {0.2, true}, 0}}),
            "section 'S1': a joint move to 'P30', which is not a teaching point: MoveAbsJ needs a joint target");
  EXPECT_EQ(refusal("tp", {job::Home{2, {50, false}}}),
            "section 'S1': 'home 2' at 50 mm/s: the controller's HOME program takes a percentage of the robot's speed");
  EXPECT_EQ(refusal("tp", {job::GetP{job::Variable{101}}}),
            "section 'S1': 'P101' needs position register PR[101]; a FANUC controller has PR[1] .. PR[100]");
  EXPECT_EQ(refusal("tp", {job::GetP{job::Variable{100}}}),
            "section 'S1': 'P100' is PR[100], which the TP back-end sets to define the user frame");
  EXPECT_EQ(refusal("inform", {job::GetP{job::Variable{92}}}),
            "section 'S1': 'P92' is P092, which the INFORM back-end sets to define the user frame");
}

// The refusal of `target` for one_job with the robot system's frame numbers set so.
std::string frame_refusal(const char* target, int tool_frame, int user_frame) {
  const job::Program p = program();
  job::Job j = one_job(p);
  j.section = "S1";
  j.controller.tool_frame = tool_frame;
  j.controller.user_frame = user_frame;
  Diagnostics diags;
  EXPECT_FALSE(backend(target).emit(j, diags, {})) << target;
  EXPECT_EQ(diags.error_count(), 1) << target;
  return diags.all().empty() ? "" : diags.all()[0].message;
}

// A tool or user frame number the controller does not have is refused, never written.
TEST(VendorBackends, RefuseFrameNumbersTheirControllersDoNotHave) {
  EXPECT_EQ(frame_refusal("tp", 1, 10), "section 'S1': 'cart01' has user_frame = 10; a FANUC controller has UFRAME[1] .. UFRAME[9]");
  EXPECT_EQ(frame_refusal("tp", 0, 1), "section 'S1': 'cart01' has tool_frame = 0; a FANUC controller has UTOOL[1] .. UTOOL[10]");
  EXPECT_EQ(frame_refusal("krl", 1, 33),
            "section 'S1': 'cart01' has user_frame = 33; a KUKA controller has BASE_DATA[1] .. BASE_DATA[32]");
  EXPECT_EQ(frame_refusal("krl", 17, 1),
            "section 'S1': 'cart01' has tool_frame = 17; a KUKA controller has TOOL_DATA[1] .. TOOL_DATA[16]");
  EXPECT_EQ(frame_refusal("inform", 1, 24),
            "section 'S1': 'cart01' has user_frame = 24; older Yaskawa controllers have UF#(1) .. UF#(23)");
  EXPECT_EQ(frame_refusal("inform", 24, 1),
            "section 'S1': 'cart01' has tool_frame = 24; older Yaskawa controllers have tools 0 .. 23");
}

// The frame numbers of the robot system are the ones each job selects.
TEST(VendorBackends, SelectTheSystemsToolAndUserFrame) {
  const job::Program p = program();
  job::Job j = one_job(p);
  j.controller.tool_frame = 3;
  j.controller.user_frame = 7;
  Diagnostics diags;
  const auto tp = backend("tp").emit(j, diags, {});
  const auto krl = backend("krl").emit(j, diags, {});
  const auto inform = backend("inform").emit(j, diags, {});
  ASSERT_TRUE(tp && krl && inform);
  EXPECT_EQ(lines_with(tp->at(0).contents, "UFRAME"),
            (std::vector<std::string>{"UFRAME[7]=PR[100] ;", "UFRAME_NUM=7 ;"}));
  EXPECT_EQ(lines_with(tp->at(0).contents, "UTOOL_NUM"), std::vector<std::string>{"UTOOL_NUM=3 ;"});
  EXPECT_EQ(lines_with(tp->at(0).contents, "UF : 7, UT : 3").size(), 2u + 1u) << "the points and the offset";
  EXPECT_EQ(lines_with(krl->at(0).contents, "BAS(#"),
            (std::vector<std::string>{"BAS(#INITMOV,0)", "BAS(#TOOL,3)", "BAS(#BASE,7)", "BAS(#VEL_PTP,20)"}));
  EXPECT_EQ(lines_with(inform->at(0).contents, "///TOOL"), std::vector<std::string>{"///TOOL 3\r"});
  EXPECT_EQ(lines_with(inform->at(0).contents, "UF#"),
            (std::vector<std::string>{"MFRAME UF#(7) PX091 PX092 PX093\r", "IMOV P090 V=30.0 UF#(7)\r"}));
}

// TP writes what the pendant writes: a negative constant argument in parentheses, and the
// four spaces before the ';' of a motion, an assignment of a register and nothing else.
TEST(TpBackend, WritesConstantsAndLineEndsAsThePendantDoes) {
  const job::Program p = program();
  Diagnostics diags;
  const auto files = backend("tp").emit(one_job(p), diags, {});
  ASSERT_TRUE(files);
  const std::string& text = files->at(0).contents;
  EXPECT_EQ(lines_with(text, "CALL "), (std::vector<std::string>{"CALL HOME(1,20) ;", "CALL TOUCH(2,(-1),50.000,10.000,30) ;"}));
  EXPECT_EQ(lines_with(text, "    ;"),
            (std::vector<std::string>{"PR[100]=P[4]    ;", "J P[1] 20% FINE    ;", "L P[2] 50mm/sec FINE    ;",
                                      "L P[3] 30mm/sec FINE INC    ;", "PR[1]=LPOS    ;", "L PR[30] WELD_SPEED FINE    ;",
                                      "P[2] WELD_SPEED FINE    ;"}));
}

// The controller generation decides how the arc is switched: R-30iA `Arc Start[schedule]`,
// R-30iB `Weld Start[procedure,schedule]`; both declare the arc equipment in /APPL.
TEST(TpBackend, SwitchesTheArcAsItsControllerGenerationDoes) {
  const job::Program p = program();
  const job::Job j = one_job(p);
  Diagnostics diags;
  const auto r30ia = backend("tp").emit(j, diags, {});
  const auto r30ib = backend("tp:r30ib").emit(j, diags, {});
  ASSERT_TRUE(r30ia && r30ib);
  EXPECT_EQ(lines_with(r30ia->at(0).contents, " Start["), std::vector<std::string>{"Arc Start[12] ;"});
  EXPECT_EQ(lines_with(r30ia->at(0).contents, " End["), std::vector<std::string>{"Arc End[2] ;"});
  EXPECT_EQ(lines_with(r30ib->at(0).contents, " Start["), std::vector<std::string>{"Weld Start[12,1] ;"});
  EXPECT_EQ(lines_with(r30ib->at(0).contents, " End["), std::vector<std::string>{"Weld End[12,2] ;"});
  for (const auto* files : {&*r30ia, &*r30ib}) {
    EXPECT_EQ(lines_with(files->at(0).contents, "ARC"),
              (std::vector<std::string>{"ARC : TRUE ;", "ARC Welding Equipment : 1,*,*,*,*;"}));
    EXPECT_EQ(lines_with(files->at(0).contents, "COMMENT"), std::vector<std::string>{"COMMENT\t\t= \"demo_std cart01\";"});
  }
}

// URScript: the teaching points as joint positions in radians, every move to them by name, the
// section's frame and the calibrated tool as poses (metres and rotation vectors), and the
// arc, touch, weaving and home as the cell's functions, by the names the robot system gives
// or the defaults.
TEST(UrscriptBackend, WritesJointTargetsAndCallsTheCellsFunctions) {
  const job::Program p = program();
  job::Job j = one_job(p);
  j.controller.section_in_base = {rot_z(deg(90)), Vec3(800, -400, -350)};
  j.controller.tool = {rot_y(deg(-18)), Vec3(0, 0, 410)};
  j.controller.calls["arc_on"] = "arc_start";
  Diagnostics diags;
  const auto files = backend("urscript").emit(j, diags, {});
  ASSERT_TRUE(files) << diags.all().at(0).message;
  ASSERT_EQ(files->size(), 1u);
  EXPECT_EQ((*files)[0].name, "S_01.script");
  EXPECT_EQ((*files)[0].contents,
            "def S_01():\n"
            "  # demo_std on cart01, section S/01 of block : written by weldc compile\n"
            "  # the teaching points: joint positions, rad\n"
            "  T00 = [0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000]\n"
            "  T01 = [-0.000010, 0.123450, -1.500000, 3.141590, 0.500000, -0.250000]\n"
            "  # the section's frame [W] in the base frame: touches search along its axes\n"
            "  section = p[0.800000, -0.400000, -0.350000, 0.000000, 0.000000, 1.570796]\n"
            "  set_tcp(p[0.000000, 0.000000, 0.410000, 0.000000, -0.314159, 0.000000])\n"
            "  weld_home(1)\n"
            "  movej(T00, a=1.4, v=0.62832)\n"
            "  movel(T01, a=1.2, v=0.05000)\n"
            "  P30 = weld_touch(section, 2, -1, 0.050000, 0.01000)\n"
            "  movel(pose_add(get_actual_tcp_pose(), p[-0.0100000, 0.0000000, -0.0025000, 0, 0, 0]), a=1.2, v=0.03000)\n"
            "  P01 = get_actual_tcp_pose()\n"
            "  arc_start(12)\n"
            "  weld_weave(12)\n"
            "  movel(P30, a=1.2, v=0.00200)\n"
            "  weld_weave(0)\n"
            "  weld_weave(12)\n"
            "  movec(P01, T01, a=1.2, v=0.00200, r=0, mode=0)\n"
            "  weld_weave(0)\n"
            "  weld_arc_off(2)\n"
            "end\n");
  // The offset (0, 10, -2.5) mm in [W], turned 90 deg about z into the base: (-10, 0, -2.5).
}

// The I/O a robot system names for the cell's functions is given to them as their last
// argument: the arc's output to arc on and off, the touch's input to the search. A number the
// control box does not have is refused.
TEST(UrscriptBackend, GivesTheCellsFunctionsTheSystemsIo) {
  const job::Program p = program();
  job::Job j = one_job(p);
  j.controller.io = {{"arc_output", 3}, {"touch_input", 5}};
  Diagnostics diags;
  const auto files = backend("urscript").emit(j, diags, {});
  ASSERT_TRUE(files) << diags.all().at(0).message;
  EXPECT_EQ(lines_with((*files)[0].contents, "weld_"),
            (std::vector<std::string>{"weld_home(1)", "P30 = weld_touch(section, 2, -1, 0.050000, 0.01000, 5)",
                                      "weld_arc_on(12, 3)", "weld_weave(12)", "weld_weave(0)", "weld_weave(12)",
                                      "weld_weave(0)", "weld_arc_off(2, 3)"}));
  j.controller.io["touch_input"] = 8;
  EXPECT_FALSE(backend("urscript").emit(j, diags, {}));
  EXPECT_EQ(diags.all().back().message,
            "section 'S/01': 'cart01' has touch_input = 8; an e-Series controller's standard digital I/O are 0 to 7");
}

// What URScript cannot say the way weldc means it is refused: a joint move to a pose (the
// controller's IK would choose the joints), a joint move at a path speed, weaving where the
// robot system names no function for it.
TEST(UrscriptBackend, RefusesWhatItWouldHaveToGuess) {
  EXPECT_EQ(refusal("urscript", {job::MoveJ{job::Variable{30}, {0.2, true}, 0}}),
            "section 'S1': a joint move to 'P30', which is not a teaching point: movej to a pose would let the "
            "controller's inverse kinematics choose the joints");
  EXPECT_EQ(refusal("urscript", {job::MoveJ{kT01, {100, false}, 0}}),
            "section 'S1': a joint move to 'T01' at a path speed: movej takes a joint speed");
  const job::Program p = program();
  job::Job j = one_job(p);
  j.controller.calls.clear();
  Diagnostics diags;
  EXPECT_FALSE(backend("urscript").emit(j, diags, {}));
  ASSERT_EQ(diags.all().size(), 1u) << "once, for the program's two weaving moves";
  EXPECT_EQ(diags.all()[0].message,
            "section 'S/01': a weaving move: URScript has no weaving of its own, and 'cart01' names no function for it "
            "(weave_call in the robot system)");
}

// V= is in the unit the controller is set to: mm/s by default, cm/min with inform:cm_min;
// each job says which in its first line. Joint speeds are percentages either way.
TEST(InformBackend, WritesPathSpeedsInTheControllersUnit) {
  const job::Program p = program();
  const job::Job j = one_job(p);
  Diagnostics diags;
  const auto mm_s = backend("inform").emit(j, diags, {});
  const auto cm_min = backend("inform:cm_min").emit(j, diags, {});
  ASSERT_TRUE(mm_s && cm_min);
  EXPECT_EQ(lines_with(mm_s->at(0).contents, "V="),
            (std::vector<std::string>{"'V= IN MM/S\r", "MOVL C00001 V=50.0 PL=0\r",
                                      "IMOV P090 V=30.0 UF#(1)\r", "MOVL P030 V=2.0 PL=0\r", "MOVC P030 V=2.0\r",
                                      "MOVC P001 V=2.0\r", "MOVC C00001 V=2.0\r"}));
  EXPECT_EQ(lines_with(cm_min->at(0).contents, "V="),
            (std::vector<std::string>{"'V= IN CM/MIN\r", "MOVL C00001 V=300.0 PL=0\r",
                                      "IMOV P090 V=180.0 UF#(1)\r", "MOVL P030 V=12.0 PL=0\r", "MOVC P030 V=12.0\r",
                                      "MOVC P001 V=12.0\r", "MOVC C00001 V=12.0\r"}));
  EXPECT_EQ(lines_with(cm_min->at(0).contents, "VJ="), std::vector<std::string>{"MOVJ C00000 VJ=20.00 PL=0\r"});
  EXPECT_EQ(lines_with(mm_s->at(0).contents, "VJ="), lines_with(cm_min->at(0).contents, "VJ="));
}

// The joints each format writes read back to what it was given, to its rounding.
TEST(VendorBackends, WrittenJointsReadBack) {
  const job::Program p = program();
  const job::Job j = one_job(p);
  for (const std::string& name : backend_names()) {
    Diagnostics diags;
    const auto files = backend(name).emit(j, diags, {});
    ASSERT_TRUE(files) << name;
    const auto written = backend(name).written_joints(j, *files);
    ASSERT_TRUE(written) << name;
    ASSERT_EQ(written->size(), j.points.size()) << name;
    for (size_t k = 0; k < j.points.size(); ++k) {
      // One step of the coarsest grid: a pulse of joint 6 (1/455.11 deg) or 1e-4 rad.
      EXPECT_LT(((*written)[k] - j.points[k].joints).cwiseAbs().maxCoeff(), 1e-4 + 1e-9) << name << " " << k;
    }
  }
}

// Every format writes the joints as the controller counts them: FANUC's J3 against the floor,
// an axis counted the other way from an offset zero, encoder pulses that count down from their
// zero pulse. Each reads back to the model's joints.
TEST(VendorBackends, WriteTheControllersValues) {
  const job::Program p = program();
  job::Job j = one_job(p);
  JointConvention::Gain gain = JointConvention::Gain::Identity();
  gain(0, 0) = -1;             // J1 = -q1 + 10 deg
  gain(2, 2) = gain(2, 1) = -1;  // J3 = -q3 - q2
  Joints offset = Joints::Zero();
  offset[0] = deg(10);
  j.controller.convention = *JointConvention::make(gain, offset);
  j.controller.pulses_per_degree[0] = -1365.33;
  j.controller.zero_pulse[0] = 4096;
  const Joints& q = j.points[1].joints;  // -0.00001, 0.12345, -1.5, 3.14159, 0.5, -0.25 rad
  Diagnostics diags;
  const auto tp = backend("tp").emit(j, diags, {});
  const auto inform = backend("inform").emit(j, diags, {});
  ASSERT_TRUE(tp && inform) << render_text(diags, SourceManager());
  EXPECT_NE(tp->at(0).contents.find(fmt::format("J1={:>11.3f} deg", 10 - to_deg(q[0]))), std::string::npos);
  EXPECT_NE(tp->at(0).contents.find(fmt::format("J3={:>11.3f} deg", to_deg(-q[2] - q[1]))), std::string::npos)
      << tp->at(0).contents;
  // Pulses: 4096 - 1365.33 * (10 deg + 0.00057 deg), then each joint's own ratio.
  const std::vector<std::string> c1 = lines_with(inform->at(0).contents, "C00001=");
  ASSERT_EQ(c1.size(), 1u);
  EXPECT_EQ(c1[0].substr(0, c1[0].find(',') + 1), fmt::format("C00001={},", std::lround(4096 - 1365.33 * (10 - to_deg(q[0])))));
  for (const std::string& name : backend_names()) {
    Diagnostics read;
    const auto files = backend(name).emit(j, read, {});
    ASSERT_TRUE(files) << name;
    const auto written = backend(name).written_joints(j, *files);
    ASSERT_TRUE(written) << name;
    for (size_t k = 0; k < j.points.size(); ++k) {
      EXPECT_LT(((*written)[k] - j.points[k].joints).cwiseAbs().maxCoeff(), 2e-4) << name << " " << k;
    }
  }
}

// The reference format is read back as it lays its points out: one line each, in the job's
// order, between the ';' lines. A file that holds them otherwise does not read back.
TEST(RefBackend, ReadsBackOnlyItsOwnLayout) {
  const job::Program p = program();
  const job::Job j = one_job(p);
  Diagnostics diags;
  const std::vector<OutputFile> files = *backend("ref").emit(j, diags, {});
  const std::string& text = files[0].contents;
  const auto written = backend("ref").written_joints(j, files);
  ASSERT_TRUE(written);
  EXPECT_EQ((*written)[1], Joints(0.0, 0.1235, -1.5, 3.1416, 0.5, -0.25));
  const size_t t00 = text.find("T00 ="), t01 = text.find("T01 =");
  const std::string t00_line = text.substr(t00, t01 - t00), t01_line = text.substr(t01, text.rfind(';') - t01);
  const std::string head = text.substr(0, t00);
  for (const std::string& changed : {head + t01_line + t00_line + ";\n",             // out of order
                                     head + t00_line + ";\n",                        // one missing
                                     head + t00_line + t01_line + t01_line + ";\n",  // one twice
                                     head + t00_line + t01_line + ";\nT02 = 0 0 0 0 0 0\n",
                                     head + t00_line + t01_line.substr(0, t01_line.size() - 8) + "\n;\n",  // five joints
                                     head + t00_line + "T01 = 0 0 0 0 0 0 0\n;\n"}) {
    EXPECT_FALSE(backend("ref").written_joints(j, {{files[0].name, changed}})) << changed;
  }
}

}  // namespace
}  // namespace weldc
