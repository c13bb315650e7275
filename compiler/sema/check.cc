#include "compiler/sema/check.h"

#include <set>

#include <fmt/format.h>

#include "compiler/sema/robots.h"
#include "runtime/frame.h"

namespace weldc {
namespace {

const Dimension kLength = Dimension::of(Dimension::kLength);
const Dimension kAngle = Dimension::of(Dimension::kAngle);
const Dimension kTime = Dimension::of(Dimension::kTime);
const Dimension kSpeed = kLength / kTime;

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "'" : ", '") + n + "'";
  return out.empty() ? "none" : out;
}

// Reports E0201 for a name seen before in the same declaration.
class NameSet {
 public:
  NameSet(Diagnostics& diags, const char* what) : diags_(diags), what_(what) {}
  bool add(const ast::Name& n) {
    const auto [it, inserted] = seen_.emplace(n.text, n.span);
    if (inserted) return true;
    Diagnostic& d = diags_.error(DiagId::E0201, n.span, fmt::format("{} '{}' is defined twice", what_, n.text));
    d.secondary.push_back({it->second, "first defined here"});
    return false;
  }

 private:
  Diagnostics& diags_;
  const char* what_;
  std::map<std::string, Span> seen_;
};

std::string format_value(const Value& v) {
  if (v.kind != Value::Kind::kNumber) return describe(v);
  if (v.dimension == kAngle) return fmt::format("{:g} deg", to_deg(v.x[0]));
  const std::string unit = canonical_unit(v.dimension);
  return fmt::format("{:g}{}{}", v.x[0], unit.empty() ? "" : " ", unit);
}

// A section's parameter, checked: its dimension, range and default.
struct ParamInfo {
  const ast::Param* decl = nullptr;
  Dimension dimension;
  std::optional<double> low, high, default_value;
};

Evaluator constant_evaluator(Diagnostics& diags) {
  return Evaluator(diags, [](const std::string&) { return std::optional<Value>(); });
}

std::optional<ParamInfo> check_param(Diagnostics& diags, const ast::Param& p) {
  ParamInfo info;
  info.decl = &p;
  const std::optional<Dimension> d = dimension_named(p.dimension.text);
  if (!d) {
    Diagnostic& e = diags.error(DiagId::E0200, p.dimension.span, fmt::format("unknown dimension '{}'", p.dimension.text));
    const std::vector<std::string> names = {"length", "angle", "time", "speed", "angular_speed", "current",
                                            "voltage", "frequency", "number"};
    if (auto near = closest(p.dimension.text, names)) e.help = fmt::format("did you mean '{}'?", *near);
    e.notes.push_back("the dimensions are " + joined(names));
    return std::nullopt;
  }
  info.dimension = *d;
  Evaluator eval = constant_evaluator(diags);
  const std::string what = fmt::format("the range of '{}'", p.name.text);
  if (p.low) info.low = eval.quantity(*p.low, *d, what);
  if (p.high) info.high = eval.quantity(*p.high, *d, what);
  if (p.low && (!info.low || !info.high)) return std::nullopt;
  if (info.low && *info.low >= *info.high) {
    Diagnostic& e = diags.error(DiagId::E0404, p.low->span, fmt::format("the range of '{}' is empty", p.name.text));
    e.secondary.push_back({p.high->span, "is not above the low end"});
    return std::nullopt;
  }
  if (p.default_value) {
    info.default_value = eval.quantity(*p.default_value, *d, fmt::format("the default of '{}'", p.name.text));
    if (!info.default_value) return std::nullopt;
    if (info.low && (*info.default_value < *info.low || *info.default_value > *info.high)) {
      Diagnostic& e = diags.error(DiagId::E0303, p.default_value->span,
                                  fmt::format("the default of '{}' is outside its range", p.name.text));
      e.secondary.push_back({{p.low->span.file, p.low->span.begin, p.high->span.end}, "the range"});
      return std::nullopt;
    }
  }
  return info;
}

// The value a parameter takes when no section gives one: for checking the expressions.
Value sample(const ParamInfo& p) {
  if (p.default_value) return Value::number(*p.default_value, p.dimension);
  if (p.low) return Value::number(0.5 * (*p.low + *p.high), p.dimension);
  return Value::number(1, p.dimension);
}

std::vector<std::string> names_of(const Scope& scope) {
  std::vector<std::string> out;
  for (const auto& [name, _] : scope) out.push_back(name);
  return out;
}

Evaluator scoped_evaluator(Diagnostics& diags, const Scope& scope, std::string where) {
  return Evaluator(
      diags,
      [&scope](const std::string& name) -> std::optional<Value> {
        const auto it = scope.find(name);
        if (it == scope.end()) return std::nullopt;
        return it->second;
      },
      [&scope, where](Diagnostic& d, const std::string& name) {
        const std::vector<std::string> known = names_of(scope);
        if (auto near = closest(name, known)) d.help = fmt::format("did you mean '{}'?", *near);
        d.notes.push_back(fmt::format("the names in {} are {}", where, joined(known)));
      });
}

// --- sections

std::map<std::string, ParamInfo> params_of(Diagnostics& diags, const ast::Section& s, bool* ok) {
  std::map<std::string, ParamInfo> out;
  for (const ast::SectionItem& item : s.items) {
    const ast::Param* p = std::get_if<ast::Param>(&item);
    if (p == nullptr) continue;
    if (auto info = check_param(diags, *p)) out.emplace(p->name.text, *info); else *ok = false;
  }
  return out;
}

}  // namespace

std::optional<Dimension> dimension_named(const std::string& name) {
  if (name == "length") return kLength;
  if (name == "angle") return kAngle;
  if (name == "time") return kTime;
  if (name == "speed") return kSpeed;
  if (name == "angular_speed") return kAngle / kTime;
  if (name == "current") return Dimension::of(Dimension::kCurrent);
  if (name == "voltage") return Dimension::of(Dimension::kVoltage);
  if (name == "frequency") return Dimension::of(Dimension::kTime, -1);
  if (name == "number") return Dimension::none();
  return std::nullopt;
}

std::optional<Scope> section_scope(Diagnostics& diags, const ast::Section& s, const std::map<std::string, Value>& values,
                                   Span values_span, Scope* plates) {
  const int errors = diags.error_count();
  bool ok = true;
  const std::map<std::string, ParamInfo> params = params_of(diags, s, &ok);
  if (!ok) return std::nullopt;
  Scope scope;
  NameSet names(diags, "name");
  for (const ast::SectionItem& item : s.items) {
    std::visit(
        [&](const auto& i) {
          using T = std::decay_t<decltype(i)>;
          if constexpr (std::is_same_v<T, ast::Param>) {
            if (!names.add(i.name)) return;
            const auto given = values.find(i.name.text);
            scope[i.name.text] = given != values.end() ? given->second : sample(params.at(i.name.text));
          } else if constexpr (std::is_same_v<T, ast::Let>) {
            if (!names.add(i.name)) return;
            Evaluator eval = scoped_evaluator(diags, scope, fmt::format("section type '{}'", s.name.text));
            if (auto v = eval.eval(*i.value)) scope[i.name.text] = *v;
          } else if constexpr (std::is_same_v<T, ast::Plate>) {
            if (!names.add(i.name)) return;
            Evaluator eval = scoped_evaluator(diags, scope, fmt::format("section type '{}'", s.name.text));
            const auto v = eval.eval(*i.shape);
            if (v && v->kind != Value::Kind::kBox) {
              diags.error(DiagId::E0302, i.shape->span, fmt::format("plate '{}' must be a box, not {}", i.name.text, describe(*v)))
                  .help = "plate name = box(corner, opposite corner), both points in [W]";
            } else if (v && plates != nullptr) {
              (*plates)[i.name.text] = *v;
            }
          } else {
            static_assert(std::is_same_v<T, ast::Require>);
            Evaluator eval = scoped_evaluator(diags, scope, fmt::format("section type '{}'", s.name.text));
            const auto v = eval.eval(*i.condition);
            if (v && v->kind != Value::Kind::kBool) {
              diags.error(DiagId::E0302, i.condition->span,
                          fmt::format("a requirement must be a comparison, not {}", describe(*v)));
            } else if (v && !values.empty() && v->x[0] == 0) {
              // Only with a section's own values: the samples may miss a requirement. The
              // error is the values', where they are given; the requirement explains it.
              Diagnostic& d = diags.error(DiagId::E0307, values_span.valid() ? values_span : i.span,
                                          fmt::format("requirement of '{}' not met{}{}", s.name.text,
                                                      i.message.empty() ? "" : ": ", i.message));
              d.secondary.push_back({i.condition->span, "this is false for these values"});
            }
          }
        },
        item);
  }
  if (diags.error_count() > errors) return std::nullopt;
  return scope;
}

std::optional<Scope> rule_points(Diagnostics& diags, const ast::Rules& rules, const Scope& section) {
  const int errors = diags.error_count();
  Scope scope = section;
  Scope points;
  NameSet names(diags, "name");
  for (const auto& [name, _] : section) names.add({name, {}});
  for (const ast::RulesItem& item : rules.items) {
    const ast::Name& name = std::visit([](const auto& i) -> const ast::Name& { return i.name; }, item);
    const ast::Expr& expr = std::visit(
        [](const auto& i) -> const ast::Expr& {
          if constexpr (std::is_same_v<std::decay_t<decltype(i)>, ast::Let>) return *i.value;
          else return *i.position;
        },
        item);
    Evaluator eval = scoped_evaluator(diags, scope, fmt::format("the rules for '{}'", rules.section.text));
    const std::optional<Value> v = eval.eval(expr);
    if (!names.add(name) || !v) continue;
    if (std::holds_alternative<ast::Point>(item)) {
      if (v->kind != Value::Kind::kVector || v->dimension != kLength) {
        Diagnostic& d = diags.error(DiagId::E0302, expr.span,
                                    fmt::format("H-point '{}' must be a point in mm, not {}", name.text, describe(*v)));
        d.primary_label = describe(*v);
        d.help = "point H1 = (x, y, z), each a length";
        continue;
      }
      points[name.text] = *v;
    }
    scope[name.text] = *v;
  }
  if (diags.error_count() > errors) return std::nullopt;
  return points;
}

namespace {

void check_section(Workspace& ws, const ast::Section& s) { section_scope(ws.diagnostics(), s); }

// The section type a declaration names, or an error at the name.
Declared<ast::Section> section_named(Workspace& ws, const ast::Name& name) {
  const Declared<ast::Section> s = ws.section(name.text);
  if (!s) ws.diagnostics().error(DiagId::E0200, name.span, fmt::format("unknown section type '{}'", name.text));
  return s;
}

void check_rules(Workspace& ws, const ast::Rules& r) {
  const Declared<ast::Section> s = section_named(ws, r.section);
  if (!s) return;
  if (const auto scope = section_scope(ws.diagnostics(), *s.decl)) rule_points(ws.diagnostics(), r, *scope);
}

// A section's parameter values from `name = value` fields: known, of their dimension,
// within range, and complete (defaults fill in).
}  // namespace

std::optional<std::map<std::string, Value>> parameter_values(Diagnostics& diags, const ast::Section& s,
                                                             const ast::Fields& fields, std::string_view who) {
  const int errors = diags.error_count();
  bool ok = true;
  const std::map<std::string, ParamInfo> params = params_of(diags, s, &ok);
  if (!ok) return std::nullopt;
  std::map<std::string, Value> values;
  Evaluator eval = constant_evaluator(diags);
  std::map<std::string, Span> given;
  for (const ast::Field& f : fields.items) {
    const auto p = params.find(f.key.text);
    if (p == params.end()) {
      std::vector<std::string> names;
      for (const auto& [n, _] : params) names.push_back(n);
      Diagnostic& d = diags.error(DiagId::E0400, f.key.span,
                                  fmt::format("section type '{}' has no parameter '{}'", s.name.text, f.key.text));
      if (auto near = closest(f.key.text, names)) d.help = fmt::format("did you mean '{}'?", *near);
      d.notes.push_back(fmt::format("its parameters are {}", joined(names)));
      continue;
    }
    if (const auto [it, inserted] = given.emplace(f.key.text, f.key.span); !inserted) {
      Diagnostic& d = diags.error(DiagId::E0402, f.key.span, fmt::format("'{}' is given twice", f.key.text));
      d.secondary.push_back({it->second, "first given here"});
      continue;
    }
    if (!f.value || f.high) {
      diags.error(DiagId::E0302, f.key.span, fmt::format("'{}' needs one value", f.key.text));
      continue;
    }
    const ParamInfo& info = p->second;
    const auto v = eval.quantity(*f.value, info.dimension, fmt::format("'{}'", f.key.text));
    if (!v) continue;
    if (info.low && (*v < *info.low || *v > *info.high)) {
      const Value low = Value::number(*info.low, info.dimension), high = Value::number(*info.high, info.dimension);
      Diagnostic& d = diags.error(DiagId::E0303, f.value->span,
                                  fmt::format("'{}' = {} is outside the range of section type '{}': {} .. {}", f.key.text,
                                              format_value(Value::number(*v, info.dimension)), s.name.text,
                                              format_value(low), format_value(high)));
      d.secondary.push_back({{info.decl->low->span.file, info.decl->low->span.begin, info.decl->high->span.end}, "the range"});
      continue;
    }
    values[f.key.text] = Value::number(*v, info.dimension);
  }
  for (const auto& [name, info] : params) {
    if (values.count(name) || given.count(name)) continue;
    if (info.default_value) {
      values[name] = Value::number(*info.default_value, info.dimension);
    } else {
      diags.error(DiagId::E0401, fields.span, fmt::format("{} gives no '{}', and it has no default", who, name))
          .help = fmt::format("add {} = ... ({})", name, dimension_name(info.dimension));
    }
  }
  if (diags.error_count() > errors) return std::nullopt;
  return values;
}

namespace {

// --- programs

const std::vector<std::string> kConditionFields = {
    "current", "voltage", "speed", "weave_width", "weave_frequency", "torch_angle", "travel_angle", "file"};

Dimension condition_dimension(const std::string& field) {
  if (field == "current") return Dimension::of(Dimension::kCurrent);
  if (field == "voltage") return Dimension::of(Dimension::kVoltage);
  if (field == "speed") return kSpeed;
  if (field == "weave_width") return kLength;
  if (field == "weave_frequency") return Dimension::of(Dimension::kTime, -1);
  if (field == "torch_angle" || field == "travel_angle") return kAngle;
  return Dimension::none();  // file: a condition-file number
}

class ProgramChecker {
 public:
  ProgramChecker(Workspace& ws, const ast::Program& p) : ws_(ws), diags_(ws.diagnostics()), p_(p) {}

  void check() {
    const Declared<ast::Section> section = section_named(ws_, p_.section);
    std::optional<Scope> points;
    if (section) {
      if (p_.proven_on) {
        if (auto values = parameter_values(diags_, *section.decl, *p_.proven_on, "the standard member")) {
          if (auto scope = section_scope(diags_, *section.decl, *values, p_.proven_on->span)) {
            const Declared<ast::Rules> rules = ws_.rules_for(p_.section.text);
            // No rules at all: no H-point is defined, and every bound point says so.
            points = rules ? rule_points(diags_, *rules.decl, *scope) : Scope{};
          }
        }
      } else {
        diags_.error(DiagId::E0401, p_.name.span, fmt::format("program '{}' does not say what it was proven on", p_.name.text))
            .help = "proven on { param = value, ... }: the standard member's dimensions";
      }
    }
    std::optional<RobotModel> robot;
    if (p_.taught_on) {
      robot = robot_model(ws_, p_.taught_on->text, p_.taught_on->span);
    } else {
      diags_.error(DiagId::E0401, p_.name.span, fmt::format("program '{}' does not say which robot it was taught on", p_.name.text))
          .help = "taught on mini6";
    }
    check_teach(points, robot);
    check_conditions();
    check_body();
  }

 private:
  void check_teach(const std::optional<Scope>& points, const std::optional<RobotModel>& robot) {
    NameSet names(diags_, "teaching point");
    Evaluator eval = constant_evaluator(diags_);
    for (const ast::TeachPoint& t : p_.teach) {
      if (!names.add(t.name)) continue;
      if (ast::variable_number(t.name.text)) {
        diags_.error(DiagId::E0204, t.name.span, fmt::format("teaching point '{}' is named like a P variable", t.name.text))
            .help = "name teaching points T00, T01, ...; P30 is a position a touch or getp sets";
        continue;
      }
      teach_points_.insert(t.name.text);
      if (t.at && points && !points->count(t.at->text)) report_unknown_hpoint(*t.at, *points);
      const auto v = eval.eval(*t.joints);
      if (!v) continue;
      if (v->kind != Value::Kind::kJoints) {
        diags_.error(DiagId::E0302, t.joints->span, fmt::format("teaching point '{}' must be six joint angles, not {}", t.name.text, describe(*v)))
            .help = "joints(j1, j2, j3, j4, j5, j6) deg";
        continue;
      }
      if (!robot) continue;
      for (int i = 0; i < kAxes; ++i) {
        const JointRange& range = robot->limits[i];
        if (range.contains(v->x[i])) continue;
        Diagnostic& d = diags_.error(
            DiagId::E0303, t.joints->span,
            fmt::format("teaching point '{}' has joint {} at {:g} deg, outside {}'s range {:g} .. {:g} deg", t.name.text, i + 1,
                        to_deg(v->x[i]), robot->name, to_deg(range.min), to_deg(range.max)));
        d.secondary.push_back({p_.taught_on->span, "the robot it was taught on"});
      }
    }
  }

  void report_unknown_hpoint(const ast::Name& h, const Scope& points) {
    // Defined for another section type? Say so: the program is bound to the wrong rules.
    for (const ast::Rules* rules : ws_.all_rules()) {
      const ast::Rules& other = *rules;
      if (other.section.text == p_.section.text) continue;
      for (const ast::RulesItem& item : other.items) {
        const ast::Point* point = std::get_if<ast::Point>(&item);
        if (point == nullptr || point->name.text != h.text) continue;
        Diagnostic& d = diags_.error(DiagId::E0502, h.span,
                                     fmt::format("H-point '{}' belongs to the rules for '{}', not to those for '{}'", h.text,
                                                 other.section.text, p_.section.text));
        d.secondary.push_back({point->name.span, fmt::format("defined for '{}' here", other.section.text)});
        return;
      }
    }
    std::vector<std::string> known = names_of(points);
    Diagnostic& d = diags_.error(DiagId::E0502, h.span,
                                 fmt::format("H-point '{}' is not defined in the rules for '{}'", h.text, p_.section.text));
    if (auto near = closest(h.text, known)) d.help = fmt::format("did you mean '{}'?", *near);
    d.notes.push_back(fmt::format("the rules for '{}' define {}", p_.section.text, joined(known)));
  }

  void check_conditions() {
    NameSet names(diags_, "condition");
    Evaluator eval = constant_evaluator(diags_);
    for (const ast::Condition& c : p_.conditions) {
      if (!names.add(c.name)) continue;
      conditions_.insert(c.name.text);
      for (const ast::Field& f : c.fields.items) {
        if (f.key.text == "speed") welding_speed_.insert(c.name.text);
      }
      for (const ast::Field& f : c.fields.items) {
        if (std::find(kConditionFields.begin(), kConditionFields.end(), f.key.text) == kConditionFields.end()) {
          Diagnostic& d = diags_.error(DiagId::E0400, f.key.span, fmt::format("a welding condition has no field '{}'", f.key.text));
          if (auto near = closest(f.key.text, kConditionFields)) d.help = fmt::format("did you mean '{}'?", *near);
          d.notes.push_back("the fields of a condition are " + joined(kConditionFields));
          continue;
        }
        if (f.value) eval.quantity(*f.value, condition_dimension(f.key.text), fmt::format("'{}'", f.key.text));
      }
    }
  }

  // A move's speed: a speed, or a percentage of the robot's (plain number, 20 % = 0.2).
  void check_speed(const ast::Expr* speed, bool percent_allowed) {
    if (speed == nullptr) return;
    Evaluator eval = constant_evaluator(diags_);
    const auto v = eval.eval(*speed);
    if (!v) return;
    const bool is_speed = v->kind == Value::Kind::kNumber && v->dimension == kSpeed;
    const bool is_percent = v->kind == Value::Kind::kNumber && v->dimension.dimensionless();
    if (is_speed && v->x[0] > 0) return;
    if (percent_allowed && is_percent && v->x[0] > 0 && v->x[0] <= 1) return;
    if (is_speed || is_percent) {
      diags_.error(DiagId::E0303, speed->span,
                   percent_allowed ? "a speed must be above 0, and a percentage 1 % to 100 %" : "a speed must be above 0");
      return;
    }
    diags_.error(DiagId::E0302, speed->span,
                 fmt::format("a speed must be {}, not {}", percent_allowed ? "a speed or a percentage" : "a speed", describe(*v)))
        .primary_label = describe(*v);
  }

  void read_target(const ast::Name& t) {
    if (teach_points_.count(t.text)) return;
    if (const std::optional<int> number = ast::variable_number(t.text)) {
      if (set_.count(*number)) return;
      Diagnostic& d = diags_.error(DiagId::E0500, t.span, fmt::format("'{}' is read before a touch or getp sets it", t.text));
      d.help = fmt::format("touch ... -> {} or getp {} before this line", t.text, t.text);
      return;
    }
    Diagnostic& d = diags_.error(DiagId::E0200, t.span, fmt::format("unknown teaching point '{}'", t.text));
    std::vector<std::string> known(teach_points_.begin(), teach_points_.end());
    if (auto near = closest(t.text, known)) d.help = fmt::format("did you mean '{}'?", *near);
    else d.notes.push_back("a target is a teaching point of the program, or a P variable set before it (P30)");
  }

  // A weaving move runs at the welding speed of the condition the arc is on with.
  void check_weave(const ast::Instruction& in, const ast::Expr* speed, const std::optional<std::string>& arc) {
    if (speed != nullptr) return;
    if (arc && welding_speed_.count(*arc)) return;
    Diagnostic& d = diags_.error(DiagId::E0503, in.span,
                                 arc ? fmt::format("a weaving move needs a welding speed, and condition '{}' gives none", *arc)
                                     : std::string("a weaving move needs the arc on, with a condition that gives its speed"));
    d.help = arc ? fmt::format("add speed = ... to condition '{}'", *arc) : "arc on COND before it, with speed = ... in COND";
  }

  void check_body() {
    std::optional<Span> arc_on;  // where the arc was switched on, while it is on
    std::optional<std::string> arc_condition;  // and with which condition
    Evaluator eval = constant_evaluator(diags_);
    for (const ast::Instruction& in : p_.body) {
      std::visit(
          [&](const auto& op) {
            using T = std::decay_t<decltype(op)>;
            if constexpr (std::is_same_v<T, ast::Home>) {
              check_speed(op.speed.get(), true);
            } else if constexpr (std::is_same_v<T, ast::MoveJ>) {
              read_target(op.target);
              check_speed(op.speed.get(), true);
            } else if constexpr (std::is_same_v<T, ast::MoveL>) {
              read_target(op.target);
              check_speed(op.speed.get(), false);
              check_weave(in, op.speed.get(), arc_condition);
            } else if constexpr (std::is_same_v<T, ast::MoveC>) {
              read_target(op.via);
              read_target(op.target);
              check_speed(op.speed.get(), false);
              check_weave(in, op.speed.get(), arc_condition);
            } else if constexpr (std::is_same_v<T, ast::IMov>) {
              const auto v = eval.eval(*op.offset);
              if (v && (v->kind != Value::Kind::kVector || v->dimension != kLength)) {
                diags_.error(DiagId::E0302, op.offset->span, fmt::format("an incremental move is a point offset in mm, not {}", describe(*v)));
              }
              check_speed(op.speed.get(), false);
            } else if constexpr (std::is_same_v<T, ast::Touch>) {
              check_speed(op.speed.get(), false);
              const auto length = eval.quantity(*op.within, kLength, "a touch's search length");
              if (length && *length <= 0) diags_.error(DiagId::E0303, op.within->span, "a touch's search length must be above 0");
              set_.insert(ast::variable_number(op.result.text).value_or(-1));
            } else if constexpr (std::is_same_v<T, ast::GetP>) {
              set_.insert(ast::variable_number(op.result.text).value_or(-1));
            } else if constexpr (std::is_same_v<T, ast::ArcOn>) {
              if (!conditions_.count(op.condition.text)) {
                diags_.error(DiagId::E0200, op.condition.span, fmt::format("unknown welding condition '{}'", op.condition.text));
              }
              if (arc_on) {
                Diagnostic& d = diags_.error(DiagId::E0501, in.span, "arc on while the arc is already on");
                d.secondary.push_back({*arc_on, "switched on here"});
              }
              arc_on = in.span;
              arc_condition = op.condition.text;
            } else {
              static_assert(std::is_same_v<T, ast::ArcOff>);
              if (!arc_on) diags_.error(DiagId::E0501, in.span, "arc off while the arc is off");
              arc_on.reset();
              arc_condition.reset();
            }
          },
          in.op);
    }
    if (arc_on) {
      Diagnostic& d = diags_.error(DiagId::E0501, *arc_on, "the program ends with the arc on");
      d.help = "add 'arc off' after the last weld";
    }
  }

  Workspace& ws_;
  Diagnostics& diags_;
  const ast::Program& p_;
  std::set<std::string> teach_points_, conditions_;
  std::set<std::string> welding_speed_;  // conditions that give a welding speed
  std::set<int> set_;                    // numbers of the P variables written so far
};

// --- blocks

void check_block(Workspace& ws, const ast::Block& b) {
  Diagnostics& diags = ws.diagnostics();
  NameSet ids(diags, "section");
  std::set<std::string> robots_checked;
  for (const ast::BlockSection& s : b.sections) {
    ids.add(s.id);
    const Declared<ast::Section> type = section_named(ws, s.type);
    if (type) {
      const std::string who = fmt::format("section '{}'", s.id.text);
      if (auto values = parameter_values(diags, *type.decl, s.values, who)) {
        section_scope(diags, *type.decl, *values, s.values.span);
      }
    }
    if (robots_checked.insert(s.robot.text).second) {
      const Declared<ast::Robot> robot = ws.robot(s.robot.text);
      if (!robot) {
        Diagnostic& d = diags.error(DiagId::E0200, s.robot.span, fmt::format("unknown robot system '{}'", s.robot.text));
        if (auto near = closest(s.robot.text, ws.robot_names())) d.help = fmt::format("did you mean '{}'?", *near);
      } else {
        robot_model(ws, *robot.decl);
      }
    }
    if (s.program) {
      const Declared<ast::Program> program = ws.program(s.program->text);
      if (!program) {
        diags.error(DiagId::E0200, s.program->span, fmt::format("unknown standard program '{}'", s.program->text));
      } else if (program.decl->section.text != s.type.text) {
        Diagnostic& d = diags.error(DiagId::E0204, s.program->span,
                                    fmt::format("program '{}' is for section type '{}', not '{}'", s.program->text,
                                                program.decl->section.text, s.type.text));
        d.secondary.push_back({program.decl->section.span, "its section type"});
      }
    } else if (type && ws.programs_for(s.type.text).empty()) {
      diags.error(DiagId::E0401, s.type.span, fmt::format("there is no standard program for section type '{}'", s.type.text))
          .help = "import one, or name it: ... robot cart01 program NAME";
    }
  }
}

}  // namespace

bool check_declaration(Workspace& ws, const ast::Declaration& decl) {
  const int errors = ws.diagnostics().error_count();
  std::visit(
      [&](const auto& d) {
        using T = std::decay_t<decltype(d)>;
        if constexpr (std::is_same_v<T, ast::Robot>) {
          robot_model(ws, d);
        } else if constexpr (std::is_same_v<T, ast::Section>) {
          check_section(ws, d);
        } else if constexpr (std::is_same_v<T, ast::Rules>) {
          check_rules(ws, d);
        } else if constexpr (std::is_same_v<T, ast::Program>) {
          ProgramChecker(ws, d).check();
        } else {
          static_assert(std::is_same_v<T, ast::Block>);
          check_block(ws, d);
        }
      },
      decl);
  return ws.diagnostics().error_count() == errors;
}

void check_file(Workspace& ws, int source) {
  const ast::File* file = ws.file(source);
  if (file == nullptr) return;
  for (const ast::Declaration& decl : file->declarations) check_declaration(ws, decl);
}

}  // namespace weldc
