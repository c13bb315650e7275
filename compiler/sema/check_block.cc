// The checks of a block manifest: its sections' types, values and requirements, robot
// systems and programs.
#include <set>

#include <fmt/format.h>

#include "compiler/sema/check.h"
#include "compiler/sema/check_helpers.h"
#include "compiler/sema/robots.h"

namespace weldc {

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

}  // namespace weldc
