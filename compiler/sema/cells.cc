#include "compiler/sema/cells.h"

#include <algorithm>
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

namespace {

// Whether precedence name `name` names section `s`: its id, or its type.
bool names(const ast::Name& name, const ast::BlockSection& s) { return s.id.text == name.text || s.type.text == name.text; }

std::string cell_key(const ast::BlockSection& s) { return s.cell ? "cell " + s.cell->text : "section " + s.id.text; }

}  // namespace

std::optional<std::vector<int>> cell_order(const ast::Block& block, const std::vector<int>& sections) {
  // Kahn's, taking the first in manifest order of those whose predecessors are all placed.
  const size_t n = sections.size();
  std::vector<std::vector<bool>> before(n, std::vector<bool>(n, false));  // before[a][b]: a before b
  for (const ast::Precedence& p : block.precedences) {
    for (size_t a = 0; a < n; ++a) {
      for (size_t b = 0; b < n; ++b) {
        if (a != b && names(p.first, block.sections[sections[a]]) && names(p.then, block.sections[sections[b]])) before[a][b] = true;
      }
    }
  }
  std::vector<int> order;
  std::vector<bool> placed(n, false);
  while (order.size() < n) {
    size_t next = n;
    for (size_t b = 0; b < n && next == n; ++b) {
      if (placed[b]) continue;
      bool free = true;
      for (size_t a = 0; a < n && free; ++a) free = placed[a] || !before[a][b];
      if (free) next = b;
    }
    if (next == n) return std::nullopt;  // a cycle
    placed[next] = true;
    order.push_back(sections[next]);
  }
  return order;
}

void check_precedences(Diagnostics& diags, const ast::Block& block, const std::vector<std::string>& section_types) {
  if (block.precedences.empty()) return;
  std::set<std::string> types(section_types.begin(), section_types.end()), ids;
  for (const ast::BlockSection& s : block.sections) ids.insert(s.id.text);
  std::vector<std::string> known(types.begin(), types.end());
  known.insert(known.end(), ids.begin(), ids.end());
  bool named = true;
  for (const ast::Precedence& p : block.precedences) {
    for (const ast::Name* n : {&p.first, &p.then}) {
      if (types.count(n->text) || ids.count(n->text)) continue;
      Diagnostic& d = diags.error(DiagId::E0200, n->span, fmt::format("'{}' is no section type, nor a section of block '{}'", n->text, block.name.text));
      if (auto near = closest(n->text, known)) d.help = fmt::format("did you mean '{}'?", *near);
      named = false;
    }
    // Two sections by their ids: in one cell, where one robot welds them in turn.
    if (ids.count(p.first.text) && ids.count(p.then.text)) {
      const auto find = [&](const std::string& id) {
        return &*std::find_if(block.sections.begin(), block.sections.end(), [&](const ast::BlockSection& s) { return s.id.text == id; });
      };
      const ast::BlockSection *a = find(p.first.text), *b = find(p.then.text);
      if (cell_key(*a) != cell_key(*b)) {
        Diagnostic& d = diags.error(DiagId::E0732, p.span,
                                    fmt::format("sections '{}' and '{}' are not in one cell: weldc plans the order of a cell's "
                                                "sections, not a wait between two robots",
                                                a->id.text, b->id.text));
        for (const ast::BlockSection* s : {a, b}) {
          d.secondary.push_back({s->cell ? s->cell->span : s->id.span, s->cell ? fmt::format("'{}' is welded from here", s->id.text)
                                                                               : fmt::format("'{}' names no cell", s->id.text)});
        }
        named = false;
      }
    }
  }
  if (!named) return;
  std::map<std::string, std::vector<int>> cells;
  for (size_t i = 0; i < block.sections.size(); ++i) cells[cell_key(block.sections[i])].push_back(static_cast<int>(i));
  for (const auto& [key, sections] : cells) {
    if (!cell_order(block, sections)) {
      diags.error(DiagId::E0732, block.precedences.front().span,
                  fmt::format("the precedences go round in a cycle in {}: no order of its sections keeps them all", key))
          .help = "drop one of the precedences the cycle is made of";
      continue;
    }
    // An order written (weldc plan -o) keeps every precedence between two sections of one robot.
    for (const ast::Precedence& p : block.precedences) {
      for (const int a : sections) {
        for (const int b : sections) {
          const ast::BlockSection &first = block.sections[a], &then = block.sections[b];
          if (a == b || !names(p.first, first) || !names(p.then, then) || !first.order || !then.order ||
              first.robot.text != then.robot.text || *first.order < *then.order) {
            continue;
          }
          Diagnostic& d = diags.error(DiagId::E0732, then.order_span,
                                      fmt::format("section '{}' is at place {} of the order of '{}' and '{}' at place {}, which "
                                                  "'weld {} before {}' forbids",
                                                  then.id.text, *then.order, then.robot.text, first.id.text, *first.order,
                                                  p.first.text, p.then.text));
          d.secondary.push_back({p.span, "the precedence"});
        }
      }
    }
  }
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
