// Kinematics benchmarks: weldc's runtime against Orocos KDL on the exact same chain,
// same targets, same seeds, in one run (Release build). docs/benchmarks.md has the table.
//
// The KDL chain is cart01 in metres, so that KDL's default tolerances and weights mean what
// they were made for; its NR tolerance of 1e-9 (m per position component, rad per rotation
// component) matches weldc's 1e-6 mm and 1e-9 rad.
#include <random>
#include <vector>

#include <benchmark/benchmark.h>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <kdl/chainiksolvervel_wdls.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "weldc/runtime/ik.h"
#include "runtime/testdata/paper_robots.h"
#include "runtime/testdata/random_joints.h"

namespace weldc {
namespace {

constexpr int kTargets = 1000;
// Enough distinct targets to tell 99.99 % apart from 99.9 %: the restarts' figure.
constexpr int kManyTargets = 20000;
constexpr int kPasses = 5;  // over the targets, per IK benchmark run
constexpr double kMetre = 1000.0;  // mm

KDL::Frame kdl_pose(const XyzZyx& p) {
  return KDL::Frame(KDL::Rotation::RotZ(p.rz) * KDL::Rotation::RotY(p.ry) * KDL::Rotation::RotX(p.rx),
                    KDL::Vector(p.x / kMetre, p.y / kMetre, p.z / kMetre));
}

// KDL's Segment stores joint.pose(0).Inverse() * f_tip, so the joint offset goes in the
// frame, not the joint.
KDL::Chain kdl_chain(const RobotModel& robot) {
  KDL::Chain chain;
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), kdl_pose(robot.base)));
  for (const HayatiLink& l : robot.links) {
    const KDL::Frame link =
        KDL::Frame(KDL::Rotation::RotZ(l.dtheta)) *
        KDL::Frame(KDL::Rotation::RotX(l.alpha) * KDL::Rotation::RotY(l.beta),
                   KDL::Vector(l.a / kMetre, 0, l.d / kMetre));
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), link));
  }
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), kdl_pose(robot.tool)));
  return chain;
}

KDL::JntArray kdl_joints(const Joints& q) {
  KDL::JntArray out(kAxes);
  for (int i = 0; i < kAxes; ++i) out(i) = q[i];
  return out;
}

// The shared workload: targets from random configurations within limits and away from
// singularities, seeds 0.1 rad from them and seeds drawn anywhere within limits.
struct Workload {
  Kinematics kinematics{paper_cart01()};
  KDL::Chain chain = kdl_chain(kinematics.robot());
  std::vector<Joints> configurations, near_seeds, random_seeds;
  std::vector<Frame> targets;

  explicit Workload(int count) {
    std::mt19937_64 random(2026);
    std::uniform_real_distribution<double> offset(-0.1, 0.1);
    auto anywhere = [&] { return random_joints(kinematics.robot(), random); };
    while (static_cast<int>(configurations.size()) < count) {
      const Joints q = anywhere();
      if (smallest_singular_value(kinematics, q) < 1e-3) continue;
      Joints seed = q;
      for (int i = 0; i < kAxes; ++i) seed[i] += offset(random);
      configurations.push_back(q);
      near_seeds.push_back(seed);
      random_seeds.push_back(anywhere());
      targets.push_back(kinematics.tip(q));
    }
  }

  // The same acceptance for every solver: FK of its answer within 2e-6 mm and 2e-6 rad
  // of the target, within limits. The orientation bound is KDL's floor: its
  // Rotation::GetRot reads angles below ~1.4e-6 rad as 0, so KDL cannot do better;
  // weldc's own answers meet 1e-9 rad (tests/ and runtime/ik_test.cc check that).
  bool meets(int n, const Joints& q) const {
    const Frame tip = kinematics.tip(q);
    const Frame& t = targets[n];
    return (tip.p - t.p).norm() <= 2e-6 &&
           rotation_vector(t.R * tip.R.transpose()).norm() <= 2e-6 &&
           !joint_outside_limits(kinematics.robot(), q);
  }
};

const Workload& workload() {
  static const Workload w(kTargets);
  return w;
}

const Workload& many_targets() {
  static const Workload w(kManyTargets);
  return w;
}

Joints from_kdl(const KDL::JntArray& q) {
  Joints out;
  for (int i = 0; i < kAxes; ++i) out[i] = q(i);
  return out;
}

// Solve rate and iterations, judged after the timed loop so that the check costs no one
// time: every answer of the last pass over the targets is kept.
void report(benchmark::State& state, const Workload& w, const std::vector<Joints>& answers,
            const std::vector<bool>& claimed, long iterations) {
  int solved = 0;
  const int targets = static_cast<int>(w.targets.size());
  for (int n = 0; n < targets; ++n) solved += claimed[n] && w.meets(n, answers[n]);
  state.counters["solved_%"] = 100.0 * solved / targets;
  if (iterations > 0) {
    state.counters["iter/solve"] =
        benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kAvgIterations);
  }
}

void BM_FK_weldc(benchmark::State& state) {
  const Workload& w = workload();
  int n = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(w.kinematics.tip(w.configurations[n]));
    n = (n + 1) % kTargets;
  }
}

void BM_FK_KDL(benchmark::State& state) {
  const Workload& w = workload();
  KDL::ChainFkSolverPos_recursive fk(w.chain);
  std::vector<KDL::JntArray> q;
  for (const Joints& c : w.configurations) q.push_back(kdl_joints(c));
  KDL::Frame out;
  int n = 0;
  for (auto _ : state) {
    fk.JntToCart(q[n], out);
    benchmark::DoNotOptimize(out);
    n = (n + 1) % kTargets;
  }
}

void BM_Jacobian_weldc(benchmark::State& state) {
  const Workload& w = workload();
  int n = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(w.kinematics.jacobian(w.configurations[n]));
    n = (n + 1) % kTargets;
  }
}

void BM_Jacobian_KDL(benchmark::State& state) {
  const Workload& w = workload();
  KDL::ChainJntToJacSolver solver(w.chain);
  std::vector<KDL::JntArray> q;
  for (const Joints& c : w.configurations) q.push_back(kdl_joints(c));
  KDL::Jacobian J(kAxes);
  int n = 0;
  for (auto _ : state) {
    solver.JntToJac(q[n], J);
    benchmark::DoNotOptimize(J.data);
    n = (n + 1) % kTargets;
  }
}

enum class Seeds { kNear, kRandom };

const std::vector<Joints>& seeds_of(const Workload& w, Seeds seeds) {
  return seeds == Seeds::kNear ? w.near_seeds : w.random_seeds;
}

// How a solve treats its seed: as the taught configuration, whose branch it keeps
// (solve_ik), or as a guess, any branch will do (solve_ik_nearest).
enum class Branch { kSeeds, kNearest };

void BM_IK_weldc(benchmark::State& state, Seeds seeds, int restarts, const Workload& w,
                 Branch branch = Branch::kSeeds) {
  IkOptions options;
  options.restarts = restarts;
  const auto solve = branch == Branch::kSeeds ? solve_ik : solve_ik_nearest;
  const int targets = static_cast<int>(w.targets.size());
  std::vector<Joints> answers(targets);
  std::vector<bool> claimed(targets);
  int n = 0;
  long iterations = 0;
  for (auto _ : state) {
    const IkResult r = solve(w.kinematics, w.targets[n], seeds_of(w, seeds)[n], options);
    answers[n] = r.joints;
    claimed[n] = r.ok();
    iterations += r.iterations;
    n = (n + 1) % targets;
  }
  report(state, w, answers, claimed, iterations);
}

void BM_IK_weldc(benchmark::State& state, Seeds seeds, int restarts) {
  BM_IK_weldc(state, seeds, restarts, workload());
}

void BM_IK_weldc_nearest(benchmark::State& state, Seeds seeds, int restarts) {
  BM_IK_weldc(state, seeds, restarts, workload(), Branch::kNearest);
}

enum class KdlSolver { kNrPinv, kNrWdls, kNrJl, kLma };

void BM_IK_KDL(benchmark::State& state, Seeds seeds, KdlSolver which) {
  const Workload& w = workload();
  KDL::ChainFkSolverPos_recursive fk(w.chain);
  KDL::ChainIkSolverVel_pinv pinv(w.chain);
  KDL::ChainIkSolverVel_wdls wdls(w.chain);
  KDL::JntArray q_min(kAxes), q_max(kAxes);
  for (int i = 0; i < kAxes; ++i) {
    q_min(i) = w.kinematics.robot().limits[i].min;
    q_max(i) = w.kinematics.robot().limits[i].max;
  }
  KDL::ChainIkSolverPos_NR nr_pinv(w.chain, fk, pinv, 100, 1e-9);
  KDL::ChainIkSolverPos_NR nr_wdls(w.chain, fk, wdls, 100, 1e-9);
  KDL::ChainIkSolverPos_NR_JL nr_jl(w.chain, q_min, q_max, fk, pinv, 100, 1e-9);
  KDL::ChainIkSolverPos_LMA lma(w.chain, 1e-9, 500);
  KDL::ChainIkSolverPos* solver = which == KdlSolver::kNrPinv   ? static_cast<KDL::ChainIkSolverPos*>(&nr_pinv)
                                  : which == KdlSolver::kNrWdls ? static_cast<KDL::ChainIkSolverPos*>(&nr_wdls)
                                  : which == KdlSolver::kNrJl   ? static_cast<KDL::ChainIkSolverPos*>(&nr_jl)
                                                                : static_cast<KDL::ChainIkSolverPos*>(&lma);
  std::vector<KDL::JntArray> kdl_seeds;
  std::vector<KDL::Frame> kdl_targets;
  for (int n = 0; n < kTargets; ++n) {
    kdl_seeds.push_back(kdl_joints(seeds_of(w, seeds)[n]));
    KDL::Frame target;
    fk.JntToCart(kdl_joints(w.configurations[n]), target);
    kdl_targets.push_back(target);
  }
  KDL::JntArray out(kAxes);
  std::vector<Joints> answers(kTargets);
  std::vector<bool> claimed(kTargets);
  int n = 0;
  for (auto _ : state) {
    claimed[n] = solver->CartToJnt(kdl_seeds[n], kdl_targets[n], out) >= 0;
    answers[n] = from_kdl(out);
    n = (n + 1) % kTargets;
  }
  // KDL leaves 2*pi turns as they fall: wrap into the limits before judging.
  for (Joints& q : answers) {
    for (int i = 0; i < kAxes; ++i) {
      const JointRange& r = w.kinematics.robot().limits[i];
      while (q[i] > r.max) q[i] -= 2 * kPi;
      while (q[i] < r.min) q[i] += 2 * kPi;
    }
  }
  report(state, w, answers, claimed, 0);
}

// Each runs whole passes over the targets, so the solve rates are exact.
#define WELDC_IK_BENCH(...) BENCHMARK_CAPTURE(__VA_ARGS__)->Iterations(kPasses * kTargets)

BENCHMARK(BM_FK_weldc);
BENCHMARK(BM_FK_KDL);
BENCHMARK(BM_Jacobian_weldc);
BENCHMARK(BM_Jacobian_KDL);
WELDC_IK_BENCH(BM_IK_weldc, seeded_0.1rad, Seeds::kNear, 0);
WELDC_IK_BENCH(BM_IK_KDL, NR_pinv_seeded_0.1rad, Seeds::kNear, KdlSolver::kNrPinv);
WELDC_IK_BENCH(BM_IK_KDL, NR_wdls_seeded_0.1rad, Seeds::kNear, KdlSolver::kNrWdls);
WELDC_IK_BENCH(BM_IK_KDL, NR_JL_seeded_0.1rad, Seeds::kNear, KdlSolver::kNrJl);
WELDC_IK_BENCH(BM_IK_KDL, LMA_seeded_0.1rad, Seeds::kNear, KdlSolver::kLma);
WELDC_IK_BENCH(BM_IK_weldc, random_seed, Seeds::kRandom, 0);
WELDC_IK_BENCH(BM_IK_weldc, random_seed_32_restarts, Seeds::kRandom, 32);
BENCHMARK_CAPTURE(BM_IK_weldc, random_seed_64_restarts_20000_targets, Seeds::kRandom, 64, many_targets())
    ->Iterations(kManyTargets);
// One walk from the ideal arm's solution nearest the seed: the single shot.
WELDC_IK_BENCH(BM_IK_weldc_nearest, random_seed, Seeds::kRandom, 0);
WELDC_IK_BENCH(BM_IK_weldc_nearest, random_seed_32_restarts, Seeds::kRandom, 32);
BENCHMARK_CAPTURE(BM_IK_weldc, nearest_random_seed_32_restarts_20000_targets, Seeds::kRandom, 32,
                  many_targets(), Branch::kNearest)
    ->Iterations(kManyTargets);
WELDC_IK_BENCH(BM_IK_KDL, NR_pinv_random_seed, Seeds::kRandom, KdlSolver::kNrPinv);
WELDC_IK_BENCH(BM_IK_KDL, NR_wdls_random_seed, Seeds::kRandom, KdlSolver::kNrWdls);
WELDC_IK_BENCH(BM_IK_KDL, NR_JL_random_seed, Seeds::kRandom, KdlSolver::kNrJl);
WELDC_IK_BENCH(BM_IK_KDL, LMA_random_seed, Seeds::kRandom, KdlSolver::kLma);

}  // namespace
}  // namespace weldc

BENCHMARK_MAIN();
