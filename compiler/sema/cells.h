// A block's layout: its cells (where in the block a cart is set down to weld the sections that
// name them), what moving a cart between them costs, and each robot's order.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "compiler/front/ast.h"
#include "compiler/front/diagnostics.h"

namespace weldc {

struct CellPoint {
  double x_mm = 0, y_mm = 0;  // in the block's frame
};

struct CellPlace {
  CellPoint at;
  const ast::Cell* decl = nullptr;
};

// What moving a cart to a cell costs: a setup (the crane's or the hands' move, the cart set
// down on its datum bars and clamped) and the distance at the move's speed.
struct CartMoves {
  double setup_s = 300;
  double speed_mm_s = 100;
};

// A move to a cell at `to` from one at `from`: the setup, and the distance where both have a
// place (none: a system's first cell, or a section without a cell).
double cart_move_s(const CartMoves& moves, const std::optional<CellPoint>& from, const std::optional<CellPoint>& to);

// The block's `moves { setup = ..., speed = ... }`, each checked (a time and a speed, above 0;
// nothing else), the defaults for what it does not say.
CartMoves block_moves(Diagnostics& diags, const ast::Block& block);

// The sections of one cell (indexes into block.sections, in manifest order) in the order the
// block's `weld A before B` ask, the rest as the manifest has them; none where they ask for a
// cycle.
std::optional<std::vector<int>> cell_order(const ast::Block& block, const std::vector<int>& sections);

// The block's precedences checked: each names one of `section_types` (those declared) or a
// section's id (E0200), two sections named by id are in one cell, no cell's precedences go
// round in a cycle, and each ordered robot's order keeps them (E0732).
void check_precedences(Diagnostics& diags, const ast::Block& block, const std::vector<std::string>& section_types);

// Each robot system's `order`s: its sections ordered all or none (E0401), each place 1 or more
// (E0303) and given once (E0201).
void check_orders(Diagnostics& diags, const ast::Block& block);

// The cells `block` declares, by name, each read: x and y lengths, once each, nothing else; a
// name declared twice (E0201) and every mistake said into `diags`. A cell with a mistake in its
// position is left out; each section's `cell` is checked against what is declared (E0200,
// with the nearest name).
std::map<std::string, CellPlace> block_cells(Diagnostics& diags, const ast::Block& block);

}  // namespace weldc
