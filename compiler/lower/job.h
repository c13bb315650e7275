// What `weldc compile` makes of a standard program and of one section: the program lowered
// to plain numbers once (the same for every section of its type), and the job of one
// section (its teaching points retargeted). Back-ends read these and nothing else, so a
// back-end never sees the syntax tree, evaluates an expression, resolves a name or tracks
// the arc: every instruction says where it goes, at what speed in mm/s, and with which
// welding condition the arc is on while it runs. A back-end only formats.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "compiler/front/source.h"
#include "weldc/runtime/clearance.h"
#include "weldc/runtime/frame.h"
#include "weldc/runtime/robot_model.h"

namespace weldc::job {

// A teaching point of the program: an index into Program::teach and Job::points.
struct TeachRef {
  int index = 0;
  friend bool operator==(const TeachRef&, const TeachRef&) = default;
};
// A position variable (P30), set on the controller by a touch or a get-position.
struct Variable {
  int number = 0;
  friend bool operator==(const Variable&, const Variable&) = default;
};
// Where a move goes: resolved once, when the program is lowered.
using Target = std::variant<TeachRef, Variable>;

// A move's speed: mm/s, or a fraction of the robot's joint speeds (20 % = 0.2).
struct Speed {
  double value = 0;
  bool percent = false;
};

// A welding condition: the controller's condition number and what the program says of it.
struct Condition {
  std::string name;
  int number = 1;  // `file = n`, else its place among the program's conditions, from 1
  std::optional<double> current_a, voltage_v, speed_mm_s, weave_width_mm, weave_frequency_hz;
};

struct Home {
  int number = 1;
  Speed speed;
};
struct MoveJ {
  Target target;
  Speed speed;
  int pl = 0;
};
// A linear move. A weaving one runs at its condition's welding speed, resolved into `speed`.
struct MoveL {
  Target target;
  Speed speed;
  bool weave = false;
  int pl = 0;
};
struct MoveC {
  Target via, target;
  Speed speed;
  bool weave = false;
};
struct IMov {
  Eigen::Vector3d offset_mm;
  Speed speed;
};
struct Touch {
  int axis = 0;  // 0 x, 1 y, 2 z
  int sign = 1;  // +1 or -1
  Speed speed;
  double within_mm = 0;
  Variable result;
  // The unit vector it searches along, in [W].
  Eigen::Vector3d direction() const {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d[axis] = sign;
    return d;
  }
};
struct GetP {
  Variable result;
};
struct ArcOn {
  int condition = 0;  // index into Program::conditions
};
struct ArcOff {
  int end = 1;
};
using Op = std::variant<Home, MoveJ, MoveL, MoveC, IMov, Touch, GetP, ArcOn, ArcOff>;

// One instruction with the state it runs in.
struct Instruction {
  Op op;
  // The condition (index into Program::conditions) the arc is on with while this runs;
  // for `arc on` the one it switches on, for `arc off` the one it switches off.
  std::optional<int> arc;
  Span span;  // of the instruction in the program, for messages
  int line = 0;  // where it starts in the program's file, for reports without a caret
};

// A teaching point of the standard program as taught.
struct TaughtPoint {
  std::string name;
  std::string hpoint;  // empty: fixed
  Joints joints;       // rad, the taught-on robot's model joints (the program writes its controller's)
  Frame tip;           // their forward kinematics there: the torch pose to keep
  double wrist_angle = 0;  // joint 5's link angle there (its joint plus dtheta): the wrist's side
  Span span;           // of its name in the program, for messages
  // The joints it was taught at on arms of other models (`teach on MODEL`), by model: the
  // model's joints, used on that model's systems instead of carrying the torch pose.
  std::map<std::string, Joints> on_arms;
};

struct Program {
  std::string name;
  std::string section_type;
  std::string taught_on;
  std::string taught_on_model;  // the robot model taught_on is (itself, or the model it calibrates)
  std::vector<TaughtPoint> teach;
  std::vector<Condition> conditions;
  std::vector<Instruction> body;
};

// "P30": a variable's name as the program and the reference format write it.
std::string variable_name(Variable v);
// The name of a target: the teaching point's, or the variable's.
std::string target_name(const Program& program, const Target& target);

// An instruction as the program writes it, short: "movel T03", "touch -z", "home 1".
std::string describe(const Program& program, const Instruction& in);

// A teaching point of one section's job.
struct Point {
  std::string name;
  bool retargeted = false;
  Frame tip;     // the torch tip in [W] on the section's robot system
  Joints joints;  // rad, the model's: a back-end writes the controller's (Controller::convention)
  // How the tip moves with each joint there (mm/rad): what a back-end that rounds the
  // joints needs to round them where the tip moves least (round_for_tip in backend.h).
  Eigen::Matrix<double, 3, kAxes> tip_jacobian = Eigen::Matrix<double, 3, kAxes>::Zero();
};

// What the job's robot system says of its controller.
struct Controller {
  // How the controller counts the joints, and their ranges in its values (rad).
  JointConvention convention;
  std::array<JointRange, kAxes> limits{};
  // Encoder pulses per degree of each controller value (signed; 0: not known) and at its zero.
  std::array<double, kAxes> pulses_per_degree{};
  std::array<double, kAxes> zero_pulse{};
  double tip_tolerance_mm = 0.05;  // how far the written joints may put the tip from the target
  int tool_frame = 1;  // the controller's tool that holds the torch
  // The user frame a job defines as the section's frame [W] and runs its touches, incremental
  // moves and stored positions in: its number, and [W] in the robot's base frame [R] (the
  // inverse of the calibrated base W_T_R). A back-end writes it as its controller defines a
  // frame, so that a direction along [W]'s axes is one along the frame's (docs/backends.md).
  int user_frame = 1;
  Frame section_in_base;
  // What a format that moves by speeds and accelerations of its own needs (URScript): each
  // joint's top speed (rad/s), the torch's tip in the flange frame (6_T_E, calibrated), and the
  // names of the cell's functions by purpose (arc_on, arc_off, touch, weave, home) and the
  // I/O given to them (arc_output, touch_input).
  std::array<double, kAxes> max_speed{};
  Frame tool;
  std::map<std::string, std::string> calls;
  std::map<std::string, int> io;
};

// What the path simulation of a job found (compiler/lower/simulate_job.h).
struct Simulation {
  double cycle_s = 0;     // the simulated motion's time, joint-speed saturation included
  double arc_time_s = 0;  // of it, with the arc on
  int samples = 0;
  Clearance nearest;         // the least clearance along the whole job
  std::string nearest_at;    // the move and how far along it: "movel T03 (line 54), 40% along"
  Vec3 nearest_tip = Vec3::Zero();
  double least_singular_value = 0;  // of the Cartesian moves
  std::string placement;     // "robust", "fails: ...", or empty when not checked
};

struct Job {
  std::string block;
  std::string section;
  // The name its files take in its robot system's folder, less each format's extension: the
  // build chooses it (compiler/build/names.h), a back-end appends its extension.
  std::string file_stem;
  std::string robot;  // the robot system
  Controller controller;
  const Program* program = nullptr;
  std::vector<Point> points;  // in the program's teach order
  double estimated_cycle_s = 0;  // the walk's estimate, from the distances and speeds
  double arc_time_s = 0;
  std::optional<Simulation> simulation;  // none: not simulated (--no-simulate)
  // The RMS tip error (1 sigma, mm) its robot system's calibration predicts at the retargeted
  // points; none for a system without a calibration's covariance.
  std::optional<double> predicted_tip_error_mm;
};

}  // namespace weldc::job
