#include "weldc/runtime/simulator.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <fmt/format.h>

namespace weldc {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// A joint change in one sample beyond which the IK is taken to have left the branch, once the
// sample is as short as kFinestStep allows.
constexpr double kJump_rad = 0.35;
// The finest a move's sampling goes, as a fraction of its coarsest step.
constexpr double kFinestStep = 1.0 / 4096;
// How fast the torch turns on a move whose tip stays put (a controller's orientation speed).
constexpr double kOrientationSpeed_rad_s = deg(90);

// The rotation taking `from` to `to`, `fraction` of the way (slerp): at a constant rate, by the
// shorter way, rotation_angle(from, to) in all.
class Slerp {
 public:
  Slerp(const Mat3& from, const Mat3& to) : from_matrix_(from), from_(from), to_(to) {
    // The shorter way; the angle between once, not at every sample as Eigen's slerp takes it.
    double cos_half = from_.dot(to_);
    if (cos_half < 0) {
      to_.coeffs() = -to_.coeffs();
      cos_half = -cos_half;
    }
    half_angle_ = std::acos(std::min(1.0, cos_half));
    sin_half_angle_ = std::sin(half_angle_);
  }
  Mat3 at(double fraction) const {
    if (half_angle_ == 0) return from_matrix_;  // the torch keeps its orientation: most welds
    if (sin_half_angle_ < 1e-9) return from_.slerp(fraction, to_).toRotationMatrix();  // nearly none
    const double a = std::sin((1 - fraction) * half_angle_) / sin_half_angle_;
    const double b = std::sin(fraction * half_angle_) / sin_half_angle_;
    Eigen::Quaterniond q;
    q.coeffs() = a * from_.coeffs() + b * to_.coeffs();
    return q.toRotationMatrix();
  }

 private:
  Mat3 from_matrix_;
  Eigen::Quaterniond from_, to_;
  double half_angle_ = 0, sin_half_angle_ = 0;
};

// The difference of two rotations by the angle between them is 2 sqrt(2) sin(angle / 2) in
// Frobenius norm: exact, with no product of the two nor an atan2.
double rotation_angle(const Mat3& from, const Mat3& to) {
  return 2 * std::asin(std::min(1.0, (to - from).norm() / (2 * std::sqrt(2.0))));
}

// The side of the seam a weave swings to: across the travel and the torch's axis.
Vec3 weave_side(const Vec3& tangent, const Mat3& torch) {
  const Vec3 side = tangent.cross(torch.col(2));
  return side.norm() < 1e-9 ? Vec3::Zero() : side.normalized();
}

// The weave's offset at `time_s` into a move of `duration_s`: whole periods only, so the
// tip ends the move on its seam.
double weave_offset(const Weave& w, double time_s, double duration_s) {
  const double periods = std::floor(duration_s * w.frequency_hz);
  if (time_s * w.frequency_hz >= periods) return 0;
  return 0.5 * w.width_mm * std::sin(2 * kPi * w.frequency_hz * time_s);
}

// An eighth of a weave's largest acceleration across the seam, mm/s^2 (0 without one).
double weave_bend(const std::optional<Weave>& w) {
  if (!w) return 0;
  const double omega = 2 * kPi * w->frequency_hz;
  return 0.5 * w->width_mm * omega * omega / 8;
}


// A weave's quarter period as a fraction of a move of `duration_s` (0: none).
double weave_quarter(const std::optional<Weave>& w, double duration_s) {
  if (!w || w->frequency_hz <= 0 || duration_s <= 0) return 0;
  return 1 / (4 * w->frequency_hz * duration_s);
}

// The joints' rates where the arm at `q` follows `pose_at` at `fraction` of a move of
// `duration_s`: the tip's twist (by a central difference of the path, exact to a micrometre per
// second) through the inverse of the Jacobian.
template <typename PoseAt>
Joints joint_rate(const Kinematics& robot, const Joints& q, PoseAt& pose_at, double fraction, double duration_s) {
  constexpr double kHalfSpan_s = 1e-4;
  const double h = kHalfSpan_s / duration_s;
  const Frame before = pose_at(fraction - h, fraction * duration_s - kHalfSpan_s);
  const Frame after = pose_at(fraction + h, fraction * duration_s + kHalfSpan_s);
  Eigen::Matrix<double, 6, 1> twist;
  twist << (after.p - before.p) / (2 * kHalfSpan_s), before.R * rotation_vector(before.R.transpose() * after.R) / (2 * kHalfSpan_s);
  const Jacobian J = robot.jacobian(q);
  return J.partialPivLu().solve(twist);
}

// A weave's joint rate above this share of its limit is near it: its periods are all sampled.
// A line's, too: it is sampled every joint step, never a stretched one.
constexpr double kNearSpeed = 0.9;
// Where a line's or a circle's joints run straight, its samples may be this many steps (of the
// tip, the torch and the joints) apart; straight: each joint's answer within kStraight of the
// step's largest turn (and kStraightAbs_rad) of the first-order prediction from the two samples
// before. A joint that strays that little from the prediction strays a quarter as much from
// its chord between the samples: it cannot turn back, or peak past a limit, unseen.
constexpr double kStretch = 4;
constexpr double kStraight = 0.1;
constexpr double kStraightAbs_rad = 1e-5;

PathFault make_fault(PathFaultKind kind, double fraction, const Vec3& tip, int joint = -1, double value = 0,
                     double limit = 0) {
  PathFault f;
  f.kind = kind;
  f.fraction = fraction;
  f.tip = tip;
  f.joint = joint;
  f.value = value;
  f.limit = limit;
  return f;
}

PathFault fault_of(const IkResult& r, const RobotModel& robot, double fraction, const Vec3& tip, double margin) {
  PathFault f;
  f.fraction = fraction;
  f.tip = tip;
  switch (r.status) {
    case IkStatus::kJointLimit: {
      f.kind = PathFaultKind::kJointLimit;
      f.joint = r.joint;
      f.value = robot.controller.controller_value(r.joints, r.joint);
      const JointRange& range = robot.limits[r.joint];
      f.limit = f.value > range.max ? range.max : range.min;
      break;
    }
    case IkStatus::kSingular:
    case IkStatus::kSingularStop:
      f.kind = PathFaultKind::kSingular;
      f.value = r.smallest_singular_value;
      f.limit = margin;
      break;
    case IkStatus::kUnreachable:
      f.kind = PathFaultKind::kUnreachable;
      f.value = r.reach_shortfall_mm;
      break;
    case IkStatus::kConverged:
    case IkStatus::kNotConverged:
    case IkStatus::kInvalidInput:
      f.kind = PathFaultKind::kUnreachable;
      f.value = r.position_error_mm;
      break;
  }
  return f;
}

}  // namespace

std::string PathFault::describe() const {
  switch (kind) {
    case PathFaultKind::kUnreachable:
      return fmt::format("the tip cannot follow the path: out of reach by {:.1f} mm", value);
    case PathFaultKind::kJointLimit:
      return fmt::format("joint {} would go to {:.1f} deg, beyond its limit {:.1f} deg", joint + 1, to_deg(value),
                         to_deg(limit));
    case PathFaultKind::kJointSpeed:
      return fmt::format("joint {} would turn at {:.0f} deg/s, above its limit {:.0f} deg/s: the move keeps it at "
                         "{:.1f} mm/s or slower",
                         joint + 1, to_deg(value), to_deg(limit), slower_mm_s);
    case PathFaultKind::kSingular: {
      // Found where it first comes below the margin: as many places as show it below.
      int places = 4;
      while (places < 6 && fmt::format("{:.{}f}", value, places) == fmt::format("{:.{}f}", limit, places)) ++places;
      return fmt::format("the arm comes near a singularity: smallest singular value {:.{}f}, below the margin {:g}", value,
                         places, limit);
    }
    case PathFaultKind::kWristFlip:
      return fmt::format("the wrist flips: joint 5 crosses 0 deg at {:.1f} deg", to_deg(value));
    case PathFaultKind::kJointTurnsBack:
      return fmt::format("joint {} turns back by {:.1f} deg within {:g} mm of tip travel: the arm changes configuration",
                         joint + 1, to_deg(value), limit);
    case PathFaultKind::kJointJump:
      return fmt::format("joint {} jumps by {:.1f} deg between two samples: the arm changes configuration", joint + 1,
                         to_deg(value));
    case PathFaultKind::kCollision: {
      if (value <= 0) return fmt::format("{} hits {}, {:.1f} mm deep", contact.part, contact.other, -value);
      // To hundredths, or as many more places as it takes to show it nearer than the clearance.
      int places = 2;
      while (places < 6 && fmt::format("{:.{}f}", value, places) == fmt::format("{:.{}f}", limit, places)) ++places;
      return fmt::format("{} comes {:.{}f} mm from {}, nearer than the clearance {:g} mm", contact.part, value, places,
                         contact.other, limit);
    }
    case PathFaultKind::kTouchMissed:
      if (std::isinf(value)) return "the touch finds no plate in its direction";
      return fmt::format("the touch finds no plate within {:g} mm: the nearest, '{}', is {:.1f} mm away", limit,
                         contact.other, value);
    case PathFaultKind::kTouchStartsInside:
      return fmt::format("the touch starts inside plate '{}'", contact.other);
    case PathFaultKind::kDegenerateCircle:
      return "the circle's three points are in line";
    case PathFaultKind::kWeaveTooLong:
      return fmt::format("the weave swings {:.0f} times in the move, more than the {:g} the simulation follows", value,
                         limit);
  }
  return {};
}

Levers levers_at(const Kinematics& robot, const std::array<Frame, kAxes + 2>& frames, GroupSet groups,
                 Joints* from_base, Joints* from_tip) {
  namespace cg = clearance_groups;
  std::array<int, kAxes> first_axis;
  first_axis.fill(kAxes);
  for (int g = 0; g < cg::kTorch; ++g) {
    const int lo = g / (kAxes + 1), hi = g % (kAxes + 1);
    if ((groups >> g & 1) && hi > lo) first_axis[hi - 1] = std::min(first_axis[hi - 1], lo);
  }
  Levers out;
  if (from_tip != nullptr) from_tip->setZero();
  // Joint i turns about frames[i]'s z axis, through its origin.
  const ArmVolume& volume = robot.robot().volume;
  const Vec3& tip = frames[kAxes + 1].p;
  for (int k = 0; k < kAxes; ++k) {
    out[k].setZero();
    if (first_axis[k] > k) continue;
    auto add = [&](const Frame& frame, const Capsule& c) {
      const Vec3 a = frame * c.a, b = frame * c.b;
      if (from_tip != nullptr) (*from_tip)[k] = std::max((*from_tip)[k], std::max((a - tip).norm(), (b - tip).norm()) + c.radius);
      // The joints beyond the link too where the bound from the tip is asked for.
      for (int i = first_axis[k]; i < (from_tip != nullptr ? kAxes : k + 1); ++i) {
        const Vec3 z = frames[i].R.col(2);
        // Farthest at an end: the distance from a line is convex along a segment. (Of the
        // segment alone: a capsule is the points within its radius of it, so its distance from
        // anything changes by no more than the segment's points move.)
        const double farthest = std::max(z.cross(a - frames[i].p).squaredNorm(), z.cross(b - frames[i].p).squaredNorm());
        out[k][i] = std::max(out[k][i], std::sqrt(farthest));
      }
    };
    for (const Capsule& c : volume.links[k]) add(frames[k + 1], c);
    if (k == kAxes - 1) {
      for (const Capsule& c : volume.torch) add(frames[kAxes + 1], c);
    }
  }
  if (from_base != nullptr) {
    from_base->setZero();
    for (int k = 0; k < kAxes; ++k) {
      auto add = [&](const Frame& frame, const Capsule& c) {
        for (const Vec3& p : {c.a, c.b}) (*from_base)[k] = std::max((*from_base)[k], (frame * p - frames[0].p).norm() + c.radius);
      };
      for (const Capsule& c : volume.links[k]) add(frames[k + 1], c);
      if (k == kAxes - 1) {
        for (const Capsule& c : volume.torch) add(frames[kAxes + 1], c);
      }
    }
  }
  return out;
}

double motion_from_tip(const Joints& lever, double from_tip_mm, const Joints& e, int link, double tip_mm,
                       double turn_rad) {
  // Relative to the tool, the joints beyond the link turn it as levered_motion turns a link
  // relative to the base, from the link's side (the tool's axes, not yet turned, stay); the tool
  // itself moves its points by the tip's motion and its turn times their distance from the tip.
  double beyond = 0;
  for (int i = link; i < kAxes; ++i) beyond += e[i] * (lever[i] + beyond);
  return tip_mm + turn_rad * from_tip_mm + beyond;
}

double levered_motion(const Joints& lever, const Joints& e, int lo, int hi) {
  // Turned joint by joint from the outermost in, each turn moves a point by the angle times its
  // distance from that joint's axis: its distance where the levers were taken plus how far the
  // outer turns have moved it (the axes of the inner joints, not yet turned, stay where they were).
  double moved = 0;
  for (int i = hi - 1; i >= lo; --i) moved += e[i] * (lever[i] + moved);
  return moved;
}

PathSimulator::PathSimulator(const Kinematics& robot, std::vector<Obstacle> plates, SimulationLimits limits)
    : robot_(robot), plates_(std::move(plates)), limits_(limits) {
  const ArmVolume& v = robot.robot().volume;
  has_solids_ = !v.torch.empty() || std::any_of(v.links.begin(), v.links.end(), [](const auto& l) { return !l.empty(); });
  ik_.restarts = 0;  // stay on the branch the path is on
  ik_.margin = 3 * limits_.singularity_margin;  // where the value itself is worth computing
}

void PathSimulator::place(const Joints& q) {
  q_ = q;
  tip_of_q_.reset();
  placed_ = true;
  if (trace_ != nullptr) trace_->push_back({time_s_, q_, robot_.tip(q_)});
}

void PathSimulator::accept(const Joints& q, const Frame& tip, double dt) {
  q_ = q;
  tip_of_q_.reset();
  time_s_ += dt;
  if (trace_ != nullptr) trace_->push_back({time_s_, q_, tip});
}

void PathSimulator::accept(const Joints& q, double dt) {
  q_ = q;
  tip_of_q_.reset();
  time_s_ += dt;
  if (trace_ != nullptr) trace_->push_back({time_s_, q_, tip()});
}

void PathSimulator::set_budgets(const SplitClearance& split, const Levers& levers, const Joints& from_tip, const Joints& q,
                                const Vec3& tip, double fraction, GroupSet groups, Budgets* budgets) const {
  namespace cg = clearance_groups;
  if (budgets->origins.size() >= 8) {  // keep the origins some group still counts from
    std::vector<Origin> kept;
    std::array<int, cg::kCount> renumbered;
    renumbered.fill(-1);
    for (int g = 0; g < cg::kCount; ++g) {
      if (budgets->mm[g] == kInfinity || (groups >> g & 1)) continue;
      int& to = renumbered[budgets->origin[g]];
      if (to < 0) {
        to = static_cast<int>(kept.size());
        kept.push_back(budgets->origins[budgets->origin[g]]);
      }
      budgets->origin[g] = to;
    }
    budgets->origins = std::move(kept);
  }
  const int origin = static_cast<int>(budgets->origins.size());
  budgets->origins.push_back({q, tip, fraction, {}, {}, true});
  if (groups >> cg::kTorch & 1) {  // the torch's groups are measured together, and their facings
    budgets->facings = split.facings;
    budgets->toward.assign(split.facings.size(), 0);
    budgets->toward_reached = budgets->toward;
  }
  const double slack = limits_.clearance_tolerance_mm - limits_.clearance_mm;
  for (int g = 0; g < cg::kCount; ++g) {
    if (!(groups >> g & 1)) continue;
    budgets->origin[g] = origin;
    budgets->live &= ~(GroupSet{1} << g);
    // The torch's groups in a joint move: as link 6's solids and the torch's move, from the base.
    if (g >= cg::kTorch) budgets->lever[g] = levers[kAxes - 1];
    if (g == cg::kTipZone) {
      budgets->mm[g] = split.tip_zone.measured()
                           ? split.tip_zone.mm + limits_.clearance_tolerance_mm - limits_.tip_zone_clearance_mm
                           : kInfinity;
      budgets->reach_mm[g] = split.tip_zone_reach_mm;
    } else if (g >= cg::kTorch) {
      budgets->mm[g] = split.torch[g - cg::kTorch].mm + slack;
      budgets->reach_mm[g] = split.torch[g - cg::kTorch].reach_mm;
    } else {
      budgets->mm[g] = split.by_joints_mm[g / (kAxes + 1)][g % (kAxes + 1)] + slack;
    }
    if (budgets->mm[g] == kInfinity) continue;
    budgets->live |= GroupSet{1} << g;
    if (g < cg::kTorch) {
      const int lo = g / (kAxes + 1), hi = g % (kAxes + 1);
      budgets->lever[g] = levers[hi - 1];
      budgets->from_tip[g] = from_tip[hi - 1];
      if (lo > 0) budgets->inner_lever[g] = levers[lo - 1];
    }
  }
}

bool PathSimulator::measure(MoveReport& report, const Vec3& tip, double fraction, bool tip_may_touch, GroupSet groups,
                            Budgets* budgets) {
  const Joints& q = q_;
  namespace cg = clearance_groups;
  if (groups == kAllGroups) {
    budgets->mm.fill(kInfinity);
    budgets->live = 0;
    budgets->origins.clear();
  }
  if (!has_solids_) return true;
  // Pairs farther apart than this by their bound are taken at their bound: it steps far enough.
  const double far_mm = limits_.clearance_mm + 1;
  // FCL measures only what may be a fault or the move's least clearance so far (the
  // placement runs report none); the rest are bounds, enough to step by.
  ExactBelow exact{limits_.clearance_mm, limits_.tip_zone_clearance_mm};
  if (limits_.whole_path) exact.nearest_mm = report.nearest.measured() ? std::max(exact.nearest_mm, report.nearest.mm) : kInfinity;
  SplitClearance partial;
  const SplitClearance* split = &partial;
  std::optional<std::array<Frame, kAxes + 2>> frames;  // at q, once
  const auto frames_at = [&]() -> const std::array<Frame, kAxes + 2>& {
    if (!frames) {
      frames = robot_.frames(q);
      tip_of_q_ = frames->back();  // the tip the fault and the nearest pair are reported at
    }
    return *frames;
  };
  if (groups == kAllGroups) {
    const size_t end = ends_seen_++;
    // A run that checks the moves' ends only: a move's start is where the one before it ended,
    // checked there with the same tip zone already.
    if (!limits_.whole_path && end_checked_ && end_checked_->first == q && end_checked_->second == tip_may_touch) {
      return true;
    }
    if (!limits_.whole_path) end_checked_.emplace(q, tip_may_touch);  // if clear: a fault ends the run
    // Only the groups the compared run's measure there does not prove clear: the nearest pair,
    // if it is nearer than the clearance, is in one of them.
    GroupSet asked = kAllGroups;
    if (compared_ends_ != nullptr && end < compared_ends_->size()) {
      asked = unproven_by((*compared_ends_)[end], tip_may_touch);
      if (asked == 0) return true;
    }
    // A move starts where the one before it ended: that measure, taken again if it measured as
    // much as this one asks for.
    const auto covers = [&](const LastMeasure& m) {
      return m.q == q && m.tip_may_touch == tip_may_touch && (asked & ~m.groups) == 0 &&
             (!m.split.nearest.bound || m.exact.nearest_mm >= exact.nearest_mm) &&
             (!m.split.tip_zone.bound || m.exact.tip_zone_mm >= exact.tip_zone_mm);
    };
    if (!last_measure_ || !covers(*last_measure_)) {
      last_measure_ = LastMeasure{q, tip_may_touch, exact, asked,
                                  split_clearance(robot_, frames_at(), plates_, tip_may_touch, far_mm, exact, asked,
                                                  limits_.whole_path)};
    }
    split = &last_measure_->split;
    if (kept_ends_ != nullptr) {
      MoveEnd e{robot_.base(), q, frames_at().back(), *split, {}, {}, {}};
      // (The levers from the tip at a joint move's ends too: the compared runs bound by them.)
      e.levers = levers_at(robot_, frames_at(), kAllGroups, &e.from_base, &e.from_tip);
      kept_ends_->push_back(std::move(e));
      const MoveEnd& kept = kept_ends_->back();
      if (limits_.whole_path) set_budgets(*split, kept.levers, kept.from_tip, q, tip, fraction, groups, budgets);
      return report_measured(report, *split, fraction, this->tip().p);
    }
  } else {
    partial = split_clearance(robot_, frames_at(), plates_, tip_may_touch, far_mm, exact, groups, true);
  }
  // The groups measured, from where they were measured (a run checking the moves' ends only
  // steps by none).
  // (The torch's groups with link 6's against the plates: a joint move bounds them by its levers;
  // a pair of links with the inner link's against the plates: a line, by each one's motion.)
  GroupSet levered = groups >> cg::kTorch & 1 ? groups | GroupSet{1} << cg::joints(0, kAxes) : groups;
  for (int lo = 1; lo < kAxes; ++lo) {
    for (int hi = lo + 1; hi <= kAxes; ++hi) {
      if (groups >> cg::joints(lo, hi) & 1) levered |= GroupSet{1} << cg::joints(0, lo);
    }
  }
  if (limits_.whole_path) {
    // (A joint move bounds no pair from the tip: its tip does not run along a chord.)
    Joints from_tip = Joints::Zero();
    const Levers levers = levers_at(robot_, frames_at(), levered, nullptr, budgets->joint_move ? nullptr : &from_tip);
    set_budgets(*split, levers, from_tip, q, tip, fraction, groups, budgets);
  }
  return report_measured(report, *split, fraction, this->tip().p);
}

bool PathSimulator::report_measured(MoveReport& report, const SplitClearance& split, double fraction,
                                    const Vec3& tip) const {
  const Clearance& c = split.nearest;
  if (!c.measured()) return true;
  if (!c.bound && (!report.nearest.measured() || c.mm < report.nearest.mm)) {
    report.nearest = c;
    report.nearest_tip = tip;
    report.nearest_fraction = fraction;
  }
  const Clearance& tip_zone = split.tip_zone;
  for (const auto& [pair, limit] : {std::pair{&c, limits_.clearance_mm}, std::pair{&tip_zone, limits_.tip_zone_clearance_mm}}) {
    if (pair->measured() && pair->mm < limit) {
      PathFault f;
      f.kind = PathFaultKind::kCollision;
      f.fraction = fraction;
      f.tip = tip;
      f.value = pair->mm;
      f.limit = limit;
      f.contact = *pair;
      report.fault = f;
      return false;
    }
  }
  return true;
}

double PathSimulator::measured_clear_at(const Budgets& budgets, GroupSet groups) {
  double earliest = 1;
  for (GroupSet live = groups & budgets.live; live != 0; live &= live - 1) {
    earliest = std::min(earliest, budgets.origins[budgets.origin[std::countr_zero(live)]].fraction);
  }
  return earliest;
}

template <typename ArmAt>
void PathSimulator::first_too_near(MoveReport& report, GroupSet groups, bool tip_may_touch, double clear, double too_near,
                                   double finest, ArmAt arm_at) const {
  const ExactBelow exact{limits_.clearance_mm, limits_.tip_zone_clearance_mm};
  // The fault at `fraction`, if the arm is too near there.
  const auto fault_at = [&](double fraction) -> std::optional<MoveReport> {
    const std::optional<Joints> q = arm_at(fraction);
    if (!q) return std::nullopt;
    const auto frames = robot_.frames(*q);
    MoveReport at;
    const SplitClearance split =
        split_clearance(robot_, frames, plates_, tip_may_touch, limits_.clearance_mm + 1, exact, groups);
    if (report_measured(at, split, fraction, frames.back().p)) return std::nullopt;
    return at;
  };
  if (!arm_at(clear) || fault_at(clear)) return;  // not known clear there: the fault stays where it was found
  std::optional<MoveReport> first;
  while (too_near - clear > finest) {
    const double mid = 0.5 * (clear + too_near);
    if (std::optional<MoveReport> at = fault_at(mid)) {
      too_near = mid;
      first = std::move(at);
    } else {
      clear = mid;
    }
  }
  if (!first) return;
  report.fault = first->fault;
  report.nearest = first->nearest;
  report.nearest_tip = first->nearest_tip;
  report.nearest_fraction = first->nearest_fraction;
}

void PathSimulator::compare_to(const std::vector<MoveEnd>* ends) {
  compared_ends_ = ends;
  if (ends == nullptr || ends->empty()) return;
  const Frame& base = robot_.base(), &was = ends->front().base;  // every end's: the job's robot stays put
  base_offset_mm_ = (base.p - was.p).norm();
  base_turn_rad_ = rotation_angle(was.R, base.R);
}

GroupSet PathSimulator::unproven_by(const MoveEnd& end, bool tip_may_touch) const {
  namespace cg = clearance_groups;
  if (end.split.tip_zone.measured() == tip_may_touch) return kAllGroups;  // not the same kind of move
  const double offset_mm = base_offset_mm_, base_turn = base_turn_rad_;
  // (The tip as a solve placed it, to the IK's tolerance.)
  const double tip_mm = (tip().p - end.tip.p).norm() + ik_.position_tolerance_mm;
  const double tip_turn = rotation_angle(end.tip.R, tip().R) + ik_.orientation_tolerance_rad;
  const Joints dq = (q_ - end.q).cwiseAbs();
  GroupSet unproven = 0;
  for (int hi = 1; hi <= kAxes; ++hi) {
    const Joints& lever = end.levers[hi - 1];
    // levered_motion from joint lo up, for every lo at once: each joint further in adds its turn.
    double by_joints = 0;
    for (int lo = hi - 1; lo >= 0; --lo) {
      by_joints += dq[lo] * (lever[lo] + by_joints);
      const double mm = end.split.by_joints_mm[lo][hi];
      if (mm == kInfinity) continue;
      // The plates (inner side 0) stay where they were; the base moved, and turned; or the link
      // moved with the tool, which the touches brought back near where it was.
      double moved = lo > 0 ? by_joints : by_joints + offset_mm + base_turn * (end.from_base[hi - 1] + by_joints);
      if (lo == 0 && mm - moved < limits_.clearance_mm) {
        moved = std::min(moved, motion_from_tip(lever, end.from_tip[hi - 1], dq, hi, tip_mm, tip_turn));
      }
      if (mm - moved < limits_.clearance_mm) unproven |= GroupSet{1} << cg::joints(lo, hi);
    }
  }
  // The torch's solids by their facings where the whole path measured them: each comes nearer
  // its plate only as far as the tip moved toward it, and the turn about the tip swings it.
  const Vec3 tip_moved = tip().p - end.tip.p;
  const auto reach_of = [&](int g) { return g == cg::kTipZone ? end.split.tip_zone_reach_mm : end.split.torch[g - cg::kTorch].reach_mm; };
  GroupSet faced = 0;
  for (const SplitClearance::Facing& f : end.split.facings) {
    faced |= GroupSet{1} << f.group;
    const double toward = f.normal.isZero() ? tip_mm : std::max(0.0, f.normal.dot(tip_moved)) + ik_.position_tolerance_mm;
    const double limit = f.group == cg::kTipZone ? limits_.tip_zone_clearance_mm : limits_.clearance_mm;
    if (f.mm - (toward + tip_turn * reach_of(f.group)) < limit) unproven |= GroupSet{1} << f.group;
  }
  for (int k = 0; k < SplitClearance::kTorchParts; ++k) {
    const SplitClearance::TorchPart& part = end.split.torch[k];
    if (faced >> cg::torch(k) & 1) continue;
    if (part.mm - (tip_mm + tip_turn * part.reach_mm) < limits_.clearance_mm) unproven |= GroupSet{1} << cg::torch(k);
  }
  const Clearance& zone = end.split.tip_zone;
  if (!(faced >> cg::kTipZone & 1) && zone.measured() &&
      zone.mm - (tip_mm + tip_turn * end.split.tip_zone_reach_mm) < limits_.tip_zone_clearance_mm) {
    unproven |= GroupSet{1} << cg::kTipZone;
  }
  return unproven;
}

template <typename Reach>
double PathSimulator::room(Budgets& budgets, Reach reach, const Chord* chord, GroupSet* stale) const {
  namespace cg = clearance_groups;
  for (Origin& o : budgets.origins) o.reached = reach(o);
  // The torch's groups by their facings: each plate's by how far the tip has come toward it (the
  // farthest of the chord's ends, and the path's bend), the rest by how far it has come.
  std::array<double, cg::kCount> by_facings;
  by_facings.fill(kInfinity);
  const bool facing = chord != nullptr && !budgets.facings.empty();
  if (facing) {
    const Origin& o = budgets.origins[budgets.origin[budgets.facings.front().group]];
    for (size_t i = 0; i < budgets.facings.size(); ++i) {
      const SplitClearance::Facing& f = budgets.facings[i];
      double toward = o.reached.tip_mm;
      if (!f.normal.isZero()) {
        toward = std::max(budgets.toward[i],
                          std::max(f.normal.dot(chord->from - o.tip), f.normal.dot(chord->to - o.tip)) + chord->bend_mm);
      }
      budgets.toward_reached[i] = toward;
      const double moved = std::max(0.0, toward) + o.reached.turn_rad * budgets.reach_mm[f.group];
      const double slack = limits_.clearance_tolerance_mm -
                           (f.group == cg::kTipZone ? limits_.tip_zone_clearance_mm : limits_.clearance_mm);
      if (moved > 0) by_facings[f.group] = std::min(by_facings[f.group], (f.mm + slack) / moved);
    }
  }
  double least = kInfinity;
  *stale = 0;
  GroupSet soon = 0;
  for (GroupSet live = budgets.live; live != 0; live &= live - 1) {
    const int g = std::countr_zero(live);
    const Origin& o = budgets.origins[budgets.origin[g]];
    double factor = kInfinity;
    if (g >= cg::kTorch && facing) {
      factor = by_facings[g];
    } else {
      // The torch's groups by the tip's motion and the torch's turn along a line, by the joints'
      // levers in a joint move.
      const bool by_tip = g >= cg::kTorch && chord != nullptr;
      const int lo = g < cg::kTorch ? g / (kAxes + 1) : 0, hi = g < cg::kTorch ? g % (kAxes + 1) : kAxes;
      double moved = by_tip ? o.reached.tip_mm + o.reached.turn_rad * budgets.reach_mm[g]
                            : levered_motion(budgets.lever[g], o.reached.joints, lo, hi);
      // A pair of links along a line: each link's own motion in [W], the outer one's from the
      // tip's, where the wrist turns more than the arm (only where the levers leave the pair
      // less than twice its motion: what the factor is beyond that changes nothing).
      if (g < cg::kTorch && chord != nullptr && budgets.mm[g] < 2 * moved) {
        const Excursion& e = o.reached;
        const double inner = lo > 0 ? levered_motion(budgets.inner_lever[g], e.joints, 0, lo) : 0;
        moved = std::min(moved, motion_from_tip(budgets.lever[g], budgets.from_tip[g], e.joints, hi, e.tip_mm, e.turn_rad) + inner);
      }
      if (moved <= 0) continue;
      factor = budgets.mm[g] / moved;
    }
    if (factor == kInfinity) continue;
    least = std::min(least, factor);
    if (factor < 1 && !o.fresh) *stale |= GroupSet{1} << g;
    if (factor < 2 && !o.fresh) soon |= GroupSet{1} << g;
  }
  // A measure's own cost is most of it: the groups that would soon run out are measured with
  // the ones that have.
  if (*stale != 0) *stale |= soon;
  // The torch's groups are measured together: one placement of the torch serves them all.
  constexpr GroupSet kTorchGroups = kAllGroups & ~((GroupSet{1} << cg::kTorch) - 1);
  if (*stale & kTorchGroups) *stale |= kTorchGroups;
  return least;
}

void PathSimulator::advance(Budgets& budgets) {
  for (Origin& o : budgets.origins) {
    o.excursion = o.reached;
    o.fresh = false;
  }
  budgets.toward = budgets.toward_reached;
}

MoveReport PathSimulator::interpolate_joints(const Joints& to, double duration_s) {
  MoveReport report;
  report.seconds = duration_s;
  const Joints from = q_, dq = to - from;
  Budgets budgets;
  budgets.joint_move = true;
  if (!measure(report, tip().p, 0, false, kAllGroups, &budgets)) return report;
  if (!limits_.whole_path) {
    accept(to, duration_s);
    report.samples = 1;
    measure(report, tip().p, 1, false, kAllGroups, &budgets);
    return report;
  }
  // Joint interpolation passes singular configurations freely and keeps within the limits
  // its ends are within: only the clearance is left to check on the way, which the budgets
  // keep over a step of any length (the joints' excursion over it is their change). The steps
  // start at a degree and grow to kStretch degrees where the budgets allow.
  const double widest = dq.cwiseAbs().maxCoeff();
  const double coarsest = widest > 0 ? std::min(1.0, limits_.step_rad / widest) : 1.0;
  const auto arm_at = [&](double f) -> std::optional<Joints> { return from + f * dq; };
  double s = 0, ds = coarsest;
  while (s < 1) {
    const double next = std::min(1.0, s + ds);
    const Joints q = from + next * dq;
    // Joint interpolation: monotone, so the farthest is the latest; the torch moves with all
    // the joints, by their levers.
    GroupSet stale = 0;
    const double factor = room(
        budgets,
        [&](const Origin& o) {
          Excursion e;
          e.joints = (q - o.q).cwiseAbs();
          return e;
        },
        nullptr, &stale);
    if (factor < 1) {
      if (stale != 0) {  // measure here, where the samples so far are proven clear
        const double clear = measured_clear_at(budgets, stale);
        if (!measure(report, tip().p, s, false, stale, &budgets)) {
          first_too_near(report, stale, false, clear, s, coarsest * kFinestStep, arm_at);
          return report;
        }
      } else {
        ds *= std::max(0.1, 0.9 * factor);
      }
      continue;
    }
    advance(budgets);
    accept(q, (next - s) * duration_s);
    ++report.samples;
    s = next;
    ds = std::min(kStretch * coarsest, 2 * ds);
  }
  const double clear = measured_clear_at(budgets, kAllGroups);
  if (!measure(report, tip().p, 1, false, kAllGroups, &budgets)) {
    first_too_near(report, kAllGroups, false, clear, 1, coarsest * kFinestStep, arm_at);
  }
  return report;
}

MoveReport PathSimulator::joint_move(const Joints& to, double fraction) {
  double duration = 0;
  const Joints turn = robot_.robot().controller.to_controller_change(to - q_);
  for (int i = 0; i < kAxes; ++i) duration = std::max(duration, std::abs(turn[i]) / (fraction * robot_.robot().max_speed[i]));
  return interpolate_joints(to, duration);
}

MoveReport PathSimulator::joint_move_at(const Joints& to, double speed_mm_s) {
  double duration = (robot_.tip(to).p - tip().p).norm() / speed_mm_s;
  const Joints turn = robot_.robot().controller.to_controller_change(to - q_);
  for (int i = 0; i < kAxes; ++i) duration = std::max(duration, std::abs(turn[i]) / robot_.robot().max_speed[i]);
  return interpolate_joints(to, duration);
}

// What one Cartesian move carries through its samples: the joints' course, for the
// configuration checks.
struct PathSimulator::Course {
  struct Run {
    int direction = 0;          // of the joint's current monotone run: -1, 0 (none yet), +1
    double start = 0;           // the joint's value where the run began
    double start_travel = 0;    // the tip's travel there
    double start_turn = 0;      // the torch's turning there
    double previous = 0;        // how far the run before turned
    double previous_start_travel = 0;
    double previous_start_turn = 0;
  };
  std::array<Run, kAxes> runs;
  double travel = 0;  // mm, of the tip so far
  double turn = 0;    // rad, of the torch so far (the sum of its turns between samples)
};

MoveReport PathSimulator::end_of_move(const Frame& end, double duration_s, bool tip_may_touch, const Joints* taught) {
  MoveReport report;
  report.seconds = duration_s;
  const RobotModel& robot = robot_.robot();
  Budgets budgets;
  if (!measure(report, tip().p, 0, tip_may_touch, kAllGroups, &budgets)) return report;
  // From where the whole path ended this move, if it is known: the displaced arm's answer is
  // a few degrees from it on the branch the whole path took, where from the move's start it
  // is as far as the move is long.
  const bool compared = compared_ends_ != nullptr && ends_seen_ < compared_ends_->size();
  // A teaching point is joints, which the controller ends the move at: where the whole path
  // ended it too, its limits and singular values, which do not depend on where the cart
  // stands, were checked there. Only the clearance is left, as at any end.
  constexpr double kSameJoints_rad = 1e-6;  // far above a solve's own tolerance
  if (taught != nullptr && compared && (*taught - (*compared_ends_)[ends_seen_].q).cwiseAbs().maxCoeff() <= kSameJoints_rad) {
    accept(*taught, end, duration_s);
    tip_of_q_ = end;  // the teaching point as this robot reaches it
    report.samples = 1;
    measure(report, end.p, 1, tip_may_touch, kAllGroups, &budgets);
    return report;
  }
  const std::optional<Joints> predicted = seeds_ != nullptr ? seeds_->seed(ends_seen_) : std::nullopt;
  IkResult r;
  if (predicted) r = solve_ik(robot_, end, *predicted, ik_);
  // An answer far from its prediction is on another branch than the runs before found: the
  // whole path's is the one to keep to.
  constexpr double kNearPrediction_rad = 0.1;
  if (!predicted || !r.ok() || (r.joints - *predicted).cwiseAbs().maxCoeff() > kNearPrediction_rad) {
    r = solve_ik(robot_, end, compared ? (*compared_ends_)[ends_seen_].q : q_, ik_);
  }
  if (seeds_ != nullptr && r.ok()) seeds_->answer(ends_seen_, r.joints);
  if (!r.ok()) {
    report.fault = fault_of(r, robot, 1, end.p, limits_.singularity_margin);
    return report;
  }
  // The value itself only where the solve's factorisation says it is near the margin.
  if (!r.above_margin) {
    report.least_singular_value = r.smallest_singular_value;
    if (report.least_singular_value < limits_.singularity_margin) {
      report.fault = make_fault(PathFaultKind::kSingular, 1, end.p, -1, report.least_singular_value, limits_.singularity_margin);
      return report;
    }
  }
  accept(r.joints, end, duration_s);
  // The tip where the solve put it, to its tolerance (unproven_by allows for it): no forward
  // kinematics for what most ends need only to be proven clear by the whole path's measure.
  tip_of_q_ = end;
  report.samples = 1;
  measure(report, end.p, 1, tip_may_touch, kAllGroups, &budgets);
  return report;
}

template <typename PoseAt>
MoveReport PathSimulator::follow(PoseAt pose_at, double duration_s, double turn_rad, double max_fraction_step,
                                 const std::optional<Weave>& weave, double speed_mm_s, double path_bend_mm_s2,
                                 bool tip_may_touch) {
  MoveReport report;
  report.seconds = duration_s;
  const RobotModel& robot = robot_.robot();
  const double quarter = weave_quarter(weave, duration_s), period = 4 * quarter;
  const double bend_mm_s2 = path_bend_mm_s2 + weave_bend(weave);
  const double sway_mm = weave ? weave->width_mm / 2 : 0;  // the most the weave strays from its seam
  // Four samples a period: a weave of more periods than that bounds is refused before the first.
  if (quarter > 0 && quarter < 0.25 / limits_.most_weave_periods) {
    report.fault = make_fault(PathFaultKind::kWeaveTooLong, 0, tip().p, -1, std::floor(0.25 / quarter + 1e-9),
                              limits_.most_weave_periods);
    return report;
  }
  Budgets budgets;
  if (!measure(report, tip().p, 0, tip_may_touch, kAllGroups, &budgets)) return report;
  const double wrist_offset = robot.links[4].dtheta;
  const bool wrist_side = std::signbit(q_[4] + wrist_offset);
  Course course;
  Vec3 last_tip = tip().p;
  std::optional<PathFault> too_fast;
  double too_fast_ratio = 0;
  // A fault that stops the move (a collision, a singularity, a limit) is the one to fix
  // first: slowing down does not help it. A joint too fast is reported when nothing else is.
  auto finish = [&]() -> MoveReport {
    if (too_fast && !report.fault) report.fault = too_fast;
    return report;
  };
  const double finest = max_fraction_step * kFinestStep;
  // The arm on the path, solved from where it is: where a clearance fault first occurs.
  const auto arm_on_path = [&](double f) -> std::optional<Joints> {
    const IkResult at = solve_ik(robot_, pose_at(f, f * duration_s), q_, ik_);
    if (!at.ok()) return std::nullopt;
    return at.joints;
  };
  double s = 0, ds = max_fraction_step;
  Frame last_target = tip();
  // The last sample solved but not taken: after a measure the loop comes back to it.
  struct Solved {
    double fraction;
    Frame target;
    IkResult ik;
    std::optional<Joints> predicted;  // the first-order seed it was solved from, if it was
  };
  std::optional<Solved> pending;
  // The two samples before the last taken, to seed the next solve by the joints' course through
  // the three (a line's or a circle's; the first-order step where there are two): from there
  // most solves need one Newton step, from the last sample two. The first-order step is what
  // the straightness test holds a sample to.
  std::optional<std::pair<double, Joints>> before, before_that;
  // A weave is sampled a period at a time, four samples (its extremes and its crossings of the
  // seam), and between such periods, where the step spans more than two, it jumps whole periods
  // from crossing to crossing: the periods between differ from the ones sampled by no more than
  // the seam's own step does. The period being sampled, from the crossing it began at, and the
  // last one sampled whole: its samples' joints by phase (1-3, and 4: the next crossing) less
  // the crossing's, to seed the next period's solves, and how far they swung off the period's
  // course, what a jump adds to the joints' excursion.
  struct SampledPeriod {
    double start = -1;  // fraction of the crossing it began at (-1: none yet)
    Joints start_q;
    std::array<std::optional<Joints>, 5> shape;  // of the last period sampled whole
    std::array<std::optional<Joints>, 5> building;
    Joints sway = Joints::Zero();
    double whole_at = -1;  // where the last period sampled whole ended: a jump starts only there
    bool near = true;  // and it came near a fault somewhere
    bool near_building = false, near_now = false;
  } sampled;
  // How far the joints may turn in the next sample: one joint step, kStretch where they ran
  // straight over the last.
  double joint_step = limits_.joint_step_rad;
  // Whether a sample's joints `r`, `dq` from the last over `step_s`, ran straight (kStraight)
  // and far from every fault: not above 90% of a joint's speed, not near a limit or the wrist's
  // flip, and the singular values computed on the move so far all above six margins (the
  // value itself is computed only at every eighth sample: stretched, those would be too few).
  const auto runs_straight = [&](const IkResult& r, const std::optional<Joints>& predicted, const Joints& dq,
                                 double step_s, const MoveReport& so_far) {
    if (!predicted || !r.above_margin || so_far.least_singular_value < 2 * ik_.margin || step_s <= 0) return false;
    const double widest = dq.cwiseAbs().maxCoeff();
    const Joints rate = robot.controller.to_controller_change(dq) / step_s;
    const Joints at = robot.controller.to_controller(r.joints);
    for (int i = 0; i < kAxes; ++i) {
      const double off = std::abs(r.joints[i] - (*predicted)[i]);
      if (off > kStraight * widest + kStraightAbs_rad) return false;
      // (Its rate, changing by under 2 * off / step_s across the step, stays under its speed;
      // nothing between the samples comes nearer a limit than `off` past the nearer of the two.)
      if (std::abs(rate[i]) + 2 * off / step_s > kNearSpeed * robot.max_speed[i]) return false;
      if (at[i] - robot.limits[i].min < off || robot.limits[i].max - at[i] < off) return false;
    }
    // (Nor does the wrist cross its zero and back.)
    return std::abs(r.joints[4] + robot.links[4].dtheta) > std::abs(r.joints[4] - (*predicted)[4]);
  };
  const auto quarter_at = [&](double f) { return std::floor(f / quarter + 1e-9); };
  const auto on_quarter = [&](double f) { return std::abs(f / quarter - std::round(f / quarter)) < 1e-6; };
  while (s < 1) {
    double next = std::min(1.0, s + ds);
    bool jumps = false;  // over whole periods, from a crossing to a crossing
    if (quarter > 0) {
      const double k = quarter_at(s), periods = std::floor(ds / period);
      // (To the move's end too, where the weave has stopped on its seam after its last period.)
      if (on_quarter(s) && k > 0 && static_cast<long>(std::round(k)) % 4 == 0 && periods >= 2 &&
          sampled.whole_at == s && !sampled.near) {
        next = std::min(1.0, (std::round(k) + 4 * (periods - 1)) * quarter);
        jumps = true;
      } else {
        next = std::min(next, (k + 1) * quarter);
      }
    }
    if (!pending || pending->fraction != next) {
      const Frame t = pose_at(next, next * duration_s);
      Joints seed = q_;
      std::optional<Joints> predicted;
      const int phase = quarter > 0 && on_quarter(next) && sampled.start >= 0
                            ? static_cast<int>(std::round((next - sampled.start) / quarter))
                            : -1;
      if (jumps) {
        seed += *sampled.shape[4] * std::round((next - s) / period);
      } else if (phase >= 1 && phase <= 4 && sampled.shape[phase]) {
        seed = sampled.start_q + *sampled.shape[phase];
      } else if (before && before_that && quarter == 0) {
        const double x0 = before_that->first, x1 = before->first, x2 = s;
        const double l0 = (next - x1) * (next - x2) / ((x0 - x1) * (x0 - x2));
        const double l1 = (next - x0) * (next - x2) / ((x1 - x0) * (x1 - x2));
        const double l2 = (next - x0) * (next - x1) / ((x2 - x0) * (x2 - x1));
        seed = l0 * before_that->second + l1 * before->second + l2 * q_;
        predicted = q_ + (q_ - before->second) * ((next - s) / (s - before->first));
      } else if (before) {
        seed += (q_ - before->second) * ((next - s) / (s - before->first));
        predicted = seed;
      }
      // The solve computes the singular value itself only below the least the move has had so
      // far and three margins (above, the value changes nothing the move reports), and at every
      // eighth sample below the least: the report's, by the factorisation the solve ends with.
      IkOptions ik = ik_;
      ik.margin = report.samples % 8 == 0 ? report.least_singular_value : std::min(ik_.margin, report.least_singular_value);
      pending = Solved{next, t, solve_ik(robot_, t, seed, ik), predicted};
    }
    const Frame& target = pending->target;
    const IkResult& r = pending->ik;
    const Joints dq = r.joints - q_;
    Eigen::Index widest = 0;
    const double jump = dq.cwiseAbs().maxCoeff(&widest);
    if ((!r.ok() || jump > kJump_rad) && ds > finest) {
      ds /= 2;  // a long step may leave the branch where a short one does not
      continue;
    }
    if (!r.ok()) {
      report.fault = fault_of(r, robot, next, target.p, limits_.singularity_margin);
      return finish();
    }
    // A step on which the joints turn much more than the tip's travel allowed for: shorter.
    if (jump > 2 * joint_step && ds > finest) {
      ds *= std::max(0.1, limits_.joint_step_rad / jump);
      continue;
    }
    // One stretched beyond a joint step where the joints no longer run straight: one step.
    const double step_s = (next - s) * duration_s;
    const bool straight = quarter == 0 && runs_straight(r, pending->predicted, dq, step_s, report);
    const bool stretched = jump > 2 * limits_.joint_step_rad || next - s > max_fraction_step * (1 + 1e-9);
    if (stretched && !straight && ds > finest) {
      ds = std::min(max_fraction_step, ds * std::min(1.0, limits_.joint_step_rad / jump));
      continue;
    }
    if (jump > kJump_rad) {
      report.fault = make_fault(PathFaultKind::kJointJump, next, target.p, static_cast<int>(widest), jump, kJump_rad);
      return finish();
    }
    // The arm moves with the joints; the torch as the controller moves the tool between the
    // samples: its tip along the chord (a weave's curve strays from it by less than its bend)
    // while it turns, each part's points moving by the turn times their distance from the tip.
    // A jump's chord runs along the seam from crossing to crossing: the weave strays from it
    // by its half width, the joints swing off their course by as much as the last period's did.
    const double bend_mm = jumps ? sway_mm + path_bend_mm_s2 * step_s * step_s : bend_mm_s2 * step_s * step_s;
    const double turn_step = (next - s) * turn_rad;
    const Chord chord{last_target.p, target.p, bend_mm};
    GroupSet stale = 0;
    const double factor = room(
        budgets,
        [&](const Origin& o) {
          Excursion e = o.excursion;
          e.joints = e.joints.cwiseMax((r.joints - o.q).cwiseAbs() + (jumps ? sampled.sway : Joints::Zero()));
          e.tip_mm = std::max(e.tip_mm, std::max((last_target.p - o.tip).norm(), (target.p - o.tip).norm()) + bend_mm);
          e.turn_rad += turn_step;
          return e;
        },
        &chord, &stale);
    if (factor < 1) {
      if (stale != 0) {  // measure those here, where the samples so far are proven clear
        const double clear = measured_clear_at(budgets, stale);
        if (!measure(report, last_target.p, s, tip_may_touch, stale, &budgets)) {
          first_too_near(report, stale, tip_may_touch, clear, s, finest, arm_on_path);
          return finish();
        }
      } else {
        ds *= std::max(0.1, 0.9 * factor);
      }
      continue;
    }
    const double dt = (next - s) * duration_s;
    // A joint too fast (its controller value's rate: what its motor turns at): the move goes
    // on, to say how slow all of it must run. Between two samples of a straight path the rate
    // is nearly constant, their difference says it. A weave's rate swings within each quarter
    // period: the rate is the travel's plus the weave's times the cosine of its phase, and so
    // peaks at its crossings of the seam, where it is taken, from the Jacobian.
    const double quarters = quarter > 0 ? next / quarter : 0;
    const bool crossing = quarter > 0 && std::abs(quarters - std::round(quarters)) < 1e-6 &&
                          static_cast<long>(std::round(quarters)) % 2 == 0;
    Joints turn = Joints::Zero();
    if (crossing) turn = robot.controller.to_controller_change(joint_rate(robot_, r.joints, pose_at, next, duration_s));
    if (quarter == 0 && dt > 0) turn = robot.controller.to_controller_change(dq) / dt;
    for (int i = 0; i < kAxes && dt > 0; ++i) {
      const double ratio = std::abs(turn[i]) / robot.max_speed[i];
      if (ratio > 1 + 1e-9 && (!too_fast || ratio > too_fast_ratio)) {
        too_fast = make_fault(PathFaultKind::kJointSpeed, next, target.p, i, std::abs(turn[i]), robot.max_speed[i]);
        too_fast_ratio = ratio;
        too_fast->slower_mm_s = speed_mm_s / ratio;
      }
    }
    // Near a fault (a joint near its limit or its speed, the wrist near its flip or a
    // singularity) a weave's periods are all sampled: none is jumped over where one might hide it.
    if (quarter > 0) {
      const bool near_singular = !r.above_margin && r.smallest_singular_value <= ik_.margin;
      bool near = near_singular || std::abs(r.joints[4] + wrist_offset) < 2 * (sampled.sway[4] + limits_.joint_step_rad);
      const Joints at = robot.controller.to_controller(r.joints);
      for (int i = 0; i < kAxes && !near; ++i) {
        const double room = 2 * (sampled.sway[i] + limits_.joint_step_rad);
        near = std::abs(turn[i]) > kNearSpeed * robot.max_speed[i] || at[i] - robot.limits[i].min < room ||
               robot.limits[i].max - at[i] < room;
      }
      sampled.near_now = near;
    }
    // The margin at every sample, by the solve's Cholesky factorisation; the value itself
    // where it is within three margins, and at every eighth sample, for the report.
    const double margin = limits_.singularity_margin;
    // (At the eighth samples, only where it may be below the least so far.)
    if (!r.above_margin) {
      const double sigma = r.smallest_singular_value;
      // Below the margin: found where it first comes below, as short a step as it takes.
      if (sigma < margin && ds > finest) {
        ds /= 2;
        continue;
      }
      report.least_singular_value = std::min(report.least_singular_value, sigma);
      if (sigma < margin) {
        report.fault = make_fault(PathFaultKind::kSingular, next, target.p, -1, sigma, margin);
        return finish();
      }
    }
    if (std::signbit(r.joints[4] + wrist_offset) != wrist_side) {
      if (ds > finest) {  // where it flips
        ds /= 2;
        continue;
      }
      report.fault = make_fault(PathFaultKind::kWristFlip, next, target.p, 4, r.joints[4], -wrist_offset);
      return finish();
    }
    const double travel_before = course.travel, turn_before = course.turn;
    course.travel += (target.p - last_tip).norm();
    course.turn += turn_step;
    for (int i = 0; i < kAxes; ++i) {
      Course::Run& run = course.runs[i];
      if (dq[i] == 0) continue;
      const int direction = dq[i] > 0 ? 1 : -1;
      if (run.direction != direction) {
        if (run.direction != 0) {
          run.previous = std::abs(q_[i] - run.start);
          run.previous_start_travel = run.start_travel;
          run.previous_start_turn = run.start_turn;
        }
        run = {direction, q_[i], travel_before, turn_before, run.previous, run.previous_start_travel, run.previous_start_turn};
      }
      // A swing there and back that the torch's own turning over the same stretch does not
      // ask for: the wrap of a seam over an edge turns the wrist and back by as much as the
      // torch turns, a change of configuration by much more.
      const double back = std::abs(r.joints[i] - run.start);
      const double allowed = limits_.reversal_rad + (course.turn - run.previous_start_turn);
      if (run.previous > allowed && back > allowed &&
          course.travel - run.previous_start_travel < limits_.reversal_travel_mm) {
        report.fault = make_fault(PathFaultKind::kJointTurnsBack, next, target.p, i, back, limits_.reversal_travel_mm);
        return finish();
      }
    }
    last_tip = target.p;
    before_that = before;
    before.emplace(s, q_);
    accept(r.joints, target, dt);
    ++report.samples;
    advance(budgets);
    last_target = target;
    const double step_fraction = next - s;
    s = next;
    ds = std::min(straight && quarter == 0 ? kStretch * max_fraction_step : max_fraction_step, 2 * ds);
    if (quarter == 0) {
      // The joints' turn sets the step where it outruns the tip's travel: a joint step, or
      // kStretch of them where they ran straight.
      joint_step = straight ? kStretch * limits_.joint_step_rad : limits_.joint_step_rad;
      if (jump > 0) ds = std::min(ds, step_fraction * joint_step / jump);
    } else if (on_quarter(s) && static_cast<long>(std::round(quarter_at(s))) % 4 == 0) {
      // A crossing that ends a period sampled whole: its shape, and the step by its joints'
      // turn over the period rather than by the swing within it.
      if (sampled.start >= 0 && std::abs(s - sampled.start - period) < 1e-6 * period) {
        sampled.building[4] = q_ - sampled.start_q;
        if (std::all_of(sampled.building.begin() + 1, sampled.building.end(), [](const auto& q) { return q.has_value(); })) {
          sampled.shape = sampled.building;
          sampled.near = sampled.near_building || sampled.near_now;
          sampled.whole_at = s;
          sampled.sway.setZero();
          for (int p = 1; p <= 3; ++p) {
            sampled.sway = sampled.sway.cwiseMax((*sampled.shape[p] - (p / 4.0) * *sampled.shape[4]).cwiseAbs());
          }
          const double turned = sampled.shape[4]->cwiseAbs().maxCoeff();
          if (turned > 0) ds = std::min(ds, period * limits_.joint_step_rad / turned);
        }
      }
      sampled.start = s;
      sampled.start_q = q_;
      sampled.building = {};
      sampled.near_building = sampled.near_now;
    } else if (sampled.start >= 0 && on_quarter(s)) {
      const long phase = std::lround((s - sampled.start) / quarter);
      if (phase >= 1 && phase <= 3) sampled.building[phase] = q_ - sampled.start_q;
      sampled.near_building = sampled.near_building || sampled.near_now;
    }
  }
  const double clear = measured_clear_at(budgets, kAllGroups);
  if (!measure(report, last_target.p, 1, tip_may_touch, kAllGroups, &budgets)) {
    first_too_near(report, kAllGroups, tip_may_touch, clear, 1, finest, arm_on_path);
  }
  return finish();
}

MoveReport PathSimulator::linear_move(const Frame& to, double speed_mm_s, std::optional<Weave> weave, bool tip_may_touch,
                                      const Joints* taught) {
  const Frame from = tip();
  const Vec3 chord = to.p - from.p;
  const double length = chord.norm(), turn = rotation_angle(from.R, to.R);
  const double duration = std::max(length / speed_mm_s, turn / kOrientationSpeed_rad_s);
  if (!limits_.whole_path) return end_of_move(to, duration, tip_may_touch, taught);
  double step = 1;
  if (length > 0) step = std::min(step, limits_.step_mm / length);
  if (turn > 0) step = std::min(step, limits_.step_rad / turn);
  const Vec3 tangent = length > 0 ? Vec3(chord / length) : Vec3::Zero();
  const Slerp torch(from.R, to.R);
  auto pose_at = [&](double s, double t) {
    Frame f{torch.at(s), from.p + s * chord};
    if (weave) f.p += weave_offset(*weave, t, duration) * weave_side(tangent, f.R);
    return f;
  };
  return follow(pose_at, duration, turn, step, weave, speed_mm_s, 0, tip_may_touch);
}

MoveReport PathSimulator::circular_move(const Vec3& via, const Frame& to, double speed_mm_s, std::optional<Weave> weave,
                                        bool tip_may_touch, const Joints* taught) {
  const Frame from = tip();
  const Vec3 u = via - from.p, v = to.p - from.p, w = u.cross(v);
  if (w.squaredNorm() <= 1e-12 * u.squaredNorm() * v.squaredNorm() || w.squaredNorm() == 0) {
    MoveReport report;
    report.fault = make_fault(PathFaultKind::kDegenerateCircle, 0, from.p);
    return report;
  }
  const Vec3 center = from.p + (u.squaredNorm() * v.cross(w) + v.squaredNorm() * w.cross(u)) / (2 * w.squaredNorm());
  const Vec3 normal = w.normalized();
  const double radius = (from.p - center).norm();
  const Vec3 x_axis = (from.p - center) / radius, y_axis = normal.cross(x_axis);
  auto angle_to = [&](const Vec3& p) {
    const Vec3 r = p - center;
    const double a = std::atan2(r.dot(y_axis), r.dot(x_axis));
    return a < 0 ? a + 2 * kPi : a;
  };
  const double sweep = angle_to(to.p);  // via lies between 0 and it, by the normal's choice
  const double length = radius * sweep, turn = rotation_angle(from.R, to.R);
  const double duration = std::max(length / speed_mm_s, turn / kOrientationSpeed_rad_s);
  if (!limits_.whole_path) return end_of_move(to, duration, tip_may_touch, taught);
  double step = std::min(1.0, limits_.step_mm / length);
  if (turn > 0) step = std::min(step, limits_.step_rad / turn);
  const Slerp torch(from.R, to.R);
  auto pose_at = [&](double s, double t) {
    const double a = s * sweep;
    const Vec3 radial = std::cos(a) * x_axis + std::sin(a) * y_axis;
    Frame f{torch.at(s), s == 1 ? to.p : Vec3(center + radius * radial)};
    if (weave) f.p += weave_offset(*weave, t, duration) * weave_side(normal.cross(radial), f.R);
    return f;
  };
  const double speed = length / duration;
  return follow(pose_at, duration, turn, step, weave, speed_mm_s, speed * speed / radius / 8, tip_may_touch);
}

MoveReport PathSimulator::touch(const Vec3& direction, double speed_mm_s, double search_mm) {
  const Frame from = tip();
  double nearest = kInfinity;
  const Obstacle* plate = nullptr;
  for (const Obstacle& o : plates_) {
    const std::optional<double> d = ray_entry(o.box, from.p, direction);
    if (d && *d < nearest) {
      nearest = *d;
      plate = &o;
    }
  }
  MoveReport report;
  if (plate != nullptr && strictly_inside(plate->box, from.p)) {
    report.fault = make_fault(PathFaultKind::kTouchStartsInside, 0, from.p, -1, 0, search_mm);
    report.fault->contact.other = plate->name;
    return report;
  }
  if (plate == nullptr || nearest > search_mm) {
    report.fault = make_fault(PathFaultKind::kTouchMissed, 1, from.p, -1, nearest, search_mm);
    if (plate != nullptr) report.fault->contact.other = plate->name;
    return report;
  }
  report = linear_move({from.R, from.p + nearest * direction}, speed_mm_s, std::nullopt, true);
  report.touch_travel_mm = nearest;
  return report;
}

}  // namespace weldc
