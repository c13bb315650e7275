#include "compiler/plan/schedule.h"
#include "compiler/plan/random_problems.h"

#include <algorithm>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

namespace weldc::plan {
namespace {

// The finish time of `plan`, recomputed from its routes alone.
double finish_of(const Problem& p, const Plan& plan) {
  double finish = 0;
  for (size_t k = 0; k < plan.routes.size(); ++k) {
    double clock = 0;
    for (size_t n = 0; n < plan.routes[k].cells.size(); ++n) {
      const int c = plan.routes[k].cells[n];
      clock += move_s(p.moves, n == 0 ? nullptr : &p.cells[plan.routes[k].cells[n - 1]], p.cells[c]) + p.weld_s[c][k];
    }
    finish = std::max(finish, clock);
  }
  return finish;
}

// The best plan there is, by trying every assignment and every order (tiny problems only).
double optimum(const Problem& p) {
  const int n = static_cast<int>(p.cells.size()), m = static_cast<int>(p.systems.size());
  double best = kCannot;
  std::vector<int> of(n, 0);
  for (;;) {
    double finish = 0;
    for (int k = 0; k < m && finish < best; ++k) {
      std::vector<int> mine;
      for (int c = 0; c < n; ++c) {
        if (of[c] == k) mine.push_back(c);
      }
      double route = kCannot;
      do {
        double clock = 0;
        for (size_t i = 0; i < mine.size(); ++i) {
          clock += move_s(p.moves, i == 0 ? nullptr : &p.cells[mine[i - 1]], p.cells[mine[i]]) + p.weld_s[mine[i]][k];
        }
        route = std::min(route, clock);
      } while (std::next_permutation(mine.begin(), mine.end()));
      finish = std::max(finish, route);
    }
    best = std::min(best, finish);
    int c = 0;
    while (c < n && ++of[c] == m) of[c++] = 0;
    if (c == n) return best;
  }
}

TEST(Schedule, AMoveIsItsSetupAndItsDistanceAtTheMovesSpeed) {
  const CartMoves cost{300, 100};
  const Cell a = cell_at("A", 0, 0), b = cell_at("B", 3000, 4000);
  Cell unplaced;
  EXPECT_DOUBLE_EQ(move_s(cost, nullptr, a), 300);
  EXPECT_DOUBLE_EQ(move_s(cost, &a, b), 300 + 50);
  EXPECT_DOUBLE_EQ(move_s(cost, &a, unplaced), 300);
}

// Every cell planned once, on a system that can weld it; each route's times add up; the
// bound is below the plan, and on small problems the plan is the best there is or near it.
TEST(Schedule, PlansAreFeasibleTimedRightAndAboveTheBound) {
  std::mt19937 rng(45);
  for (int trial = 0; trial < 12; ++trial) {
    const Problem p = random_problem(rng, 6, 2 + trial % 2, trial % 3 == 0 ? 3 : 0);
    const Plan start = longest_first(p);
    const Plan plan = improved(p, start);
    std::vector<int> seen;
    for (size_t k = 0; k < plan.routes.size(); ++k) {
      for (const int c : plan.routes[k].cells) {
        seen.push_back(c);
        EXPECT_LT(p.weld_s[c][k], kCannot) << "cell " << c << " on a system that cannot weld it";
      }
    }
    std::sort(seen.begin(), seen.end());
    std::vector<int> every(p.cells.size());
    std::iota(every.begin(), every.end(), 0);
    EXPECT_EQ(seen, every) << "every cell once";
    EXPECT_TRUE(plan.feasible);
    EXPECT_NEAR(plan.finish_s, finish_of(p, plan), 1e-6);
    EXPECT_LE(plan.finish_s, start.finish_s + 1e-6) << "the search never makes the start worse";
    const double best = optimum(p);
    EXPECT_LE(lower_bound(p), best + 1e-6);
    EXPECT_LE(best, plan.finish_s + 1e-6);
    EXPECT_LE(plan.finish_s, 1.10 * best) << "trial " << trial;
  }
}

// Twenty random blocks of 50 to 300 cells on 2 to 8 systems, some cells only some systems can
// weld: every plan feasible, its finish time the one its routes give, no worse than longest
// first, and the same plan each time it is made.
TEST(Schedule, TwentyRandomBlocks) {
  std::mt19937 rng(21);
  std::uniform_int_distribution<int> cells(50, 300), systems(2, 8);
  for (int block = 0; block < 20; ++block) {
    const Problem p = random_problem(rng, cells(rng) / 4, systems(rng), 4);
    const Plan first = longest_first(p);
    const Plan plan = improved(p, first);
    ASSERT_TRUE(plan.feasible) << "block " << block;
    EXPECT_NEAR(plan.finish_s, finish_of(p, plan), 1e-6);
    EXPECT_LE(plan.finish_s, first.finish_s + 1e-6);
    EXPECT_GE(plan.finish_s, lower_bound(p) - 1e-6);
    size_t planned = 0;
    for (const Route& r : plan.routes) planned += r.cells.size();
    EXPECT_EQ(planned, p.cells.size());
    const Plan again = improved(p, longest_first(p));
    for (size_t k = 0; k < plan.routes.size(); ++k) EXPECT_EQ(plan.routes[k].cells, again.routes[k].cells);
  }
}

TEST(Schedule, ACellNoSystemCanWeldIsLeftOutAndSaid) {
  Problem p;
  p.systems = {"a", "b"};
  p.cells = {cell_at("A", 0, 0), cell_at("B", 0, 900)};
  p.weld_s = {{100, 200}, {kCannot, kCannot}};
  EXPECT_EQ(cells_no_system_can_weld(p), std::vector<int>{1});
  const Plan plan = improved(p, longest_first(p));
  EXPECT_TRUE(plan.feasible);
  EXPECT_EQ(plan.routes[0].cells, std::vector<int>{0});
  EXPECT_TRUE(plan.routes[1].cells.empty());
}

}  // namespace
}  // namespace weldc::plan
