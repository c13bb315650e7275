// A standard program's teaching points as a robot's pendant records them: reached by jogging,
// shown to 0.01 deg, written as `joints(...) deg`. What `weldc teach` writes, and the language
// server's quick fix that teaches a point not taught yet.
#pragma once

#include <optional>
#include <string>

#include "weldc/runtime/ik.h"
#include "weldc/runtime/kinematics.h"

namespace weldc {

// The joints at `target` reached as a pendant's jog reaches them: from `from` (if any) in
// small steps of the torch pose, each solved from the one before, so the arm keeps its
// configuration on the way instead of jumping to another branch. Without `from`, seedless.
IkResult jog(const Kinematics& kinematics, const std::optional<Joints>& from, const Frame& target);

// Joints as a pendant shows them: to 0.01 deg.
Joints round_as_pendant(const Joints& controller);

// "joints(-9.53, 14.94, ...) deg", as a pendant shows them: two decimals.
std::string joints_text(const Joints& q);

}  // namespace weldc
