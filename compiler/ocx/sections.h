// The sections of weldc's section types recognised in a double bottom's seams: each floor's face
// is a wall a cart stands against, and what it can weld from there — the floor's corner with a
// girder, the girder's foot, a longitudinal through the floor's slot (boxed, with the floor's
// foot either side, a collar closing the slot), a bracket's toe, the floor's foot between — is a
// section with its parameters measured from the plates and stiffeners. What no section welds is
// said with why, a piece of seam at a time (docs/ocx.md).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "compiler/ocx/model.h"
#include "compiler/ocx/seams.h"

namespace weldc::ocx {

// A section type's parameter as measured: mm, or degrees when `angle`.
struct Parameter {
  std::string name;
  double value = 0;
  bool angle = false;
};

struct FoundSection {
  std::string id, type, cell;
  std::vector<Parameter> parameters;  // what the geometry gives; the others are left to the type's defaults
  std::vector<std::string> seams;     // the seams it welds, in whole or in part
};

// Where a cart is set down: the bay between two floors and two girders or longitudinals (or
// the block's edge), its centre in the model's frame.
struct FoundCell {
  std::string name;
  double x_mm = 0, y_mm = 0;
};

// A piece of a seam no section welds: one fillet of the joint (the side its bead is on: "+x",
// "-y", ...; a butt seam's is empty), from and to along the seam from its first point.
struct NotCovered {
  std::string seam, side;
  double from_mm = 0, to_mm = 0;
  std::string why;
  std::string reason;  // why, without the parts' names: what a summary counts by
};

struct Recognised {
  std::vector<FoundCell> cells;  // those the sections are in
  std::vector<FoundSection> sections;
  std::vector<NotCovered> not_covered;
};

// What weldc's section types take, as the compiler checks them: why `type` does not take these
// values (a range, a requirement: the compiler's own message), or empty when it does.
using TypeCheck = std::function<std::string(const std::string& type, const std::vector<Parameter>& values)>;
// A type's range of a length parameter, mm; none when it has none.
using TypeRange = std::function<std::optional<std::pair<double, double>>(const std::string& type, const std::string& parameter)>;

// The sections of the floors in `seams` (those find_seams gave for `model`), in the frame of a
// ship: floors across x, girders and longitudinals along it, down the gravity's direction.
Recognised recognise_sections(const Model& model, const std::vector<Seam>& seams, const SeamSettings& settings,
                              const TypeCheck& check, const TypeRange& range);

}  // namespace weldc::ocx
