#include "compiler/lint/lint.h"

#include <algorithm>
#include <optional>

#include "compiler/lint/allow.h"
#include "compiler/lint/program_rules.h"
#include "compiler/lint/range.h"
#include "compiler/lower/lower.h"
#include "compiler/lower/section_job.h"
#include "compiler/sema/check.h"

namespace weldc {
namespace {

struct Loaded {
  const ast::Program* program;
  int source;
};

// The robot a program was taught on, as a system (its motion limits with it).
std::optional<RobotSystem> taught_on(Workspace& ws, const ast::Program& p) {
  if (!p.taught_on) return std::nullopt;
  const Declared<ast::Robot> robot = ws.robot(p.taught_on->text);
  if (!robot) return std::nullopt;
  return robot_system(ws, *robot.decl);
}

// The program's H-points at its standard member, and its plates; none where it binds no
// point. The checker has reported whatever makes them fail.
std::optional<Scope> standard_member(Workspace& ws, const ast::Program& p, std::vector<Obstacle>* plates) {
  const bool binds = std::any_of(p.teach.begin(), p.teach.end(), [](const ast::TeachPoint& t) { return t.at.has_value(); });
  const Declared<ast::Section> section = ws.section(p.section.text);
  const Declared<ast::Rules> rules = ws.rules_for(p.section.text);
  if (!binds || !section || !rules || !p.proven_on) return std::nullopt;
  Diagnostics reported_already;
  Scope boxes;
  std::optional<Scope> points = standard_member_points(reported_already, *section.decl, *rules.decl, *p.proven_on, &boxes);
  *plates = plates_of(boxes);
  return points;
}

// The findings of the rules asked for, in the order of their files and places, to the
// workspace's diagnostics.
void report(Workspace& ws, const LintOptions& options, std::vector<Diagnostic> findings) {
  std::stable_sort(findings.begin(), findings.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return a.span.file != b.span.file ? a.span.file < b.span.file : a.span.begin < b.span.begin;
  });
  for (Diagnostic& d : findings) {
    const std::string id = info(d.id).id;
    if (!options.rules.empty() && std::find(options.rules.begin(), options.rules.end(), id) == options.rules.end()) {
      continue;
    }
    ws.diagnostics().report(std::move(d));
  }
}

}  // namespace

int lint_programs(Workspace& ws, const LintOptions& options) {
  // Everything loaded is checked first, as `weldc check` does; a program is linted only if
  // it checks clean.
  std::vector<Loaded> programs;
  for (int source = 0; source < ws.sources().size(); ++source) {
    const ast::File* file = ws.file(source);
    if (file == nullptr || (options.source >= 0 && source != options.source)) continue;
    for (const ast::Declaration& decl : file->declarations) {
      const bool clean = check_declaration(ws, decl);
      if (const ast::Program* p = std::get_if<ast::Program>(&decl); p && clean) programs.push_back({p, source});
    }
  }
  // The robot systems the range rules try: those asked for, else every one loaded.
  std::vector<std::string> systems = options.robots;
  if (systems.empty()) {
    for (const std::string& name : ws.robot_names()) {
      if (ws.robot(name).decl->system) systems.push_back(name);
    }
  }
  Diagnostics findings;
  std::vector<int> files;
  int compiled = 0;
  for (const Loaded& loaded : programs) {
    const ast::Program& p = *loaded.program;
    const std::optional<job::Program> lowered = lower_program(ws, p);
    const std::optional<RobotSystem> robot = taught_on(ws, p);
    if (!lowered || !robot) continue;
    std::vector<Obstacle> plates;
    const std::optional<Scope> hpoints = standard_member(ws, p, &plates);
    const ProgramFacts facts{&p, *lowered, *robot, hpoints ? &*hpoints : nullptr, plates};
    lint_unused_points(facts, findings);
    lint_unused_conditions(facts, findings);
    lint_untaught(facts, options.untaught_mm, findings);
    lint_arc_on_air_moves(facts, findings);
    lint_weld_without_touch(facts, findings);
    lint_degenerate_arcs(facts, findings);
    lint_speeds(facts, findings);
    lint_wrist_swings(facts, options.wrist_swing_rad, findings);
    if (options.ranges) compiled += lint_ranges(ws, p, *lowered, systems, options.range, findings);
    if (std::find(files.begin(), files.end(), loaded.source) == files.end()) files.push_back(loaded.source);
  }
  std::sort(files.begin(), files.end());
  report(ws, options, apply_allows(ws.sources(), files, findings.all()));
  return compiled;
}

void lint_job(Workspace& ws, job::Program job, const std::string& robot, const LintOptions& options) {
  const Declared<ast::Robot> declared = ws.robot(robot);
  if (!declared) return;
  const std::optional<RobotSystem> system = robot_system(ws, *declared.decl);
  if (!system) return;
  // The teaching points as the robot running the job puts its tip: the torch poses the
  // rules compare.
  const Kinematics kinematics(system->model);
  job.taught_on = robot;
  for (job::TaughtPoint& t : job.teach) {
    t.joints = system->model.controller.to_model(t.joints);  // the file's are the controller's
    t.tip = kinematics.tip(t.joints);
    t.wrist_angle = t.joints[4] + system->model.links[4].dtheta;
  }
  const ProgramFacts facts{nullptr, job, *system, nullptr, {}};
  Diagnostics findings;
  lint_unused_points(facts, findings);
  lint_arc_on_air_moves(facts, findings);
  lint_weld_without_touch(facts, findings);
  lint_degenerate_arcs(facts, findings);
  lint_speeds(facts, findings);
  lint_wrist_swings(facts, options.wrist_swing_rad, findings);
  report(ws, options, findings.all());
}

}  // namespace weldc
