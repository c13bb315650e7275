#include "weldc/runtime/ik.h"

#include <random>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "runtime/testdata/paper_robots.h"
#include "runtime/testdata/random_joints.h"

namespace weldc {
namespace {

// The pose error measured independently of the solver: FK of its answer against the target.
void expect_meets(const Kinematics& k, const Frame& target, const Joints& q) {
  const Frame tip = k.tip(q);
  EXPECT_LE((tip.p - target.p).norm(), 1e-6);
  EXPECT_LE(rotation_vector(target.R * tip.R.transpose()).norm(), 1e-9);
}

void expect_joints(const Joints& got, const Joints& want, double tolerance) {
  EXPECT_LT((got - want).cwiseAbs().maxCoeff(), tolerance) << "got (rad) " << got.transpose()
                                                           << "\nwant " << want.transpose();
}

const Joints kTable2Start = joints_deg(20, -10, 40, -30, 60, -50);

// From the paper's start to the exact solution, in no more updates than the paper took.
void expect_table2(const Joints& exact, int paper_updates) {
  const Kinematics cart01(paper_cart01());
  const Frame target = cart01.tip(exact);
  const IkResult r = solve_ik(cart01, target, kTable2Start);
  ASSERT_EQ(r.status, IkStatus::kConverged) << r.describe();
  EXPECT_LE(r.iterations, paper_updates);
  expect_joints(r.joints, exact, 1e-9);
  expect_meets(cart01, target, r.joints);
}

TEST(Table2, Example1ReachesTheExactSolutionInFourUpdates) {
  expect_table2(joints_deg(10, -20, 30, -40, 50, -60), 4);
}

TEST(Table2, Example2NearTheWristSingularityInSixUpdates) {
  expect_table2(joints_deg(10, -20, 30, -40, 0, -60), 6);
}

// Random configurations well inside the limits, so that a seed near them is a fair one,
// and ten times further from a singularity than IkOptions::singular_threshold (singular
// targets have their own tests).
std::vector<Joints> random_configurations(const Kinematics& k, int count, unsigned seed) {
  std::mt19937_64 random(seed);
  std::vector<Joints> out;
  while (static_cast<int>(out.size()) < count) {
    const Joints q = random_joints(k.robot(), random, 0.2);
    if (smallest_singular_value(k, q) >= 10 * IkOptions{}.singular_threshold) out.push_back(q);
  }
  return out;
}

// Seeded `distance` away in a random direction: every joint off by up to `distance`.
// Every target is met; the answer is the solution nearest the seed as far as a local
// solver can know: no farther from it than the configuration the target came from, except
// for a small share close to singular surfaces, where another exact solution lies between.
void round_trips_from_nearby_seeds(double distance, double share_no_farther) {
  const Kinematics cart01(paper_cart01());
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> offset(-distance, distance);
  int no_farther = 0;
  const auto configurations = random_configurations(cart01, 3000, 3);
  for (const Joints& q : configurations) {
    Joints seed = q;
    for (int i = 0; i < kAxes; ++i) seed[i] += offset(random);
    const Frame target = cart01.tip(q);
    const IkResult r = solve_ik(cart01, target, seed);
    ASSERT_EQ(r.status, IkStatus::kConverged) << r.describe() << "\nfor " << q.transpose();
    expect_meets(cart01, target, r.joints);
    EXPECT_FALSE(joint_outside_limits(cart01.robot(), r.joints));
    const double answer_to_seed = (r.joints - seed).cwiseAbs().maxCoeff();
    if (answer_to_seed <= (q - seed).cwiseAbs().maxCoeff() + 1e-6) ++no_farther;
  }
  EXPECT_GE(no_farther, share_no_farther * configurations.size());
}

TEST(IkRoundTrip, SeededPointOneRadianAway) { round_trips_from_nearby_seeds(0.1, 0.985); }

TEST(IkRoundTrip, SeededTenDegreesAway) { round_trips_from_nearby_seeds(deg(10), 0.97); }

TEST(IkRoundTrip, Unseeded) {
  const Kinematics cart01(paper_cart01());
  for (const Joints& q : random_configurations(cart01, 1000, 5)) {
    const Frame target = cart01.tip(q);
    const IkResult r = solve_ik_seedless(cart01, target);
    ASSERT_EQ(r.status, IkStatus::kConverged) << r.describe() << "\nfor " << q.transpose();
    expect_meets(cart01, target, r.joints);
    EXPECT_FALSE(joint_outside_limits(cart01.robot(), r.joints));
  }
}

TEST(IkRoundTrip, Deterministic) {
  const Kinematics cart01(paper_cart01());
  const Frame target = cart01.tip(joints_deg(-30, 10, 80, 100, -70, 200));
  const IkResult a = solve_ik_seedless(cart01, target);
  const IkResult b = solve_ik_seedless(cart01, target);
  EXPECT_EQ(a.joints, b.joints);
  EXPECT_EQ(a.evaluations, b.evaluations);
}

// Seeds drawn anywhere within the limits, as a caller with no taught configuration has.
std::vector<Joints> random_seeds(const Kinematics& k, int count, unsigned seed) {
  std::mt19937_64 random(seed);
  std::vector<Joints> out(count);
  for (Joints& q : out) q = random_joints(k.robot(), random);
  return out;
}

// A seed near each configuration: every joint off by up to 0.1 rad.
std::vector<Joints> seeds_near(const std::vector<Joints>& configurations, unsigned seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> offset(-0.1, 0.1);
  std::vector<Joints> out = configurations;
  for (Joints& q : out) {
    for (int i = 0; i < kAxes; ++i) q[i] += offset(random);
  }
  return out;
}

// From a random seed, one walk from the ideal arm's solution nearest it: most targets are
// met (docs/kinematics.md gives the share over 20 000), every answer within limits.
TEST(IkNearest, FromARandomSeedInOneWalk) {
  const Kinematics cart01(paper_cart01());
  const auto configurations = random_configurations(cart01, 2000, 17);
  const auto seeds = random_seeds(cart01, 2000, 18);
  int solved = 0;
  for (size_t n = 0; n < configurations.size(); ++n) {
    const Frame target = cart01.tip(configurations[n]);
    const IkResult r = solve_ik_nearest(cart01, target, seeds[n]);
    if (!r.ok()) continue;
    ++solved;
    expect_meets(cart01, target, r.joints);
    EXPECT_FALSE(joint_outside_limits(cart01.robot(), r.joints));
  }
  EXPECT_GE(solved, 0.97 * configurations.size());
}

TEST(IkNearest, WithRestartsEveryTarget) {
  const Kinematics cart01(paper_cart01());
  const auto configurations = random_configurations(cart01, 2000, 19);
  const auto seeds = random_seeds(cart01, 2000, 20);
  IkOptions options;
  options.restarts = 32;
  for (size_t n = 0; n < configurations.size(); ++n) {
    const Frame target = cart01.tip(configurations[n]);
    const IkResult r = solve_ik_nearest(cart01, target, seeds[n], options);
    ASSERT_TRUE(r.ok()) << r.describe() << "\nfor " << configurations[n].transpose();
    expect_meets(cart01, target, r.joints);
  }
}

// Seeded near the configuration a target came from, the answer is that configuration but for
// a few near a singular surface, where branches lie within degrees of one another and the
// calibration's differences from the ideal arm can put the nearest start on the neighbour.
TEST(IkNearest, NearTheConfigurationIsTheConfiguration) {
  const Kinematics cart01(paper_cart01());
  const auto configurations = random_configurations(cart01, 2000, 22);
  const auto seeds = seeds_near(configurations, 21);
  int same = 0;
  for (size_t n = 0; n < configurations.size(); ++n) {
    const Joints& q = configurations[n];
    const IkResult r = solve_ik_nearest(cart01, cart01.tip(q), seeds[n]);
    same += r.ok() && (r.joints - q).cwiseAbs().maxCoeff() < 1e-6;
  }
  EXPECT_GE(same, 0.96 * configurations.size());
}

// keep_nearest walks from the seed as well as from every ideal solution: seeded near the
// configuration a target came from, the answer is that configuration or one nearer the seed
// but for a few near singular surfaces, where no walk reaches it (solve_ik_nearest alone
// answers with the configuration for about 96.5 %).
TEST(IkNearest, KeepingTheNearestNearTheConfigurationIsItOrNearer) {
  const Kinematics cart01(paper_cart01());
  const auto configurations = random_configurations(cart01, 2000, 22);
  const auto seeds = seeds_near(configurations, 21);
  IkOptions options;
  options.keep_nearest = true;
  int same = 0, nearer = 0;
  for (size_t n = 0; n < configurations.size(); ++n) {
    const Joints& q = configurations[n];
    const Joints& seed = seeds[n];
    const IkResult r = solve_ik_nearest(cart01, cart01.tip(q), seed, options);
    if (!r.ok()) continue;
    if ((r.joints - q).cwiseAbs().maxCoeff() < 1e-6) ++same;
    else if ((r.joints - seed).norm() < (q - seed).norm()) ++nearer;
  }
  EXPECT_GE(same + nearer, 0.995 * configurations.size());
  EXPECT_GE(same, 0.99 * configurations.size());
}

// From random seeds, keep_nearest meets every target solve_ik_nearest meets, never farther
// from the seed, and nearer where the first walk's answer was not the nearest.
TEST(IkNearest, KeepingTheNearestIsNeverFartherThanTheFirstFound) {
  const Kinematics cart01(paper_cart01());
  const auto configurations = random_configurations(cart01, 2000, 23);
  const auto seeds = random_seeds(cart01, 2000, 24);
  IkOptions first;
  first.restarts = 32;
  IkOptions keep = first;
  keep.keep_nearest = true;
  int nearer = 0;
  for (size_t n = 0; n < configurations.size(); ++n) {
    const Frame target = cart01.tip(configurations[n]);
    const IkResult a = solve_ik_nearest(cart01, target, seeds[n], first);
    const IkResult b = solve_ik_nearest(cart01, target, seeds[n], keep);
    ASSERT_TRUE(a.ok() && b.ok()) << a.describe() << "; " << b.describe();
    expect_meets(cart01, target, b.joints);
    const double distance_a = (a.joints - seeds[n]).norm(), distance_b = (b.joints - seeds[n]).norm();
    ASSERT_LE(distance_b, distance_a + 1e-9) << "for " << configurations[n].transpose();
    nearer += distance_b < distance_a - 1e-6;
  }
  EXPECT_GT(nearer, 0);
}

// An arm the ideal arm does not cover is solved from the seed, as solve_ik does.
TEST(IkNearest, AnArmOutsideTheFamilyStartsFromTheSeed) {
  RobotModel robot = paper_cart01();
  robot.links[1].alpha = deg(20);
  const Kinematics k(robot);
  const Joints q = joints_deg(10, -20, 30, -40, 50, -60);
  const Joints seed = joints_deg(12, -22, 31, -41, 52, -55);
  const IkResult nearest = solve_ik_nearest(k, k.tip(q), seed);
  const IkResult seeded = solve_ik(k, k.tip(q), seed);
  ASSERT_TRUE(nearest.ok()) << nearest.describe();
  EXPECT_EQ(nearest.joints, seeded.joints);
  EXPECT_EQ(nearest.evaluations, seeded.evaluations);
}

TEST(IkStatusTest, FarTargetIsOutOfReachByItsDistance) {
  const Kinematics cart01(paper_cart01());
  // The base is at (428, 814, 343) in [W]; the arm and torch together are under 1.3 m.
  Frame target = cart01.tip(Joints::Zero());
  target.p = Vec3(428, 814 + 5000, 343);
  const IkResult r = solve_ik(cart01, target, Joints::Zero());
  EXPECT_EQ(r.status, IkStatus::kUnreachable) << r.describe();
  EXPECT_GT(r.reach_shortfall_mm, 5000 - 1300);
  EXPECT_LT(r.reach_shortfall_mm, 5000 - 500);
  EXPECT_EQ(r.describe(), fmt::format("out of reach by {:.3f} mm", r.reach_shortfall_mm));
}

TEST(IkStatusTest, PoseBeyondAJointLimitNamesTheJoint) {
  const Kinematics cart01(paper_cart01());
  // Joint 1 at 175 deg, 5 deg past its +170 deg limit.
  const Joints beyond = joints_deg(175, -20, 30, -40, 50, -60);
  const IkResult r = solve_ik(cart01, cart01.tip(beyond), joints_deg(172, -20, 30, -40, 50, -60));
  ASSERT_EQ(r.status, IkStatus::kJointLimit) << r.describe();
  EXPECT_EQ(r.joint, 0);
  EXPECT_NEAR(to_deg(r.limit_excess_rad), 5, 1e-6);
  EXPECT_EQ(r.describe(), "the pose needs joint 1 at 175.000 deg, 5.000 deg beyond its limit");
}

// A seed beyond a limit that already puts the tip on the target is no answer: the solve kept
// inside the limits starts from it clamped into them. (It returned such a seed as converged:
// a carried point on the FANUC M-10iA, joint 2 at -125.7 deg, 35.7 deg beyond its range.)
TEST(IkStatusTest, ASeedBeyondALimitOnTheTargetIsNoAnswer) {
  const Kinematics cart01(paper_cart01());
  const Joints beyond = joints_deg(175, -20, 30, -40, 50, -60);
  const IkResult r = solve_ik(cart01, cart01.tip(beyond), beyond);
  ASSERT_EQ(r.status, IkStatus::kJointLimit) << r.describe();
  EXPECT_EQ(r.joint, 0);
  EXPECT_NEAR(to_deg(r.limit_excess_rad), 5, 1e-6);
}

TEST(IkStatusTest, SixthJointWrapsToTheTurnNearestTheSeed) {
  const Kinematics cart01(paper_cart01());
  const Joints q = joints_deg(10, -20, 30, -40, 50, 300);
  // Seeded near -60 deg, the same flange pose: the answer stays at -60, not 300.
  const IkResult r = solve_ik(cart01, cart01.tip(q), joints_deg(12, -22, 31, -41, 52, -55));
  ASSERT_EQ(r.status, IkStatus::kConverged) << r.describe();
  EXPECT_NEAR(to_deg(r.joints[5]), -60, 1e-7);
}

// A configuration on the wrist singularity of cart01, found by bisection on det J over
// joint 5 (it changes sign between 8 and 12 deg for these other joints).
Joints wrist_singular_configuration(const Kinematics& k) {
  double low = deg(8), high = deg(12);
  auto det = [&](double j5) {
    Joints q = joints_deg(10, -20, 30, -40, 0, -60);
    q[4] = j5;
    return k.jacobian(q).determinant();
  };
  const bool low_positive = det(low) > 0;
  EXPECT_NE(low_positive, det(high) > 0);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (low + high);
    ((det(mid) > 0) == low_positive ? low : high) = mid;
  }
  Joints q = joints_deg(10, -20, 30, -40, 0, -60);
  q[4] = 0.5 * (low + high);
  return q;
}

TEST(IkStatusTest, SingularTargetIsReportedSingular) {
  const Kinematics cart01(paper_cart01());
  const Joints singular = wrist_singular_configuration(cart01);
  const Joints seed = singular + Joints::Constant(0.05);
  const IkResult r = solve_ik(cart01, cart01.tip(singular), seed);
  EXPECT_EQ(r.status, IkStatus::kSingular) << r.describe();
  EXPECT_LT(r.smallest_singular_value, IkOptions{}.singular_threshold);
}

// A caller's margin checked by the solve itself: above it, or the value given.
TEST(IkStatusTest, TheAnswersMarginIsToldWhenAsked) {
  const Kinematics cart01(paper_cart01());
  const Joints q = joints_deg(10, -20, 30, -40, 50, -60);
  const double sigma = smallest_singular_value(cart01, q);
  ASSERT_GT(sigma, 0.05);
  IkOptions options;
  const Joints seed = q + Joints::Constant(0.02);
  EXPECT_FALSE(solve_ik(cart01, cart01.tip(q), seed, options).above_margin) << "not asked";
  options.margin = 0.9 * sigma;
  const IkResult above = solve_ik(cart01, cart01.tip(q), seed, options);
  ASSERT_TRUE(above.ok()) << above.describe();
  EXPECT_TRUE(above.above_margin);
  options.margin = 1.1 * sigma;
  const IkResult below = solve_ik(cart01, cart01.tip(q), seed, options);
  ASSERT_TRUE(below.ok()) << "near the margin is not singular: " << below.describe();
  EXPECT_FALSE(below.above_margin);
  EXPECT_NEAR(below.smallest_singular_value, sigma, 1e-6);
}

TEST(IkStatusTest, NotANumberIsRefused) {
  const Kinematics cart01(paper_cart01());
  Frame target = cart01.tip(Joints::Zero());
  target.p.x() = NAN;
  const IkResult r = solve_ik(cart01, target, Joints::Zero());
  EXPECT_EQ(r.status, IkStatus::kInvalidInput);
  EXPECT_EQ(r.describe(), "the target or the seed is not a finite number");
}

}  // namespace
}  // namespace weldc
