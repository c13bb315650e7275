#include "runtime/clearance.h"

#include <cmath>

#include <fmt/format.h>

namespace weldc {
namespace {

// A part of the robot, placed in [W].
struct Placed {
  std::string part;
  int link = -1;  // 0..5 for a link's capsules; -1 otherwise
  std::vector<Capsule> capsules;
  std::vector<Box> boxes;
};

void keep_nearer(Clearance& best, double mm, const std::string& part, const std::string& other) {
  if (mm < best.mm || best.part.empty()) best = {mm, part, other};
}

double nearest(const Placed& a, const Placed& b) {
  double d = std::numeric_limits<double>::infinity();
  for (const Capsule& c : a.capsules) {
    for (const Capsule& e : b.capsules) d = std::min(d, distance(c, e));
    for (const Box& x : b.boxes) d = std::min(d, distance(c, x));
  }
  for (const Box& x : a.boxes) {
    for (const Capsule& e : b.capsules) d = std::min(d, distance(e, x));
  }
  return d;
}

}  // namespace

std::vector<Capsule> torch_outside_tip_zone(const std::vector<Capsule>& torch, double zone) {
  std::vector<Capsule> out;
  for (Capsule c : torch) {
    const bool a_in = c.a.norm() < zone, b_in = c.b.norm() < zone;
    if (a_in && b_in) continue;
    if (a_in || b_in) {
      // Where the segment leaves the sphere of radius `zone` about the tip.
      Vec3& inside = a_in ? c.a : c.b;
      const Vec3& outside = a_in ? c.b : c.a;
      const Vec3 d = outside - inside;
      const double p = inside.dot(d) / d.squaredNorm(), q = (inside.squaredNorm() - zone * zone) / d.squaredNorm();
      const double t = -p + std::sqrt(std::max(0.0, p * p - q));
      inside = inside + t * d;
    }
    out.push_back(c);
  }
  return out;
}

Clearance clearance(const Kinematics& robot, const Joints& q, const std::vector<Obstacle>& obstacles,
                    bool tip_may_touch) {
  const ArmVolume& volume = robot.robot().volume;
  const auto frames = robot.frames(q);  // base, links 1..6, tip
  std::vector<Placed> parts;
  for (int i = 0; i < kAxes; ++i) {
    Placed link{fmt::format("link {}", i + 1), i, {}, {}};
    for (const Capsule& c : volume.links[i]) link.capsules.push_back(frames[i + 1] * c);
    parts.push_back(std::move(link));
  }
  Placed torch{"torch", -1, {}, {}}, torch_near_plates{"torch", -1, {}, {}};
  for (const Capsule& c : volume.torch) torch.capsules.push_back(frames[kAxes + 1] * c);
  for (const Capsule& c : tip_may_touch ? torch_outside_tip_zone(volume.torch, volume.tip_zone_mm) : volume.torch) {
    torch_near_plates.capsules.push_back(frames[kAxes + 1] * c);
  }
  Placed cart{"cart", -1, {}, {}};
  for (const Box& b : volume.cart) cart.boxes.push_back(frames[0] * b);

  Clearance best;
  for (const Obstacle& o : obstacles) {
    const Placed plate{o.name, -1, {}, {o.box}};
    for (const Placed& p : parts) keep_nearer(best, nearest(p, plate), p.part, o.name);
    keep_nearer(best, nearest(torch_near_plates, plate), "torch", o.name);
  }
  for (int i = 0; i < kAxes; ++i) {
    for (int j = i + 2; j < kAxes; ++j) keep_nearer(best, nearest(parts[i], parts[j]), parts[i].part, parts[j].part);
  }
  for (int i = 0; i < 4; ++i) keep_nearer(best, nearest(torch, parts[i]), "torch", parts[i].part);
  for (int i = 2; i < kAxes; ++i) keep_nearer(best, nearest(cart, parts[i]), "cart", parts[i].part);
  keep_nearer(best, nearest(cart, torch), "cart", "torch");
  if (std::isinf(best.mm)) return {};  // no solids to measure
  return best;
}

}  // namespace weldc
