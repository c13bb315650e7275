// A block manifest as a CSV table, as a CAD export gives it: one row a section.
//
//   section,type,robot,program,height [mm],floor_t [mm],girder_t
//   S001,corner_v,cart01,,640,13,12 mm
//
// Columns `section`, `type` and `robot` are required, `program` optional (empty: the type's
// one); every other column is a parameter of the row's section type, named in the header
// with an optional [unit] that applies to plain numbers below it (a cell may carry its own
// unit). Fields may be "quoted" (RFC 4180, "" for a quote). The block is named after the
// file (B21P.csv is block B21P).
//
// The table becomes the same ast::Block a .weld manifest gives, every value's span on its
// cell, so that the checker's errors point at file:line:column of the table.
#pragma once

#include <optional>

#include "compiler/front/ast.h"
#include "compiler/front/diagnostics.h"
#include "compiler/front/source.h"

namespace weldc {

std::optional<ast::File> parse_csv_manifest(const SourceManager& sources, int source, Diagnostics& diags);

}  // namespace weldc
