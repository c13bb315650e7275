// KDL's frames as weldc's: the tests that move an arm with Orocos KDL compare in millimetres.
#pragma once

#include <kdl/frames.hpp>

#include "weldc/runtime/frame.h"

namespace weldc {

inline Frame frame_of(const KDL::Frame& f) {
  Frame out;
  for (int r = 0; r < 3; ++r) {
    out.p[r] = f.p(r) * 1000;
    for (int c = 0; c < 3; ++c) out.R(r, c) = f.M(r, c);
  }
  return out;
}

}  // namespace weldc
