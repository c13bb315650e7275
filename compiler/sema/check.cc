#include "compiler/sema/check.h"

#include <fmt/format.h>

#include "compiler/sema/robots.h"

namespace weldc {
namespace {

void check_section(Workspace& ws, const ast::Section& s) { section_scope(ws.diagnostics(), s); }

void check_rules(Workspace& ws, const ast::Rules& r) {
  const Declared<ast::Section> s = section_named(ws, r.section);
  if (!s) return;
  if (const auto scope = section_scope(ws.diagnostics(), *s.decl)) rule_points(ws.diagnostics(), r, *scope);
}

}  // namespace

// The section type a declaration names, or an error at the name.
Declared<ast::Section> section_named(Workspace& ws, const ast::Name& name) {
  const Declared<ast::Section> s = ws.section(name.text);
  if (!s) unknown_declaration(ws, ws.diagnostics(), name.span, fmt::format("unknown section type '{}'", name.text));
  return s;
}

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
          check_program(ws, d);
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
