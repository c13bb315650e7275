#include "compiler/sema/functions.h"

namespace weldc {

const std::vector<FunctionSignature>& language_functions() {
  static const std::vector<FunctionSignature> functions = {
      {"pose", {"x", "y", "z", "rz", "ry", "rx"}, "a pose Trans(x, y, z) * Rotz(rz) * Roty(ry) * Rotx(rx): three lengths, three angles"},
      {"joints", {"j1", "j2", "j3", "j4", "j5", "j6"}, "six joint angles: joints(...) deg"},
      {"box", {"corner", "opposite"}, "a box between two points, its edges along [W]'s axes (a plate)"},
      {"box_at", {"pose", "size"}, "a box of any orientation: from the pose's origin along its x, y and z axes by the three lengths of size"},
      {"min", {"a", "b"}, "the smaller, of one dimension"},
      {"max", {"a", "b"}, "the larger, of one dimension"},
      {"abs", {"a"}, "the magnitude, of a's dimension"},
      {"sqrt", {"a"}, "the square root: of an area a length"},
      {"sin", {"angle"}, "a number"},
      {"cos", {"angle"}, "a number"},
      {"tan", {"angle"}, "a number"},
      {"atan2", {"y", "x"}, "the angle of (x, y) from the x axis, two values of one dimension"},
  };
  return functions;
}

}  // namespace weldc
