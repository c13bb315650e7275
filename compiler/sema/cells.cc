#include "compiler/sema/cells.h"

#include <cmath>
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
    CellPlace place{{0, 0}, &c};
    bool ok = true;
    for (const auto& [name, into] : {std::pair{"x", &place.at.x_mm}, std::pair{"y", &place.at.y_mm}}) {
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

double cart_move_s(const CartMoves& moves, const std::optional<CellPoint>& from, const std::optional<CellPoint>& to) {
  if (!from || !to) return moves.setup_s;
  return moves.setup_s + std::hypot(to->x_mm - from->x_mm, to->y_mm - from->y_mm) / moves.speed_mm_s;
}

CartMoves block_moves(Diagnostics& diags, const ast::Block& block) {
  CartMoves moves;
  if (!block.moves) return moves;
  const FieldSet fields(block.moves->items, {"setup", "speed"}, fmt::format("'moves' of block '{}'", block.name.text), diags);
  Evaluator eval = constant_evaluator(diags);
  for (const auto& [name, dimension, into, unit] :
       {std::tuple{"setup", kTime, &moves.setup_s, "s"}, std::tuple{"speed", kSpeed, &moves.speed_mm_s, "mm/s"}}) {
    const ast::Field* f = fields.get(name);
    if (f == nullptr || !f->value) continue;
    const std::optional<double> v = eval.quantity(*f->value, dimension, fmt::format("a move's '{}'", name));
    if (!v) continue;
    if (*v < 0 || (*v == 0 && dimension == kSpeed)) {
      diags.error(DiagId::E0303, f->value->span, fmt::format("a move's '{}' must be above 0 {}", name, unit));
      continue;
    }
    *into = *v;
  }
  return moves;
}

void check_orders(Diagnostics& diags, const ast::Block& block) {
  std::map<std::string, std::vector<const ast::BlockSection*>> by_robot;
  for (const ast::BlockSection& s : block.sections) by_robot[s.robot.text].push_back(&s);
  for (const auto& [robot, sections] : by_robot) {
    const ast::BlockSection* ordered = nullptr;
    const ast::BlockSection* unordered = nullptr;
    std::map<int, const ast::BlockSection*> places;
    for (const ast::BlockSection* s : sections) {
      if (!s->order) {
        if (unordered == nullptr) unordered = s;
        continue;
      }
      if (ordered == nullptr) ordered = s;
      if (*s->order < 1) {
        diags.error(DiagId::E0303, s->order_span, fmt::format("section '{}': a place in an order is 1 or more", s->id.text));
        continue;
      }
      if (const auto [first, inserted] = places.emplace(*s->order, s); !inserted) {
        Diagnostic& d = diags.error(DiagId::E0201, s->order_span,
                                    fmt::format("sections '{}' and '{}' are both at place {} of the order of '{}'", first->second->id.text,
                                                s->id.text, *s->order, robot));
        d.secondary.push_back({first->second->order_span, "first here"});
      }
    }
    if (ordered && unordered) {
      Diagnostic& d = diags.error(DiagId::E0401, unordered->robot.span,
                                  fmt::format("section '{}' has no place in the order of '{}', which section '{}' gives", unordered->id.text,
                                              robot, ordered->id.text));
      d.secondary.push_back({ordered->order_span, "an order given here"});
      d.help = "a robot system's sections are ordered all or none (weldc plan -o writes every one)";
    }
  }
}

}  // namespace weldc
