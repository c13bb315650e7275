#include "compiler/sema/check.h"

#include <filesystem>

#include <fmt/format.h>
#include <fmt/ranges.h>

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

Declared<ast::Section> section_named(Workspace& ws, const ast::Name& name) {
  return section_named(ws, ws.diagnostics(), name);
}

Declared<ast::Section> section_named(Workspace& ws, Diagnostics& diags, const ast::Name& name) {
  const Declared<ast::Section> s = ws.section(name.text);
  if (s) return s;
  Diagnostic& d = unknown_declaration(ws, diags, name.span, fmt::format("unknown section type '{}'", name.text));
  // Where it was looked for, so that a suggestion is never taken for a type that was not.
  std::vector<std::string> read;
  for (int f = 0; f < ws.sources().size(); ++f) {
    if (ws.file(f) != nullptr && ws.sources().file(f).path() != ws.sources().file(name.span.file).path()) {
      read.push_back(fmt::format("'{}'", ws.sources().file(f).path()));
    }
  }
  const bool table = std::filesystem::path(ws.sources().file(name.span.file).path()).extension() == ".csv";
  constexpr size_t kShown = 4;
  std::string files = fmt::format("{}", fmt::join(read.begin(), read.begin() + std::min(read.size(), kShown), ", "));
  if (read.size() > kShown) files += fmt::format(" and {} more", read.size() - kShown);
  const std::string here = read.empty() ? "this file, which imports none"
                                        : fmt::format("this file and the {} read with it: {}", read.size(), files);
  d.notes.push_back(table ? fmt::format("looked for in sections/{}.weld of the standard library ({}) and in {}", name.text,
                                        ws.stdlib_searched(), here)
                          : fmt::format("looked for in {}", here));
  if (const std::optional<std::filesystem::path> in_stdlib = ws.find_in_stdlib("sections/" + name.text)) {
    const bool program = ws.find_in_stdlib("programs/" + name.text).has_value();
    d.help = fmt::format("the standard library has it ({}): import {}/{}", in_stdlib->string(),
                         program ? "programs" : "sections", name.text);
  } else if (const std::optional<std::string> near = closest(name.text, ws.section_names())) {
    d.help = fmt::format("did you mean '{}'?", *near);
  }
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
