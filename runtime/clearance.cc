#include "weldc/runtime/clearance.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace weldc {
namespace {

// A sphere holding a capsule: what a pair's cheap lower bound is taken from.
struct Bound {
  Vec3 centre;
  double radius;
};
Bound bound_of(const Capsule& c) { return {0.5 * (c.a + c.b), 0.5 * (c.b - c.a).norm() + c.radius}; }

// A part of the robot, placed in [W], each capsule with its sphere.
struct Placed {
  const std::string* part;
  int link = 0;  // what moves it: 0 the base (the cart, the plates), 1..6 a link (the torch: 6)
  std::vector<Capsule> capsules;
  std::vector<Bound> spheres;
  std::vector<Box> boxes;
};

// Two parts whose pairs a group asks for.
struct Wanted {
  const Placed* a;
  const Placed* b;
  int group;
};

// Two solids to measure, and a distance they cannot be nearer than.
struct Pair {
  double lower_bound;
  const Capsule* capsule;
  const Capsule* other_capsule;  // or
  const Box* box;
  const std::string* part;
  const std::string* other;
};

// Pairs by group (clearance_groups).
constexpr int kTorchGroup = clearance_groups::kTorch;
constexpr int kTipZoneGroup = clearance_groups::kTipZone;
constexpr int kGroups = clearance_groups::kCount;
using Groups = std::array<std::vector<Pair>, kGroups>;

bool has(GroupSet set, int group) { return (set >> group & 1) != 0; }

// The pairs of `a` and `b`, in `group`.
void add_pairs(Groups& groups, const Placed& a, const Placed& b, int group) {
  std::vector<Pair>& pairs = groups[group];
  for (size_t i = 0; i < a.capsules.size(); ++i) {
    const Bound& s = a.spheres[i];
    for (size_t j = 0; j < b.capsules.size(); ++j) {
      const Bound& t = b.spheres[j];
      pairs.push_back({(s.centre - t.centre).norm() - s.radius - t.radius, &a.capsules[i], &b.capsules[j], nullptr, a.part, b.part});
    }
    for (const Box& x : b.boxes) {
      pairs.push_back({distance(s.centre, x) - s.radius, &a.capsules[i], nullptr, &x, a.part, b.part});
    }
  }
  for (const Box& x : a.boxes) {
    for (size_t j = 0; j < b.capsules.size(); ++j) {
      const Bound& t = b.spheres[j];
      pairs.push_back({distance(t.centre, x) - t.radius, &b.capsules[j], nullptr, &x, a.part, b.part});
    }
  }
}

// How near two solids can be at most, to a micrometre (while apart), cheaper than FCL measures it.
double tight_bound(const Pair& pair) {
  return pair.box != nullptr ? distance_lower_bound(*pair.capsule, *pair.box)
                             : distance_lower_bound(*pair.capsule, *pair.other_capsule);
}

// The distance: while the two are apart the closed form the bound is (its micrometre given back,
// within FCL's accuracy of FCL's answer, at a tenth of its cost); where they touch or overlap,
// FCL's, which says how deep.
double exact(const Pair& pair) {
  if (const double bound = tight_bound(pair); bound > 0) return bound + kLowerBoundSlack_mm;
  return pair.box != nullptr ? distance(*pair.capsule, *pair.box) : distance(*pair.capsule, *pair.other_capsule);
}

// A group's nearest pair found so far: its distance (or bound) and which pair.
struct Nearest {
  double mm = SplitClearance::kNone;
  const Pair* pair = nullptr;
  bool bound_only = false;  // `mm` is the pair's bound, not measured
};

// A group's nearest pair by the pairs' tight bounds, each taken where the pair's sphere bound is
// below the least found (most pairs are far apart, and the sphere alone says so). Enough to step
// by: it is within a micrometre of the distance while the two are apart.
Nearest bounded_in(const std::vector<Pair>& pairs, const Pair* first) {
  Nearest best{tight_bound(*first), first, true};
  for (const Pair& pair : pairs) {
    if (&pair == first || pair.lower_bound >= best.mm) continue;
    if (const double b = tight_bound(pair); b < best.mm) best = {b, &pair, true};
  }
  return best;
}

// A group's nearest pair, measured: FCL measures the pair of the least tight bound, and any
// other whose tight bound is below what it measured.
Nearest measured_in(const std::vector<Pair>& pairs, const Pair* first) {
  struct Candidate {
    double bound;
    const Pair* pair;
  };
  std::array<Candidate, 64> near;  // a group's pairs with the least bounds
  size_t count = 0;
  Nearest best{tight_bound(*first), first, true};
  near[count++] = {best.mm, first};
  for (const Pair& pair : pairs) {
    if (&pair == first || pair.lower_bound >= best.mm) continue;
    const double b = tight_bound(pair);
    if (count < near.size()) near[count++] = {b, &pair};
    if (b < best.mm) best = {b, &pair, true};
  }
  if (count == near.size()) {  // too many to keep: measure them all
    best = {exact(*first), first, false};
    for (const Pair& pair : pairs) {
      if (&pair == first || pair.lower_bound >= best.mm) continue;
      const double d = exact(pair);
      if (d < best.mm) best = {d, &pair, false};
    }
    return best;
  }
  best = {exact(*best.pair), best.pair, false};
  for (size_t k = 0; k < count; ++k) {
    if (near[k].pair == best.pair || near[k].bound >= best.mm) continue;
    const double d = exact(*near[k].pair);
    if (d < best.mm) best = {d, near[k].pair, false};
  }
  return best;
}

// The nearest pair of every group by its bounds (where every pair of a group is `far_mm` apart
// or more by its sphere, that bound); measured where `exact` asks for it.
SplitClearance nearest_by_group(const Groups& groups, double far_mm, const ExactBelow& exact) {
  std::array<const Pair*, kGroups> first{};
  std::array<Nearest, kGroups> nearest;
  for (int g = 0; g < kGroups; ++g) {
    for (const Pair& pair : groups[g]) {
      if (first[g] == nullptr || pair.lower_bound < first[g]->lower_bound) first[g] = &pair;
    }
    if (first[g] == nullptr) continue;
    nearest[g] = first[g]->lower_bound >= far_mm ? Nearest{first[g]->lower_bound, first[g], true}
                                                 : bounded_in(groups[g], first[g]);
  }
  int least = -1;
  for (;;) {  // the nearest of all measured, where it is nearer than asked
    least = -1;
    for (int g = 0; g < kTipZoneGroup; ++g) {
      if (nearest[g].pair != nullptr && (least < 0 || nearest[g].mm < nearest[least].mm)) least = g;
    }
    if (least < 0 || !nearest[least].bound_only || nearest[least].mm >= exact.nearest_mm) break;
    nearest[least] = measured_in(groups[least], first[least]);
  }
  Nearest& tip = nearest[kTipZoneGroup];
  if (tip.pair != nullptr && tip.bound_only && tip.mm < exact.tip_zone_mm) {
    tip = measured_in(groups[kTipZoneGroup], first[kTipZoneGroup]);
  }
  SplitClearance out;
  for (int k = 0; k < SplitClearance::kTorchParts; ++k) out.torch[k].mm = nearest[kTorchGroup + k].mm;
  for (int lo = 0; lo <= kAxes; ++lo) {
    for (int hi = 0; hi <= kAxes; ++hi) out.by_joints_mm[lo][hi] = nearest[lo * (kAxes + 1) + hi].mm;
  }
  if (least >= 0) {
    const Nearest& n = nearest[least];
    out.nearest = {n.mm, *n.pair->part, *n.pair->other, n.bound_only};
  }
  if (tip.pair != nullptr) out.tip_zone = {tip.mm, *tip.pair->part, *tip.pair->other, tip.bound_only};
  return out;
}

// Farther apart than this by their spheres, a torch group's pairs are one facing without a plane:
// the torch travels this far before they matter.
constexpr double kFacingFar_mm = 150;

// SplitClearance::facings of the torch's groups asked for.
void add_facings(const Groups& groups, GroupSet asked, std::vector<SplitClearance::Facing>& out) {
  for (int g = kTorchGroup; g <= kTipZoneGroup; ++g) {
    if (!has(asked, g)) continue;
    double far = SplitClearance::kNone;
    for (const Pair& pair : groups[g]) {
      if (pair.lower_bound >= kFacingFar_mm) {
        far = std::min(far, pair.lower_bound);
        continue;
      }
      SplitClearance::Facing f{g, 0, Vec3::Zero()};
      f.mm = distance_lower_bound(*pair.capsule, *pair.box, &f.normal);
      out.push_back(f);
    }
    if (far < SplitClearance::kNone) out.push_back({g, far, Vec3::Zero()});
  }
}

}  // namespace

namespace {

// The torch's capsules cut where they cross the sphere of radius `zone` about the tip (the
// origin): the parts inside it, or the parts outside.
std::vector<Capsule> cut_at_tip_zone(const std::vector<Capsule>& torch, double zone, bool keep_inside) {
  std::vector<Capsule> out;
  for (Capsule c : torch) {
    const bool a_in = c.a.norm() < zone, b_in = c.b.norm() < zone;
    if (a_in == b_in) {
      if (a_in == keep_inside) out.push_back(c);
      continue;
    }
    const Vec3 inside = a_in ? c.a : c.b, d = (a_in ? c.b : c.a) - inside;
    const double p = inside.dot(d) / d.squaredNorm(), q = (inside.squaredNorm() - zone * zone) / d.squaredNorm();
    const Vec3 crossing = inside + (-p + std::sqrt(std::max(0.0, p * p - q))) * d;
    (a_in == keep_inside ? c.b : c.a) = crossing;
    out.push_back(c);
  }
  return out;
}

}  // namespace

std::vector<Capsule> torch_outside_tip_zone(const std::vector<Capsule>& torch, double zone) {
  return cut_at_tip_zone(torch, zone, false);
}

std::vector<Capsule> torch_inside_tip_zone(const std::vector<Capsule>& torch, double zone) {
  return cut_at_tip_zone(torch, zone, true);
}

Clearance clearance(const Kinematics& robot, const Joints& q, const std::vector<Obstacle>& obstacles,
                    bool tip_may_touch) {
  const SplitClearance split = split_clearance(robot, q, obstacles, tip_may_touch);
  return split.tip_zone.measured() && split.tip_zone.mm < split.nearest.mm ? split.tip_zone : split.nearest;
}

SplitClearance split_clearance(const Kinematics& robot, const Joints& q, const std::vector<Obstacle>& obstacles,
                               bool tip_may_touch, double far_mm, const ExactBelow& exact, GroupSet groups) {
  return split_clearance(robot, robot.frames(q), obstacles, tip_may_touch, far_mm, exact, groups);
}

SplitClearance split_clearance(const Kinematics& robot, const std::array<Frame, kAxes + 2>& frames,
                               const std::vector<Obstacle>& obstacles, bool tip_may_touch, double far_mm,
                               const ExactBelow& exact, GroupSet groups_asked, bool facings) {
  static const std::array<std::string, kAxes> kLinkNames = {"link 1", "link 2", "link 3", "link 4", "link 5", "link 6"};
  static const std::string kTorch = "torch", kTipZone = "torch tip", kCart = "cart";
  // The solids placed and their pairs, in buffers kept from one call to the next (the path
  // simulator measures hundreds of thousands of times per block): refilled, not reallocated.
  struct Scratch {
    std::array<Placed, kAxes> links;
    Placed torch{&kTorch, kAxes, {}, {}, {}}, tip_zone{&kTipZone, kAxes, {}, {}, {}};
    std::array<Placed, SplitClearance::kTorchParts> torch_parts;
    Placed cart{&kCart, 0, {}, {}, {}};
    std::vector<Placed> plates;
    Groups groups;
    // The torch cut at its tip zone, in the tool frame, for the torch and zone it was cut from.
    std::vector<Capsule> cut_from;
    double cut_zone = -1;
    std::array<std::vector<Capsule>, SplitClearance::kTorchParts> outside;
    std::array<double, SplitClearance::kTorchParts> outside_reach{};
    std::vector<Capsule> inside;
    double inside_reach = 0;
    std::vector<Wanted> wanted;
  };
  thread_local Scratch s;
  const ArmVolume& volume = robot.robot().volume;
  if (s.cut_zone != volume.tip_zone_mm || s.cut_from != volume.torch) {
    s.cut_from = volume.torch;
    s.cut_zone = volume.tip_zone_mm;
    auto reach = [](const Capsule& c) { return std::max(c.a.norm(), c.b.norm()) + c.radius; };
    const std::vector<Capsule> outside = torch_outside_tip_zone(volume.torch, volume.tip_zone_mm);
    for (auto& part : s.outside) part.clear();
    s.outside_reach.fill(0);
    for (size_t i = 0; i < outside.size(); ++i) {
      const size_t k = std::min(i, s.outside.size() - 1);
      s.outside[k].push_back(outside[i]);
      s.outside_reach[k] = std::max(s.outside_reach[k], reach(outside[i]));
    }
    s.inside = torch_inside_tip_zone(volume.torch, volume.tip_zone_mm);
    s.inside_reach = 0;
    for (const Capsule& c : s.inside) s.inside_reach = std::max(s.inside_reach, reach(c));
  }
  // The pairs asked for, and the solids they need placed.
  std::vector<Wanted>& wanted = s.wanted;
  wanted.clear();
  std::array<bool, kAxes> link_needed{};
  bool torch_needed = false, cart_needed = false, torch_parts_needed = false, plates_needed = false;
  auto want = [&](const Placed& a, const Placed& b, int group) {
    if (has(groups_asked, group)) wanted.push_back({&a, &b, group});
  };
  s.plates.resize(obstacles.size());
  for (const Placed& plate : s.plates) {
    for (int i = 0; i < kAxes; ++i) want(s.links[i], plate, clearance_groups::joints(0, i + 1));
    for (size_t k = 0; k < s.torch_parts.size(); ++k) want(s.torch_parts[k], plate, kTorchGroup + static_cast<int>(k));
    if (!tip_may_touch) want(s.tip_zone, plate, kTipZoneGroup);
  }
  for (int i = 0; i < kAxes; ++i) {
    for (int j = i + 2; j < kAxes; ++j) want(s.links[i], s.links[j], clearance_groups::joints(i + 1, j + 1));
  }
  for (int i = 0; i < 4; ++i) want(s.torch, s.links[i], clearance_groups::joints(i + 1, kAxes));
  for (int i = 2; i < kAxes; ++i) want(s.cart, s.links[i], clearance_groups::joints(0, i + 1));
  want(s.cart, s.torch, clearance_groups::joints(0, kAxes));
  for (const Wanted& w : wanted) {
    for (const Placed* p : {w.a, w.b}) {
      if (p >= &s.links[0] && p <= &s.links[kAxes - 1]) link_needed[p - &s.links[0]] = true;
      else if (p == &s.torch) torch_needed = true;
      else if (p == &s.cart) cart_needed = true;
      else if (p == &s.tip_zone || (p >= &s.torch_parts[0] && p <= &s.torch_parts.back())) torch_parts_needed = true;
      else plates_needed = true;
    }
  }

  auto place = [](Placed& part, const Frame& frame, const std::vector<Capsule>& capsules) {
    part.capsules.clear();
    part.spheres.clear();
    for (const Capsule& c : capsules) {
      part.capsules.push_back(frame * c);
      part.spheres.push_back(bound_of(part.capsules.back()));
    }
  };
  for (int i = 0; i < kAxes; ++i) {
    s.links[i].part = &kLinkNames[i];
    s.links[i].link = i + 1;
    if (link_needed[i]) place(s.links[i], frames[i + 1], volume.links[i]);
  }
  const Frame& tip = frames[kAxes + 1];
  if (torch_needed) place(s.torch, tip, volume.torch);
  if (torch_parts_needed) {
    for (size_t k = 0; k < s.torch_parts.size(); ++k) {
      s.torch_parts[k].part = &kTorch;
      s.torch_parts[k].link = kAxes;
      place(s.torch_parts[k], tip, s.outside[k]);
    }
    place(s.tip_zone, tip, s.inside);
  }
  if (cart_needed) {
    s.cart.boxes.clear();
    for (const Box& b : volume.cart) s.cart.boxes.push_back(frames[0] * b);
  }
  if (plates_needed) {
    for (size_t k = 0; k < obstacles.size(); ++k) {
      s.plates[k].part = &obstacles[k].name;
      s.plates[k].boxes.assign(1, obstacles[k].box);
    }
  }

  Groups& groups = s.groups;
  for (auto& group : groups) group.clear();
  for (const Wanted& w : wanted) add_pairs(groups, *w.a, *w.b, w.group);
  SplitClearance out = nearest_by_group(groups, far_mm, exact);
  for (size_t k = 0; k < s.torch_parts.size(); ++k) out.torch[k].reach_mm = s.outside_reach[k];
  out.tip_zone_reach_mm = s.inside_reach;
  if (facings) add_facings(groups, groups_asked, out.facings);
  return out;
}

}  // namespace weldc
