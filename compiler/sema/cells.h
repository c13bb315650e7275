// A block's cells: where in the block a cart is set down to weld the sections that name them.
#pragma once

#include <map>
#include <string>

#include "compiler/front/ast.h"
#include "compiler/front/diagnostics.h"

namespace weldc {

struct CellPlace {
  double x_mm = 0, y_mm = 0;  // in the block's frame
  const ast::Cell* decl = nullptr;
};

// The cells `block` declares, by name, each read: x and y lengths, once each, nothing else; a
// name declared twice (E0201) and every mistake said into `diags`. A cell with a mistake in its
// position is left out; each section's `cell` is checked against what is declared (E0200,
// with the nearest name).
std::map<std::string, CellPlace> block_cells(Diagnostics& diags, const ast::Block& block);

}  // namespace weldc
