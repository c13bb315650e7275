#include "compiler/front/units.h"

#include <numbers>

#include <fmt/format.h>

namespace weldc {
namespace {

const Dimension kLength = Dimension::of(Dimension::kLength);
const Dimension kAngle = Dimension::of(Dimension::kAngle);
const Dimension kTime = Dimension::of(Dimension::kTime);
const Dimension kPerTime = Dimension::of(Dimension::kTime, -1);

const std::array<Unit, 18> kUnits = {{
    {"mm", kLength, 1, 1},
    {"cm", kLength, 10, 1},
    {"m", kLength, 1000, 1},
    {"deg", kAngle, std::numbers::pi, 180},
    {"rad", kAngle, 1, 1},
    {"s", kTime, 1, 1},
    {"ms", kTime, 1, 1000},
    {"min", kTime, 60, 1},
    {"A", Dimension::of(Dimension::kCurrent), 1, 1},
    {"V", Dimension::of(Dimension::kVoltage), 1, 1},
    {"Hz", kPerTime, 1, 1},
    {"%", Dimension::none(), 1, 100},
    {"mm/s", kLength / kTime, 1, 1},
    {"cm/min", kLength / kTime, 10, 60},
    {"m/min", kLength / kTime, 1000, 60},
    {"deg/s", kAngle / kTime, std::numbers::pi, 180},
    {"rad/s", kAngle / kTime, 1, 1},
    {"L/min", Dimension::of(Dimension::kLength, 3) / kTime, 1e6, 60},
}};

}  // namespace

Dimension Dimension::operator*(const Dimension& o) const {
  Dimension d;
  for (int i = 0; i < kBases; ++i) d.exponent[i] = static_cast<int8_t>(exponent[i] + o.exponent[i]);
  return d;
}

Dimension Dimension::operator/(const Dimension& o) const {
  Dimension d;
  for (int i = 0; i < kBases; ++i) d.exponent[i] = static_cast<int8_t>(exponent[i] - o.exponent[i]);
  return d;
}

std::string canonical_unit(const Dimension& d) {
  static constexpr const char* kNames[Dimension::kBases] = {"mm", "rad", "s", "A", "V"};
  std::string numerator, denominator;
  for (int i = 0; i < Dimension::kBases; ++i) {
    const int e = d.exponent[i];
    if (e == 0) continue;
    std::string& side = e > 0 ? numerator : denominator;
    if (!side.empty()) side += "*";
    side += kNames[i];
    if (std::abs(e) != 1) side += fmt::format("^{}", std::abs(e));
  }
  if (denominator.empty()) return numerator;
  return (numerator.empty() ? std::string("1") : numerator) + "/" + denominator;
}

std::string dimension_name(const Dimension& d) {
  if (d.dimensionless()) return "number";
  if (d == kLength) return "length";
  if (d == kAngle) return "angle";
  if (d == kTime) return "time";
  if (d == Dimension::of(Dimension::kCurrent)) return "current";
  if (d == Dimension::of(Dimension::kVoltage)) return "voltage";
  if (d == kPerTime) return "frequency";
  if (d == kLength / kTime) return "speed";
  if (d == kAngle / kTime) return "angular speed";
  if (d == Dimension::of(Dimension::kLength, 3) / kTime) return "volume flow";
  return "quantity in " + canonical_unit(d);
}

std::optional<Unit> find_unit(std::string_view name) {
  // Compared a byte at a time in place: every number of every section's rules names its
  // unit, the names are a few bytes, and == called memcmp for each of the same length.
  for (const Unit& u : kUnits) {
    if (u.name.size() != name.size()) continue;
    size_t i = 0;
    while (i < name.size() && u.name[i] == name[i]) ++i;
    if (i == name.size()) return u;
  }
  return std::nullopt;
}

const std::array<Unit, 18>& all_units() { return kUnits; }

double to_canonical(double value, const Unit& unit) { return value * unit.multiply / unit.divide; }

double from_canonical(double value, const Unit& unit) { return value * unit.divide / unit.multiply; }

double in_degrees(double radians) { return radians * 180 / std::numbers::pi; }

}  // namespace weldc
