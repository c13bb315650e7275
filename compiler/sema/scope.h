// A section type's names evaluated: its parameters' values as a section gives them, its
// lets and plates, and the H-points of its rules. What the checker proves of every section
// type, and what `weldc compile` evaluates for each section. They report to a sink of their
// own rather than the workspace's, so that sections can be evaluated on several threads,
// each with its own diagnostics.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/front/ast.h"
#include "compiler/front/diagnostics.h"
#include "compiler/sema/eval.h"

namespace weldc {

// A section type's parameter as checked: its dimension, and its range and default in
// canonical units.
struct ParameterInfo {
  const ast::Param* decl = nullptr;
  Dimension dimension;
  std::optional<double> low, high, default_value;
};
using SectionParameters = std::map<std::string, ParameterInfo>;

// Names and their values, in the names' order: a section's parameter values, the names its
// expressions see, the H-points of its rules.
using Scope = std::map<std::string, Value, NameOrder>;

// A section type's parameters, each with a known dimension, a range that is not empty and a
// default within it; nothing after reporting what is wrong. The same for every section of
// the type: checked once, it serves them all.
std::optional<SectionParameters> checked_parameters(Diagnostics& diags, const ast::Section& section);

// A section's parameter values from `name = value` fields: known, of their dimension,
// within range, and complete (defaults fill in). `who` names the giver in messages.
std::optional<Scope> parameter_values(Diagnostics& diags, const ast::Section& section,
                                                             const ast::Fields& fields, std::string_view who);
// The same against the type's parameters checked already.
std::optional<Scope> parameter_values(Diagnostics& diags, const ast::Section& section,
                                                             const SectionParameters& parameters,
                                                             const ast::Fields& fields, std::string_view who);

// The names a section type's expressions see, with values: its parameters (bound to
// `values`, or else to their defaults, or else to the middle of their range) and its
// lets. Empty if the section type has errors. With `values`, its requirements must hold,
// and a requirement that does not is reported at `values_span`. `plates`, if given,
// receives the plates' boxes.
std::optional<Scope> section_scope(Diagnostics& diags, const ast::Section& section,
                                   const Scope& values = {}, Span values_span = {},
                                   Scope* plates = nullptr);

// The H-points of the rules for a section type, evaluated in `scope`. `names`, if given,
// receives every name the rules declare (lets and points) with its value.
std::optional<Scope> rule_points(Diagnostics& diags, const ast::Rules& rules, const Scope& scope, Scope* names = nullptr);

// The H-points at a program's standard member: its `proven_on` values given to `section`'s
// parameters, `rules` evaluated there. `plates`, if given, receives the member's plates.
std::optional<Scope> standard_member_points(Diagnostics& diags, const ast::Section& section, const ast::Rules& rules,
                                            const ast::Fields& proven_on, Scope* plates = nullptr);

// A section type's parameter and the range its sections may give it, canonical units.
struct ParameterRange {
  std::string name;
  Dimension dimension;
  std::optional<double> low, high;  // none: the parameter has no range
  double default_value = 0;         // its default, else the middle of its range, else 1
};
// Its parameters in the order declared; nothing after reporting why.
std::optional<std::vector<ParameterRange>> parameter_ranges(Diagnostics& diags, const ast::Section& section);

// The dimension named in a param declaration: length, angle, speed, ...
std::optional<Dimension> dimension_named(const std::string& name);

// A welding condition's fields, and the dimension of each (`file`, a condition-file number,
// is a number).
extern const std::vector<std::string> kConditionFields;
Dimension condition_dimension(const std::string& field);

}  // namespace weldc
