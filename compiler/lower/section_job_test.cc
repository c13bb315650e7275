#include "compiler/lower/section_job.h"

#include <gtest/gtest.h>

#include "compiler/front/workspace.h"
#include "compiler/lower/lower.h"
#include "compiler/sema/robots.h"

namespace weldc {
namespace {

// One section of the example block, ready to compile with the limits a test sets.
class OneSection : public testing::Test {
 protected:
  void SetUp() override {
    ASSERT_GE(ws_.load(WELDC_SOURCE_DIR "/tests/cases/compile/fail_touch_too_short.weld"), 0);
    ASSERT_FALSE(diags_.has_errors());
    const ast::Block& block = *ws_.block("SHORT").decl;
    const ast::Program& program = *ws_.program("vertical_fillet_std").decl;
    lowered_ = lower_program(ws_, program);
    ASSERT_TRUE(lowered_);
    robot_.emplace(*robot_model(ws_, "cart01"));
    in_.block = "SHORT";
    in_.section = &block.sections[0];
    in_.type = ws_.section("vertical_fillet").decl;
    in_.rules = ws_.rules_for("vertical_fillet").decl;
    in_.program = &*lowered_;
    in_.robot = &*robot_;
  }

  Diagnostics diags_;
  Workspace ws_{diags_, {WELDC_SOURCE_DIR "/stdlib"}};
  std::optional<job::Program> lowered_;
  std::optional<Kinematics> robot_;
  SectionInputs in_;
};

TEST_F(OneSection, CompilesWithTheDefaultLimits) {
  Diagnostics diags;
  const auto job = compile_section(in_, diags);
  ASSERT_TRUE(job) << diags.all().at(0).message;
  EXPECT_EQ(job->points.size(), 5u);
}

// An IK stopped before it converges is refused with what it reached, not taken.
TEST_F(OneSection, AnIkThatDoesNotConvergeIsRefused) {
  in_.limits.ik.max_iterations = 1;
  Diagnostics diags;
  EXPECT_FALSE(compile_section(in_, diags));
  ASSERT_GE(diags.all().size(), 1u);
  const Diagnostic& d = diags.all()[0];
  EXPECT_EQ(info(d.id).id, std::string("E0704"));
  EXPECT_TRUE(d.message.starts_with("section 'S1': 'T01' (at 'H1'): not converged after "))
      << d.message;
}

// The margin is the compiler's to set: at 0.5, the block's points are all too near a singularity.
TEST_F(OneSection, RefusesWhatIsNearerASingularityThanTheMargin) {
  in_.limits.singularity_margin = 0.5;
  Diagnostics diags;
  EXPECT_FALSE(compile_section(in_, diags));
  ASSERT_GE(diags.all().size(), 1u);
  EXPECT_EQ(info(diags.all()[0].id).id, std::string("E0702"));
}

}  // namespace
}  // namespace weldc
