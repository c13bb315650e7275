// Dimensions and units of the weld language.
//
// Every value carries a dimension: exponents over five base dimensions. Angle is one of
// them, so `10 mm + 2 deg` is an error and an angle never passes for a plain number.
// Values are kept in canonical units -- mm, rad, s, A, V -- and converted once, at the
// literal, by a multiplication and a division (the same arithmetic as the runtime's deg()).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace weldc {

struct Dimension {
  enum Base { kLength, kAngle, kTime, kCurrent, kVoltage, kBases };
  std::array<int8_t, kBases> exponent{};

  static Dimension none() { return {}; }
  static Dimension of(Base b, int power = 1) {
    Dimension d;
    d.exponent[b] = static_cast<int8_t>(power);
    return d;
  }
  Dimension operator*(const Dimension& o) const;
  Dimension operator/(const Dimension& o) const;
  bool operator==(const Dimension& o) const = default;
  bool dimensionless() const { return *this == none(); }
};

// Common names: "length", "angle", "speed", "angular speed", "frequency", "number", ...;
// otherwise the canonical unit, e.g. "mm^2".
std::string dimension_name(const Dimension& d);
// The canonical unit a dimension is shown in: "mm", "rad", "mm/s", "" for numbers.
std::string canonical_unit(const Dimension& d);

struct Unit {
  std::string_view name;  // as written: "mm", "cm/min", "%"
  Dimension dimension;
  double multiply;  // value_canonical = value * multiply / divide
  double divide;
};

// The unit written `name`, if the language has it.
std::optional<Unit> find_unit(std::string_view name);
// All of them, for messages ("did you mean") and the docs.
const std::array<Unit, 18>& all_units();

double to_canonical(double value, const Unit& unit);
double from_canonical(double value, const Unit& unit);

// Radians (the canonical angle) in degrees, for messages.
double in_degrees(double radians);

}  // namespace weldc
