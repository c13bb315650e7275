#include "compiler/lint/range.h"

#include <atomic>
#include <cmath>
#include <map>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "compiler/front/parallel.h"
#include "compiler/front/units.h"
#include "compiler/lower/section_job.h"
#include "compiler/sema/robots.h"
#include "compiler/sema/scope.h"
#include "runtime/halton.h"
#include "weldc/runtime/ik.h"
#include "weldc/runtime/margins.h"

namespace weldc {
namespace {

// The unit a canonical value is written in: the unit of the dimension that scales by 1.
std::string unit_of(const Dimension& d) {
  for (const Unit& u : all_units()) {
    if (u.dimension == d && u.multiply == 1 && u.divide == 1) return std::string(u.name);
  }
  return {};
}

// A value as a person reads it: lengths in mm, angles in degrees.
std::string shown(const ParameterRange& p, double v) {
  if (p.dimension == Dimension::of(Dimension::kAngle)) return fmt::format("{:.1f} deg", v * 180 / M_PI);
  const std::string unit = unit_of(p.dimension);
  return fmt::format("{:.0f}{}{}", v, unit.empty() ? "" : " ", unit);
}

using Sample = std::vector<double>;  // a value per parameter, canonical

// What fails at one sample: by rule and subject, the message.
struct Failure {
  DiagId rule;
  std::string message;
};
using Failures = std::map<std::string, Failure>;  // key: rule id and subject

std::optional<DiagId> range_rule(DiagId id) {
  switch (id) {
    case DiagId::E0700:
    case DiagId::E0703:
    case DiagId::E0704: return DiagId::LintRangeReach;
    case DiagId::E0701: return DiagId::LintRangeLimit;
    case DiagId::E0702: return DiagId::LintRangeSingular;
    case DiagId::E0705: return DiagId::LintRangeTouch;
    case DiagId::E0720:
    case DiagId::E0721:
    case DiagId::E0722:
    case DiagId::E0723:
    case DiagId::E0724:
    case DiagId::E0725:
    case DiagId::E0726: return DiagId::LintRangePath;
    default: return std::nullopt;
  }
}

// What a failure is about, the same at every section it fails at: the place in the program
// it names last (the teaching point retargeted, the touch, the move simulated), else the
// start of its message ("fixed point 'T00'").
std::string subject_of(const Diagnostic& d, const std::string& message) {
  if (!d.secondary.empty()) return fmt::format("@{}:{}", d.secondary.back().span.file, d.secondary.back().span.begin);
  size_t end = message.size();
  for (const char* cut : {" has ", " is ", ":"}) end = std::min(end, message.find(cut));
  return message.substr(0, end);
}

// One margin, the least seen: how much, where in the job, and at which section. Margins
// within a millionth of their unit (mm, rad, singular value) of each other tie: the first
// stays, so that where several sections or points share the least margin, as a touch's
// standoff does, which is named does not hang on the last bits of their joints.
struct Least {
  static constexpr double kSame = 1e-6;
  double value = INFINITY;
  std::string at;  // "'T05'", "joint 5 at 'T03'", "along the path", ...
  Sample section;

  void offer(double v, const std::string& where) {
    if (v < value - kSame) value = v, at = where;
  }
  void offer(const Least& other, const Sample& s) {
    if (other.value < value - kSame) *this = other, section = s;
  }
};

// The least margins of a job that compiled, over its teaching points (and its path, where
// simulated), or of the sections of a range that passed.
struct Margins {
  Least reach_mm, limit_rad, sigma, clearance_mm;

  void offer(const Margins& other, const Sample& s) {
    reach_mm.offer(other.reach_mm, s);
    limit_rad.offer(other.limit_rad, s);
    sigma.offer(other.sigma, s);
    clearance_mm.offer(other.clearance_mm, s);
  }
};

Margins margins_of(const job::Job& job, const Kinematics& robot) {
  Margins m;
  for (const job::Point& p : job.points) {
    m.reach_mm.offer(reach_margin_mm(robot, p.joints), fmt::format("'{}'", p.name));
    const LimitMargin limit = limit_margin(robot.robot(), p.joints);
    m.limit_rad.offer(limit.rad, fmt::format("joint {} at '{}'", limit.joint + 1, p.name));
    m.sigma.offer(smallest_singular_value(robot, p.joints), fmt::format("at '{}'", p.name));
  }
  if (const auto& sim = job.simulation) {
    m.sigma.offer(sim->least_singular_value, "along the path");
    if (sim->nearest.measured()) {
      m.clearance_mm.offer(sim->nearest.mm,
                           fmt::format("{} to {}, {}", sim->nearest.part, sim->nearest.other, sim->nearest_at));
    }
  }
  return m;
}

// "48.2 mm of reach, 12.3 deg to a joint limit, a smallest singular value of 0.031 and
// 6.1 mm of clearance".
std::string margins_text(const Margins& m) {
  std::string text = fmt::format("{:.1f} mm of reach, {:.1f} deg to a joint limit", m.reach_mm.value,
                                 m.limit_rad.value * 180 / M_PI);
  if (std::isfinite(m.clearance_mm.value)) {
    return text + fmt::format(", a smallest singular value of {:.3f} and {:.1f} mm of clearance", m.sigma.value,
                              m.clearance_mm.value);
  }
  return text + fmt::format(" and a smallest singular value of {:.3f}", m.sigma.value);
}

// What one sample came to.
struct Outcome {
  bool feasible = false;  // a section its type allows: every requirement holds
  Failures failures;
  std::optional<Margins> margins;  // where the job compiled, if asked for
};

// How far a sample is taken: its teaching points and touches only; its path too; and the
// margins of a job that passes.
enum class Depth { kPoints, kPath, kPathAndMargins };

// One robot system's sections of the range, each compiled on its own (so on any thread).
class RangeRun {
 public:
  RangeRun(const ast::Program& ast, const job::Program& program, const ast::Section& section, const ast::Rules& rules,
           const std::vector<ParameterRange>& params, const std::string& robot_name, const RobotModel& model)
      : program_(program), params_(params), robot_(model) {
    member_ = ast::BlockSection{{"range", ast.name.span}, ast.section, {}, {robot_name, ast.name.span}, ast.name,
                                std::nullopt, std::nullopt, {}, ast.name.span};
    in_.block = "lint";
    in_.section = &member_;
    in_.type = &section;
    in_.rules = &rules;
    in_.program = &program_;
    in_.robot = &robot_;
    in_.controller.limits = model.limits;
  }

  int compiled() const { return compiled_; }

  // The path is simulated as the robot runs it from where the cart stands: how far its
  // placement may be off is the cell's tolerance, which compile checks for each section.
  Outcome at(const Sample& s, Depth depth) const {
    ast::Fields fields;
    for (size_t i = 0; i < params_.size(); ++i) {
      auto value = std::make_unique<ast::Expr>();
      value->span = member_.span;
      value->node = ast::Number{s[i], unit_of(params_[i].dimension), member_.span, {}};
      fields.items.push_back({{params_[i].name, member_.span}, std::move(value), nullptr, member_.span});
    }
    SectionInputs in = in_;
    in.values = &fields;
    const SimulationOptions simulation;
    if (depth != Depth::kPoints) in.simulation = &simulation;
    ++compiled_;
    Diagnostics diags;
    const std::optional<job::Job> job = compile_section(in, diags);

    Outcome out;
    for (const Diagnostic& d : diags.all()) {
      if (d.id == DiagId::E0307) return out;
      const std::optional<DiagId> rule = range_rule(d.id);
      if (!rule) continue;
      std::string message = d.message;
      const std::string prefix = "section 'range': ";
      if (message.starts_with(prefix)) message = message.substr(prefix.size());
      out.failures.emplace(fmt::format("{} {}", info(*rule).id, subject_of(d, message)), Failure{*rule, message});
    }
    out.feasible = true;
    if (job && depth == Depth::kPathAndMargins) out.margins = margins_of(*job, robot_);
    return out;
  }

 private:
  const job::Program& program_;
  const std::vector<ParameterRange>& params_;
  Kinematics robot_;
  ast::BlockSection member_;
  SectionInputs in_;
  mutable std::atomic<int> compiled_ = 0;
};

// The i-th point (from 1) of the Halton sequence in [0, 1)^n.
std::vector<double> halton(int index, size_t n) {
  static constexpr int kPrimes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37};
  std::vector<double> u(n, 0.5);
  for (size_t k = 0; k < n && k < std::size(kPrimes); ++k) u[k] = radical_inverse(index, kPrimes[k]);
  return u;
}

}  // namespace

int lint_ranges(Workspace& ws, const ast::Program& ast, const job::Program& program,
                 const std::vector<std::string>& systems, const RangeOptions& options, Diagnostics& findings) {
  const Declared<ast::Section> section = ws.section(ast.section.text);
  const Declared<ast::Rules> rules = ws.rules_for(ast.section.text);
  if (!section || !rules) return 0;
  Diagnostics reported_already;
  const std::optional<std::vector<ParameterRange>> params = parameter_ranges(reported_already, *section.decl);
  if (!params) return 0;
  std::vector<size_t> ranged;
  for (size_t i = 0; i < params->size(); ++i) {
    if ((*params)[i].low) ranged.push_back(i);
  }
  Sample base;
  for (const ParameterRange& p : *params) base.push_back(p.default_value);
  // The corners (of the first max_corners_parameters ranged parameters; the others at their
  // defaults), then the interior points.
  std::vector<Sample> samples;
  const size_t cornered = std::min(ranged.size(), static_cast<size_t>(options.max_corners_parameters));
  for (size_t mask = 0; mask < (size_t{1} << cornered); ++mask) {
    Sample s = base;
    for (size_t k = 0; k < cornered; ++k) {
      const ParameterRange& p = (*params)[ranged[k]];
      s[ranged[k]] = (mask >> k) & 1 ? *p.high : *p.low;
    }
    samples.push_back(s);
  }
  for (int n = 1; n <= options.interior; ++n) {
    const std::vector<double> u = halton(n, ranged.size());
    Sample s = base;
    for (size_t k = 0; k < ranged.size(); ++k) {
      const ParameterRange& p = (*params)[ranged[k]];
      s[ranged[k]] = *p.low + u[k] * (*p.high - *p.low);
    }
    samples.push_back(s);
  }
  // Every sample on every system, its path simulated.
  struct System {
    std::string name;
    std::unique_ptr<RangeRun> run;
  };
  std::vector<System> runs;
  for (const std::string& name : systems) {
    const Declared<ast::Robot> robot = ws.robot(name);
    if (!robot) continue;
    const std::optional<RobotSystem> system = robot_system(ws, *robot.decl);
    if (!system) continue;
    runs.push_back({name, std::make_unique<RangeRun>(ast, program, *section.decl, *rules.decl, *params, name, system->model)});
  }
  const int threads = threads_or_all(options.threads);
  std::vector<Outcome> outcomes(runs.size() * samples.size());
  parallel_for(outcomes.size(), threads, [&](size_t i) {
    outcomes[i] = runs[i / samples.size()].run->at(samples[i % samples.size()], Depth::kPathAndMargins);
  });

  // Each failure once: where it is first seen, and at how many of the sections tried.
  struct Found {
    size_t system;
    std::string key;
    Failure failure;
    Sample at;
    int count = 0;
  };
  std::vector<Found> found;
  std::vector<int> feasible(runs.size(), 0);
  // The least margins where it passes, and at which sample.
  std::vector<std::optional<Margins>> least(runs.size());
  for (size_t r = 0; r < runs.size(); ++r) {
    std::map<std::string, size_t> index;
    for (size_t k = 0; k < samples.size(); ++k) {
      const Outcome& o = outcomes[r * samples.size() + k];
      if (!o.feasible) continue;
      ++feasible[r];
      for (const auto& [key, f] : o.failures) {
        const auto [it, inserted] = index.emplace(key, found.size());
        if (inserted) found.push_back({r, key, f, samples[k]});
        ++found[it->second].count;
      }
      if (!o.failures.empty() || !o.margins) continue;
      if (!least[r]) least[r].emplace();
      least[r]->offer(*o.margins, samples[k]);
    }
  }

  // Along each ranged parameter, for each failure that some section passes: does moving the
  // parameter to its other end cure it, and where between does it start? A failure of the
  // teaching points is bisected without the path, which only comes after them.
  struct Step {
    size_t found, parameter;
    std::string when, with;  // one of the two
  };
  std::vector<Step> steps;
  for (size_t f = 0; f < found.size(); ++f) {
    if (found[f].count == feasible[found[f].system]) continue;
    for (const size_t i : ranged) steps.push_back({f, i, {}, {}});
  }
  parallel_for(steps.size(), threads, [&](size_t k) {
    Step& step = steps[k];
    const Found& f = found[step.found];
    const RangeRun& run = *runs[f.system].run;
    const Depth depth = f.failure.rule == DiagId::LintRangePath ? Depth::kPath : Depth::kPoints;
    const ParameterRange& p = (*params)[step.parameter];
    const size_t i = step.parameter;
    Sample other = f.at;
    const bool at_high = f.at[i] - *p.low > *p.high - f.at[i];
    other[i] = at_high ? *p.low : *p.high;
    Outcome there = run.at(other, depth);
    if (!there.feasible) {  // the other end is no section with the others as they are: try its default
      other[i] = p.default_value;
      there = run.at(other, depth);
    }
    if (!there.feasible || there.failures.count(f.key)) {
      step.with = fmt::format("{} = {}", p.name, shown(p, f.at[i]));
      return;
    }
    double fails = f.at[i], passes = other[i];
    for (int b = 0; b < options.bisections; ++b) {
      Sample mid = f.at;
      mid[i] = 0.5 * (fails + passes);
      const Outcome m = run.at(mid, depth);
      if (m.feasible && !m.failures.count(f.key)) passes = mid[i];
      else fails = mid[i];
    }
    step.when = fmt::format("{} {} {}", p.name, at_high ? ">" : "<", shown(p, passes));
  });

  auto values_at = [&](const Sample& at) {
    std::vector<std::string> values;
    for (size_t i = 0; i < params->size(); ++i) values.push_back(fmt::format("{} = {}", (*params)[i].name, shown((*params)[i], at[i])));
    return fmt::format("{}", fmt::join(values, ", "));
  };
  auto margins_note = [&](size_t r) {
    if (!least[r]) {
      return fmt::format("no section of the range compiles on '{}', for this rule or another: no margin is known", runs[r].name);
    }
    return fmt::format("where it passes, the least margins are {}", margins_text(*least[r]));
  };
  for (size_t f = 0; f < found.size(); ++f) {
    const Found& at = found[f];
    const std::string& name = runs[at.system].name;
    if (at.count == feasible[at.system]) {
      Diagnostic& d = findings.error(at.failure.rule, ast.name.span,
                                     fmt::format("{} at every section of the range ({} tried)", at.failure.message,
                                                 feasible[at.system]));
      d.primary_label = fmt::format("on '{}'", name);
      d.help = "teach the program for this robot system, or weld this section type with another";
      continue;
    }
    std::vector<std::string> when, with;
    for (const Step& step : steps) {
      if (step.found != f) continue;
      if (!step.when.empty()) when.push_back(step.when);
      if (!step.with.empty()) with.push_back(step.with);
    }
    std::string message = fmt::format("{} when {}", at.failure.message,
                                      when.empty() ? "the section is as below" : fmt::format("{}", fmt::join(when, " and ")));
    if (!with.empty()) message += fmt::format(" (with {})", fmt::join(with, ", "));
    Diagnostic& d = findings.error(at.failure.rule, ast.name.span, message);
    d.primary_label = fmt::format("on '{}'", name);
    d.notes.push_back(fmt::format("it fails at {}", values_at(at.at)));
    d.notes.push_back(margins_note(at.system));
    d.help = "narrow the section type's range, or teach the program so that it reaches the whole of it";
  }
  if (options.margins) {
    for (size_t r = 0; r < runs.size(); ++r) {
      if (!least[r]) continue;
      const Margins& m = *least[r];
      Diagnostic& d = findings.note(DiagId::LintRangeMargin, ast.name.span,
                                    fmt::format("'{}' keeps {} on '{}' over its range ({} sections)", ast.name.text,
                                                margins_text(m), runs[r].name, feasible[r]));
      d.primary_label = fmt::format("on '{}'", runs[r].name);
      d.notes.push_back(fmt::format("the least reach: at {}, when {}", m.reach_mm.at, values_at(m.reach_mm.section)));
      d.notes.push_back(
          fmt::format("the least room to a joint limit: {}, when {}", m.limit_rad.at, values_at(m.limit_rad.section)));
      d.notes.push_back(fmt::format("the smallest singular value: {}, when {}", m.sigma.at, values_at(m.sigma.section)));
      if (std::isfinite(m.clearance_mm.value)) {
        d.notes.push_back(
            fmt::format("the least clearance: {}, when {}", m.clearance_mm.at, values_at(m.clearance_mm.section)));
      }
    }
  }
  int compiled = 0;
  for (const System& s : runs) compiled += s.run->compiled();
  return compiled;
}

}  // namespace weldc
