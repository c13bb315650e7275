#include "compiler/plan/plan.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include "compiler/build/disk.h"
#include "compiler/build/options.h"
#include "compiler/build/plan.h"
#include "compiler/build/plan_chart.h"
#include "compiler/build/resources.h"
#include "compiler/front/parallel.h"
#include "compiler/front/workspace.h"
#include "compiler/plan/bound.h"
#include "compiler/plan/feasibility.h"
#include "compiler/sema/cells.h"
#include "compiler/sema/check.h"

namespace weldc {
namespace {

using Json = nlohmann::ordered_json;
using plan::kCannot;

// How far CBC searches for the bound: a count of nodes, not a time, so that the same block
// gets the same bound on any machine (the time limit is only a cap).
constexpr int kNodeLimit = 2000;

// "5 h 12 min" for a planner; the seconds are in the JSON.
std::string hours(double s) {
  const long minutes = std::lround(s / 60);
  return minutes >= 60 ? fmt::format("{} h {:02} min", minutes / 60, minutes % 60) : fmt::format("{} min", minutes);
}

double tenths(double s) { return std::round(s * 10) / 10; }

// The systems a plan may use: those given, else those the block's sections name, in the order
// first named.
std::vector<std::string> candidate_systems(const ast::Block& block, const std::vector<std::string>& given) {
  if (!given.empty()) return given;
  std::vector<std::string> systems;
  for (const ast::BlockSection& s : block.sections) {
    if (std::find(systems.begin(), systems.end(), s.robot.text) == systems.end()) systems.push_back(s.robot.text);
  }
  return systems;
}

// The block's cells as the plan's: those its sections name, in the order first named, each
// one's sections in the order the block's precedences ask; a section naming none is a cell of
// its own, with no place.
std::vector<plan::Cell> plan_cells(const ast::Block& block, const std::map<std::string, CellPlace>& places) {
  std::vector<plan::Cell> cells;
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < block.sections.size(); ++i) {
    const ast::BlockSection& s = block.sections[i];
    const std::string name = s.cell ? s.cell->text : s.id.text;
    auto [it, inserted] = index.emplace(s.cell ? "cell:" + name : "section:" + name, cells.size());
    if (inserted) {
      plan::Cell c;
      c.name = name;
      if (s.cell) c.place = places.at(name).at;
      cells.push_back(std::move(c));
    }
    cells[it->second].sections.push_back(static_cast<int>(i));
  }
  // Each cell's sections in the order its precedences ask (checked before: no cycle).
  for (plan::Cell& c : cells) c.sections = cell_order(block, c.sections).value_or(c.sections);
  return cells;
}

// The manifest's own assignment, timed as a plan is: each system's sections in manifest order,
// a move wherever the next is in another cell. Its cells may be split between systems.
struct AsGiven {
  double finish_s = 0;
  bool feasible = true;
  std::string why_not;  // the first section its own system cannot weld
};
AsGiven as_given(const ast::Block& block, const plan::Problem& p, const std::vector<std::vector<plan::Candidate>>& of,
                 const std::vector<int>& cell_of_section) {
  AsGiven given;
  for (const ast::BlockSection& s : block.sections) {
    if (std::find(p.systems.begin(), p.systems.end(), s.robot.text) == p.systems.end()) {
      given.feasible = false;
      given.why_not = fmt::format("section '{}' is given '{}', which is not among the systems planned", s.id.text, s.robot.text);
      return given;
    }
  }
  for (size_t k = 0; k < p.systems.size(); ++k) {
    double end = 0;
    int last_cell = -1;
    for (size_t i = 0; i < block.sections.size(); ++i) {
      if (block.sections[i].robot.text != p.systems[k]) continue;
      const plan::Candidate& c = of[i][k];
      if (!c.weld_s) {
        if (given.feasible) given.why_not = fmt::format("section '{}' on '{}': {}", block.sections[i].id.text, p.systems[k], c.reason);
        given.feasible = false;
        continue;
      }
      const int cell = cell_of_section[i];
      if (cell != last_cell) end += plan::move_s(p.moves, last_cell < 0 ? nullptr : &p.cells[last_cell], p.cells[cell]);
      end += *c.weld_s;
      last_cell = cell;
    }
    given.finish_s = std::max(given.finish_s, end);
  }
  return given;
}

// Each cell to the system that the manifest gives most of its sections (where it can weld
// them all): the manifest's assignment as a start for the search.
std::vector<std::vector<int>> majority_routes(const ast::Block& block, const plan::Problem& p) {
  std::vector<std::vector<int>> routes(p.systems.size());
  for (size_t c = 0; c < p.cells.size(); ++c) {
    std::vector<int> votes(p.systems.size(), 0);
    for (const int i : p.cells[c].sections) {
      const auto it = std::find(p.systems.begin(), p.systems.end(), block.sections[i].robot.text);
      if (it != p.systems.end()) ++votes[it - p.systems.begin()];
    }
    int best = -1;
    for (size_t k = 0; k < p.systems.size(); ++k) {
      if (p.weld_s[c][k] < kCannot && (best < 0 || votes[k] > votes[best])) best = static_cast<int>(k);
    }
    if (best >= 0) routes[best].push_back(static_cast<int>(c));
  }
  return routes;
}

// The manifest's text with each section's robot system and its place in that system's order
// set: every other byte as it was (comments, layout, the sections' order).
std::string planned_text(std::string_view text, const ast::Block& block, const std::vector<std::string>& robot_of,
                         const std::vector<int>& order_of) {
  struct Edit {
    uint32_t begin, end;
    std::string text;
  };
  std::vector<Edit> edits;
  // A table (a CSV manifest) has its order in a column: its cells written, or the column added
  // at the end of the header and of each row.
  const bool table = block.header.has_value();
  const bool order_column = table && std::any_of(block.sections.begin(), block.sections.end(),
                                                 [](const ast::BlockSection& s) { return s.order_span.valid(); });
  if (table && !order_column) edits.push_back({block.header->end, block.header->end, ",order"});
  for (size_t i = 0; i < block.sections.size(); ++i) {
    const ast::BlockSection& s = block.sections[i];
    if (robot_of[i] != s.robot.text) edits.push_back({s.robot.span.begin, s.robot.span.end, robot_of[i]});
    if (s.order_span.valid()) {
      edits.push_back({s.order_span.begin, s.order_span.end, std::to_string(order_of[i])});
    } else if (table) {
      edits.push_back({s.span.end, s.span.end, fmt::format(",{}", order_of[i])});
    } else {
      const uint32_t after = s.cell ? s.cell->span.end : s.program ? s.program->span.end : s.robot.span.end;
      edits.push_back({after, after, fmt::format(" order {}", order_of[i])});
    }
  }
  std::stable_sort(edits.begin(), edits.end(), [](const Edit& a, const Edit& b) { return a.begin < b.begin; });
  std::string out;
  uint32_t at = 0;
  for (const Edit& e : edits) {
    out.append(text.substr(at, e.begin - at));
    out += e.text;
    at = e.end;
  }
  out.append(text.substr(at));
  return out;
}

// The plan as its chart draws it: each system's moves and sections in time, the cells by robot.
Chart chart_of(const ast::Block& block, const plan::Problem& problem, const plan::Plan& plan,
                     const std::vector<std::vector<plan::Candidate>>& of) {
  Chart chart;
  chart.block = block.name.text;
  chart.finish_s = plan.finish_s;
  std::vector<int> row_of_cell(problem.cells.size(), -1);
  for (size_t k = 0; k < plan.routes.size(); ++k) {
    ChartRow& row = chart.rows.emplace_back();
    row.system = problem.systems[k];
    double clock = 0;
    for (size_t n = 0; n < plan.routes[k].cells.size(); ++n) {
      const int c = plan.routes[k].cells[n];
      row_of_cell[c] = static_cast<int>(k);
      const double move = plan::move_s(problem.moves, n == 0 ? nullptr : &problem.cells[plan.routes[k].cells[n - 1]], problem.cells[c]);
      row.bars.push_back({clock, clock + move, problem.cells[c].name, ""});
      clock += move;
      for (const int i : problem.cells[c].sections) {
        if (!of[i][k].weld_s) continue;  // a section no system can weld: not planned
        row.bars.push_back({clock, clock + *of[i][k].weld_s, block.sections[i].id.text, block.sections[i].type.text});
        clock += *of[i][k].weld_s;
      }
    }
  }
  for (size_t c = 0; c < problem.cells.size(); ++c) {
    if (problem.cells[c].place) chart.cells.push_back({problem.cells[c].name, *problem.cells[c].place, row_of_cell[c]});
  }
  return chart;
}

}  // namespace

int run_plan(const std::vector<std::string>& files, const PlanOptions& options, std::ostream& out, std::ostream& err) {
  Diagnostics diags;
  Workspace ws(diags, stdlib_of(options.common));
  auto refuse = [&]() {
    if (options.common.format == OutputFormat::kJson) out << render_json(diags, ws.sources());
    else err << render_text(diags, ws.sources());
    return 1;
  };
  std::vector<int> given;
  for (const std::string& path : files) {
    const int source = ws.load(path);
    if (source < 0 || std::find(given.begin(), given.end(), source) == given.end()) given.push_back(source);
  }
  if (std::find(given.begin(), given.end(), -1) != given.end()) return refuse();
  // A candidate the files do not declare may be the standard library's (robots/NAME), as a
  // table's robot systems are.
  for (const std::string& name : options.systems) {
    if (ws.robot(name)) continue;
    if (const std::optional<std::filesystem::path> file = ws.find_in_stdlib("robots/" + name)) ws.load(*file);
  }
  // Everything checked as weldc check checks it: a plan of a manifest with errors is no plan.
  for (int source = 0; source < ws.sources().size(); ++source) check_file(ws, source);
  CompileOptions compile;
  compile.common = options.common;
  compile.threads = options.threads;
  Resources resources(ws, given, compile);
  check_manifests(ws, diags, given, resources, options.common.strict);
  if (diags.error_count() > 0) return refuse();
  if (resources.blocks.size() != 1) {
    fmt::print(err, "weldc plan: error: the files hold {} blocks: plan one block at a time\n", resources.blocks.size());
    return 2;
  }
  const ast::Block& block = *resources.blocks.front();
  const std::vector<std::string> systems = candidate_systems(block, options.systems);
  for (const std::string& name : systems) {
    const Declared<ast::Robot> robot = ws.robot(name);
    if (!robot || !robot.decl->system) {
      Diagnostic& d = diags.error(DiagId::E0200, {}, fmt::format("--systems: there is no robot system '{}'", name));
      if (auto near = closest(name, ws.robot_names())) d.help = fmt::format("did you mean '{}'?", *near);
      else d.help = "give the file it is declared in after the manifest";
    }
  }
  if (diags.error_count() > 0) return refuse();
  const std::map<std::string, CellPlace> places = block_cells(diags, block);

  // 1. Which system can weld which section.
  const plan::Feasibility feasible =
      plan::feasibility(resources, ws, given, compile, block, systems, threads_or_all(options.threads));
  const std::vector<std::vector<plan::Candidate>>& of = feasible.of;

  // 2. The problem: cells, each system's time on each.
  plan::Problem problem;
  problem.systems = systems;
  problem.cells = plan_cells(block, places);
  problem.moves = block_moves(diags, block);
  // The sections no system can weld: said, left out of the plan (their cells planned without
  // them), never dropped from the manifest.
  std::vector<int> unplanned;
  std::vector<bool> planned(block.sections.size(), true);
  for (size_t i = 0; i < block.sections.size(); ++i) {
    if (std::none_of(of[i].begin(), of[i].end(), [](const plan::Candidate& c) { return c.weld_s.has_value(); })) {
      unplanned.push_back(static_cast<int>(i));
      planned[i] = false;
    }
  }
  std::vector<int> cell_of_section(block.sections.size());
  for (size_t c = 0; c < problem.cells.size(); ++c) {
    std::vector<double> row(systems.size(), 0);
    bool any = false;
    for (const int i : problem.cells[c].sections) {
      cell_of_section[i] = static_cast<int>(c);
      if (!planned[i]) continue;
      any = true;
      for (size_t k = 0; k < systems.size(); ++k) row[k] = of[i][k].weld_s ? row[k] + *of[i][k].weld_s : kCannot;
    }
    if (!any) row.assign(systems.size(), kCannot);
    problem.weld_s.push_back(std::move(row));
  }
  // A cell whose sections no one system can weld all of (each of them can, on some system):
  // a cell is welded from one placement by one robot, so that is the manifest's mistake.
  for (const int c : plan::cells_no_system_can_weld(problem)) {
    const plan::Cell& cell = problem.cells[c];
    if (!cell.place || std::none_of(cell.sections.begin(), cell.sections.end(), [&](int i) { return planned[i]; })) continue;
    std::vector<std::string> who;
    for (const int i : cell.sections) {
      if (!planned[i]) continue;
      std::vector<std::string> can;
      for (size_t k = 0; k < systems.size(); ++k) {
        if (of[i][k].weld_s) can.push_back(systems[k]);
      }
      if (can.size() < systems.size()) who.push_back(fmt::format("'{}' only on {}", block.sections[i].id.text, fmt::join(can, ", ")));
    }
    Diagnostic& d = diags.error(DiagId::E0731, places.at(cell.name).decl->name.span,
                                fmt::format("no one robot system can weld every section of cell '{}'", cell.name));
    d.notes.push_back(fmt::format("{}", fmt::join(who, "; ")));
    d.help = "a cell is welded from one placement by one robot: give these sections cells of their own";
  }
  if (unplanned.size() == block.sections.size()) {
    diags.error(DiagId::E0730, block.name.span, fmt::format("no robot system of the plan can weld any section of block '{}'", block.name.text))
        .notes.push_back(fmt::format("the systems tried: {}", fmt::join(systems, ", ")));
  }
  if (diags.error_count() > 0) return refuse();

  // 3. The bound, and the plans: longest first, then searched from it, from the manifest's own
  // cells and from CBC's assignment; the best of them.
  const plan::AssignmentBound proven = plan::assignment_bound(problem, kNodeLimit, options.time_limit_s);
  const double bound = std::max(plan::lower_bound(problem), proven.bound_s);
  const plan::Plan first = plan::longest_first(problem);
  plan::Plan best = plan::improved(problem, first);
  std::vector<std::vector<std::vector<int>>> starts{majority_routes(block, problem)};
  if (!proven.system_of_cell.empty()) {
    std::vector<std::vector<int>> routes(systems.size());
    for (size_t c = 0; c < proven.system_of_cell.size(); ++c) {
      if (proven.system_of_cell[c] >= 0) routes[proven.system_of_cell[c]].push_back(static_cast<int>(c));
    }
    starts.push_back(std::move(routes));
  }
  for (std::vector<std::vector<int>>& start : starts) {
    plan::Plan other = plan::improved(problem, plan::ordered_routes(problem, std::move(start)));
    if (other.feasible && (other.finish_s < best.finish_s - 1e-6 ||
                           (std::abs(other.finish_s - best.finish_s) <= 1e-6 && other.move_total_s < best.move_total_s - 1e-6))) {
      best = std::move(other);
    }
  }
  const AsGiven manifest = as_given(block, problem, of, cell_of_section);
  const double gap = bound > 0 ? (best.finish_s - bound) / bound : 0;

  // Each section's system and place in its order: the route's cells in turn, each cell's
  // sections in manifest order; a section no system can weld keeps its robot system, after the
  // planned ones.
  std::vector<std::string> robot_of(block.sections.size());
  std::vector<int> order_of(block.sections.size(), 0);
  std::map<std::string, int> placed;
  for (size_t k = 0; k < best.routes.size(); ++k) {
    for (const int c : best.routes[k].cells) {
      for (const int i : problem.cells[c].sections) {
        if (!planned[i]) continue;
        robot_of[i] = systems[k];
        order_of[i] = ++placed[systems[k]];
      }
    }
  }
  for (const int i : unplanned) {
    robot_of[i] = block.sections[i].robot.text;
    order_of[i] = ++placed[robot_of[i]];
  }
  // The files asked for, each whole or not at all.
  std::vector<std::pair<std::string, std::string>> written;
  if (!options.output.empty()) {
    written.emplace_back(options.output, planned_text(ws.sources().file(block.name.span.file).text(), block, robot_of, order_of));
  }
  if (!options.svg.empty()) written.emplace_back(options.svg, chart_svg(chart_of(block, problem, best, of)));
  for (const auto& [path, text] : written) {
    RealDisk disk;
    std::string error;
    if (!write_file_atomically(disk, path, text, &error)) {
      fmt::print(err, "weldc plan: error: {}\n", error);
      return 1;
    }
  }

  Json report{{"block", block.name.text},
              {"sections", block.sections.size()},
              {"cells", problem.cells.size()},
              {"systems", systems},
              {"moves", {{"setup_s", problem.moves.setup_s}, {"speed_mm_s", problem.moves.speed_mm_s}}},
              {"finish_s", tenths(best.finish_s)},
              {"lower_bound_s", tenths(bound)},
              {"gap", std::round(gap * 10000) / 10000},
              {"bound_proven", proven.optimal},
              {"longest_first_s", tenths(first.finish_s)},
              {"feasibility", {{"compiled", feasible.compiled}, {"remembered", feasible.remembered}, {"twins", feasible.twins}}}};
  report["manifest"] = manifest.feasible ? Json{{"finish_s", tenths(manifest.finish_s)}}
                                         : Json{{"finish_s", nullptr}, {"cannot", manifest.why_not}};
  Json robots = Json::array();
  for (size_t k = 0; k < best.routes.size(); ++k) {
    const plan::Route& r = best.routes[k];
    Json cells = Json::array();
    double clock = 0;
    for (size_t n = 0; n < r.cells.size(); ++n) {
      const plan::Cell& cell = problem.cells[r.cells[n]];
      clock += plan::move_s(problem.moves, n == 0 ? nullptr : &problem.cells[r.cells[n - 1]], cell);
      Json sections = Json::array();
      for (const int i : cell.sections) {
        if (planned[i]) sections.push_back(block.sections[i].id.text);
      }
      const double weld = problem.weld_s[r.cells[n]][k];
      cells.push_back({{"cell", cell.name}, {"start_s", tenths(clock)}, {"end_s", tenths(clock + weld)}, {"sections", sections}});
      clock += weld;
    }
    robots.push_back({{"system", systems[k]},
                      {"weld_s", tenths(r.weld_s)},
                      {"move_s", tenths(r.move_s)},
                      {"idle_s", tenths(best.finish_s - r.finish_s())},
                      {"cells", cells}});
  }
  report["robots"] = robots;
  Json cannot = Json::array();
  for (const int i : unplanned) {
    Json why = Json::object();
    for (size_t k = 0; k < systems.size(); ++k) why[systems[k]] = of[i][k].reason;
    cannot.push_back({{"section", block.sections[i].id.text}, {"reasons", why}});
  }
  report["cannot_be_welded"] = cannot;

  if (options.common.format == OutputFormat::kJson) {
    out << report.dump(2) << "\n";
  } else {
    fmt::print(out, "block {}: {} sections in {} cells, on {} ({} sections on systems compiled, {} as the last plan found them{})\n",
               block.name.text, block.sections.size(), problem.cells.size(), fmt::join(systems, ", "), feasible.compiled,
               feasible.remembered,
               feasible.twins ? fmt::format(", {} as an identical section's", feasible.twins) : std::string());
    fmt::print(out, "finish {} ({:.0f} s); lower bound {:.0f} s, gap {:.1f} %\n", hours(best.finish_s), best.finish_s, bound,
               100 * gap);
    if (manifest.feasible) {
      fmt::print(out, "the manifest's assignment: {:.0f} s ({:+.1f} %); longest first, nearest next: {:.0f} s ({:+.1f} %)\n",
                 manifest.finish_s, 100 * (manifest.finish_s - best.finish_s) / best.finish_s, first.finish_s,
                 100 * (first.finish_s - best.finish_s) / best.finish_s);
    } else {
      fmt::print(out, "the manifest's assignment is not one to compare: {}\n", manifest.why_not);
    }
    for (size_t k = 0; k < best.routes.size(); ++k) {
      const plan::Route& r = best.routes[k];
      fmt::print(out, "{}: {} cells, welding {:.0f} s, moving {:.0f} s, idle {:.0f} s\n", systems[k], r.cells.size(), r.weld_s,
                 r.move_s, best.finish_s - r.finish_s());
      std::vector<std::string> cells;
      for (const int c : r.cells) cells.push_back(problem.cells[c].name);
      if (!cells.empty()) fmt::print(out, "  {}\n", fmt::join(cells, " "));
    }
    for (const int i : unplanned) {
      fmt::print(out, "section {} cannot be welded by any system:\n", block.sections[i].id.text);
      for (size_t k = 0; k < systems.size(); ++k) fmt::print(out, "  {}: {}\n", systems[k], of[i][k].reason);
    }
  }
  return unplanned.empty() ? 0 : 1;
}

}  // namespace weldc
