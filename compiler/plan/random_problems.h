// Test and benchmark support: blocks of random cells, as the scheduling tests and the planning
// benchmark use them.
#pragma once

#include <random>
#include <string>

#include "compiler/plan/schedule.h"

namespace weldc::plan {

inline Cell cell_at(const std::string& name, double x, double y) {
  Cell c;
  c.name = name;
  c.place = CellPoint{x, y};
  return c;
}

// A block of `cells` cells on a grid 850 by 900 mm, on `systems` systems, each cell's time on
// each system drawn from `rng`; a system cannot weld a cell one time in `cannot`.
inline Problem random_problem(std::mt19937& rng, int cells, int systems, int cannot) {
  Problem p;
  // Names appended, not "cart" + ...: g++ 12 warns of that (-Wrestrict) where it is inlined.
  for (int k = 0; k < systems; ++k) p.systems.push_back(std::string("cart").append(std::to_string(k)));
  std::uniform_real_distribution<double> weld(300, 3000), slower(1, 2);
  std::uniform_int_distribution<int> no(0, cannot);
  for (int c = 0; c < cells; ++c) {
    p.cells.push_back(cell_at(std::string("C").append(std::to_string(c)), 850.0 * (c % 8), 900.0 * (c / 8)));
    const double base = weld(rng);
    std::vector<double> row;
    for (int k = 0; k < systems; ++k) row.push_back(cannot > 0 && no(rng) == 0 && k > 0 ? kCannot : base * slower(rng));
    p.weld_s.push_back(row);
  }
  return p;
}

}  // namespace weldc::plan
