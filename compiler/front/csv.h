// CSV tables (RFC 4180: "quoted" fields, "" for a quote inside one), split into rows and
// cells that keep their place in the file, so that errors point at file:line:column. One
// reader for every table weldc takes: block manifests, calibration measurements.
#pragma once

#include <string>
#include <vector>

#include "compiler/front/diagnostics.h"
#include "compiler/front/source.h"

namespace weldc {

struct CsvCell {
  std::string text;
  uint32_t begin = 0, end = 0;  // the cell's bytes in the file (inside any quotes)
};

struct CsvRow {
  int line = 0;
  uint32_t begin = 0, end = 0;
  std::vector<CsvCell> cells;
};

// The file's rows, blank lines skipped; empty after reporting a malformed row (E0600).
std::vector<CsvRow> split_csv(const SourceFile& file, int source, Diagnostics& diags);

}  // namespace weldc
