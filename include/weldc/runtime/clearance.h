// How far a robot at given joints is from what it could hit: its links' capsules and the torch
// against the obstacles (a section's plates), and its links, torch and cart against each other
// where they are not neighbours. The nearest pair, and how near. The cart is not measured
// against the plates: it stands on them, its datum bars in contact by design.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "weldc/runtime/geometry.h"
#include "weldc/runtime/kinematics.h"

namespace weldc {

struct Obstacle {
  std::string name;
  Box box;  // in [W]
};

struct Clearance {
  double mm = std::numeric_limits<double>::infinity();  // the least distance; 0 or less: in contact
  std::string part;   // of the robot: "link 3", "torch", "cart"
  std::string other;  // an obstacle's name, or another part of the robot
  bool bound = false;  // `mm` is a lower bound of the distance, within a micrometre of it while apart
  bool measured() const { return !part.empty(); }  // false: the robot has no solids
};

// The clearance of the robot at `q`. With `tip_may_touch` (touch-sensing, welding) the
// torch's tip zone is left out against the obstacles. Pairs of the robot with itself: links
// two or more apart, the torch against links 1 to 4, the cart against links 3 to 6 and the
// torch; the others are joined, or too near by build to be told from touching.
Clearance clearance(const Kinematics& robot, const Joints& q, const std::vector<Obstacle>& obstacles,
                    bool tip_may_touch);

// The same, by what moves the two solids of a pair apart: the torch against the plates (the
// tip's motion bounds it), and every other pair by the joints between its parts (a link against
// a plate: joints 1 to the link; link 4 against link 6: joints 5 and 6). The path simulator
// steps by each. Without `tip_may_touch`, the tip zone against the plates is a pair of its own:
// it may come nearer than the rest (the wire at a seam's start) as long as it does not touch.
struct SplitClearance {
  static constexpr double kNone = std::numeric_limits<double>::infinity();  // no such pair
  // The torch outside its tip zone against the plates, by its parts (its capsules as cut, the
  // last holding any beyond): as it turns, a part moves by the turn times its reach.
  static constexpr int kTorchParts = 6;
  struct TorchPart {
    double reach_mm = 0;  // the farthest any point of the part is from the tip
    double mm = kNone;
  };
  std::array<TorchPart, kTorchParts> torch;
  double tip_zone_reach_mm = 0;  // the same for the tip zone
  // [lo][hi]: pairs moved apart by joints lo+1 .. hi (0: the plates or the cart; 6: link 6 or
  // the torch), mm
  std::array<std::array<double, kAxes + 1>, kAxes + 1> by_joints_mm;
  Clearance nearest;   // of all but the tip zone
  Clearance tip_zone;  // the tip zone against the plates, if measured
  // Where asked for (split_clearance's `facings`): the torch's solids (its parts, the tip zone)
  // against the plates, pair by pair, each with a plane between the two. A solid of the torch
  // translated by t and turned by angle a about the tip stays at least
  // mm - normal.dot(t) - a * reach from the plate: it comes nearer only as fast as it moves
  // toward the plate, not as fast as it moves (a torch along a seam, parallel to its plates).
  // A group's pairs far apart are one facing without a plane (zero normal): the least of their
  // bounds, which the solid comes nearer by as much as it moves.
  struct Facing {
    int group;    // clearance_groups::torch(k) or kTipZone
    double mm;    // apart across the plane, no more than the distance
    Vec3 normal;  // the plane's, unit, from the torch's solid toward the plate; zero: none
  };
  std::vector<Facing> facings;
};
// Which of split_clearance's answers FCL measures: the nearest pair of all where its bound is
// below `nearest_mm`, the tip zone where below `tip_zone_mm`. The rest are bounds.
struct ExactBelow {
  double nearest_mm = SplitClearance::kNone;
  double tip_zone_mm = SplitClearance::kNone;
};
// The groups of SplitClearance, a bit each: the pairs moved apart by joints lo+1 .. hi at
// joints_group(lo, hi), the torch's parts at torch_group(k), the tip zone last.
namespace clearance_groups {
constexpr int joints(int lo, int hi) { return lo * (kAxes + 1) + hi; }
constexpr int kTorch = (kAxes + 1) * (kAxes + 1);
constexpr int torch(int k) { return kTorch + k; }
constexpr int kTipZone = kTorch + SplitClearance::kTorchParts;
constexpr int kCount = kTipZone + 1;
}  // namespace clearance_groups
using GroupSet = std::uint64_t;
static_assert(clearance_groups::kCount <= 64);
inline constexpr GroupSet kAllGroups = (GroupSet{1} << clearance_groups::kCount) - 1;
// Each group's distance is a lower bound within a micrometre of it (a group whose pairs are all at
// least `far_mm` apart by their bounding spheres: that cruder bound), which is enough to step
// by; FCL measures only what `exact` asks for (by default the nearest and the tip zone). Only
// the groups in `groups` are measured (the others, and `nearest` and `tip_zone`, as if the
// groups had no pairs): the path simulator measures again only the pairs whose budget ran out.
SplitClearance split_clearance(const Kinematics& robot, const Joints& q, const std::vector<Obstacle>& obstacles,
                               bool tip_may_touch, double far_mm = std::numeric_limits<double>::infinity(),
                               const ExactBelow& exact = {}, GroupSet groups = kAllGroups);
// The same where the robot's frames at q (Kinematics::frames) are known.
// `facings`: SplitClearance::facings of the torch's groups measured.
SplitClearance split_clearance(const Kinematics& robot, const std::array<Frame, kAxes + 2>& frames,
                               const std::vector<Obstacle>& obstacles, bool tip_may_touch, double far_mm,
                               const ExactBelow& exact, GroupSet groups, bool facings = false);

// The torch's capsules without the tip zone: each end within `tip_zone_mm` of the tip moved
// out along its capsule to that distance; a capsule wholly inside is left out.
std::vector<Capsule> torch_outside_tip_zone(const std::vector<Capsule>& torch, double tip_zone_mm);
// The rest: each capsule's part within `tip_zone_mm` of the tip.
std::vector<Capsule> torch_inside_tip_zone(const std::vector<Capsule>& torch, double tip_zone_mm);

}  // namespace weldc
