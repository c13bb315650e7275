// Solids for clearance and collision checks: capsules (a segment swept by a sphere: what an
// arm's link, a torch neck or a cable looks like) and boxes (plates, a cart's body and its
// datum bars), and the distance between them. FCL, the collision library MoveIt uses, does
// the work behind this small interface; nothing outside geometry.cc sees it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "weldc/runtime/frame.h"

namespace weldc {

struct Capsule {
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();  // the segment's ends, mm
  double radius = 0;                         // mm
  bool operator==(const Capsule&) const = default;
};

// A box: its centre and axes are `pose`'s origin and axes, `size` its full edge lengths (mm).
struct Box {
  Frame pose;
  Vec3 size = Vec3::Zero();
};

// The box of a plate given by two opposite corners in [W], its edges along [W]'s axes.
Box box_between(const Vec3& corner, const Vec3& opposite);

Capsule operator*(const Frame& frame, const Capsule& capsule);
Box operator*(const Frame& frame, const Box& box);

// The distance between the two solids' surfaces, mm: positive while they are apart, 0 or
// less (as deep as they overlap) where they touch or overlap.
double distance(const Capsule& capsule, const Box& box);
double distance(const Capsule& capsule, const Capsule& other);
// A point's distance from a box, mm: 0 inside it.
double distance(const Vec3& point, const Box& box);

// Where a ray from `origin` along the unit vector `direction` enters the box: its distance
// (mm), 0 when the origin is strictly inside, none when the ray misses. A ray that only runs
// along a face or touches an edge counts as entering there.
std::optional<double> ray_entry(const Box& box, const Vec3& origin, const Vec3& direction);

// How much less than the closed-form distance distance_lower_bound returns, mm: rounding, and
// FCL's own accuracy.
inline constexpr double kLowerBoundSlack_mm = 1e-3;
// While the two are apart, no more than distance(capsule, box) and within a micrometre of it;
// where they touch or overlap, 0 or less (how deep is FCL's to say): what tells, without FCL,
// which pairs FCL need not measure. (The squared distance from a point of the segment to the
// box is a convex quadratic along the segment between the points where it crosses the planes
// of the box's faces: its least value in closed form, piece by piece.)
// `normal` (if given): the unit direction from the capsule's nearest point to the box's, the
// normal of a plane between the two they are that far apart across; zero where the capsule's
// segment meets the box.
double distance_lower_bound(const Capsule& capsule, const Box& box, Vec3* normal = nullptr);
// The same for two capsules: their segments' distance in closed form, less the radii.
double distance_lower_bound(const Capsule& capsule, const Capsule& other);
bool strictly_inside(const Box& box, const Vec3& point);

}  // namespace weldc
