#include "weldc/runtime/placement.h"

#include <gtest/gtest.h>

namespace weldc {
namespace {

// Joints that change with the displacement as a linear map: what the seeds are exact for.
Joints joints_at(const Joints& whole_path, const Displacement& d) {
  Joints q = whole_path;
  q[0] += 0.002 * d.offset_mm.x() - 0.5 * d.turn_rad;
  q[1] += 0.001 * d.offset_mm.y() + 0.0005 * d.offset_mm.z();
  q[2] -= 0.003 * d.offset_mm.z();
  q[3] += 0.7 * d.turn_rad;
  q[5] += 0.0004 * d.offset_mm.x() + 0.0002 * d.offset_mm.y();
  return q;
}

// The tolerance's corners and its axes: every run from the one whose displacement the runs
// before it combine to is seeded, and exactly where the joints change linearly.
TEST(DisplacedSeeds, ARunTheRunsBeforeSpanIsSeededByTheirCombination) {
  const std::vector<Joints> ends = {Joints::Constant(0.3), Joints::Constant(-0.2)};
  const std::vector<Displacement> runs = placement_samples(Placement{});
  DisplacedSeeds seeds(ends, runs);
  std::vector<int> unseeded;
  for (size_t run = 0; run < runs.size(); ++run) {
    seeds.begin(run);
    for (size_t end = 0; end < ends.size(); ++end) {
      const Joints answer = joints_at(ends[end], runs[run]);
      if (const std::optional<Joints> seed = seeds.seed(end)) {
        EXPECT_LT((*seed - answer).cwiseAbs().maxCoeff(), 1e-12) << run;
      } else if (end == 0) {
        unseeded.push_back(static_cast<int>(run));
      }
      seeds.answer(end, answer);
    }
  }
  // The first corner, and the two that differ from it along x and y only; after the one along z
  // too, four independent displacements span them all.
  EXPECT_EQ(unseeded, (std::vector<int>{0, 1, 2, 4}));
}

// Joints that change with the displacement to second order as well: its products two at a time.
Joints joints_to_second_order(const Joints& whole_path, const Displacement& d) {
  Joints q = joints_at(whole_path, d);
  const Vec3& o = d.offset_mm;
  const double turn = d.turn_rad * 1000;
  q[0] += 2e-5 * o.x() * o.y() - 3e-6 * o.x() * o.x();
  q[1] += 1e-5 * o.z() * turn + 4e-6 * turn * turn;
  q[4] -= 5e-6 * o.y() * o.y() + 2e-6 * o.x() * turn;
  q[2] += 3e-6 * o.z() * o.z() - 1e-6 * o.y() * o.z() + 2e-6 * o.x() * o.z() - 3e-6 * o.y() * turn;
  return q;
}

// Once the runs before span a run's displacement and its products two at a time, its seeds are
// exact to second order: the corners that the ones before span so (the eighth, whose three
// offsets' signs the seven before combine to, and from the twelfth on all but the thirteenth),
// and each axis's second run. The corners give the squares only as their sum: an offset's first
// run alone, its own square not yet spanned, is seeded to first order; the turn's, after the
// three offsets', is spanned.
TEST(DisplacedSeeds, ARunTheRunsBeforeSpanToSecondOrderIsSeededExactlyToSecondOrder) {
  const std::vector<Joints> ends = {Joints::Constant(0.3)};
  const std::vector<Displacement> runs = placement_samples(Placement{});
  DisplacedSeeds seeds(ends, runs);
  std::vector<int> inexact;
  for (size_t run = 0; run < runs.size(); ++run) {
    seeds.begin(run);
    const Joints answer = joints_to_second_order(ends[0], runs[run]);
    const std::optional<Joints> seed = seeds.seed(0);
    if (!seed || (*seed - answer).cwiseAbs().maxCoeff() > 1e-12) inexact.push_back(static_cast<int>(run));
    seeds.answer(0, answer);
  }
  EXPECT_EQ(inexact, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 8, 9, 10, 12, 16, 18, 20}));
}

// The combinations are kept from one job to the next: runs of another list combine their own,
// not the last one's.
TEST(DisplacedSeeds, OtherRunsCombineTheirOwn) {
  const std::vector<Joints> ends = {Joints::Constant(0.3)};
  const auto along = [](double x, double y) { return Displacement{Vec3(x, y, 0), 0}; };
  // The third run twice the first and once the second, then once each.
  for (const double twice : {2.0, 1.0, 2.0}) {
    const std::vector<Displacement> runs = {along(8, 0), along(0, 8), along(8 * twice, 8)};
    DisplacedSeeds seeds(ends, runs);
    for (size_t run = 0; run < runs.size(); ++run) {
      seeds.begin(run);
      const Joints answer = joints_at(ends[0], runs[run]);
      if (run == 2) {
        ASSERT_TRUE(seeds.seed(0).has_value()) << twice;
        EXPECT_LT((*seeds.seed(0) - answer).cwiseAbs().maxCoeff(), 1e-12) << twice;
      }
      seeds.answer(0, answer);
    }
  }
}

// An end a run before did not solve (a joint move's, or after it stopped) gives no seed.
TEST(DisplacedSeeds, AnEndARunBeforeDidNotSolveIsNotSeeded) {
  const std::vector<Joints> ends = {Joints::Zero(), Joints::Zero()};
  const std::vector<Displacement> runs = placement_samples(Placement{});
  DisplacedSeeds seeds(ends, runs);
  for (int run = 0; run < 3; ++run) {
    seeds.begin(run);
    seeds.answer(0, joints_at(ends[0], runs[run]));
    if (run != 1) seeds.answer(1, joints_at(ends[1], runs[run]));
  }
  seeds.begin(3);  // (+8, +8, -8) mm, -1 deg: the second and third less the first
  EXPECT_TRUE(seeds.seed(0).has_value());
  EXPECT_FALSE(seeds.seed(1).has_value());
  EXPECT_FALSE(seeds.seed(2).has_value()) << "no such end";
}

}  // namespace
}  // namespace weldc
