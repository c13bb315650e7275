// The checks of a block manifest: its sections' types, values and requirements, robot
// systems and programs.
#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "compiler/sema/check.h"
#include "compiler/sema/cells.h"
#include "compiler/sema/check_helpers.h"
#include "compiler/sema/robots.h"

namespace weldc {

std::string section_id_key(std::string_view id) {
  std::string key(id);
  for (char& c : key) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return key;
}

void report_id_collision(Diagnostics& diags, const ast::Name& id, const ast::Name& first) {
  if (id.text == first.text) {
    Diagnostic& d = diags.error(DiagId::E0708, id.span, fmt::format("section '{}' is given twice", id.text));
    d.secondary.push_back({first.span, "first given here"});
    return;
  }
  Diagnostic& d = diags.error(DiagId::E0708, id.span,
                              fmt::format("section '{}' differs from '{}' only in case, which controllers ignore",
                                          id.text, first.text));
  d.primary_label = "its job would take the other's name";
  d.secondary.push_back({first.span, fmt::format("'{}' given here", first.text)});
  d.help = "give one of the two sections another id";
}

bool check_table_columns(Workspace& ws, const ast::Block& b) {
  if (!b.header) return true;
  bool ok = true;
  std::set<std::string> types_seen;
  for (const ast::BlockSection& s : b.sections) {
    if (!types_seen.insert(s.type.text).second) continue;
    const Declared<ast::Section> type = ws.section(s.type.text);
    if (!type) continue;  // reported with the section
    std::vector<std::string> missing;
    for (const ast::SectionItem& item : type.decl->items) {
      const ast::Param* p = std::get_if<ast::Param>(&item);
      if (p == nullptr || !p->default_value) continue;  // without a default, each row is refused
      if (std::none_of(b.columns.begin(), b.columns.end(), [&](const ast::Block::Column& c) { return c.name == p->name.text; })) {
        missing.push_back(fmt::format("'{}'", p->name.text));
      }
    }
    if (missing.empty()) continue;
    const int rows = static_cast<int>(std::count_if(b.sections.begin(), b.sections.end(),
                                                    [&](const ast::BlockSection& other) { return other.type.text == s.type.text; }));
    const bool strict = ws.strict_tables();
    std::string message = fmt::format("the table has no column for {} of section type '{}': its {} {} would take the default{}",
                                      fmt::join(missing, ", "), s.type.text, rows, rows == 1 ? "row" : "rows",
                                      missing.size() == 1 ? "" : "s");
    Diagnostic& d = strict ? ws.diagnostics().error(DiagId::E0603, *b.header, std::move(message))
                           : ws.diagnostics().warning(DiagId::W0600, *b.header, std::move(message));
    d.primary_label = "this header";
    d.notes.push_back("a CAD export that drops a column is a wrong block, not a default one");
    d.help = strict ? "add the columns, with every row's value" : "add the columns; --strict makes this an error";
    ok = ok && !strict;
  }
  return ok;
}

bool check_table_units(Workspace& ws, const ast::Block& b) {
  bool ok = true;
  for (const ast::Block::Column& column : b.columns) {
    const std::optional<Unit> unit = column.unit.empty() ? std::nullopt : find_unit(column.unit);
    if (!unit) continue;  // none, or unknown: said when the header was read
    std::set<std::string> types_seen;
    for (const ast::BlockSection& s : b.sections) {
      if (!types_seen.insert(s.type.text).second) continue;
      const Declared<ast::Section> type = ws.section(s.type.text);
      if (!type) continue;
      const auto param = std::find_if(type.decl->items.begin(), type.decl->items.end(), [&](const ast::SectionItem& item) {
        const ast::Param* p = std::get_if<ast::Param>(&item);
        return p != nullptr && p->name.text == column.name;
      });
      if (param == type.decl->items.end()) continue;
      const ast::Param& p = std::get<ast::Param>(*param);
      const std::optional<Dimension> want = dimension_named(p.dimension.text);
      if (!want || *want == unit->dimension) continue;
      Diagnostic& d = ws.diagnostics().error(
          DiagId::E0302, column.unit_span,
          fmt::format("column '{}' is in {}, {}, but '{}' of section type '{}' is {}", column.name, column.unit,
                      a_dimension(unit->dimension), p.name.text, s.type.text, a_dimension(*want)));
      d.primary_label = "the unit of every row";
      d.secondary.push_back({p.dimension.span, "the parameter's dimension"});
      d.help = fmt::format("write the column's unit as [{}]", canonical_unit(*want));
      ok = false;
      break;  // one error for the column: every row has it
    }
  }
  return ok;
}

void check_block(Workspace& ws, const ast::Block& b) {
  Diagnostics& diags = ws.diagnostics();
  check_table_columns(ws, b);
  // A column in a unit of the wrong dimension makes every row's value wrong: said once, above.
  const bool units_ok = check_table_units(ws, b);
  block_cells(diags, b);
  block_moves(diags, b);
  check_orders(diags, b);
  check_precedences(diags, b, ws.section_names());
  std::map<std::string, const ast::Name*> ids;
  std::set<std::string> robots_checked;
  // Each section type's parameters, checked once for the block's sections of the type (what
  // is wrong with them would be said once all the same: the sink drops repeated messages).
  std::map<const ast::Section*, std::optional<SectionParameters>> parameters;
  for (const ast::BlockSection& s : b.sections) {
    if (const auto [it, inserted] = ids.emplace(section_id_key(s.id.text), &s.id); !inserted) {
      report_id_collision(diags, s.id, *it->second);
    }
    const Declared<ast::Section> type = section_named(ws, s.type);
    if (type && units_ok) {
      auto [checked, first] = parameters.try_emplace(type.decl);
      if (first) checked->second = checked_parameters(diags, *type.decl);
      if (checked->second) {
        const std::string who = fmt::format("section '{}'", s.id.text);
        if (auto values = parameter_values(diags, *type.decl, *checked->second, s.values, who)) {
          section_scope(diags, *type.decl, *values, s.values.span);
        }
      }
    }
    if (robots_checked.insert(s.robot.text).second) {
      const Declared<ast::Robot> robot = ws.robot(s.robot.text);
      if (!robot) {
        Diagnostic& d = unknown_declaration(ws, diags, s.robot.span, fmt::format("unknown robot system '{}'", s.robot.text));
        if (auto near = closest(s.robot.text, ws.robot_names())) d.help = fmt::format("did you mean '{}'?", *near);
      } else {
        robot_model(ws, *robot.decl);
      }
    }
    if (s.program) {
      const Declared<ast::Program> program = ws.program(s.program->text);
      if (!program) {
        unknown_declaration(ws, diags, s.program->span, fmt::format("unknown standard program '{}'", s.program->text));
      } else if (program.decl->section.text != s.type.text) {
        Diagnostic& d = diags.error(DiagId::E0204, s.program->span,
                                    fmt::format("program '{}' is for section type '{}', not '{}'", s.program->text,
                                                program.decl->section.text, s.type.text));
        d.secondary.push_back({program.decl->section.span, "its section type"});
      }
    } else if (type && ws.programs_for(s.type.text).empty()) {
      diags.error(DiagId::E0401, s.type.span, fmt::format("there is no standard program for section type '{}'", s.type.text))
          .help = fmt::format("import one, or name one on the section: section {} : {} {{ ... }} robot {} program NAME",
                        s.id.text, s.type.text, s.robot.text);
    }
  }
}

}  // namespace weldc
