#include "compiler/driver/commands.h"

#include <sstream>

#include <gtest/gtest.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace weldc {
namespace {

struct Output {
  int code;
  std::string out, err;
};

CommonOptions text() {
  CommonOptions o;
  o.stdlib = {WELDC_SOURCE_DIR "/stdlib"};
  return o;
}

CommonOptions json() {
  CommonOptions o;
  o.format = OutputFormat::kJson;
  o.stdlib = {WELDC_SOURCE_DIR "/stdlib"};
  return o;
}

Output fk(const std::string& robot, const std::string& joints, CommonOptions options = json(),
          JointsAs as = JointsAs::kController) {
  std::ostringstream out, err;
  const int code = run_fk(robot, joints, false, as, options, out, err);
  return {code, out.str(), err.str()};
}

Output ik(const std::string& robot, const std::string& pose, const std::string& seed,
          const std::string& near = "", JointsAs as = JointsAs::kController) {
  std::ostringstream out, err;
  const int code = run_ik(robot, pose, {seed, near}, false, as, json(), out, err);
  return {code, out.str(), err.str()};
}

// Table 2 end to end: fk of example 1's exact solution, then ik of that pose from the
// paper's start gives the exact solution back.
TEST(Commands, Table2ThroughFkAndIk) {
  const Output f = fk("cart01", "10,-20,30,-40,50,-60");
  ASSERT_EQ(f.code, 0) << f.err;
  const auto j = nlohmann::json::parse(f.out);
  EXPECT_NEAR(j["position_mm"][0].get<double>(), 262.2317, 5e-5);
  EXPECT_NEAR(j["position_mm"][1].get<double>(), 750.8658, 5e-5);
  EXPECT_NEAR(j["position_mm"][2].get<double>(), -128.8888, 5e-5);
  ASSERT_EQ(j["rotation"].size(), 3u);
  std::string pose;
  for (int i = 0; i < 6; ++i) pose += fmt::format("{}{:.17g}", i ? "," : "", j["pose"][i].get<double>());

  const Output i = ik("cart01", pose, "20,-10,40,-30,60,-50");
  ASSERT_EQ(i.code, 0) << i.err;
  const auto r = nlohmann::json::parse(i.out);
  const double exact[6] = {10, -20, 30, -40, 50, -60};
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(r["joints_deg"][k].get<double>(), exact[k], 1e-7) << k;
  EXPECT_LE(r["iterations"].get<int>(), 4);
  EXPECT_LE(r["position_error_mm"].get<double>(), 1e-6);
  EXPECT_LE(r["orientation_error_rad"].get<double>(), 1e-9);
}

// fk and ik take and give the joints as the controller counts them (the pendant's), or as the
// model does with --joints-as model: the same pose either way, FANUC's J3 the model's minus
// the negated J2 (controller = -q3 - q2).
TEST(Commands, JointsAsTheControllerOrTheModelCountsThem) {
  const Output pendant = fk("fanuc_m10ia", "10,30,-20,40,-50,60");
  const Output model = fk("fanuc_m10ia", "10,30,-10,-40,-50,-60", json(), JointsAs::kModel);
  ASSERT_EQ(pendant.code, 0) << pendant.err;
  ASSERT_EQ(model.code, 0) << model.err;
  const auto a = nlohmann::json::parse(pendant.out), b = nlohmann::json::parse(model.out);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a["position_mm"][k].get<double>(), b["position_mm"][k].get<double>(), 1e-9);
  std::string pose;
  for (int i = 0; i < 6; ++i) pose += fmt::format("{}{:.17g}", i ? "," : "", a["pose"][i].get<double>());
  const Output answer = ik("fanuc_m10ia", pose, "12,28,-22,38,-48,62");
  ASSERT_EQ(answer.code, 0) << answer.err;
  const auto r = nlohmann::json::parse(answer.out);
  EXPECT_EQ(r["joints_as"], "controller");
  const double given[6] = {10, 30, -20, 40, -50, 60};
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(r["joints_deg"][k].get<double>(), given[k], 1e-7) << k;
  const Output as_model = ik("fanuc_m10ia", pose, "12,28,-6,-38,-48,-62", "", JointsAs::kModel);
  ASSERT_EQ(as_model.code, 0) << as_model.err;
  const auto m = nlohmann::json::parse(as_model.out);
  EXPECT_EQ(m["joints_as"], "model");
  const double model_joints[6] = {10, 30, -10, -40, -50, -60};
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(m["joints_deg"][k].get<double>(), model_joints[k], 1e-7) << k;
  // A range is the controller's: J3 at -190 deg on the pendant is beyond its -180 deg.
  const Output beyond = fk("fanuc_m10ia", "0,0,-190,0,0,0", text());
  EXPECT_NE(beyond.err.find("joint 3 at -190 deg is outside the range -180 .. 265 deg of 'fanuc_m10ia' [W0900]"),
            std::string::npos)
      << beyond.err;
}

// --near answers in the configuration nearest the guess, whichever that is: near Table 2's
// example 1, example 1; near its other wrist configuration, that one.
TEST(Commands, IkNearAnswersInTheConfigurationNearestTheGuess) {
  const Output f = fk("cart01", "10,-20,30,-40,50,-60");
  ASSERT_EQ(f.code, 0) << f.err;
  const auto j = nlohmann::json::parse(f.out);
  std::string pose;
  for (int i = 0; i < 6; ++i) pose += fmt::format("{}{:.17g}", i ? "," : "", j["pose"][i].get<double>());

  const Output near = ik("cart01", pose, "", "15,-15,25,-45,45,-55");
  ASSERT_EQ(near.code, 0) << near.err;
  const auto r = nlohmann::json::parse(near.out);
  const double exact[6] = {10, -20, 30, -40, 50, -60};
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(r["joints_deg"][k].get<double>(), exact[k], 1e-7) << k;

  // The other wrist configuration, (-9.5, -19.6, 15.2, 127.0, -60.9, 109.1) deg with this
  // offset wrist: what a solve seeded on that branch finds.
  const std::string other_wrist = "10,-20,30,140,-50,120";
  const Output flipped = ik("cart01", pose, "", other_wrist);
  ASSERT_EQ(flipped.code, 0) << flipped.err;
  const Output seeded = ik("cart01", pose, other_wrist);
  ASSERT_EQ(seeded.code, 0) << seeded.err;
  const auto a = nlohmann::json::parse(flipped.out)["joints_deg"];
  const auto b = nlohmann::json::parse(seeded.out)["joints_deg"];
  EXPECT_NEAR(a[3].get<double>(), 127.0229, 1e-4);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(a[k].get<double>(), b[k].get<double>(), 1e-6) << k;
}

// Near a singular surface the walk from the ideal solution nearest the guess can end on a
// branch far from it: here one 62 deg away on joint 1, while a configuration 3 deg from the
// guess meets the pose. --near walks from the guess and every ideal solution, and keeps the
// nearest answer.
TEST(Commands, IkNearKeepsTheNearestAnswerOfItsWalks) {
  const Output near = ik("cart01", "252.251,1326.559,314.332,50.8662,-56.2157,-126.1227", "",
                         "136.27,48.92,98.88,-120.91,-107.52,235.59");
  ASSERT_EQ(near.code, 0) << near.err;
  const auto r = nlohmann::json::parse(near.out);
  const double nearest[6] = {133.0852, 49.8222, 100.5533, -116.5568, -104.2510, 234.4528};
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(r["joints_deg"][k].get<double>(), nearest[k], 1e-3) << k;
}

TEST(Commands, IkNearAndSeedExcludeEachOther) {
  const Output both = ik("cart01", "500,800,0,0,180,0", "0,0,0,0,0,0", "0,0,0,0,0,0");
  EXPECT_EQ(both.code, 2);
  EXPECT_EQ(both.err, "weldc ik: error: --seed and --near exclude each other: give one\nRun with --help for more information.\n");
  const Output bad = ik("cart01", "500,800,0,0,180,0", "", "1,2,3");
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.err.rfind("weldc ik: error: --near needs ", 0), 0u) << bad.err;
}

TEST(Commands, IkOutOfReachExitsOneWithTheReason) {
  const Output i = ik("mini6", "5000,0,0,0,0,0", "0,0,0,0,0,0");
  EXPECT_EQ(i.code, 1);
  const auto r = nlohmann::json::parse(i.out);
  EXPECT_EQ(r["status"], "unreachable");
  EXPECT_GT(r["reach_shortfall_mm"].get<double>(), 3000);
  EXPECT_EQ(i.err.rfind("weldc ik: error: no solution on 'mini6': out of reach by ", 0), 0u) << i.err;
}

TEST(Commands, BadJointsAreAUsageError) {
  const Output f = fk("cart01", "10,-20,abc,1,2,3");
  EXPECT_EQ(f.code, 2);
  EXPECT_EQ(f.err, "weldc fk: error: --joints needs 'abc' is not a number\nRun with --help for more information.\n");
}

TEST(Commands, UnknownRobotIsAnInputError) {
  CommonOptions text = json();
  text.format = OutputFormat::kText;
  const Output f = fk("cart99", "0,0,0,0,0,0", text);
  EXPECT_EQ(f.code, 1);
  EXPECT_EQ(f.err, "weldc: error: no 'robots/cart99' in the standard library (searched " WELDC_SOURCE_DIR
                   "/stdlib) [E0202]\n1 error\n");
}

}  // namespace
}  // namespace weldc
