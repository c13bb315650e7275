// The Halton sequence: well spread points in the unit cube, the same on every run.
#pragma once

namespace weldc {

// The index-th value (from 1) of the van der Corput sequence in `base` (a prime), in [0, 1):
// the Halton point's coordinate for that base.
inline double radical_inverse(int index, int base) {
  double f = 1, value = 0;
  for (int i = index; i > 0; i /= base) {
    f /= base;
    value += f * (i % base);
  }
  return value;
}

}  // namespace weldc
