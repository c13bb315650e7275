// A six-axis arm as the paper models it: Hayati-modified DH links, joint
// limits and speeds, and the base and tool transforms. A robot model (nominal values) and
// a robot system (one calibrated machine) are both a RobotModel; they differ in their
// numbers only.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "weldc/runtime/frame.h"
#include "weldc/runtime/geometry.h"

namespace weldc {

constexpr int kAxes = 6;
using Joints = Eigen::Matrix<double, kAxes, 1>;

// A_i = Rotz(theta_i + dtheta) * Trans(a, 0, d) * Rotx(alpha) * Roty(beta)   (eq. 3)
struct HayatiLink {
  double dtheta = 0;  // rad, joint zero offset
  double a = 0;       // mm
  double d = 0;       // mm
  double alpha = 0;   // rad, twist about the new x
  double beta = 0;    // rad, twist about the new y: the Hayati parameter for parallel axes
};

struct JointRange {
  double min = 0;  // rad
  double max = 0;  // rad
  bool contains(double q) const { return q >= min && q <= max; }
};

// How the robot's controller counts its joints, on its pendant and in its job files: each
// controller value an affine function of the model's joint angles, c = gain * q + offset
// (rad). The identity where the controller counts as the model does (mini6); a sign where an
// axis turns the other way, an offset where its zero is elsewhere, and a coupling where the
// controller measures a joint against another link than the model (FANUC's J3 against the
// floor, not the upper arm: c3 = -q3 - q2 for the M-10iA). Invertible by construction.
class JointConvention {
 public:
  using Gain = Eigen::Matrix<double, kAxes, kAxes>;
  JointConvention() = default;
  // Null when `gain` is singular: no controller values would say where the arm is.
  static std::optional<JointConvention> make(const Gain& gain, const Joints& offset);

  Joints to_controller(const Joints& q) const { return identity_ ? q : Joints(gain_ * q + offset_); }
  Joints to_model(const Joints& c) const { return identity_ ? c : Joints(inverse_ * (c - offset_)); }
  // How far the controller values move when the model's move by `dq`.
  Joints to_controller_change(const Joints& dq) const { return identity_ ? dq : Joints(gain_ * dq); }
  // One controller value: joint i's (0-based).
  double controller_value(const Joints& q, int i) const {
    return identity_ ? q[i] : gain_.row(i).dot(q) + offset_[i];
  }
  // How a controller value moves with a model joint: d c / d q, and its inverse.
  const Gain& gain() const { return gain_; }
  const Gain& inverse() const { return inverse_; }
  const Joints& offset() const { return offset_; }
  bool identity() const { return identity_; }

 private:
  Gain gain_ = Gain::Identity();
  Gain inverse_ = Gain::Identity();
  Joints offset_ = Joints::Zero();
  bool identity_ = true;
};

// The robot's solids, for clearance and collisions: capsules per link in that link's frame
// (the frame after A_i), the torch's in the tool frame [E] (the tip at its origin), the
// cart's body and datum bars as boxes in the base frame [R]. Empty where a file gives none.
struct ArmVolume {
  std::array<std::vector<Capsule>, kAxes> links;
  std::vector<Capsule> torch;
  // The torch's last millimetres (the wire's stick-out and the contact tip): within this
  // distance of the tip it may touch a plate while touch-sensing or welding.
  double tip_zone_mm = 0;
  std::vector<Box> cart;
};

struct RobotModel {
  std::string name;
  // The robot model it is: its own name for a model, the model it calibrates for a system. A
  // program taught on one model is carried to an arm of another by the torch's poses.
  std::string model;
  std::array<HayatiLink, kAxes> links;
  // How its controller counts the joints; `limits` are of the controller's values, as its
  // data sheet and its pendant give them.
  JointConvention controller;
  std::array<JointRange, kAxes> limits;
  std::array<double, kAxes> max_speed{};  // rad/s
  XyzZyx base;  // W_T_R   (eq. 1)
  XyzZyx tool;  // F_T_E   (eq. 2): in the flange frame [F], frame 6 unless `flange` says otherwise
  // For an arm described by its joints' origins and axes (an imported URDF), where the links'
  // own frames sit: frame 0 in the base frame [R] (R_T_0, `mount`: joint 1's axis is frame 0's
  // z) and the flange frame [F] in frame 6 (6_T_F, `flange`). Both the identity for an arm
  // written in links: W_T_E = W_T_R * R_T_0 * A_1 ... A_6 * 6_T_F * F_T_E.
  XyzZyx mount;
  XyzZyx flange;
  ArmVolume volume;
  // The controller's home positions by number (`home 1` in a program): the joints.
  std::map<int, Joints> homes;
};

// Joints from degrees, in the order j1..j6.
Joints joints_deg(double j1, double j2, double j3, double j4, double j5, double j6);

// The first joint (0-based) whose controller value is outside its range, if any; `q` the
// model's joint angles.
std::optional<int> joint_outside_limits(const RobotModel& robot, const Joints& q);

// The model joint angles in the middle of every joint's range.
Joints middle_of_ranges(const RobotModel& robot);

// The values model joint `i` may take with the others held at `q`, every controller value
// within its range (empty, min > max, where none does).
JointRange model_range(const RobotModel& robot, const Joints& q, int i);

}  // namespace weldc
