#include "compiler/sema/scope.h"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "compiler/sema/check_helpers.h"

namespace weldc {
namespace {

// The names an expression reads, each once, in the order it first reads them.
void names_read(const ast::Expr& e, std::vector<std::string>* names) {
  std::visit(
      [&](const auto& node) {
        using T = std::decay_t<decltype(node)>;
        if constexpr (std::is_same_v<T, ast::Reference>) {
          if (std::find(names->begin(), names->end(), node.name) == names->end()) names->push_back(node.name);
        } else if constexpr (std::is_same_v<T, ast::List>) {
          for (const ast::ExprPtr& item : node.items) names_read(*item, names);
        } else if constexpr (std::is_same_v<T, ast::Call>) {
          for (const ast::ExprPtr& arg : node.args) names_read(*arg, names);
        } else if constexpr (std::is_same_v<T, ast::Member>) {
          names_read(*node.object, names);
        } else if constexpr (std::is_same_v<T, ast::Unary>) {
          names_read(*node.operand, names);
        } else if constexpr (std::is_same_v<T, ast::Binary>) {
          names_read(*node.lhs, names);
          names_read(*node.rhs, names);
        }
      },
      e.node);
}

std::optional<ParameterInfo> check_param(Diagnostics& diags, const ast::Param& p) {
  ParameterInfo info;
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
Value sample(const ParameterInfo& p) {
  if (p.default_value) return Value::number(*p.default_value, p.dimension);
  if (p.low) return Value::number(0.5 * (*p.low + *p.high), p.dimension);
  return Value::number(1, p.dimension);
}

// An evaluator that reads names from `scope`, and from `outer` (the section's, for its rules:
// looked up where they are rather than copied in for every section). An unknown name's note
// says where the names were looked up: in `what` 'owner'.
Evaluator scoped_evaluator(Diagnostics& diags, const Scope& scope, std::string_view what, const std::string& owner,
                           const Scope* outer = nullptr) {
  return Evaluator(
      diags,
      [&scope, outer](const std::string& name) -> const Value* {
        if (const auto it = scope.find(name); it != scope.end()) return &it->second;
        if (outer == nullptr) return nullptr;
        if (const auto it = outer->find(name); it != outer->end()) return &it->second;
        return nullptr;
      },
      [&scope, outer, what, &owner](Diagnostic& d, const std::string& unknown) {
        std::vector<std::string> known = names_of(scope);
        if (outer != nullptr) {
          for (const auto& [n, _] : *outer) known.push_back(n);
          std::sort(known.begin(), known.end());
        }
        if (auto near = closest(unknown, known)) d.help = fmt::format("did you mean '{}'?", *near);
        d.notes.push_back(fmt::format("the names in {} '{}' are {}", what, owner, joined(known)));
      });
}

}  // namespace

std::optional<SectionParameters> checked_parameters(Diagnostics& diags, const ast::Section& s) {
  SectionParameters out;
  bool ok = true;
  for (const ast::SectionItem& item : s.items) {
    const ast::Param* p = std::get_if<ast::Param>(&item);
    if (p == nullptr) continue;
    if (auto info = check_param(diags, *p)) out.emplace(p->name.text, *info); else ok = false;
  }
  if (!ok) return std::nullopt;
  return out;
}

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

std::optional<Scope> section_scope(Diagnostics& diags, const ast::Section& s, const Scope& values,
                                   Span values_span, Scope* plates) {
  const int errors = diags.error_count();
  // The parameters' ranges and defaults are needed only for a parameter without a value: a
  // section's values (from parameter_values, which checked them) leave none without.
  const bool every_value = std::all_of(s.items.begin(), s.items.end(), [&](const ast::SectionItem& item) {
    const ast::Param* p = std::get_if<ast::Param>(&item);
    return p == nullptr || values.count(p->name.text) > 0;
  });
  const std::optional<SectionParameters> params = every_value ? SectionParameters() : checked_parameters(diags, s);
  if (!params) return std::nullopt;
  Scope scope;
  // One evaluator for every item: it looks names up in `scope` as the items fill it.
  Evaluator eval = scoped_evaluator(diags, scope, "section type", s.name.text);
  NameSet names(diags, "name");
  for (const ast::SectionItem& item : s.items) {
    std::visit(
        [&](const auto& i) {
          using T = std::decay_t<decltype(i)>;
          if constexpr (std::is_same_v<T, ast::Param>) {
            if (!names.add(i.name)) return;
            const auto given = values.find(i.name.text);
            scope[i.name.text] = given != values.end() ? given->second : sample(params->at(i.name.text));
          } else if constexpr (std::is_same_v<T, ast::Let>) {
            if (!names.add(i.name)) return;
            scope[i.name.text] = eval.eval(*i.value).value_or(Value::poisoned());
          } else if constexpr (std::is_same_v<T, ast::Plate>) {
            if (!names.add(i.name)) return;
            const auto v = eval.eval(*i.shape);
            if (v && v->kind != Value::Kind::kBox) {
              diags.error(DiagId::E0302, i.shape->span, fmt::format("plate '{}' must be a box, not {}", i.name.text, describe(*v)))
                  .help = "plate name = box(corner, opposite corner), both points in [W]";
            } else if (v && plates != nullptr) {
              (*plates)[i.name.text] = *v;
            }
          } else {
            static_assert(std::is_same_v<T, ast::Require>);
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
              std::vector<std::string> read, values_read;
              names_read(*i.condition, &read);
              for (const std::string& name : read) {
                if (const auto it = scope.find(name); it != scope.end()) {
                  values_read.push_back(fmt::format("{} = {}", name, format_value(it->second)));
                }
              }
              if (!values_read.empty()) d.notes.push_back(fmt::format("with {}", fmt::join(values_read, ", ")));
            }
          }
        },
        item);
  }
  if (diags.error_count() > errors) return std::nullopt;
  return scope;
}

std::optional<Scope> rule_points(Diagnostics& diags, const ast::Rules& rules, const Scope& section, Scope* names_out) {
  const int errors = diags.error_count();
  Scope scope;  // the rules' own names: each new, and none of the section's
  Scope points;
  NameSet names(diags, "name");
  // One evaluator for every rule: it looks names up in `scope` as the rules fill it, and in
  // the section's.
  Evaluator eval = scoped_evaluator(diags, scope, "the rules for", rules.section.text, &section);
  for (const ast::RulesItem& item : rules.items) {
    const ast::Name& name = std::visit([](const auto& i) -> const ast::Name& { return i.name; }, item);
    const ast::Expr& expr = std::visit(
        [](const auto& i) -> const ast::Expr& {
          if constexpr (std::is_same_v<std::decay_t<decltype(i)>, ast::Let>) return *i.value;
          else return *i.position;
        },
        item);
    const std::optional<Value> v = eval.eval(expr);
    if (!names.add(name, section, "section type", rules.section.text)) continue;
    if (!v) {
      scope[name.text] = Value::poisoned();
      continue;
    }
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
  if (names_out != nullptr) *names_out = scope;
  return points;
}

std::optional<Scope> parameter_values(Diagnostics& diags, const ast::Section& s,
                                                             const ast::Fields& fields, std::string_view who) {
  const std::optional<SectionParameters> params = checked_parameters(diags, s);
  if (!params) return std::nullopt;
  return parameter_values(diags, s, *params, fields, who);
}

std::optional<Scope> parameter_values(Diagnostics& diags, const ast::Section& s,
                                                             const SectionParameters& params, const ast::Fields& fields,
                                                             std::string_view who) {
  const int errors = diags.error_count();
  Scope values;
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
    const ParameterInfo& info = p->second;
    const auto v = eval.quantity(*f.value, info.dimension, fmt::format("'{}'", f.key.text));
    if (!v) continue;
    if (info.low && (*v < *info.low || *v > *info.high)) {
      const Value low = Value::number(*info.low, info.dimension), high = Value::number(*info.high, info.dimension);
      const Value given_value = Value::number(*v, info.dimension);
      const int digits = digits_apart(given_value, *v < *info.low ? low : high);
      Diagnostic& d = diags.error(DiagId::E0303, f.value->span,
                                  fmt::format("'{}' = {} is outside the range of section type '{}': {} .. {}", f.key.text,
                                              format_value(given_value, digits), s.name.text, format_value(low, digits),
                                              format_value(high, digits)));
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

std::optional<Scope> standard_member_points(Diagnostics& diags, const ast::Section& section, const ast::Rules& rules,
                                            const ast::Fields& proven_on, Scope* plates) {
  const auto values = parameter_values(diags, section, proven_on, "the standard member");
  const auto scope = values ? section_scope(diags, section, *values, proven_on.span, plates) : std::nullopt;
  return scope ? rule_points(diags, rules, *scope) : std::nullopt;
}

std::optional<std::vector<ParameterRange>> parameter_ranges(Diagnostics& diags, const ast::Section& section) {
  std::vector<ParameterRange> out;
  bool ok = true;
  for (const ast::SectionItem& item : section.items) {
    const ast::Param* p = std::get_if<ast::Param>(&item);
    if (p == nullptr) continue;
    const std::optional<ParameterInfo> info = check_param(diags, *p);
    if (!info) {
      ok = false;
      continue;
    }
    out.push_back({p->name.text, info->dimension, info->low, info->high, sample(*info).x[0]});
  }
  if (!ok) return std::nullopt;
  return out;
}

}  // namespace weldc
