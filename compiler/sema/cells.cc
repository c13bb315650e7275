#include "compiler/sema/cells.h"

#include <set>

#include <fmt/format.h>

#include "compiler/sema/check_helpers.h"
#include "compiler/sema/eval.h"
#include "compiler/sema/field_set.h"

namespace weldc {

std::map<std::string, CellPlace> block_cells(Diagnostics& diags, const ast::Block& block) {
  std::map<std::string, CellPlace> cells;
  std::map<std::string, const ast::Cell*> declared;
  Evaluator eval = constant_evaluator(diags);
  for (const ast::Cell& c : block.cells) {
    if (const auto [first, inserted] = declared.emplace(c.name.text, &c); !inserted) {
      Diagnostic& d = diags.error(DiagId::E0201, c.name.span, fmt::format("cell '{}' is declared twice", c.name.text));
      d.secondary.push_back({first->second->name.span, "first declared here"});
      continue;
    }
    const std::string where = fmt::format("cell '{}'", c.name.text);
    const FieldSet fields(c.position.items, {"x", "y"}, where, diags);
    CellPlace place{0, 0, &c};
    bool ok = true;
    for (const auto& [name, into] : {std::pair{"x", &place.x_mm}, std::pair{"y", &place.y_mm}}) {
      const ast::Field* f = fields.get(name);
      if (f == nullptr) {
        diags.error(DiagId::E0401, c.span, fmt::format("{} has no '{}'", where, name)).help =
            fmt::format("cell {} {{ x = 3200 mm, y = 1800 mm }}: where its cart is set down, in the block's frame", c.name.text);
        ok = false;
        continue;
      }
      if (!f->value) continue;
      const std::optional<double> v = eval.quantity(*f->value, kLength, fmt::format("'{}' of {}", name, where));
      if (v) *into = *v;
      ok = ok && v.has_value();
    }
    if (ok) cells[c.name.text] = place;
  }
  std::vector<std::string> names;
  for (const auto& [name, cell] : declared) names.push_back(name);
  std::set<std::string> reported;
  for (const ast::BlockSection& s : block.sections) {
    if (!s.cell || declared.count(s.cell->text) || !reported.insert(s.cell->text).second) continue;
    Diagnostic& d = diags.error(DiagId::E0200, s.cell->span, fmt::format("unknown cell '{}'", s.cell->text));
    if (auto near = closest(s.cell->text, names)) d.help = fmt::format("did you mean '{}'?", *near);
    else d.help = fmt::format("declare it in block '{}': cell {} {{ x = ..., y = ... }}", block.name.text, s.cell->text);
  }
  return cells;
}

}  // namespace weldc
