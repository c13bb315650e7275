// The checks of a block manifest: its sections' types, values and requirements, robot
// systems and programs.
#include <cctype>
#include <map>
#include <set>

#include <fmt/format.h>

#include "compiler/sema/check.h"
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

void check_block(Workspace& ws, const ast::Block& b) {
  Diagnostics& diags = ws.diagnostics();
  std::map<std::string, const ast::Name*> ids;
  std::set<std::string> robots_checked;
  for (const ast::BlockSection& s : b.sections) {
    if (const auto [it, inserted] = ids.emplace(section_id_key(s.id.text), &s.id); !inserted) {
      report_id_collision(diags, s.id, *it->second);
    }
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

}  // namespace weldc
