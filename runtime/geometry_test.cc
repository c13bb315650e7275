#include "weldc/runtime/geometry.h"

#include <cmath>
#include <cstdlib>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace weldc {
namespace {

// Distances worked by hand, to the micrometre.
constexpr double kTolerance = 1e-3;

TEST(Geometry, CapsuleToBox) {
  const Capsule link{{0, 0, 0}, {100, 0, 0}, 10};
  const Box plate = box_between({40, 40, -10}, {60, 60, 10});  // its near face at y = 40
  EXPECT_NEAR(distance(link, plate), 30, kTolerance);
  // Beyond the segment's end: from (100, 0, 0) to the box corner edge at (110, 40).
  const Box beyond = box_between({110, 40, -10}, {130, 60, 10});
  EXPECT_NEAR(distance(link, beyond), std::hypot(10, 40) - 10, kTolerance);
}

TEST(Geometry, ABoxTurnedAboutItsCentre) {
  Box box;
  box.size = {20, 20, 20};
  box.pose.R = Eigen::AngleAxisd(kPi / 4, Vec3::UnitZ()).toRotationMatrix();
  const Capsule sphere{{30, 0, 0}, {30, 0, 0}, 5};  // a segment of no length: a sphere
  EXPECT_NEAR(distance(sphere, box), 30 - 10 * std::sqrt(2.0) - 5, kTolerance);
}

TEST(Geometry, CapsuleToCapsule) {
  const Capsule one{{0, 0, 0}, {100, 0, 0}, 10};
  EXPECT_NEAR(distance(one, Capsule{{0, 50, 0}, {100, 50, 0}, 5}), 35, kTolerance);
  // Crossing at right angles, 20 mm apart along z.
  EXPECT_NEAR(distance(one, Capsule{{50, -50, 20}, {50, 50, 20}, 5}), 5, kTolerance);
}

TEST(Geometry, TouchingAndOverlappingAreNotApart) {
  const Box plate = box_between({0, 0, 0}, {100, 100, 10});
  EXPECT_NEAR(distance(Capsule{{0, 50, 20}, {100, 50, 20}, 10}, plate), 0, kTolerance);
  EXPECT_LE(distance(Capsule{{0, 50, 15}, {100, 50, 15}, 10}, plate), kTolerance);
}

TEST(Geometry, SolidsMoveWithTheirFrame) {
  Frame f;
  f.R = Eigen::AngleAxisd(kPi / 2, Vec3::UnitZ()).toRotationMatrix();
  f.p = {1000, 0, 0};
  const Capsule moved = f * Capsule{{0, 0, 0}, {100, 0, 0}, 10};
  EXPECT_LT((moved.b - Vec3(1000, 100, 0)).norm(), 1e-12);
  const Box box = f * box_between({0, 0, 0}, {10, 20, 30});
  EXPECT_LT((box.pose.p - Vec3(990, 5, 15)).norm(), 1e-12);
}

// The cheap bounds the clearance culls pairs by: while the solids are apart, never above FCL's
// distance and within a micrometre of it; where they overlap, 0 or less (an overlap's depth
// is FCL's to measure), over capsules and boxes placed at random.
TEST(Geometry, TheLowerBoundsHoldAndAreTight) {
  std::srand(7);
  auto random = [](double lo, double hi) { return lo + (hi - lo) * std::rand() / RAND_MAX; };
  auto point = [&](double r) { return Vec3(random(-r, r), random(-r, r), random(-r, r)); };
  int apart = 0;
  for (int k = 0; k < 2000; ++k) {
    const Capsule c{point(300), point(300), random(1, 20)};
    const Capsule e{point(300), point(300), random(1, 20)};
    Box box;
    box.pose.R = Eigen::AngleAxisd(random(0, 3), point(1).normalized()).toRotationMatrix();
    box.pose.p = point(100);
    box.size = Vec3(random(5, 400), random(5, 400), random(5, 40));
    const double to_box = distance(c, box), bound = distance_lower_bound(c, box);
    if (to_box > 0) {
      ++apart;
      EXPECT_LE(bound, to_box + 1e-6) << k;
      EXPECT_LE(to_box - bound, 1e-3 + 5e-4) << k << ": a micrometre, and FCL's GJK stopping within half of one";
    } else {
      EXPECT_LE(bound, 1e-6) << k;
    }
    const double to_capsule = distance(c, e), capsule_bound = distance_lower_bound(c, e);
    if (to_capsule > 0) {
      EXPECT_LE(capsule_bound, to_capsule + 1e-6) << k;
      EXPECT_LE(to_capsule - capsule_bound, 1e-3 + 1e-6) << k;
    } else {
      EXPECT_LE(capsule_bound, 1e-6) << k;
    }
  }
  EXPECT_GT(apart, 500) << "enough of them apart to say the bound is tight";
}

// The normal the bound gives is a plane's between the two: a capsule translated by t stays at
// least the bound less t's part along the normal from the box, however far it moves across it.
TEST(Geometry, TheBoundsNormalIsAPlaneBetweenThem) {
  std::srand(11);
  auto random = [](double lo, double hi) { return lo + (hi - lo) * std::rand() / RAND_MAX; };
  auto point = [&](double r) { return Vec3(random(-r, r), random(-r, r), random(-r, r)); };
  int apart = 0, across = 0;
  for (int k = 0; k < 2000; ++k) {
    const Capsule c{point(300), point(300), random(1, 20)};
    Box box;
    box.pose.R = Eigen::AngleAxisd(random(0, 3), point(1).normalized()).toRotationMatrix();
    box.pose.p = point(100);
    box.size = Vec3(random(5, 400), random(5, 400), random(5, 40));
    Vec3 normal;
    const double bound = distance_lower_bound(c, box, &normal);
    if (bound <= 0) continue;
    ++apart;
    EXPECT_NEAR(normal.norm(), 1, 1e-12) << k;
    for (int j = 0; j < 5; ++j) {
      const Vec3 t = point(60);
      const double left = bound - normal.dot(t);
      if (left <= 0) continue;
      const Capsule moved{c.a + t, c.b + t, c.radius};
      EXPECT_GE(distance(moved, box), left - 5e-4) << k << " " << j;
      if (left > bound - t.norm() + 1) ++across;  // farther than its motion alone would say
    }
  }
  EXPECT_GT(apart, 500);
  EXPECT_GT(across, 1000) << "a motion across the normal costs less than its length";
}

}  // namespace
}  // namespace weldc
