#include "compiler/plan/bound.h"

#include <random>

#include <gtest/gtest.h>

namespace weldc::plan {
namespace {

// CBC's bound on small problems: never above the best plan there is (here the assignment with
// setups alone, cells without places: every order the same), and equal to it where CBC proves
// it; its assignment is one.
TEST(AssignmentBound, IsTheBestAssignmentWhereProvenAndNeverAboveAPlan) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> weld(100, 1000);
  for (int trial = 0; trial < 10; ++trial) {
    Problem p;
    p.systems = {"a", "b", "c"};
    for (int c = 0; c < 7; ++c) {
      p.cells.push_back(Cell{"C" + std::to_string(c), std::nullopt, {c}});
      p.weld_s.push_back({weld(rng), c % 3 == 0 ? kCannot : weld(rng), weld(rng)});
    }
    // The best assignment, by trying each one.
    double best = kCannot;
    for (int code = 0; code < 3 * 3 * 3 * 3 * 3 * 3 * 3; ++code) {
      std::vector<double> end(3, 0);
      int rest = code;
      for (int c = 0; c < 7; ++c, rest /= 3) end[rest % 3] += p.weld_s[c][rest % 3] + p.moves.setup_s;
      best = std::min(best, std::max({end[0], end[1], end[2]}));
    }
    const AssignmentBound b = assignment_bound(p, 20000, 60);
    ASSERT_TRUE(b.optimal);
    EXPECT_NEAR(b.bound_s, best, 1e-6 * best);
    ASSERT_EQ(b.system_of_cell.size(), 7u);
    std::vector<std::vector<int>> routes(3);
    for (int c = 0; c < 7; ++c) {
      ASSERT_GE(b.system_of_cell[c], 0);
      EXPECT_LT(p.weld_s[c][b.system_of_cell[c]], kCannot);
      routes[b.system_of_cell[c]].push_back(c);
    }
    EXPECT_NEAR(timed(p, routes).finish_s, best, 1e-6 * best);
    EXPECT_LE(lower_bound(p), b.bound_s + 1e-6);
  }
}

}  // namespace
}  // namespace weldc::plan
