#include "compiler/lint/range.h"

#include <cmath>
#include <map>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "compiler/front/units.h"
#include "compiler/lower/section_job.h"
#include "compiler/sema/robots.h"
#include "compiler/sema/scope.h"
#include "runtime/halton.h"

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

class RangeRun {
 public:
  RangeRun(const ast::Program& ast, const job::Program& program, const ast::Section& section, const ast::Rules& rules,
           std::vector<ParameterRange> params, const std::string& robot_name, const Kinematics& robot,
           const RobotModel& model)
      : program_(program), params_(std::move(params)), robot_name_(robot_name) {
    member_ = ast::BlockSection{{"range", ast.name.span}, ast.section, {}, {robot_name, ast.name.span}, ast.name,
                                ast.name.span};
    in_.block = "lint";
    in_.section = &member_;
    in_.type = &section;
    in_.rules = &rules;
    in_.program = &program_;
    in_.robot = &robot;
    in_.controller.limits = model.limits;
    // The path as the robot runs it, from where the cart stands: how far its placement may
    // be off is the cell's tolerance, which compile checks for each section.
    in_.simulation = &simulation_;
  }

  int compiled() const { return compiled_; }

  // Nothing where the sample is not a section its type allows (a requirement fails).
  std::optional<Failures> failures_at(const Sample& s) {
    ast::Fields fields;
    for (size_t i = 0; i < params_.size(); ++i) {
      auto value = std::make_unique<ast::Expr>();
      value->span = member_.span;
      value->node = ast::Number{s[i], unit_of(params_[i].dimension), member_.span};
      fields.items.push_back({{params_[i].name, member_.span}, std::move(value), nullptr});
    }
    in_.values = &fields;
    ++compiled_;
    Diagnostics diags;
    compile_section(in_, diags);

    Failures out;
    for (const Diagnostic& d : diags.all()) {
      if (d.id == DiagId::E0307) return std::nullopt;
      const std::optional<DiagId> rule = range_rule(d.id);
      if (!rule) continue;
      std::string message = d.message;
      const std::string prefix = "section 'range': ";
      if (message.starts_with(prefix)) message = message.substr(prefix.size());
      out.emplace(fmt::format("{} {}", info(*rule).id, subject_of(d, message)), Failure{*rule, message});
    }
    return out;
  }

 private:
  const job::Program& program_;
  std::vector<ParameterRange> params_;
  std::string robot_name_;
  ast::BlockSection member_;
  SectionInputs in_;
  SimulationOptions simulation_;
  int compiled_ = 0;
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
  int compiled = 0;
  for (const std::string& name : systems) {
    const Declared<ast::Robot> robot = ws.robot(name);
    if (!robot) continue;
    const std::optional<RobotSystem> system = robot_system(ws, *robot.decl);
    if (!system) continue;
    const Kinematics kinematics(system->model);
    RangeRun run(ast, program, *section.decl, *rules.decl, *params, name, kinematics, system->model);
    // Each failure once: where it is first seen, and at how many of the sections tried.
    std::map<std::string, std::pair<Failure, Sample>> first;
    std::map<std::string, int> count;
    int feasible = 0;
    for (const Sample& s : samples) {
      const std::optional<Failures> failed = run.failures_at(s);
      if (!failed) continue;
      ++feasible;
      for (const auto& [key, f] : *failed) {
        first.emplace(key, std::pair{f, s});
        ++count[key];
      }
    }
    for (const auto& [key, found] : first) {
      const auto& [failure, at] = found;
      if (count[key] == feasible) {
        Diagnostic& d = findings.error(failure.rule, ast.name.span,
                                       fmt::format("{} at every section of the range ({} tried)", failure.message, feasible));
        d.primary_label = fmt::format("on '{}'", name);
        d.help = "teach the program for this robot system, or weld this section type with another";
        continue;
      }
      // Along each ranged parameter: does moving it to its other end cure the failure, and
      // where between does it start?
      std::vector<std::string> when, with;
      for (const size_t i : ranged) {
        const ParameterRange& p = (*params)[i];
        Sample other = at;
        const bool at_high = at[i] - *p.low > *p.high - at[i];
        other[i] = at_high ? *p.low : *p.high;
        std::optional<Failures> there = run.failures_at(other);
        if (!there) {  // the other end is no section with the others as they are: try its default
          other[i] = p.default_value;
          there = run.failures_at(other);
        }
        if (!there || there->count(key)) {
          with.push_back(fmt::format("{} = {}", p.name, shown(p, at[i])));
          continue;
        }
        double fails = at[i], passes = other[i];
        for (int k = 0; k < options.bisections; ++k) {
          Sample mid = at;
          mid[i] = 0.5 * (fails + passes);
          const std::optional<Failures> m = run.failures_at(mid);
          if (m && !m->count(key)) passes = mid[i];
          else fails = mid[i];
        }
        when.push_back(fmt::format("{} {} {}", p.name, at_high ? ">" : "<", shown(p, passes)));
      }
      std::string message = fmt::format("{} when {}", failure.message,
                                        when.empty() ? "the section is as below" : fmt::format("{}", fmt::join(when, " and ")));
      if (!with.empty()) message += fmt::format(" (with {})", fmt::join(with, ", "));
      Diagnostic& d = findings.error(failure.rule, ast.name.span, message);
      d.primary_label = fmt::format("on '{}'", name);
      std::vector<std::string> values;
      for (size_t i = 0; i < params->size(); ++i) values.push_back(fmt::format("{} = {}", (*params)[i].name, shown((*params)[i], at[i])));
      d.notes.push_back(fmt::format("it fails at {}", fmt::join(values, ", ")));
      d.help = "narrow the section type's range, or teach the program so that it reaches the whole of it";
    }
    compiled += run.compiled();
  }
  return compiled;
}

}  // namespace weldc
