#include "compiler/build/readback.h"

#include <cmath>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "runtime/testdata/paper_robots.h"

namespace weldc {
namespace {

// A back-end whose files hold the joints it is given, as a format that rounds would.
class FakeBackend : public Backend {
 public:
  explicit FakeBackend(std::optional<std::vector<Joints>> written) : written_(std::move(written)) {}
  std::string_view name() const override { return "fake"; }
  std::optional<std::vector<OutputFile>> emit(const job::Job&, Diagnostics&, Span) const override { return {}; }
  std::optional<std::vector<Joints>> written_joints(const job::Job&, const std::vector<OutputFile>&) const override {
    return written_;
  }

 private:
  std::optional<std::vector<Joints>> written_;
};

struct Fixture {
  Kinematics robot{paper_cart01()};
  job::Job job;
  Fixture() {
    job.section = "S1";
    job.robot = "cart01";
    const Joints q = joints_deg(10, -20, 30, -40, 50, -60);
    job.points = {{"T01", true, robot.tip(q), q}};
  }
};

TEST(WrittenDeviation, IsTheTipErrorOfTheJointsAsWritten) {
  Fixture f;
  Joints rounded = f.job.points[0].joints;
  rounded[0] += 1e-4;  // the reference format's last decimal, on joint 1
  Diagnostics diags;
  const auto mm = written_deviation(f.job, FakeBackend({{rounded}}), {}, f.robot, diags, {});
  ASSERT_TRUE(mm);
  EXPECT_NEAR(*mm, (f.robot.tip(rounded).p - f.job.points[0].tip.p).norm(), 1e-12);
  EXPECT_GT(*mm, 0.01);
  EXPECT_LT(*mm, 0.05);
  EXPECT_EQ(diags.all().size(), 0u) << "within the default tolerance";

  f.job.controller.tip_tolerance_mm = 0.001;
  Diagnostics tight;
  ASSERT_TRUE(written_deviation(f.job, FakeBackend({{rounded}}), {}, f.robot, tight, {}));
  ASSERT_EQ(tight.all().size(), 1u);
  EXPECT_EQ(tight.warning_count(), 1);
  EXPECT_EQ(tight.error_count(), 0);
  EXPECT_EQ(tight.all()[0].message,
            fmt::format("section 'S1': the joints target 'fake' writes put the tip of 'T01' {:.3f} mm from its target, "
                        "beyond the tolerance 0.001 mm of 'cart01'",
                        *mm));
}

TEST(WrittenDeviation, FilesThatDoNotReadBackAreAnInternalError) {
  Fixture f;
  Diagnostics diags;
  EXPECT_FALSE(written_deviation(f.job, FakeBackend(std::nullopt), {}, f.robot, diags, {}));
  ASSERT_EQ(diags.all().size(), 1u);
  EXPECT_EQ(info(diags.all()[0].id).id, std::string("E0711"));
  EXPECT_EQ(diags.all()[0].message, "section 'S1': the files of target 'fake' do not read back to the job's 1 teaching points");
  Diagnostics short_of_points;
  EXPECT_FALSE(written_deviation(f.job, FakeBackend(std::vector<Joints>{}), {}, f.robot, short_of_points, {}));
  EXPECT_EQ(short_of_points.error_count(), 1);
}

TEST(WrittenDeviation, ANotANumberIsTheWorstOfAll) {
  Fixture f;
  Joints broken = f.job.points[0].joints;
  broken[2] = std::nan("");
  Diagnostics diags;
  const auto mm = written_deviation(f.job, FakeBackend({{broken}}), {}, f.robot, diags, {});
  ASSERT_TRUE(mm);
  EXPECT_TRUE(std::isnan(*mm));
  EXPECT_EQ(diags.warning_count(), 1) << "a NaN is never within a tolerance";
}

}  // namespace
}  // namespace weldc
