#include "runtime/kinematics.h"

#include <cmath>
#include <utility>

namespace weldc {

double arm_length(const RobotModel& robot) {
  double length = 0;
  for (const HayatiLink& l : robot.links) length += std::abs(l.a) + std::abs(l.d);
  return length > 0 ? length : 1.0;
}

Kinematics::Kinematics(RobotModel robot)
    : robot_(std::move(robot)), base_(frame_from(robot_.base)), tool_(frame_from(robot_.tool)) {
  for (int i = 0; i < kAxes; ++i) {
    const HayatiLink& l = robot_.links[i];
    link_constant_[i] = Frame{rot_x(l.alpha) * rot_y(l.beta), Vec3(l.a, 0, l.d)};
    cos_offset_[i] = std::cos(l.dtheta);
    sin_offset_[i] = std::sin(l.dtheta);
  }
}

JointSines joint_sines(const Joints& q) {
  JointSines out;
  out.q = q;
  for (int i = 0; i < kAxes; ++i) {
    out.cos[i] = std::cos(q[i]);
    out.sin[i] = std::sin(q[i]);
  }
  return out;
}

LinkAngles Kinematics::link_angles(const JointSines& joints) const {
  LinkAngles out;
  out.q = joints.q;
  for (int i = 0; i < kAxes; ++i) {
    out.cos[i] = joints.cos[i] * cos_offset_[i] - joints.sin[i] * sin_offset_[i];
    out.sin[i] = joints.sin[i] * cos_offset_[i] + joints.cos[i] * sin_offset_[i];
  }
  return out;
}

Frame Kinematics::then_link(const Frame& T, int i, double c, double s) const {
  // T * Rotz(theta) turns T's x and y axes and keeps its z; C = Trans(a, 0, d) * Rotx(alpha)
  // * Roty(beta) then moves along the turned x and the z, and twists. Written out, with
  // beta = 0 (every link but one of a pair of parallel axes) Rotx's zeros skipped: 30
  // multiplications instead of the 52 of building A_i and multiplying.
  const Vec3 x = c * T.R.col(0) + s * T.R.col(1);
  const Vec3 y = c * T.R.col(1) - s * T.R.col(0);
  const Vec3& z = T.R.col(2);
  const HayatiLink& l = robot_.links[i];
  const Mat3& C = link_constant_[i].R;
  Frame out;
  out.p = T.p + l.a * x + l.d * z;
  if (l.beta == 0) {
    out.R.col(0) = x;
    out.R.col(1) = C(1, 1) * y + C(2, 1) * z;
    out.R.col(2) = C(1, 2) * y + C(2, 2) * z;
  } else {
    for (int j = 0; j < 3; ++j) out.R.col(j) = C(0, j) * x + C(1, j) * y + C(2, j) * z;
  }
  return out;
}

LinkAngles Kinematics::link_angles(const Joints& q) const {
  LinkAngles out;
  out.q = q;
  for (int i = 0; i < kAxes; ++i) {
    const double theta = q[i] + robot_.links[i].dtheta;
    out.cos[i] = std::cos(theta);
    out.sin[i] = std::sin(theta);
  }
  return out;
}

LinkAngles Kinematics::link_angles(const Joints& q, const LinkAngles& near) const {
  LinkAngles out;
  out.q = q;
  for (int i = 0; i < kAxes; ++i) {
    const double step = q[i] - near.q[i];
    if (std::abs(step) <= kAdvanceLimit_rad) {
      // Taylor series of sin and cos to the x^15 and x^16 terms: below 2e-20 at half a
      // radian, the largest step an IK update takes. Horner's scheme, the coefficients
      // 1/n! folded at compile time (a division per term would cost more than sincos).
      const double h = step * step;
      const double sin_step =
          step * (1 + h * (-1.0 / 6 + h * (1.0 / 120 + h * (-1.0 / 5040 + h * (1.0 / 362880 +
                  h * (-1.0 / 39916800 + h * (1.0 / 6227020800 + h * (-1.0 / 1307674368000))))))));
      const double cos_step =
          1 + h * (-1.0 / 2 + h * (1.0 / 24 + h * (-1.0 / 720 + h * (1.0 / 40320 +
              h * (-1.0 / 3628800 + h * (1.0 / 479001600 + h * (-1.0 / 87178291200 +
              h * (1.0 / 20922789888000))))))));
      out.cos[i] = near.cos[i] * cos_step - near.sin[i] * sin_step;
      out.sin[i] = near.sin[i] * cos_step + near.cos[i] * sin_step;
    } else {
      const double theta = q[i] + robot_.links[i].dtheta;
      out.cos[i] = std::cos(theta);
      out.sin[i] = std::sin(theta);
    }
  }
  return out;
}

Frame Kinematics::flange(const LinkAngles& angles, JointAxes* axes) const {
  // Joint i turns about the z axis of the frame before A_i, through that frame's origin.
  Frame T = base_;
  for (int i = 0; i < kAxes; ++i) {
    axes->axis[i] = T.R.col(2);
    axes->origin[i] = T.p;
    T = then_link(T, i, angles.cos[i], angles.sin[i]);
  }
  return T;
}

Frame Kinematics::flange(const Joints& q) const {
  const LinkAngles angles = link_angles(q);
  Frame T = base_;
  for (int i = 0; i < kAxes; ++i) T = then_link(T, i, angles.cos[i], angles.sin[i]);
  return T;
}

Frame Kinematics::tip(const Joints& q) const { return flange(q) * tool_; }

std::array<Frame, kAxes + 2> Kinematics::frames(const Joints& q) const {
  return frames(link_angles(q));
}

std::array<Frame, kAxes + 2> Kinematics::frames(const LinkAngles& angles) const {
  std::array<Frame, kAxes + 2> out;
  out[0] = base_;
  for (int i = 0; i < kAxes; ++i) out[i + 1] = then_link(out[i], i, angles.cos[i], angles.sin[i]);
  out[kAxes + 1] = out[kAxes] * tool_;
  return out;
}

Frame Kinematics::flange(const Joints& q, JointAxes* axes) const {
  return flange(link_angles(q), axes);
}

Jacobian jacobian_of(const JointAxes& axes, const Vec3& point) {
  Jacobian J;
  for (int i = 0; i < kAxes; ++i) {
    J.col(i).head<3>() = axes.axis[i].cross(point - axes.origin[i]);
    J.col(i).tail<3>() = axes.axis[i];
  }
  return J;
}

void Kinematics::tip_and_jacobian(const Joints& q, Frame* tip, Jacobian* J) const {
  JointAxes axes;
  *tip = flange(q, &axes) * tool_;
  *J = jacobian_of(axes, tip->p);
}

void Kinematics::flange_and_jacobian(const Joints& q, Frame* flange_out, Jacobian* J) const {
  JointAxes axes;
  *flange_out = flange(q, &axes);
  *J = jacobian_of(axes, flange_out->p);
}

Jacobian Kinematics::jacobian(const Joints& q) const {
  Frame unused;
  Jacobian J;
  tip_and_jacobian(q, &unused, &J);
  return J;
}

}  // namespace weldc
