#include "compiler/build/emit.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <optional>
#include <set>

#include <fmt/compile.h>
#include <fmt/format.h>

#include "compiler/front/json_text.h"
#include "compiler/build/names.h"
#include "compiler/build/plan_chart.h"
#include "compiler/build/view.h"
#include "compiler/sema/cells.h"
#include "compiler/sema/check.h"

namespace weldc {
namespace {

// To a tenth, as a person reads it: 122.1, not 122.10000000000001.
double tenths(double v) { return std::round(v * 10) / 10; }

// 5123.4 s as "1 h 25 min 23 s"; under a minute as "42.1 s".
std::string duration(double seconds) {
  if (seconds < 60) return fmt::format("{:.1f} s", seconds);
  const long s = std::lround(seconds);
  if (s < 3600) return fmt::format("{} min {:02} s", s / 60, s % 60);
  return fmt::format("{} h {:02} min {:02} s", s / 3600, (s % 3600) / 60, s % 60);
}

// A teaching point's entry in index.json: its name, whether it was retargeted, the tip's pose
// and the joints in degrees, as the model counts them and as the controller does (what its
// pendant shows at the point: the job files' values before their rounding).
void write_point(JsonText& json, const job::Point& p, const JointConvention& counted) {
  const XyzZyx pose = xyz_zyx_of(p.tip);
  json.begin_object();
  json.key("name");
  json.value(p.name);
  json.key("kind");
  json.value(p.retargeted ? "retargeted" : "fixed");
  json.key("pose");
  json.begin_array();
  for (const double v : {pose.x, pose.y, pose.z, to_deg(pose.rz), to_deg(pose.ry), to_deg(pose.rx)}) json.value(v);
  json.end_array();
  json.key("joints_deg");
  json.begin_array();
  for (int i = 0; i < kAxes; ++i) json.value(to_deg(p.joints[i]));
  json.end_array();
  json.key("controller_joints_deg");
  json.begin_array();
  const Joints c = counted.to_controller(p.joints);
  for (int i = 0; i < kAxes; ++i) json.value(to_deg(c[i]));
  json.end_array();
  json.end_object();
}

// A number, or null where there is none.
void value_or_null(JsonText& json, const std::optional<double>& v) {
  if (v) json.value(*v);
  else json.null();
}

// index.json: every compiled section's entries, as nlohmann's dump(2) of {"block", "jobs",
// "failed"} writes them, into the file's text as they come (a block's index.json is a
// megabyte: not copied again); the sections' job files moved into `files` by robot system.
std::string index_json(const ast::Block& block, std::vector<Work>& work, std::map<std::string, std::string>& files) {
  std::string index = "{\n  \"block\": " + Json(block.name.text).dump() + ",\n";
  // Where each robot system's controller takes its jobs, as compiled: what weldc deploy reads.
  Json controllers = Json::object();
  for (const Work& w : work) {
    if (w.controller && !controllers.contains(w.section->robot.text)) {
      controllers[w.section->robot.text] = Json{{"url", w.controller->url}, {"target", w.controller->target}};
    }
  }
  if (!controllers.empty()) index += "  \"controllers\": " + dump_nested(controllers, 2) + ",\n";
  index += "  \"jobs\": ";
  size_t entries_size = 0;
  for (const Work& w : work) {
    if (!w.output) continue;
    for (const SectionOutput::Target& target : w.output->targets) entries_size += target.entry.size() + 2;
  }
  index.reserve(index.size() + entries_size + 64);  // grown once, not copied a dozen times
  bool no_jobs = true;
  Json failed = Json::array();
  for (Work& w : work) {
    if (!w.output) {
      failed.push_back(w.section->id.text);
      continue;
    }
    const std::string robot_folder = file_stem(w.section->robot.text);
    for (SectionOutput::Target& target : w.output->targets) {
      for (OutputFile& f : target.files) files[robot_folder + "/" + f.name] = std::move(f.contents);
      index += no_jobs ? "[\n" : ",\n";
      index += target.entry;
      no_jobs = false;
    }
  }
  index += no_jobs ? "[]" : "\n  ]";
  index += ",\n  \"failed\": " + dump_nested(failed, 2) + "\n}\n";
  return index;
}

// One robot system's summary: its jobs in welding order, and its totals.
struct RobotSummary {
  std::string text;
  int compiled = 0, refused = 0;
  double cycle = 0, arc = 0;
  double finish = 0;  // planned (an order given): the last job's end, the cart's moves included
};

// Where a robot's jobs are planned in time, in their order (weldc plan's): each one's start
// and end, a move of the cart before each job in another cell than the one before (and before
// the first), at the block's costs.
struct Planned {
  std::vector<std::pair<double, double>> times;  // a job's start and end, s
};
Planned planned_times(const ast::Block& block, const std::vector<const Work*>& jobs) {
  Diagnostics ignored;  // the layout's mistakes are the build's to say (check_layout), before this
  const std::map<std::string, CellPlace> cells = block_cells(ignored, block);
  const CartMoves moves = block_moves(ignored, block);
  Planned planned;
  double clock = 0;
  const ast::BlockSection* last = nullptr;
  auto place_of = [&](const ast::BlockSection* s) -> std::optional<CellPoint> {
    if (s == nullptr || !s->cell || !cells.count(s->cell->text)) return std::nullopt;
    return cells.at(s->cell->text).at;
  };
  for (const Work* w : jobs) {
    const ast::BlockSection* s = w->section;
    if (last == nullptr || !s->cell || !last->cell || s->cell->text != last->cell->text) {
      clock += cart_move_s(moves, place_of(last), place_of(s));
    }
    const double start = clock;
    if (w->output) clock += w->output->cycle_s;
    planned.times.emplace_back(start, clock);
    last = s;
  }
  return planned;
}

RobotSummary robot_summary(const std::string& robot, const ast::Block& block, const std::vector<const Work*>& jobs_of_robot) {
  RobotSummary summary;
  std::string& text = summary.text;
  const bool ordered = !jobs_of_robot.empty() && jobs_of_robot.front()->section->order.has_value();
  const Planned planned = ordered ? planned_times(block, jobs_of_robot) : Planned{};
  text = fmt::format("{}: block {}, jobs in welding order{}\n\n", robot, block.name.text,
                     ordered ? " (as planned: each job's start and end, the cart's moves between cells included)" : "");
  // Simulated jobs (compile --simulate) say their least clearance too.
  const bool simulated =
      std::any_of(jobs_of_robot.begin(), jobs_of_robot.end(), [](const Work* w) { return w->output.has_value(); }) &&
      std::all_of(jobs_of_robot.begin(), jobs_of_robot.end(), [](const Work* w) { return !w->output || w->output->simulated; });
  // Columns as wide as their longest name, at least as wide as the usual ones.
  size_t id_width = 12, type_width = 20, program_width = 24;
  for (const Work* w : jobs_of_robot) {
    id_width = std::max(id_width, w->section->id.text.size());
    type_width = std::max(type_width, w->section->type.text.size());
    if (w->output) program_width = std::max(program_width, w->output->program.size());
  }
  text += fmt::format("{:>4}  {:<{}} {:<{}} {:<{}} {:>10} {:>10}{}{}\n", "#", "section", id_width, "type", type_width,
                      "program", program_width, "cycle s", "arc s", simulated ? "  clearance mm" : "",
                      ordered ? "  cell          start s      end s" : "");
  int n = 0;
  for (const Work* w : jobs_of_robot) {
    ++n;
    const std::string when =
        ordered ? fmt::format("  {:<12} {:>8.1f} {:>10.1f}", w->section->cell ? w->section->cell->text : "-",
                              planned.times[n - 1].first, planned.times[n - 1].second)
                : "";
    if (!w->output) {
      ++summary.refused;
      fmt::format_to(std::back_inserter(text), FMT_COMPILE("{:>4}  {:<{}} {:<{}} refused: see the compiler's messages{}\n"), n,
                     w->section->id.text, id_width, w->section->type.text, type_width, when);
      continue;
    }
    ++summary.compiled;
    const SectionOutput& job = *w->output;
    summary.cycle += job.cycle_s;
    summary.arc += job.arc_s;
    std::string clearance;
    if (job.simulated) clearance = fmt::format("  {:>12}", job.clearance_mm ? fmt::format("{:.1f}", *job.clearance_mm) : "-");
    // A line a section: its format compiled, not parsed again for each of a ship's sections.
    fmt::format_to(std::back_inserter(text), FMT_COMPILE("{:>4}  {:<{}} {:<{}} {:<{}} {:>10.1f} {:>10.1f}{}{}\n"), n,
                   w->section->id.text, id_width, w->section->type.text, type_width, job.program, program_width, job.cycle_s,
                   job.arc_s, clearance, when);
  }
  if (ordered) summary.finish = planned.times.back().second;
  text += fmt::format("\ntotal: {} jobs{}, cycle {} (arc {}), {}\n", summary.compiled,
                      summary.refused ? fmt::format(", {} refused", summary.refused) : "", duration(summary.cycle),
                      duration(summary.arc), simulated ? "simulated" : "home moves not counted");
  if (ordered) text += fmt::format("planned: done at {} ({:.1f} s), the moves included\n", duration(summary.finish), summary.finish);
  return summary;
}

}  // namespace

SectionOutput section_output(const job::Job& j, std::vector<std::pair<const Backend*, std::vector<OutputFile>>> files,
                             const std::vector<double>& written_deviation_mm) {
  SectionOutput out;
  out.program = j.program->name;
  const auto& sim = j.simulation;
  out.simulated = sim.has_value();
  out.cycle_s = sim ? sim->cycle_s : j.estimated_cycle_s;
  out.arc_s = sim ? sim->arc_time_s : j.arc_time_s;
  if (sim && sim->nearest.measured()) out.clearance_mm = sim->nearest.mm;
  const std::string folder = file_stem(j.robot);
  for (size_t t = 0; t < files.size(); ++t) {
    auto& [target, outputs] = files[t];
    // At the depth of index.json's entries (docs/compile.md lists the fields).
    JsonText entry(2);
    entry.reserve(512 + 600 * j.points.size());  // an entry takes some 540 bytes a point
    entry.begin_object();
    for (const auto& [key, text] : {std::pair<const char*, std::string_view>{"section", j.section},
                                    {"type", j.program->section_type},
                                    {"program", j.program->name},
                                    {"robot", j.robot},
                                    {"target", target->name()}}) {
      entry.key(key);
      entry.value(text);
    }
    entry.key("files");
    entry.begin_array();
    for (const OutputFile& f : outputs) entry.value(folder + "/" + f.name);
    entry.end_array();
    if (sim) {
      entry.key("simulated_cycle_s");
      entry.value(tenths(sim->cycle_s));
      entry.key("min_clearance_mm");
      value_or_null(entry, sim->nearest.measured() ? std::optional(tenths(sim->nearest.mm)) : std::nullopt);
      if (sim->nearest.measured()) {
        entry.key("min_clearance_between");
        entry.begin_array();
        entry.value(sim->nearest.part);
        entry.value(sim->nearest.other);
        entry.end_array();
        entry.key("min_clearance_at");
        entry.value(sim->nearest_at);
      }
      entry.key("placement");
      if (sim->placement.empty()) entry.null();
      else entry.value(sim->placement);
    } else {
      entry.key("estimated_cycle_s");
      entry.value(tenths(j.estimated_cycle_s));
    }
    entry.key("written_tip_deviation_mm");
    entry.value(std::round(written_deviation_mm[t] * 1e6) / 1e6);
    entry.key("predicted_tip_error_mm");
    value_or_null(entry, j.predicted_tip_error_mm ? std::optional(std::round(*j.predicted_tip_error_mm * 1e3) / 1e3)
                                                  : std::nullopt);
    entry.key("points");
    entry.begin_array();
    for (const job::Point& p : j.points) write_point(entry, p, j.controller.convention);
    entry.end_array();
    entry.end_object();
    out.targets.push_back(SectionOutput::Target{std::string(target->name()), std::move(outputs), "    " + entry.text()});
  }
  return out;
}


namespace {

// The block's robot systems in the order the manifest first names them, and each one's jobs in
// its planned order where the manifest gives one (its sections are ordered all or none: the
// build checks it), else in manifest order.
struct RobotJobs {
  std::vector<std::string> robots;
  std::map<std::string, std::vector<const Work*>> jobs;
};
RobotJobs jobs_by_robot(const std::vector<Work>& work) {
  RobotJobs out;
  for (const Work& w : work) {
    const std::string& robot = w.section->robot.text;
    if (!out.jobs.count(robot)) out.robots.push_back(robot);
    out.jobs[robot].push_back(&w);
  }
  for (auto& [robot, jobs] : out.jobs) {
    if (std::all_of(jobs.begin(), jobs.end(), [](const Work* w) { return w->section->order.has_value(); })) {
      std::stable_sort(jobs.begin(), jobs.end(), [](const Work* a, const Work* b) { return *a->section->order < *b->section->order; });
    }
  }
  return out;
}

// The plan of a block whose robots' jobs are ordered, as its chart draws it: each robot's
// moves and jobs at their planned times, the cells by the robot that welds them. None for a
// block with no order.
std::optional<Chart> planned_chart(const ast::Block& block, const RobotJobs& robots) {
  Chart chart;
  chart.block = block.name.text;
  std::map<std::string, int> row_of_cell;
  for (const std::string& robot : robots.robots) {
    const std::vector<const Work*>& jobs = robots.jobs.at(robot);
    if (!jobs.front()->section->order) continue;
    const Planned planned = planned_times(block, jobs);
    ChartRow& row = chart.rows.emplace_back();
    row.system = robot;
    double clock = 0;
    for (size_t n = 0; n < jobs.size(); ++n) {
      const ast::BlockSection& s = *jobs[n]->section;
      const auto [start, end] = planned.times[n];
      if (start > clock) row.bars.push_back({clock, start, s.cell ? s.cell->text : s.id.text, ""});
      row.bars.push_back({start, end, s.id.text, s.type.text});
      clock = end;
      if (s.cell) row_of_cell.emplace(s.cell->text, static_cast<int>(chart.rows.size()) - 1);
    }
    chart.finish_s = std::max(chart.finish_s, clock);
  }
  if (chart.rows.empty()) return std::nullopt;
  Diagnostics ignored;  // the build has said what is wrong with the cells
  for (const auto& [name, place] : block_cells(ignored, block)) {
    const auto it = row_of_cell.find(name);
    chart.cells.push_back({name, place.at, it == row_of_cell.end() ? -1 : it->second});
  }
  return chart;
}

}  // namespace

BlockFolder block_files(const ast::Block& block, std::vector<Work>& work, const NameLimits& limits) {
  BlockFolder folder;
  std::map<std::string, std::string>& files = folder.files;
  const RobotJobs robots = jobs_by_robot(work);
  const std::vector<std::string>& robot_order = robots.robots;
  const std::map<std::string, std::vector<const Work*>>& by_robot = robots.jobs;
  files["index.json"] = index_json(block, work, files);
  folder.own.push_back("index.json");

  // The robot systems weld at once, each its jobs one after another: the block takes as long
  // as the longest of them.
  std::string block_text = fmt::format("block {}: {} robot {}, welding at once\n\n", block.name.text, robot_order.size(),
                                       robot_order.size() == 1 ? "system" : "systems");
  block_text += fmt::format("{:<12} {:>5} {:>8} {:>18} {:>18}\n", "robot", "jobs", "refused", "cycle", "arc");
  double longest = 0, planned_finish = 0;
  std::string longest_robot, planned_robot;
  std::set<std::string> folders;  // as a file system that tells names apart without case has them
  for (const std::string& robot : robot_order) {
    const RobotSummary summary = robot_summary(robot, block, by_robot.at(robot));
    if (file_stem(robot).size() <= limits.name && folders.insert(section_id_key(file_stem(robot))).second) {
      files[file_stem(robot) + "/summary.txt"] = summary.text;
      folder.own.push_back(file_stem(robot) + "/summary.txt");
    }
    block_text += fmt::format("{:<12} {:>5} {:>8} {:>18} {:>18}\n", robot, summary.compiled, summary.refused,
                              duration(summary.cycle), duration(summary.arc));
    if (summary.cycle > longest) longest = summary.cycle, longest_robot = robot;
    if (summary.finish > planned_finish) planned_finish = summary.finish, planned_robot = robot;
  }
  if (!longest_robot.empty()) {
    block_text += fmt::format("\nthe block's welding time: {}, of '{}' (the robot systems weld at once)\n", duration(longest),
                              longest_robot);
  }
  if (!planned_robot.empty()) {
    block_text += fmt::format("as planned, with the carts' moves between cells: done at {}, by '{}'\n", duration(planned_finish),
                              planned_robot);
  }
  files["summary.txt"] = block_text;
  folder.own.push_back("summary.txt");
  return folder;
}

// The page of a block's sections as far as each got (--view).
std::string block_view(const ast::Block& block, const std::vector<Work>& work) {
  std::vector<ViewSection> sections;
  for (const Work& w : work) {
    ViewSection& v = sections.emplace_back();
    v.id = w.section->id.text;
    v.type = w.section->type.text;
    v.robot = w.section->robot.text;
    if (w.resolved) {
      v.program = w.inputs.program;
      v.robot_system = w.inputs.robot;
      v.meshes = w.meshes;
      v.scene = &w.scene;
    }
    if (w.job && w.job->simulation) v.simulation = &*w.job->simulation;
    for (const Diagnostic& d : w.diags.all()) {
      if (d.severity() == Severity::Error) {
        v.refusal = d.message;
        break;
      }
    }
  }
  const std::optional<Chart> chart = planned_chart(block, jobs_by_robot(work));
  return view_page(block.name.text, sections, chart ? chart_svg(*chart) : "");
}

// weldc simulate's report of a block: per section, what its simulation found, or that it was
// refused (the diagnostics say why).
Json simulation_report(const ast::Block& block, const std::vector<Work>& work) {
  Json jobs = Json::array();
  for (const Work& w : work) {
    Json entry{{"section", w.section->id.text}, {"type", w.section->type.text}, {"robot", w.section->robot.text}};
    if (!w.job || !w.job->simulation) {
      entry["refused"] = true;
      jobs.push_back(std::move(entry));
      continue;
    }
    const job::Simulation& sim = *w.job->simulation;
    entry["program"] = w.job->program->name;
    entry["simulated_cycle_s"] = tenths(sim.cycle_s);
    entry["arc_s"] = tenths(sim.arc_time_s);
    entry["samples"] = sim.samples;
    entry["min_clearance_mm"] = sim.nearest.measured() ? Json(tenths(sim.nearest.mm)) : Json(nullptr);
    if (sim.nearest.measured()) {
      entry["min_clearance_between"] = {sim.nearest.part, sim.nearest.other};
      entry["min_clearance_at"] = sim.nearest_at;
    }
    entry["least_singular_value"] = std::round(sim.least_singular_value * 1e4) / 1e4;
    entry["placement"] = sim.placement.empty() ? Json(nullptr) : Json(sim.placement);
    jobs.push_back(std::move(entry));
  }
  return Json{{"block", block.name.text}, {"jobs", jobs}};
}

std::string simulation_text(const Json& report) {
  std::string text = fmt::format("block {}\n", report["block"].get<std::string>());
  for (const Json& j : report["jobs"]) {
    text += fmt::format("  {:<12} {:<18} {:<8} ", j["section"].get<std::string>(), j["type"].get<std::string>(),
                        j["robot"].get<std::string>());
    if (j.contains("refused")) {
      text += "refused: see the messages\n";
      continue;
    }
    text += fmt::format("cycle {:.1f} s (arc {:.1f} s), margin {:.3f}", j["simulated_cycle_s"].get<double>(),
                        j["arc_s"].get<double>(), j["least_singular_value"].get<double>());
    if (!j["min_clearance_mm"].is_null()) {
      text += fmt::format(", clearance {:.1f} mm ({} to {}, {})", j["min_clearance_mm"].get<double>(),
                          j["min_clearance_between"][0].get<std::string>(), j["min_clearance_between"][1].get<std::string>(),
                          j["min_clearance_at"].get<std::string>());
    }
    if (!j["placement"].is_null()) {
      const std::string placement = j["placement"].get<std::string>();
      text += placement == "robust" ? ", placement robust" : ", placement fails (see the warning)";
    }
    text += "\n";
  }
  return text;
}

}  // namespace weldc
