// weldc import-ocx: the weld seams of a ship's 3D model in OCX — every fillet joint of a part's
// edge on another's face and the butt seams the model declares — with their kinds, lengths,
// parts and ends, reported by kind and written as CSV; and the sections of weldc's types they
// make, written as a block manifest, with what no section welds and why (docs/ocx.md).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "compiler/driver/options.h"

namespace weldc {

struct ImportOcxOptions {
  std::string model;                // the .3docx file
  std::vector<std::string> panels;  // only these panels' parts (their names or ids); empty: all
  std::string region;               // "x0..x1,y0..y1,z0..z1" in mm: only seams whose middle is in it
  std::string seams;                // the CSV file to write; empty: none
  std::string output;               // the block manifest to write (-o); empty: none
  std::string block;                // its block's name; empty: the output file's name
  std::string robot = "cart01";     // the stdlib robot its sections name
  std::string gravity = "0,0,-1";   // down in the model's frame, as the block is welded
  CommonOptions common;
};

// weldc import-ocx MODEL.3docx [--panel NAME...] [--region ...] [-o BLOCK.weld] [--seams SEAMS.csv] [--gravity X,Y,Z]
int run_import_ocx(const ImportOcxOptions& options, std::ostream& out, std::ostream& err);

}  // namespace weldc
