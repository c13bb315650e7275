// The weld seams of an OCX model: every fillet joint where an edge of one part lies on another
// part's face — a plate's or a bracket's edge on a plate (T-joints), a stiffener's web on its
// plate — clipped to both parts and interrupted where the face has a hole (scallops, slots,
// cut-outs); and the butt seams the model declares. Each with its kind by the gravity of the
// block's welding position.
#pragma once

#include <string>
#include <vector>

#include "compiler/ocx/model.h"

namespace weldc::ocx {

struct SeamSettings {
  Point gravity = -Point::UnitZ();  // down, in the model's frame, as the block is welded
  double tolerance_mm = 1.0;        // how far an edge may be from a face it lies on, beyond the face's thickness
};

struct Seam {
  std::string id;      // F0001, F0002, ... for those found; B0001, ... for the declared butt seams
  std::string kind;    // vertical, horizontal, overhead or inclined
  bool butt = false;   // declared by the model
  std::string part_a, part_b;  // ids: a's edge (a stiffener's web) on b's face; a butt seam's own id, and none
  std::string name_a, name_b;
  double thickness_a_mm = 0, thickness_b_mm = 0;
  Piece path;
  double length_mm = 0;
};

std::vector<Seam> find_seams(const Model& model, const SeamSettings& settings);

// "vertical" etc. of a seam along `path` between the edge of a part on the side `a_side` (a unit
// vector from the seam into part a) and the face of part b with normal `b_normal`; a curved
// seam by how steep it runs on average over its length.
std::string kind_of(const Piece& path, const Point& a_side, const Point& b_normal, const Point& gravity);

}  // namespace weldc::ocx
