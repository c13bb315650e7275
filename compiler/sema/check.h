// The checks of `weldc check`, for every kind of declaration: section types,
// rule files, standard programs, robots and systems, block manifests. Diagnostics go to
// the workspace's sink; checking never stops at the first error.
#pragma once

#include <string>
#include <string_view>

#include "compiler/front/workspace.h"
#include "compiler/sema/scope.h"

namespace weldc {

// Checks every declaration of one loaded file.
void check_file(Workspace& workspace, int source);

// Checks one declaration; true if that found no error.
bool check_declaration(Workspace& workspace, const ast::Declaration& declaration);

// The checks of one kind of declaration each (check_program.cc, check_block.cc).
void check_program(Workspace& workspace, const ast::Program& program);
void check_block(Workspace& workspace, const ast::Block& block);

// A table's (a CSV manifest's) missing parameter columns: for each section type its rows use,
// the parameters with a default that no column gives, at the header; a warning, or with
// ws.strict_tables() an error. False when it reported an error.
bool check_table_columns(Workspace& workspace, const ast::Block& block);
// A table's columns whose header unit is of another dimension than their parameter's: one
// error at the header for each (every row's value would be wrong). False when it reported one.
bool check_table_units(Workspace& workspace, const ast::Block& block);

// A section id as a controller tells job names apart: without case. Two ids of a block with
// the same key would give two jobs of one name.
std::string section_id_key(std::string_view id);

// Reports `id` (of a section of a block) as colliding with `first`, the id given before it
// with the same key: the same id twice, or the same but for case.
void report_id_collision(Diagnostics& diags, const ast::Name& id, const ast::Name& first);

// The section type a declaration names, or an error at the name (into `diags`, or the
// workspace's) that says where it was looked for, and suggests only what was found there.
Declared<ast::Section> section_named(Workspace& workspace, const ast::Name& name);
Declared<ast::Section> section_named(Workspace& workspace, Diagnostics& diags, const ast::Name& name);

}  // namespace weldc
