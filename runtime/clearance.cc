#include "runtime/clearance.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace weldc {
namespace {

// A part of the robot, placed in [W].
struct Placed {
  const std::string* part;
  int link = 0;  // what moves it: 0 the base (the cart, the plates), 1..6 a link (the torch: 6)
  std::vector<Capsule> capsules;
  std::vector<Box> boxes;
};

// A sphere holding a capsule: what a pair's cheap lower bound is taken from.
struct Bound {
  Vec3 centre;
  double radius;
};
Bound bound_of(const Capsule& c) { return {0.5 * (c.a + c.b), 0.5 * (c.b - c.a).norm() + c.radius}; }

double point_to_box(const Vec3& p, const Box& box) {
  const Vec3 local = box.pose.R.transpose() * (p - box.pose.p);
  return (local.cwiseAbs() - 0.5 * box.size).cwiseMax(0.0).norm();
}

// Two solids to measure, and a distance they cannot be nearer than.
// Groups: kTorchGroup, kTipZoneGroup, or lo * (kAxes + 1) + hi for a pair moved apart by
// joints lo+1 .. hi.
constexpr int kTorchGroup = (kAxes + 1) * (kAxes + 1);
constexpr int kTipZoneGroup = kTorchGroup + 1;
constexpr int kGroups = kTipZoneGroup + 1;

struct Pair {
  int group;
  double lower_bound;
  const Capsule* capsule;
  const Capsule* other_capsule;  // or
  const Box* box;
  const std::string* part;
  const std::string* other;
};


// The pairs of `a` and `b`, in `group` (default: by the joints between them).
void add_pairs(std::vector<Pair>& pairs, const Placed& a, const Placed& b, int group = -1) {
  if (group < 0) group = std::min(a.link, b.link) * (kAxes + 1) + std::max(a.link, b.link);
  for (const Capsule& c : a.capsules) {
    const Bound s = bound_of(c);
    for (const Capsule& e : b.capsules) {
      const Bound t = bound_of(e);
      pairs.push_back({group, (s.centre - t.centre).norm() - s.radius - t.radius, &c, &e, nullptr, a.part, b.part});
    }
    for (const Box& x : b.boxes) {
      pairs.push_back({group, point_to_box(s.centre, x) - s.radius, &c, nullptr, &x, a.part, b.part});
    }
  }
  for (const Box& x : a.boxes) {
    for (const Capsule& e : b.capsules) {
      const Bound t = bound_of(e);
      pairs.push_back({group, point_to_box(t.centre, x) - t.radius, &e, nullptr, &x, a.part, b.part});
    }
  }
}

double exact(const Pair& pair) {
  return pair.box != nullptr ? distance(*pair.capsule, *pair.box) : distance(*pair.capsule, *pair.other_capsule);
}

// How near two solids can be at most, to 0.01 mm (while apart), cheaper than FCL measures it:
// which of a group's pairs need measuring.
constexpr double kTightness_mm = 0.01;
double tight_bound(const Pair& pair) {
  return pair.box != nullptr ? distance_lower_bound(*pair.capsule, *pair.box, kTightness_mm)
                             : distance_lower_bound(*pair.capsule, *pair.other_capsule);
}

// A group's nearest pair found so far: its distance (or bound) and which pair.
struct Nearest {
  double mm = SplitClearance::kNone;
  const Pair* pair = nullptr;
  bool bound_only = false;  // `mm` is the pair's bound, not measured
};

// The nearest pair of a group. Each pair's tight bound where its sphere bound is below the
// least found (most pairs are far apart, and the sphere alone says so); where the least is
// `far_mm` or more, it stands as the group's. Else FCL measures that pair, and any other whose
// tight bound is below what it measured.
Nearest nearest_in(const std::vector<Pair>& pairs, int group, const Pair* first, double far_mm) {
  struct Candidate {
    double bound;
    const Pair* pair;
  };
  std::array<Candidate, 64> near;  // a group's pairs with the least bounds
  size_t count = 0;
  Nearest best{tight_bound(*first), first, true};
  near[count++] = {best.mm, first};
  for (const Pair& pair : pairs) {
    if (pair.group != group || &pair == first || pair.lower_bound >= best.mm) continue;
    const double b = tight_bound(pair);
    if (count < near.size()) near[count++] = {b, &pair};
    if (b < best.mm) best = {b, &pair, true};
  }
  if (best.mm >= far_mm && count < near.size()) return best;
  if (count == near.size()) {  // too many to keep: measure them all, as before
    best = {exact(*first), first, false};
    for (const Pair& pair : pairs) {
      if (pair.group != group || &pair == first || pair.lower_bound >= best.mm) continue;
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

// The nearest pair of every group, or where every pair of a group is `far_mm` apart or more by
// its bound, that bound; the nearest of all exact.
SplitClearance nearest_by_group(const std::vector<Pair>& pairs, double far_mm) {
  std::array<const Pair*, kGroups> first{};
  for (const Pair& pair : pairs) {
    const Pair*& f = first[pair.group];
    if (f == nullptr || pair.lower_bound < f->lower_bound) f = &pair;
  }
  std::array<Nearest, kGroups> nearest;
  for (int g = 0; g < kGroups; ++g) {
    if (first[g] == nullptr) continue;
    nearest[g] = first[g]->lower_bound >= far_mm ? Nearest{first[g]->lower_bound, first[g], true}
                                                 : nearest_in(pairs, g, first[g], far_mm);
  }
  int least = -1;
  for (;;) {  // the nearest of all must be a distance, not a bound
    least = -1;
    for (int g = 0; g < kTipZoneGroup; ++g) {
      if (nearest[g].pair != nullptr && (least < 0 || nearest[g].mm < nearest[least].mm)) least = g;
    }
    if (least < 0 || !nearest[least].bound_only) break;
    nearest[least] = nearest_in(pairs, least, first[least], SplitClearance::kNone);  // measured, whatever its bound
  }
  SplitClearance out;
  out.torch_mm = nearest[kTorchGroup].mm;
  for (int lo = 0; lo <= kAxes; ++lo) {
    for (int hi = 0; hi <= kAxes; ++hi) out.by_joints_mm[lo][hi] = nearest[lo * (kAxes + 1) + hi].mm;
  }
  if (least >= 0) out.nearest = {nearest[least].mm, *nearest[least].pair->part, *nearest[least].pair->other};
  if (const Nearest& tip = nearest[kTipZoneGroup]; tip.pair != nullptr) {
    out.tip_zone = {tip.mm, *tip.pair->part, *tip.pair->other};
  }
  return out;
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
                               bool tip_may_touch, double far_mm) {
  static const std::array<std::string, kAxes> kLinkNames = {"link 1", "link 2", "link 3", "link 4", "link 5", "link 6"};
  static const std::string kTorch = "torch", kTipZone = "torch tip", kCart = "cart";
  // The solids placed and their pairs, in buffers kept from one call to the next (the path
  // simulator measures hundreds of thousands of times per block): refilled, not reallocated.
  struct Scratch {
    std::array<Placed, kAxes> links;
    Placed torch{&kTorch, kAxes, {}, {}}, torch_near_plates{&kTorch, kAxes, {}, {}}, tip_zone{&kTipZone, kAxes, {}, {}};
    Placed cart{&kCart, 0, {}, {}};
    std::vector<Placed> plates;
    std::vector<Pair> pairs;
  };
  thread_local Scratch s;
  const ArmVolume& volume = robot.robot().volume;
  const auto frames = robot.frames(q);  // base, links 1..6, tip
  auto place = [](Placed& part, const Frame& frame, const std::vector<Capsule>& capsules) {
    part.capsules.clear();
    for (const Capsule& c : capsules) part.capsules.push_back(frame * c);
  };
  for (int i = 0; i < kAxes; ++i) {
    s.links[i].part = &kLinkNames[i];
    s.links[i].link = i + 1;
    place(s.links[i], frames[i + 1], volume.links[i]);
  }
  const Frame& tip = frames[kAxes + 1];
  place(s.torch, tip, volume.torch);
  place(s.torch_near_plates, tip, torch_outside_tip_zone(volume.torch, volume.tip_zone_mm));
  place(s.tip_zone, tip, tip_may_touch ? std::vector<Capsule>{} : torch_inside_tip_zone(volume.torch, volume.tip_zone_mm));
  s.cart.boxes.clear();
  for (const Box& b : volume.cart) s.cart.boxes.push_back(frames[0] * b);
  s.plates.resize(obstacles.size());
  for (size_t k = 0; k < obstacles.size(); ++k) {
    s.plates[k].part = &obstacles[k].name;
    s.plates[k].boxes.assign(1, obstacles[k].box);
  }

  std::vector<Pair>& pairs = s.pairs;
  pairs.clear();
  for (const Placed& plate : s.plates) {
    for (const Placed& p : s.links) add_pairs(pairs, p, plate);
    add_pairs(pairs, s.torch_near_plates, plate, kTorchGroup);
    add_pairs(pairs, s.tip_zone, plate, kTipZoneGroup);
  }
  for (int i = 0; i < kAxes; ++i) {
    for (int j = i + 2; j < kAxes; ++j) add_pairs(pairs, s.links[i], s.links[j]);
  }
  for (int i = 0; i < 4; ++i) add_pairs(pairs, s.torch, s.links[i]);
  for (int i = 2; i < kAxes; ++i) add_pairs(pairs, s.cart, s.links[i]);
  add_pairs(pairs, s.cart, s.torch);
  return nearest_by_group(pairs, far_mm);
}

}  // namespace weldc
