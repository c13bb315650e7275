// A block's production plan as a scheduling problem: cells (the places a cart is set down in),
// each welded whole by one robot system from one placement, each system's cells in an order,
// and the block's finish time (docs/plan.md). Pure: no files, no threads, deterministic.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "compiler/sema/cells.h"

namespace weldc::plan {

inline constexpr double kCannot = std::numeric_limits<double>::infinity();

struct Cell {
  std::string name;  // the block's cell, or the section's id where the section names none
  std::optional<CellPoint> place;  // none: a section without a cell
  std::vector<int> sections;  // the block's sections welded from it, in manifest order
};

struct Problem {
  std::vector<std::string> systems;
  std::vector<Cell> cells;
  // weld_s[c][k]: how long system k takes to weld cell c's sections (their simulated cycles),
  // kCannot where it cannot weld one of them.
  std::vector<std::vector<double>> weld_s;
  CartMoves moves;
};

// The time of a move to `to` from `from` (none: the system's first cell): the setup, plus the
// distance where both cells have a place.
double move_s(const CartMoves& moves, const Cell* from, const Cell& to);

struct Route {
  std::vector<int> cells;  // in the order welded
  double weld_s = 0, move_s = 0;
  double finish_s() const { return weld_s + move_s; }
};

struct Plan {
  std::vector<Route> routes;  // one a system, as Problem::systems
  double finish_s = 0;        // the block's: the latest route's end
  double move_total_s = 0;
  bool feasible = true;  // every cell on a system that can weld it
};

// The plan of these routes, timed.
Plan timed(const Problem& problem, std::vector<std::vector<int>> routes);

// The plan of these routes, each ordered to move its cart least (nearest neighbour from each
// cell, then 2-opt).
Plan ordered_routes(const Problem& problem, std::vector<std::vector<int>> routes);

// Longest cells first, each to the system on which it would end soonest, appended after that
// system's nearest cell; then each route ordered by nearest neighbour.
Plan longest_first(const Problem& problem);

// `start` improved by local search until no move helps: a cell moved from one system to another
// or two cells swapped, each route then ordered again (nearest neighbour and 2-opt). Judged by
// the finish time, then the spread of the routes' ends, then the moving time. Deterministic.
Plan improved(const Problem& problem, Plan start);

// A bound no plan can beat: every cell takes at least its quickest system's time and a setup,
// so the block takes at least the longest such cell, at least their sum shared by all the
// systems, and at least, on each system, the cells only it can weld.
double lower_bound(const Problem& problem);

// The cells that no system can weld whole.
std::vector<int> cells_no_system_can_weld(const Problem& problem);

}  // namespace weldc::plan
