// Forward kinematics and the geometric Jacobian of a RobotModel (the seed paper's eq. 4; docs/kinematics.md):
//   W_T_E = W_T_R * A_1(q_1) * ... * A_6(q_6) * 6_T_E
#pragma once

#include <array>

#include <Eigen/Core>

#include "weldc/runtime/frame.h"
#include "weldc/runtime/robot_model.h"

namespace weldc {

// Rows: linear velocity of the torch tip (mm/rad), then angular velocity (rad/rad), both
// in [W]; column i is joint i.
using Jacobian = Eigen::Matrix<double, 6, kAxes>;

// Where each joint's axis lies for one configuration, in [W]: what a Jacobian is made of.
struct JointAxes {
  std::array<Vec3, kAxes> axis;    // unit direction
  std::array<Vec3, kAxes> origin;  // a point on it
};

// The geometric Jacobian of `point` (in [W]) from the axes, its position rows multiplied by
// `position_scale`.
Jacobian jacobian_of(const JointAxes& axes, const Vec3& point, double position_scale = 1);

// The cosines and sines of the six link angles theta_i = q_i + dtheta_i of a configuration:
// the only transcendental part of forward kinematics.
struct LinkAngles {
  Joints q = Joints::Zero();  // the configuration they belong to
  std::array<double, kAxes> cos{}, sin{};
};

// The cosines and sines of a configuration's joint values alone, without a robot's zero
// offsets: what stays the same for a touch while a calibration changes the offsets.
struct JointSines {
  Joints q = Joints::Zero();
  std::array<double, kAxes> cos{}, sin{};
};
JointSines joint_sines(const Joints& q);

// The arm's own length scale (the sum of its links' offsets, mm): what turns an angle into
// a length where the two are weighed together, in the IK's error and the calibration's.
double arm_length(const RobotModel& robot);

class Kinematics {
 public:
  explicit Kinematics(RobotModel robot);

  const RobotModel& robot() const { return robot_; }
  // The same robot with its base at `base` (W_T_R): a cart set elsewhere, without copying the
  // rest of its model.
  void set_base(const XyzZyx& base);

  // The torch tip [E] in [W].
  Frame tip(const Joints& q) const;

  // [W]-frames of the base (index 0) and of links 1..6 (index i = after A_i), then the
  // tip (index 7).
  std::array<Frame, kAxes + 2> frames(const Joints& q) const;
  std::array<Frame, kAxes + 2> frames(const LinkAngles& angles) const;

  // The analytic geometric Jacobian at the torch tip, in [W].
  Jacobian jacobian(const Joints& q) const;

  // Tip and Jacobian from one pass over the chain.
  void tip_and_jacobian(const Joints& q, Frame* tip, Jacobian* J) const;

  // The flange [6] in [W], and the Jacobian of the flange's origin: what the inverse
  // kinematics iterates on (the paper solves t_6(p, theta) = R_T_6, eq. 20).
  Frame flange(const Joints& q) const;
  // The flange, noting the joint axes on the way (for a Jacobian at no further cost).
  Frame flange(const Joints& q, JointAxes* axes) const;
  Frame flange(const LinkAngles& angles, JointAxes* axes) const;

  LinkAngles link_angles(const Joints& q) const;
  // The same within a unit in the last place, for half the instructions of the library's
  // sines and cosines: each angle advanced by the series from the nearest multiple of
  // pi / 128, whose sines are tabled. For a configuration nothing near is known of, as an
  // IK's seed.
  LinkAngles link_angles_from_grid(const Joints& q) const;
  // The same, reusing the angles of a nearby configuration: where no joint moved more than
  // kAdvanceLimit_rad, each is advanced by the angle-addition formulas, with its step's sine
  // and cosine from their series (to as many terms as the largest step needs for 2e-20),
  // which costs less than a fresh sine and cosine. Each advance rounds once more (about
  // 1e-16): a chain of a few hundred steps stays far below what a micrometre or a nanoradian
  // needs.
  LinkAngles link_angles(const Joints& q, const LinkAngles& near) const;
  static constexpr double kAdvanceLimit_rad = 0.5;
  // The same from the joints' own sines and cosines, turned by this robot's zero offsets
  // (angle addition: no sine or cosine computed).
  LinkAngles link_angles(const JointSines& joints) const;
  void flange_and_jacobian(const Joints& q, Frame* flange, Jacobian* J) const;

  // W_T_0: the base and the mount (where frame 0 sits on the base).
  const Frame& base() const { return base_; }
  // W_T_R and 6_T_F alone: the base without the mount, the flange frame without the tool.
  const Frame& placement() const { return placement_; }
  const Frame& flange_frame() const { return flange_; }
  // 6_T_E: the flange frame and the tool in it.
  const Frame& tool() const { return tool_; }
  // Trans(a, 0, d) * Rotx(alpha) * Roty(beta) of link i (0-based): A_i without its joint's turn.
  const Frame& link_constant(int i) const { return link_constant_[i]; }

 private:
  // T becomes T * A_i, with A_i = Rotz(theta_i) * link_constant_[i], from cos and sin of
  // theta_i = q_i + dtheta_i
  void then_link(int i, double cos_theta, double sin_theta, Frame* T) const;

  RobotModel robot_;
  Frame placement_;
  Frame flange_;
  Frame base_;
  Frame tool_;
  std::array<Frame, kAxes> link_constant_;  // Trans(a, 0, d) * Rotx(alpha) * Roty(beta)
  std::array<double, kAxes> cos_offset_{}, sin_offset_{};  // of each link's dtheta
};

}  // namespace weldc
