// What `weldc compile` makes of a standard program and of one section: the program lowered
// to plain numbers once (the same for every section of its type), and the job of one
// section (its teaching points retargeted). Back-ends read these and nothing else, so a
// back-end never sees the syntax tree or evaluates an expression.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "compiler/source.h"
#include "runtime/frame.h"
#include "runtime/robot_model.h"

namespace weldc::job {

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
  std::string target;
  Speed speed;
  int pl = 0;
};
// A linear move; while weaving, at the active condition's speed.
struct MoveL {
  std::string target;
  std::optional<Speed> speed;  // empty: weaving
  int pl = 0;
};
struct MoveC {
  std::string via, target;
  std::optional<Speed> speed;  // empty: weaving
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
  std::string result;
};
struct GetP {
  std::string result;
};
struct ArcOn {
  int condition = 0;  // index into Program::conditions
};
struct ArcOff {
  int end = 1;
};
using Op = std::variant<Home, MoveJ, MoveL, MoveC, IMov, Touch, GetP, ArcOn, ArcOff>;

// A teaching point of the standard program as taught.
struct TaughtPoint {
  std::string name;
  std::string hpoint;  // empty: fixed
  Joints joints;       // rad, as taught on the taught-on robot
  Frame tip;           // their forward kinematics there: the torch pose to keep
  Span span;           // of its name in the program, for messages
};

struct Program {
  std::string name;
  std::string section_type;
  std::string taught_on;
  std::vector<TaughtPoint> teach;
  std::vector<Condition> conditions;
  std::vector<Op> ops;
  std::vector<Span> op_spans;  // of each op's instruction
};

// A teaching point of one section's job.
struct Point {
  std::string name;
  bool retargeted = false;
  Frame tip;     // the torch tip in [W] on the section's robot system
  Joints joints;  // rad
};

struct Job {
  std::string block;
  std::string section;
  std::string robot;  // the robot system
  const RobotModel* model = nullptr;  // its model: limits, encoders
  const Program* program = nullptr;
  std::vector<Point> points;  // in the program's teach order
  double estimated_cycle_s = 0;
  double arc_time_s = 0;
};

}  // namespace weldc::job
