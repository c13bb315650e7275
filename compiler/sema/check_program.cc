// The checks of a standard program: its section type and rules, its taught-on robot, its
// teaching points, conditions and instructions.
#include <algorithm>
#include <map>
#include <set>

#include <fmt/format.h>

#include "compiler/sema/check.h"
#include "compiler/sema/check_helpers.h"
#include "compiler/sema/robots.h"

namespace weldc {
namespace {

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
    check_variants(robot);
    check_conditions();
    check_body();
  }

 private:
  void check_teach(const std::optional<Scope>& points, const std::optional<RobotModel>& robot) {
    NameSet names(diags_, "teaching point");
    Evaluator eval = constant_evaluator(diags_);
    std::vector<const ast::TeachPoint*> untaught;
    for (const ast::TeachPoint& t : p_.teach) {
      if (!names.add(t.name)) continue;
      if (ast::variable_number(t.name.text)) {
        diags_.error(DiagId::E0204, t.name.span, fmt::format("teaching point '{}' is named like a P variable", t.name.text))
            .help = "name teaching points T00, T01, ...; P30 is a position a touch or getp sets";
        continue;
      }
      teach_points_.insert(t.name.text);
      if (t.at && points && !points->count(t.at->text)) report_unknown_hpoint(*t.at, *points);
      if (!t.joints) {
        untaught.push_back(&t);
        continue;
      }
      check_joints(t, eval, robot ? &*robot : nullptr, p_.taught_on ? p_.taught_on->span : Span{});
    }
    if (!untaught.empty() && !ws_.teaching()) report_untaught(untaught);
  }

  // A point's joints: six angles, within the ranges of `robot` (taught on it, named at
  // `robot_span`) where it is known.
  void check_joints(const ast::TeachPoint& t, Evaluator& eval, const RobotModel* robot, Span robot_span) {
    const auto v = eval.eval(*t.joints);
    if (!v) return;
    if (v->kind != Value::Kind::kJoints) {
      diags_.error(DiagId::E0302, t.joints->span, fmt::format("teaching point '{}' must be six joint angles, not {}", t.name.text, describe(*v)))
          .help = "joints(j1, j2, j3, j4, j5, j6) deg";
      return;
    }
    if (!robot) return;
    for (int i = 0; i < kAxes; ++i) {
      const JointRange& range = robot->limits[i];
      if (range.contains(v->x[i])) continue;
      Diagnostic& d = diags_.error(
          DiagId::E0303, t.joints->span,
          fmt::format("teaching point '{}' has joint {} at {:g} deg, outside {}'s range {:g} .. {:g} deg", t.name.text, i + 1,
                      in_degrees(v->x[i]), robot->name, in_degrees(range.min), in_degrees(range.max)));
      d.secondary.push_back({robot_span, "the robot it was taught on"});
    }
  }

  // Each `teach on ROBOT`: an arm model other than the one taught on, named once; its points
  // the teach's, bound alike, each with its joints, within that arm's ranges.
  void check_variants(const std::optional<RobotModel>& taught_on) {
    std::map<std::string, Span> models;  // the variants' arm models, where each is first named
    Evaluator eval = constant_evaluator(diags_);
    for (const ast::TeachVariant& v : p_.variants) {
      const std::optional<RobotModel> arm = robot_model(ws_, v.robot.text, v.robot.span);
      if (!arm) continue;
      if (taught_on && arm->model == taught_on->model) {
        diags_.error(DiagId::E0506, v.robot.span,
                     fmt::format("program '{}' is taught on '{}' itself: its teach holds the points for it", p_.name.text, arm->model))
            .help = "a `teach on` block is for an arm of another model";
        continue;
      }
      if (const auto [first, added] = models.emplace(arm->model, v.robot.span); !added) {
        Diagnostic& d = diags_.error(DiagId::E0506, v.robot.span,
                                     fmt::format("program '{}' is taught on '{}' twice", p_.name.text, arm->model));
        d.secondary.push_back({first->second, "first here"});
        continue;
      }
      NameSet names(diags_, "teaching point");
      for (const ast::TeachPoint& t : v.points) {
        if (!names.add(t.name)) continue;
        const auto main = std::find_if(p_.teach.begin(), p_.teach.end(), [&](const ast::TeachPoint& m) { return m.name.text == t.name.text; });
        if (main == p_.teach.end()) {
          std::vector<std::string> known;
          for (const ast::TeachPoint& m : p_.teach) known.push_back(m.name.text);
          Diagnostic& d = diags_.error(DiagId::E0506, t.name.span,
                                       fmt::format("'{}' is not a teaching point of program '{}'", t.name.text, p_.name.text));
          if (const std::optional<std::string> near = closest(t.name.text, known)) d.help = fmt::format("did you mean '{}'?", *near);
          continue;
        }
        auto binding = [](const ast::TeachPoint& point) {
          return point.at ? fmt::format("bound to '{}'", point.at->text) : std::string("fixed");
        };
        if (binding(*main) != binding(t)) {
          Diagnostic& d = diags_.error(DiagId::E0506, t.name.span,
                                       fmt::format("'{}' is {} in the teach but {} on '{}'", t.name.text, binding(*main),
                                                   binding(t), v.robot.text));
          d.secondary.push_back({main->name.span, "in the teach"});
          continue;
        }
        if (!t.joints) {
          if (ws_.teaching()) continue;  // being taught now
          diags_.error(DiagId::E0506, t.span, fmt::format("'{}' on '{}' has no joints", t.name.text, v.robot.text)).help =
              fmt::format("weldc teach FILE --program {} --robot {} --in-place teaches them", p_.name.text, v.robot.text);
          continue;
        }
        check_joints(t, eval, &*arm, v.robot.span);
      }
    }
  }

  // One error for the program: its points are taught together, by one weldc teach.
  void report_untaught(const std::vector<const ast::TeachPoint*>& untaught) {
    std::string names, torches;
    for (const ast::TeachPoint* t : untaught) {
      names += fmt::format("{}'{}'", names.empty() ? "" : ", ", t->name.text);
      torches += fmt::format(" --torch {}=rz,ry,rx", t->name.text);
    }
    const ast::TeachPoint& first = *untaught.front();
    Diagnostic& d = diags_.error(
        DiagId::E0505, first.name.span,
        untaught.size() == 1
            ? fmt::format("teaching point {} of program '{}' is not taught yet: it has no joints", names, p_.name.text)
            : fmt::format("teaching points {} of program '{}' are not taught yet: they have no joints", names, p_.name.text));
    d.primary_label = fmt::format("bound to '{}'", first.at->text);
    for (size_t i = 1; i < untaught.size(); ++i) {
      d.secondary.push_back({untaught[i]->name.span, fmt::format("bound to '{}'", untaught[i]->at->text)});
    }
    d.help = fmt::format("teach on the standard member: weldc teach {} --program {}{} --in-place",
                         ws_.sources().file(first.name.span.file).path(), p_.name.text, torches);
    d.notes.push_back("the torch orientation of each: docs/authoring.md");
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
    Diagnostic& d = diags_.error(
        DiagId::E0302, speed->span,
        fmt::format("a speed must be {}, not {}", percent_allowed ? "a speed or a percentage" : "a speed", describe(*v)));
    d.primary_label = describe(*v);
    if (v->kind == Value::Kind::kNumber && v->dimension.dimensionless()) offer_unit(d, *speed, kSpeed);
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
    if (arc && !conditions_.count(*arc)) return;  // an unknown condition: said at `arc on`, once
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
                Diagnostic& d =
                    diags_.error(DiagId::E0200, op.condition.span, fmt::format("unknown welding condition '{}'", op.condition.text));
                const std::vector<std::string> known(conditions_.begin(), conditions_.end());
                if (auto near = closest(op.condition.text, known)) d.help = fmt::format("did you mean '{}'?", *near);
                else if (known.empty()) d.notes.push_back("the program declares no condition: condition NAME { current = ..., ... }");
                else d.notes.push_back(fmt::format("the program's conditions are {}", joined(known)));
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

}  // namespace

void check_program(Workspace& ws, const ast::Program& program) { ProgramChecker(ws, program).check(); }

}  // namespace weldc
