#include "compiler/lint/welding_data.h"

namespace weldc {

const std::vector<WeldingRow>& horizontal_fillet_rows() {
  static const std::vector<WeldingRow> rows = {
      {"plate 6 mm, leg 5-6 mm", {250, 280}, {26, 29}, {40, 50}},
      {"plate 9 mm, leg 6-7 mm", {280, 300}, {29, 32}, {35, 40}},
      {"plate 12 mm, leg 7-8 mm", {300, 340}, {32, 34}, {30, 35}},
  };
  return rows;
}

std::vector<const WeldingRow*> rows_for_current(const std::vector<WeldingRow>& rows, double current_a) {
  std::vector<const WeldingRow*> out;
  for (const WeldingRow& r : rows) {
    if (r.current_a.holds(current_a)) out.push_back(&r);
  }
  return out;
}

}  // namespace weldc
