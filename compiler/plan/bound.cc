#include "compiler/plan/bound.h"

#include <algorithm>
#include <cmath>

#include <coin/CbcModel.hpp>
#include <coin/CoinPackedMatrix.hpp>
#include <coin/OsiClpSolverInterface.hpp>

namespace weldc::plan {

AssignmentBound assignment_bound(const Problem& problem, int node_limit, double time_limit_s) {
  AssignmentBound out;
  const size_t systems = problem.systems.size();
  // Columns: x(c, k) for each system k that can weld cell c, then T, the finish time.
  struct Pair {
    int cell, system;
  };
  std::vector<Pair> pairs;
  std::vector<bool> planned(problem.cells.size(), false);
  for (size_t c = 0; c < problem.cells.size(); ++c) {
    for (size_t k = 0; k < systems; ++k) {
      if (problem.weld_s[c][k] == kCannot) continue;
      pairs.push_back({static_cast<int>(c), static_cast<int>(k)});
      planned[c] = true;
    }
  }
  if (pairs.empty()) return out;
  const int columns = static_cast<int>(pairs.size()) + 1, finish = columns - 1;
  // Rows: each planned cell on one system; each system's cells, a setup each, by T.
  CoinPackedMatrix rows(false, 0, 0);
  rows.setDimensions(0, columns);
  std::vector<double> row_lower, row_upper;
  std::vector<int> row_of_cell(problem.cells.size(), -1);
  for (size_t c = 0; c < problem.cells.size(); ++c) {
    if (!planned[c]) continue;
    CoinPackedVector row;
    for (size_t j = 0; j < pairs.size(); ++j) {
      if (pairs[j].cell == static_cast<int>(c)) row.insert(static_cast<int>(j), 1.0);
    }
    row_of_cell[c] = rows.getNumRows();
    rows.appendRow(row);
    row_lower.push_back(1);
    row_upper.push_back(1);
  }
  for (size_t k = 0; k < systems; ++k) {
    CoinPackedVector row;
    for (size_t j = 0; j < pairs.size(); ++j) {
      if (pairs[j].system == static_cast<int>(k)) {
        row.insert(static_cast<int>(j), problem.weld_s[pairs[j].cell][k] + problem.moves.setup_s);
      }
    }
    row.insert(finish, -1.0);
    rows.appendRow(row);
    row_lower.push_back(-COIN_DBL_MAX);
    row_upper.push_back(0);
  }
  std::vector<double> column_lower(columns, 0), column_upper(columns, 1), objective(columns, 0);
  column_upper[finish] = COIN_DBL_MAX;
  objective[finish] = 1;

  OsiClpSolverInterface solver;
  solver.messageHandler()->setLogLevel(0);
  solver.loadProblem(rows, column_lower.data(), column_upper.data(), objective.data(), row_lower.data(), row_upper.data());
  for (int j = 0; j < finish; ++j) solver.setInteger(j);
  CbcModel model(solver);
  model.setLogLevel(0);
  model.messageHandler()->setLogLevel(0);
  model.setMaximumNodes(node_limit);
  model.setMaximumSeconds(time_limit_s);
  model.branchAndBound();
  out.optimal = model.isProvenOptimal();
  out.bound_s = std::max(0.0, model.getBestPossibleObjValue());
  if (const double* best = model.bestSolution(); best != nullptr) {
    out.system_of_cell.assign(problem.cells.size(), -1);
    for (size_t j = 0; j < pairs.size(); ++j) {
      if (best[j] > 0.5) out.system_of_cell[pairs[j].cell] = pairs[j].system;
    }
    if (out.optimal) out.bound_s = std::max(out.bound_s, model.getObjValue() - 1e-6);
  }
  return out;
}

}  // namespace weldc::plan
