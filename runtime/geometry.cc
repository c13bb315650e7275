#include "weldc/runtime/geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>

#include <fcl/narrowphase/distance.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/sphere.h>

namespace weldc {
namespace {

using Transform = fcl::Transform3d;

Transform transform_of(const Frame& f) {
  Transform t = Transform::Identity();
  t.linear() = f.R;
  t.translation() = f.p;
  return t;
}

// A capsule as FCL has it: along z, centred; a segment of no length is a sphere.
struct FclCapsule {
  explicit FclCapsule(const Capsule& c) : transform(Transform::Identity()) {
    const Vec3 axis = c.b - c.a;
    const double length = axis.norm();
    transform.translation() = 0.5 * (c.a + c.b);
    if (length == 0) {
      sphere.emplace(c.radius);
      return;
    }
    transform.linear() = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), axis / length).toRotationMatrix();
    capsule.emplace(c.radius, length);
  }
  const fcl::CollisionGeometryd* geometry() const {
    return capsule ? static_cast<const fcl::CollisionGeometryd*>(&*capsule) : &*sphere;
  }
  std::optional<fcl::Capsuled> capsule;
  std::optional<fcl::Sphered> sphere;
  Transform transform;
};

double distance_between(const fcl::CollisionGeometryd* one, const Transform& at, const fcl::CollisionGeometryd* other,
                        const Transform& other_at) {
  // FCL's own GJK is the fast one apart; only libccd's gives the depth of an overlap.
  fcl::DistanceRequestd apart;
  apart.gjk_solver_type = fcl::GST_INDEP;
  fcl::DistanceResultd result;
  fcl::distance(one, at, other, other_at, apart, result);
  if (result.min_distance > 0) return result.min_distance;
  fcl::DistanceRequestd overlapping;
  overlapping.enable_signed_distance = true;
  overlapping.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::DistanceResultd depth;
  fcl::distance(one, at, other, other_at, overlapping, depth);
  return depth.min_distance;
}

}  // namespace

Box box_between(const Vec3& corner, const Vec3& opposite) {
  Box b;
  b.pose.R = Eigen::Matrix3d::Identity();
  b.pose.p = 0.5 * (corner + opposite);
  b.size = (opposite - corner).cwiseAbs();
  return b;
}

Capsule operator*(const Frame& f, const Capsule& c) { return {f.R * c.a + f.p, f.R * c.b + f.p, c.radius}; }

Box operator*(const Frame& f, const Box& b) { return {f * b.pose, b.size}; }

double distance(const Capsule& capsule, const Box& box) {
  const FclCapsule c(capsule);
  const fcl::Boxd b(box.size.x(), box.size.y(), box.size.z());
  return distance_between(c.geometry(), c.transform, &b, transform_of(box.pose));
}

double distance(const Capsule& capsule, const Capsule& other) {
  const FclCapsule c(capsule), e(other);
  return distance_between(c.geometry(), c.transform, e.geometry(), e.transform);
}

double distance(const Vec3& point, const Box& box) {
  const Vec3 local = box.pose.R.transpose() * (point - box.pose.p);
  return (local.cwiseAbs() - 0.5 * box.size).cwiseMax(0.0).norm();
}

double distance_lower_bound(const Capsule& capsule, const Box& box, Vec3* normal) {
  // In the box's frame the segment is a + t d, t in [0, 1]. Its squared distance from the box
  // is the sum over the axes of (|a_k + t d_k| - h_k)^2 where that is positive: a convex
  // quadratic in t between the points where a term starts or stops counting (at most six).
  const Vec3 a = box.pose.R.transpose() * (capsule.a - box.pose.p);
  const Vec3 d = box.pose.R.transpose() * (capsule.b - capsule.a);
  const Vec3 half = 0.5 * box.size;
  std::array<double, 8> knots{0, 1};
  size_t count = 2;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0) continue;
    for (const double face : {-half[k], half[k]}) {
      const double t = (face - a[k]) / d[k];
      if (t > 0 && t < 1) knots[count++] = t;
    }
  }
  for (size_t i = 1; i < count; ++i) {  // insertion sort: eight at most
    for (size_t j = i; j > 0 && knots[j] < knots[j - 1]; --j) std::swap(knots[j], knots[j - 1]);
  }
  double least = std::numeric_limits<double>::infinity(), least_at = 0;
  for (size_t i = 0; i + 1 < count; ++i) {
    const double lo = knots[i], hi = knots[i + 1], mid = 0.5 * (lo + hi);
    // On [lo, hi] each counting term is (s (a_k + t d_k) - h_k)^2 for the side s it is on.
    double qa = 0, qb = 0, qc = 0;  // qa t^2 + qb t + qc
    for (int k = 0; k < 3; ++k) {
      const double u = a[k] + mid * d[k];
      if (std::abs(u) <= half[k]) continue;
      const double s = u > 0 ? 1 : -1, slope = s * d[k], offset = s * a[k] - half[k];
      qa += slope * slope;
      qb += 2 * slope * offset;
      qc += offset * offset;
    }
    const double t = qa > 0 ? std::clamp(-qb / (2 * qa), lo, hi) : lo;
    if (const double squared = (qa * t + qb) * t + qc; squared < least) {
      least = squared;
      least_at = t;
    }
  }
  if (normal != nullptr) {
    const Vec3 nearest = a + least_at * d;
    const Vec3 across = nearest.cwiseMax(-half).cwiseMin(half) - nearest;
    const double apart = across.norm();
    *normal = apart > 0 ? Vec3(box.pose.R * (across / apart)) : Vec3::Zero();
  }
  // A micrometre less, so that it stays a bound.
  return std::sqrt(std::max(0.0, least)) - capsule.radius - kLowerBoundSlack_mm;
}

double distance_lower_bound(const Capsule& one, const Capsule& other) {
  // The closest points of the segments a + s u and c + t v, s and t clamped to [0, 1].
  const Vec3 u = one.b - one.a, v = other.b - other.a, w = one.a - other.a;
  const double uu = u.dot(u), vv = v.dot(v), uv = u.dot(v), uw = u.dot(w), vw = v.dot(w);
  const double denominator = uu * vv - uv * uv;
  double s = denominator > 1e-12 * uu * vv ? std::clamp((uv * vw - vv * uw) / denominator, 0.0, 1.0) : 0.0;
  double t = vv > 0 ? (uv * s + vw) / vv : 0.0;
  if (t < 0 || t > 1) {
    t = std::clamp(t, 0.0, 1.0);
    s = uu > 0 ? std::clamp((uv * t - uw) / uu, 0.0, 1.0) : 0.0;
  }
  const double apart = (w + s * u - t * v).norm();
  // Rounding: a micrometre less, so that it stays a bound.
  return apart - one.radius - other.radius - kLowerBoundSlack_mm;
}

bool strictly_inside(const Box& box, const Vec3& point) {
  const Vec3 local = box.pose.R.transpose() * (point - box.pose.p);
  return (local.cwiseAbs().array() < 0.5 * box.size.array()).all();
}

std::optional<double> ray_entry(const Box& box, const Vec3& origin, const Vec3& direction) {
  if (strictly_inside(box, origin)) return 0.0;
  const Vec3 o = box.pose.R.transpose() * (origin - box.pose.p), d = box.pose.R.transpose() * direction;
  const Vec3 half = 0.5 * box.size;
  double enter = 0, leave = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0) {  // parallel to this pair of faces: between them or never in
      if (std::abs(o[k]) > half[k]) return std::nullopt;
      continue;
    }
    double t1 = (-half[k] - o[k]) / d[k], t2 = (half[k] - o[k]) / d[k];
    if (t1 > t2) std::swap(t1, t2);
    enter = std::max(enter, t1);
    leave = std::min(leave, t2);
  }
  if (enter > leave) return std::nullopt;
  return enter;
}

}  // namespace weldc
