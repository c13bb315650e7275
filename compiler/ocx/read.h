// Reading an OCX file (schema 3.0 or 3.1) with libxml2 into a Model: its units (the OCX
// catalogue's Um, Umm, Ucm and every UnitsML unit of length the file declares), its plates and
// brackets (outer contours, inner contours, holes from the hole catalogue placed by their
// transformation), stiffeners (trace lines, web direction, the section's web thickness and
// height) and declared seams. Every mistake is said at the file's line: not XML, not OCX, a
// schema version weldc does not know, a reference to no element of the file, a contour that
// is not closed, a number that is not finite, a unit that is not a length.
#pragma once

#include <optional>

#include "compiler/front/diagnostics.h"
#include "compiler/front/source.h"
#include "compiler/ocx/model.h"

namespace weldc::ocx {

std::optional<Model> read_ocx(const SourceManager& sources, int source, Diagnostics& diags);

}  // namespace weldc::ocx
