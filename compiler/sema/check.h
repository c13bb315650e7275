// The checks of `weldc check` (SPEC §3), for every kind of declaration: section types,
// rule files, standard programs, robots and systems, block manifests. Diagnostics go to
// the workspace's sink; checking never stops at the first error.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "compiler/sema/eval.h"
#include "compiler/front/workspace.h"

namespace weldc {

// Checks every declaration of one loaded file.
void check_file(Workspace& workspace, int source);

// Checks one declaration; true if that found no error.
bool check_declaration(Workspace& workspace, const ast::Declaration& declaration);

// These report to a sink of their own rather than the workspace's, so that `weldc compile`
// can evaluate sections on several threads, each with its own diagnostics.

// A section's parameter values from `name = value` fields: known, of their dimension,
// within range, and complete (defaults fill in). `who` names the giver in messages.
std::optional<std::map<std::string, Value>> parameter_values(Diagnostics& diags, const ast::Section& section,
                                                             const ast::Fields& fields, std::string_view who);

// The names a section type's expressions see, with values: its parameters (bound to
// `values`, or else to their defaults, or else to the middle of their range) and its
// lets. Empty if the section type has errors. With `values`, its requirements must hold,
// and a requirement that does not is reported at `values_span`. `plates`, if given,
// receives the plates' boxes.
using Scope = std::map<std::string, Value>;
std::optional<Scope> section_scope(Diagnostics& diags, const ast::Section& section,
                                   const std::map<std::string, Value>& values = {}, Span values_span = {},
                                   Scope* plates = nullptr);

// The H-points of the rules for a section type, evaluated in `scope`.
std::optional<Scope> rule_points(Diagnostics& diags, const ast::Rules& rules, const Scope& scope);

// The dimension named in a param declaration: length, angle, speed, ...
std::optional<Dimension> dimension_named(const std::string& name);

}  // namespace weldc
