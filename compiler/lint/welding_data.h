// What a welding condition may ask of a CO2 process with 1.2 mm wire: the envelopes the
// `speed` rule holds conditions to (docs/lint.md gives the table and where it is from).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace weldc {

struct Band {
  double low = 0, high = 0;
  bool holds(double v) const { return v >= low && v <= high; }
};

// One row of a reference table: a plate and leg, and the current, voltage and travel speed
// that weld it.
struct WeldingRow {
  std::string what;  // "plate 9 mm, leg 6-7 mm"
  Band current_a, voltage_v, speed_cm_min;
};

// Horizontal fillets (OTC/Daihen CPTX-400 manual, "reference only").
const std::vector<WeldingRow>& horizontal_fillet_rows();

// Any arc weld: a travel speed outside this is no weld a CO2 process makes, cm/min.
inline constexpr Band kAnyWeldSpeed_cm_min{5, 150};
// Vertical-up fillets, weaving: weldc's own envelope, from common practice.
inline constexpr Band kVerticalUpCurrent_a{100, 240};
inline constexpr Band kVerticalUpVoltage_v{16, 27};
inline constexpr Band kVerticalUpSpeed_cm_min{5, 25};
// Weaving, both positions: the controllers' defaults are 2 Hz and 2.5 mm each side.
inline constexpr Band kWeaveFrequency_hz{0.5, 5};
inline constexpr Band kWeaveWidth_mm{1, 20};

// The rows whose current band holds `current_a`.
std::vector<const WeldingRow*> rows_for_current(const std::vector<WeldingRow>& rows, double current_a);

}  // namespace weldc
