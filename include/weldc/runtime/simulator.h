// The motion between teaching points, as a controller makes it, checked along the whole path:
// joint moves interpolated in the joints, linear and circular moves of the tip solved by the
// IK at every sample (seeded with the sample before, so the arm never jumps to another
// branch), weaving as a side offset, touches cast until they meet a plate. At every sample the
// joints are checked against their limits and speeds, the Jacobian against the singularity
// margin, the joints' course against a change of configuration; the clearance is measured
// often enough that no collision falls between two samples (conservative advancement: the next
// measure comes before the arm can have moved as far as the last one said it was clear).
// Knows nothing of the language: the compiler drives it instruction by instruction.
#pragma once

#include <algorithm>
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "weldc/runtime/clearance.h"
#include "weldc/runtime/ik.h"
#include "weldc/runtime/kinematics.h"
#include "weldc/runtime/placement.h"
#include "weldc/runtime/thresholds.h"

namespace weldc {

struct SimulationLimits {
  // Every solid keeps this far from the plates and from the robot's other parts; the torch's
  // tip zone may touch the plates while touch-sensing or welding.
  double clearance_mm = 5;
  // What the tip zone keeps from the plates the rest of the time: it may come near (the wire
  // at a seam's start, 3 mm off its walls) but must not touch.
  double tip_zone_clearance_mm = 1;
  // How much nearer than `clearance_mm` the arm may come between two measures unnoticed: the
  // step between measures is chosen so that it cannot come nearer.
  double clearance_tolerance_mm = 0.5;
  // The smallest singular value of the scaled Jacobian (runtime/ik.h) the path keeps above.
  double singularity_margin = thresholds::kRetargetMargin;
  // A joint that turns back by more than `reversal_rad` after turning one way by as much,
  // within `reversal_travel_mm` of tip travel, is the arm changing its configuration; where
  // the torch turns over that stretch, the joint may swing by that much more.
  double reversal_rad = deg(20);
  double reversal_travel_mm = 50;
  // Sampling: the most the tip travels (mm), the torch or a joint turns (rad), between two
  // samples; where the joints turn faster than the tip travels, they set the step. Where the
  // joints run straight, far from a fault, a line's samples may be four times as far apart
  // (PathSimulator::follow: each such sample tested for it). A weave is
  // sampled a period at a time at its crossings of the seam and at its extremes, where its
  // offset and its rate are largest, and jumps whole periods between as far as the step
  // allows, except where a fault may be near (PathSimulator::follow).
  double step_mm = 8;
  double step_rad = deg(1);
  double joint_step_rad = deg(1);
  // The most periods a weave may swing in one move: each is four samples, and a move past this
  // (a speed or a frequency off by powers of ten: a real weld swings a few hundred times) is
  // refused rather than followed for as long as it takes.
  double most_weave_periods = 10000;
  // False: each move is checked only where it ends (the touches still cast), with no joint
  // speed or path check. What the placement tolerance check runs, many times per job.
  bool whole_path = true;
};

// Weaving: a sinusoidal offset of the tip across the seam (perpendicular to the travel and to
// the torch's axis), `width_mm` from side to side, at `frequency_hz`.
struct Weave {
  double width_mm = 0;
  double frequency_hz = 0;
};

enum class PathFaultKind {
  kUnreachable,          // the IK finds no pose on the path (out of reach, stopped short)
  kJointLimit,           // a joint would go beyond its range
  kJointSpeed,           // a joint would turn faster than its speed limit
  kSingular,             // the path comes nearer a singularity than the margin
  kWristFlip,            // joint 5 crosses its zero: the wrist changes side
  kJointTurnsBack,       // a joint swings one way and back within a short tip travel
  kJointJump,            // the IK's answer jumps between two samples however short
  kCollision,            // a solid nearer than the clearance to a plate or another part
  kTouchMissed,          // a touch finds no plate within its search length
  kTouchStartsInside,    // a touch starts inside a plate
  kDegenerateCircle,     // a circle's three points are in line or coincide
  kWeaveTooLong,         // a weave swings more periods in one move than the simulation follows
};

// What stops a move, where, and by how much.
struct PathFault {
  PathFaultKind kind = PathFaultKind::kUnreachable;
  double fraction = 0;     // how far along the move, 0 to 1
  Vec3 tip = Vec3::Zero();  // where the tip is (or was to be) there, in [W]
  int joint = -1;          // 0-based, for the joint faults
  double value = 0;        // rad, rad/s, the singular value, mm (clearance, touch distance), periods
  double limit = 0;        // what `value` is held against, in the same unit
  double slower_mm_s = 0;  // kJointSpeed: the tip speed at which the joint keeps its limit
  Clearance contact;       // kCollision: the pair
  // One line for a person: "joint 4 needs 412.3 deg/s, above its limit 360 deg/s: ..."
  std::string describe() const;
};

// One sample of the simulated motion: what the view animates and the tests compare to FK.
struct PathSample {
  double time_s = 0;  // since the start of the job
  Joints joints;
  Frame tip;  // the pose the sample was solved for, in [W]
};

struct MoveReport {
  double seconds = 0;
  int samples = 0;
  // The least clearance measured along the move, where the tip was then, how far along.
  Clearance nearest;
  Vec3 nearest_tip = Vec3::Zero();
  double nearest_fraction = 0;
  double least_singular_value = std::numeric_limits<double>::infinity();
  double touch_travel_mm = 0;  // a touch: how far it went to meet the plate
  std::optional<PathFault> fault;
  bool ok() const { return !fault; }
};

// What the bound of the motion conservative advancement steps by is taken from, where the arm
// is: [k][i], how far the solids of link k + 1 (link 6: and the torch's) are from joint i's axis
// (0-based) at the configuration whose frames (Kinematics::frames) are given, for the joints that move the groups of `groups` (the pairs
// moved apart by joints lo+1 .. hi: joints lo .. hi - 1 of link hi; the others 0). `from_base`:
// how far each link's solids are from the base's origin; `from_tip`: those links' from the tip,
// and their rows' joints beyond them too (hi .. 5), what motion_from_tip takes.
using Levers = std::array<Joints, kAxes>;
Levers levers_at(const Kinematics& robot, const std::array<Frame, kAxes + 2>& frames, GroupSet groups,
                 Joints* from_base = nullptr, Joints* from_tip = nullptr);
// How far any point of link `hi`'s solids (6: and the torch's) can move relative to link `lo`
// (0: the base) when the joints change by at most `e` from where `lever` (its row of Levers)
// was taken.
double levered_motion(const Joints& lever, const Joints& e, int lo, int hi);
// How far any point of link `link`'s solids (6: and the torch's) can move in [W] when the joints
// beyond it change by at most `e`, the tip moves by `tip_mm` and the torch turns by `turn_rad`
// from where `lever` (its row of Levers) and `from_tip_mm` were taken: a line's bound, where the
// tip's motion is known and the wrist's joints turn more than the arm's.
double motion_from_tip(const Joints& lever, double from_tip_mm, const Joints& e, int link, double tip_mm,
                       double turn_rad);

// Where a move started or ended on the whole path's run, as a run of the same job with the
// robot displaced (the placement tolerance) compares its own: the arm, and how far each group of
// its solids was from the plates and from itself.
struct MoveEnd {
  Frame base;  // the robot's [W]_T_base
  Joints q;
  Frame tip;
  SplitClearance split;
  // [k][i]: how far the solids of link k + 1 (link 6: and the torch's) are from joint i's axis,
  // and (from_base) from the base's origin, (from_tip) from the tip (Levers, levers_at).
  std::array<Joints, kAxes> levers;
  Joints from_base;
  Joints from_tip;
};

class PathSimulator {
 public:
  PathSimulator(const Kinematics& robot, std::vector<Obstacle> plates, SimulationLimits limits = {});

  // Puts the arm at `q` without a move: where a job starts.
  void place(const Joints& q);
  bool placed() const { return placed_; }
  const Joints& joints() const { return q_; }
  const Frame& tip() const {
    if (!tip_of_q_) tip_of_q_ = robot_.tip(q_);
    return *tip_of_q_;
  }
  const Kinematics& robot() const { return robot_; }

  // Synchronous joint interpolation, every joint at `fraction` of its speed or slower.
  MoveReport joint_move(const Joints& to, double fraction);
  // The same, timed by the tip's chord at `speed_mm_s`, no joint faster than its limit.
  MoveReport joint_move_at(const Joints& to, double speed_mm_s);
  // The tip along a straight line, the torch's orientation slerped from where it is to `to`.
  // `taught`: the joints `to` stands for, where it is a teaching point (the controller ends the
  // move at them).
  MoveReport linear_move(const Frame& to, double speed_mm_s, std::optional<Weave> weave, bool tip_may_touch,
                         const Joints* taught = nullptr);
  // The tip along the circle from where it is through `via` to `to`'s position.
  MoveReport circular_move(const Vec3& via, const Frame& to, double speed_mm_s, std::optional<Weave> weave,
                           bool tip_may_touch, const Joints* taught = nullptr);
  // Touch-sensing: the tip along `direction` (a unit vector) until it meets a plate, if one
  // lies within `search_mm`; the arm stops there, the tip in contact.
  MoveReport touch(const Vec3& direction, double speed_mm_s, double search_mm);

  // Where every accepted sample goes from now on (none: not kept).
  void record(std::vector<PathSample>* trace) { trace_ = trace; }
  // A whole path's run: where each of its moves starts and ends goes to `ends`, in order.
  void keep_ends(std::vector<MoveEnd>* ends) { kept_ends_ = ends; }
  // A run checking the moves' ends only, of the job whose whole path `ends` kept (its robot
  // displaced): a move's end is not measured where the one it corresponds to was clear by more
  // than any solid can have moved between the two (the base's displacement, the joints'
  // difference, the torch's; the torch's solids toward the plate each faced, a link by the
  // tip's motion and the joints' beyond it where that is less), and measured where it was not.
  void compare_to(const std::vector<MoveEnd>* ends);
  // Such a run's solves where moves end start from what `seeds` predicts from the runs
  // before (where it predicts, and where the answer is near it), and give it their answers.
  void seed_by(DisplacedSeeds* seeds) { seeds_ = seeds; }

 private:
  struct Course;  // the per-move state of the sampling loop
  template <typename PoseAt>
  // `path_bend_mm_s2`: an eighth of the seam's largest acceleration (a circle's), so that it
  // times dt^2 bounds how far the seam strays from a sample's chord (the weave's is added);
  // `turn_rad`: how far the torch turns over the move, at a constant rate (slerped);
  // `weave`: its quarter periods are the samples of the periods sampled.
  MoveReport follow(PoseAt pose_at, double duration_s, double turn_rad, double max_fraction_step,
                    const std::optional<Weave>& weave, double speed_mm_s, double path_bend_mm_s2, bool tip_may_touch);
  // A run checking the moves' ends only (SimulationLimits::whole_path false): the move's start,
  // then its end, `end`, solved from the whole path's or the seeds' joints there (`taught`: the
  // joints it stands for, a teaching point's).
  MoveReport end_of_move(const Frame& end, double duration_s, bool tip_may_touch, const Joints* taught);
  MoveReport interpolate_joints(const Joints& to, double duration_s);
  // How far the parts can have moved since a measure: each joint's farthest from where it was
  // then, the tip's farthest (with its path's bend between samples), and the torch's turning
  // since. Farthest, not the sum of the steps: a weave swings the joints to and fro.
  struct Excursion {
    Joints joints = Joints::Zero();
    double tip_mm = 0;
    double turn_rad = 0;
  };
  // Where some groups were last measured, and how far the parts have moved since.
  struct Origin {
    Joints q;
    Vec3 tip;
    double fraction;  // along the move
    Excursion excursion;  // up to the last sample taken
    Excursion reached;    // with the sample being tried
    bool fresh = true;    // no sample taken since
  };
  // How far the parts may move before each group of SplitClearance (clearance_groups) must be
  // measured again: the torch's parts and its tip zone against the plates by the tip's motion
  // toward each plate and the torch's turning along a line or a circle, by the joints' (as link
  // 6's solids against the plates) in a joint move; every other pair by its joints'. Each group keeps the origin it was
  // measured at: the pairs near the plates while welding are measured often, the arm's own pairs
  // rarely, and a measure takes only the groups whose budget ran out.
  struct Budgets {
    std::array<double, clearance_groups::kCount> mm;
    std::array<double, clearance_groups::kCount> reach_mm{};  // the torch's groups: the farthest their points are from the tip
    std::array<int, clearance_groups::kCount> origin{};
    GroupSet live = 0;  // the groups with a budget (the others have no pairs, or none measured)
    // The pairs moved apart by joints: [g][i], how far the solids of the group's outer link are
    // from joint i's axis (0-based) at the group's origin (the torch's groups: link 6's and the
    // torch's solids).
    std::array<Joints, clearance_groups::kCount> lever;
    // The pairs moved apart by joints along a line: how far the outer link's solids are from the
    // tip, and the levers of the inner link (lo >= 1) from the base, at the group's origin; the
    // group's motion is then at most the outer link's in [W] (motion_from_tip) and the inner's.
    std::array<double, clearance_groups::kCount> from_tip{};
    std::array<Joints, clearance_groups::kCount> inner_lever;
    std::vector<Origin> origins;
    // The torch's groups' facings (SplitClearance::facings) where they were last measured, and
    // how far the tip has moved toward each facing's plate since: up to the last sample taken,
    // and with the sample being tried. Used where the tip runs along a line or a circle.
    std::vector<SplitClearance::Facing> facings;
    std::vector<double> toward, toward_reached;
    bool joint_move = false;  // no pair bounded from the tip, which runs along no chord
  };
  // A line's or a circle's sample tried: the chord its tip runs along from the last sample, and
  // how far the path strays from it.
  struct Chord {
    Vec3 from, to;
    double bend_mm;
  };
  // Each origin's excursion extended by the sample tried (`reach(origin)`: its `reached`), and
  // by what factor every group stays within its budget (below 1: the step is too long, and
  // about that much shorter would fit); `stale`: the groups short of room measured before the
  // last sample taken. With `chord` the torch's groups are bounded by their facings: by how far
  // the tip moves toward each plate.
  template <typename Reach>
  double room(Budgets& budgets, Reach reach, const Chord* chord, GroupSet* stale) const;
  // The sample tried is taken: every origin's excursion is what it reached.
  static void advance(Budgets& budgets);
  // The budgets of `groups` from what `split` measured of them at `q` (`levers` there), the tip
  // at `tip`.
  void set_budgets(const SplitClearance& split, const Levers& levers, const Joints& from_tip, const Joints& q,
                   const Vec3& tip, double fraction, GroupSet groups, Budgets* budgets) const;
  // The move's nearest pair and its fault (false) from what a measure found, `fraction` along,
  // the tip at `tip`.
  bool report_measured(MoveReport& report, const SplitClearance& split, double fraction, const Vec3& tip) const;
  // The earliest fraction of the move where `groups` were last measured (clear).
  static double measured_clear_at(const Budgets& budgets, GroupSet groups);
  // A measure of `groups` found the arm nearer than the clearance `too_near` along: the fault
  // where it first comes that near after `clear` (where they measured clear), found by halving
  // to `finest`, the arm's joints at a fraction given by `arm_at` (none: it cannot tell).
  // Where it first comes that near, not where a measure happened to find it: the value reported
  // is the clearance's as it crosses, whatever the sampling.
  template <typename ArmAt>
  void first_too_near(MoveReport& report, GroupSet groups, bool tip_may_touch, double clear, double too_near, double finest,
                      ArmAt arm_at) const;
  // Measures `groups` where the arm is (its origin's tip at `tip`, the sample's target): their
  // budgets from there, the move's nearest pair and its fault (false) from what they measure.
  bool measure(MoveReport& report, const Vec3& tip, double fraction, bool tip_may_touch, GroupSet groups, Budgets* budgets);
  void accept(const Joints& q, const Frame& tip, double dt);
  // The same where the tip is where the joints put it (a joint move's samples).
  void accept(const Joints& q, double dt);

  Kinematics robot_;
  std::vector<Obstacle> plates_;
  SimulationLimits limits_;
  bool has_solids_ = false;
  struct LastMeasure {
    Joints q;
    bool tip_may_touch;
    ExactBelow exact;
    GroupSet groups;  // what was measured
    SplitClearance split;
  };
  std::optional<LastMeasure> last_measure_;
  // A run checking the moves' ends only: the arm and tip zone its last end was checked with.
  std::optional<std::pair<Joints, bool>> end_checked_;
  // The groups the arm where it is is not proven clear of by `end`, the compared run's measure
  // there.
  GroupSet unproven_by(const MoveEnd& end, bool tip_may_touch) const;
  std::vector<MoveEnd>* kept_ends_ = nullptr;
  const std::vector<MoveEnd>* compared_ends_ = nullptr;
  DisplacedSeeds* seeds_ = nullptr;
  // How far the base stands from where the compared run's stood: its offset, mm, and its turn.
  double base_offset_mm_ = 0, base_turn_rad_ = 0;
  size_t ends_seen_ = 0;  // the measures at a move's start or end so far
  IkOptions ik_;
  Joints q_ = Joints::Zero();
  mutable std::optional<Frame> tip_of_q_;  // robot_.tip(q_), once asked for
  bool placed_ = false;
  double time_s_ = 0;
  std::vector<PathSample>* trace_ = nullptr;
};

}  // namespace weldc
