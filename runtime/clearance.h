// How far a robot at given joints is from what it could hit: its links' capsules and the torch
// against the obstacles (a section's plates), and its links, torch and cart against each other
// where they are not neighbours. The nearest pair, and how near. The cart is not measured
// against the plates: it stands on them, its datum bars in contact by design.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "runtime/geometry.h"
#include "runtime/kinematics.h"

namespace weldc {

struct Obstacle {
  std::string name;
  Box box;  // in [W]
};

struct Clearance {
  double mm = std::numeric_limits<double>::infinity();  // the least distance; 0 or less: in contact
  std::string part;   // of the robot: "link 3", "torch", "cart"
  std::string other;  // an obstacle's name, or another part of the robot
  bool measured() const { return !part.empty(); }  // false: the robot has no solids
};

// The clearance of the robot at `q`. With `tip_may_touch` (touch-sensing, welding) the
// torch's tip zone is left out against the obstacles. Pairs of the robot with itself: links
// two or more apart, the torch against links 1 to 4, the cart against links 3 to 6 and the
// torch; the others are joined, or too near by build to be told from touching.
Clearance clearance(const Kinematics& robot, const Joints& q, const std::vector<Obstacle>& obstacles,
                    bool tip_may_touch);

// The torch's capsules without the tip zone: each end within `tip_zone_mm` of the tip moved
// out along its capsule to that distance; a capsule wholly inside is left out.
std::vector<Capsule> torch_outside_tip_zone(const std::vector<Capsule>& torch, double tip_zone_mm);

}  // namespace weldc
