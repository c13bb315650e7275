// A plan as a picture (SVG): a Gantt chart, one row a robot system, its sections as bars
// coloured by section type and the cart's moves between them, the finish time marked; beside
// it the block from above, each cell coloured by the robot that welds it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "compiler/sema/cells.h"

namespace weldc {

struct ChartBar {
  double start_s = 0, end_s = 0;
  std::string label;  // the section's id, or the cell moved to
  std::string type;   // the section's type; empty: a move of the cart
};

struct ChartRow {
  std::string system;
  std::vector<ChartBar> bars;
};

struct ChartCell {
  std::string name;
  CellPoint at;
  int row = -1;  // the robot welding it (an index into the rows), -1: none
};

struct Chart {
  std::string block;
  std::vector<ChartRow> rows;
  std::vector<ChartCell> cells;  // those with a place
  double finish_s = 0;
};

std::string chart_svg(const Chart& chart);

}  // namespace weldc
