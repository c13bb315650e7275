#include "compiler/plan/schedule.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>

namespace weldc::plan {
namespace {

double route_move_s(const Problem& p, const std::vector<int>& cells) {
  double total = 0;
  for (size_t i = 0; i < cells.size(); ++i) total += move_s(p.moves, i == 0 ? nullptr : &p.cells[cells[i - 1]], p.cells[cells[i]]);
  return total;
}

// The cells of one route in the order that moves the cart least: nearest neighbour from each
// cell in turn, the best of them, then 2-opt (a stretch reversed) while that shortens it.
std::vector<int> ordered(const Problem& p, std::vector<int> cells) {
  if (cells.size() < 3) {
    std::sort(cells.begin(), cells.end());
    if (cells.size() == 2 && route_move_s(p, {cells[1], cells[0]}) < route_move_s(p, cells)) std::swap(cells[0], cells[1]);
    return cells;
  }
  std::sort(cells.begin(), cells.end());
  std::vector<int> best;
  double best_s = kCannot;
  for (size_t start = 0; start < cells.size(); ++start) {
    std::vector<int> route{cells[start]};
    std::vector<bool> taken(cells.size(), false);
    taken[start] = true;
    while (route.size() < cells.size()) {
      size_t next = 0;
      double nearest = kCannot;
      for (size_t i = 0; i < cells.size(); ++i) {
        if (taken[i]) continue;
        const double s = move_s(p.moves, &p.cells[route.back()], p.cells[cells[i]]);
        if (s < nearest) {
          nearest = s;
          next = i;
        }
      }
      taken[next] = true;
      route.push_back(cells[next]);
    }
    if (const double s = route_move_s(p, route); s < best_s - 1e-9) {
      best_s = s;
      best = std::move(route);
    }
  }
  for (bool better = true; better;) {
    better = false;
    for (size_t i = 0; i + 1 < best.size(); ++i) {
      for (size_t j = i + 1; j < best.size(); ++j) {
        std::vector<int> candidate = best;
        std::reverse(candidate.begin() + static_cast<long>(i), candidate.begin() + static_cast<long>(j) + 1);
        if (const double s = route_move_s(p, candidate); s < best_s - 1e-9) {
          best_s = s;
          best = std::move(candidate);
          better = true;
        }
      }
    }
  }
  return best;
}

// `route` with cell `c` where it adds the least moving.
std::vector<int> inserted(const Problem& p, std::vector<int> route, int c) {
  size_t best = route.size();
  double best_s = kCannot;
  for (size_t at = 0; at <= route.size(); ++at) {
    route.insert(route.begin() + static_cast<long>(at), c);
    if (const double s = route_move_s(p, route); s < best_s - 1e-9) {
      best_s = s;
      best = at;
    }
    route.erase(route.begin() + static_cast<long>(at));
  }
  route.insert(route.begin() + static_cast<long>(best), c);
  return route;
}

// How one plan compares with another: sooner finished, then the routes' ends closer together
// (which lets a later step finish sooner), then less moving.
std::tuple<double, double, double> judged(const Plan& plan) {
  double spread = 0;
  for (const Route& r : plan.routes) spread += r.finish_s() * r.finish_s();
  return {plan.feasible ? plan.finish_s : kCannot, spread, plan.move_total_s};
}

bool better(const Plan& a, const Plan& b) {
  const auto [fa, sa, ma] = judged(a);
  const auto [fb, sb, mb] = judged(b);
  if (std::abs(fa - fb) > 1e-6) return fa < fb;
  if (std::abs(sa - sb) > 1e-3) return sa < sb;
  return ma < mb - 1e-6;
}

std::vector<std::vector<int>> routes_of(const Plan& plan) {
  std::vector<std::vector<int>> routes;
  for (const Route& r : plan.routes) routes.push_back(r.cells);
  return routes;
}

}  // namespace

double move_s(const CartMoves& moves, const Cell* from, const Cell& to) {
  return cart_move_s(moves, from ? from->place : std::nullopt, to.place);
}

Plan timed(const Problem& problem, std::vector<std::vector<int>> routes) {
  Plan plan;
  plan.routes.resize(problem.systems.size());
  for (size_t k = 0; k < routes.size() && k < plan.routes.size(); ++k) {
    Route& r = plan.routes[k];
    r.cells = std::move(routes[k]);
    for (const int c : r.cells) {
      r.weld_s += problem.weld_s[c][k];
      plan.feasible = plan.feasible && problem.weld_s[c][k] < kCannot;
    }
    r.move_s = route_move_s(problem, r.cells);
    plan.finish_s = std::max(plan.finish_s, r.finish_s());
    plan.move_total_s += r.move_s;
  }
  return plan;
}

Plan ordered_routes(const Problem& problem, std::vector<std::vector<int>> routes) {
  for (std::vector<int>& r : routes) r = ordered(problem, std::move(r));
  return timed(problem, std::move(routes));
}

Plan longest_first(const Problem& problem) {
  const size_t systems = problem.systems.size();
  std::vector<int> order(problem.cells.size());
  std::iota(order.begin(), order.end(), 0);
  const auto quickest = [&](int c) { return *std::min_element(problem.weld_s[c].begin(), problem.weld_s[c].end()); };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return quickest(a) > quickest(b); });
  std::vector<std::vector<int>> routes(systems);
  std::vector<double> end(systems, 0);
  for (const int c : order) {
    if (quickest(c) == kCannot) continue;  // no system can: left out, and said
    size_t best = systems;
    double best_end = kCannot;
    for (size_t k = 0; k < systems; ++k) {
      if (problem.weld_s[c][k] == kCannot) continue;
      double move = problem.moves.setup_s;
      if (!routes[k].empty()) {
        move = kCannot;
        for (const int other : routes[k]) move = std::min(move, move_s(problem.moves, &problem.cells[other], problem.cells[c]));
      }
      if (const double e = end[k] + move + problem.weld_s[c][k]; e < best_end - 1e-9) {
        best_end = e;
        best = k;
      }
    }
    routes[best].push_back(c);
    end[best] = best_end;
  }
  return ordered_routes(problem, std::move(routes));
}

Plan improved(const Problem& problem, Plan plan) {
  const size_t systems = problem.systems.size();
  // Passes over every move and swap, each taken where it helps, until a pass finds none (or
  // the bound on passes, which keeps a large block's search short).
  constexpr int kMaxPasses = 100;
  for (int pass = 0; pass < kMaxPasses; ++pass) {
    bool progress = false;
    for (size_t from = 0; from < systems; ++from) {
      for (size_t i = 0; i < plan.routes[from].cells.size(); ++i) {
        const int c = plan.routes[from].cells[i];
        for (size_t to = 0; to < systems; ++to) {
          if (to == from || problem.weld_s[c][to] == kCannot) continue;
          // Moved, to where it lengthens the other route's moves least.
          std::vector<std::vector<int>> routes = routes_of(plan);
          routes[from].erase(routes[from].begin() + static_cast<long>(i));
          routes[to] = inserted(problem, std::move(routes[to]), c);
          if (Plan moved = timed(problem, std::move(routes)); better(moved, plan)) {
            plan = std::move(moved);
            progress = true;
            break;
          }
          // Swapped, each in the other's place, with each cell of the other route `from` can weld.
          bool swapped = false;
          for (size_t j = 0; j < plan.routes[to].cells.size(); ++j) {
            const int d = plan.routes[to].cells[j];
            if (problem.weld_s[d][from] == kCannot) continue;
            std::vector<std::vector<int>> other = routes_of(plan);
            other[from][i] = d;
            other[to][j] = c;
            if (Plan s = timed(problem, std::move(other)); better(s, plan)) {
              plan = std::move(s);
              swapped = progress = true;
              break;
            }
          }
          if (swapped) break;
        }
        if (i >= plan.routes[from].cells.size() || plan.routes[from].cells[i] != c) break;  // the route changed: next
      }
    }
    // Each route ordered anew, where that moves its cart less.
    std::vector<std::vector<int>> reordered = routes_of(plan);
    for (std::vector<int>& r : reordered) r = ordered(problem, r);
    if (Plan o = timed(problem, std::move(reordered)); better(o, plan)) {
      plan = std::move(o);
      progress = true;
    }
    if (!progress) break;
  }
  return plan;
}

double lower_bound(const Problem& problem) {
  double longest = 0, total = 0;
  for (size_t c = 0; c < problem.cells.size(); ++c) {
    const double quickest = *std::min_element(problem.weld_s[c].begin(), problem.weld_s[c].end());
    if (quickest == kCannot) continue;
    longest = std::max(longest, quickest + problem.moves.setup_s);
    total += quickest + problem.moves.setup_s;
  }
  double bound = std::max(longest, problem.systems.empty() ? 0 : total / static_cast<double>(problem.systems.size()));
  // And each system takes at least the cells that only it can weld.
  for (size_t k = 0; k < problem.systems.size(); ++k) {
    double only = 0;
    for (size_t c = 0; c < problem.cells.size(); ++c) {
      const std::vector<double>& row = problem.weld_s[c];
      const bool alone = row[k] < kCannot && std::count_if(row.begin(), row.end(), [](double s) { return s < kCannot; }) == 1;
      if (alone) only += row[k] + problem.moves.setup_s;
    }
    bound = std::max(bound, only);
  }
  return bound;
}

std::vector<int> cells_no_system_can_weld(const Problem& problem) {
  std::vector<int> out;
  for (size_t c = 0; c < problem.cells.size(); ++c) {
    if (std::all_of(problem.weld_s[c].begin(), problem.weld_s[c].end(), [](double s) { return s == kCannot; })) {
      out.push_back(static_cast<int>(c));
    }
  }
  return out;
}

}  // namespace weldc::plan
