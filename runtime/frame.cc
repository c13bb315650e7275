#include "weldc/runtime/frame.h"

#include <cmath>

namespace weldc {

Mat3 rot_x(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Mat3 R;
  R << 1, 0, 0,
       0, c, -s,
       0, s, c;
  return R;
}

Mat3 rot_y(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Mat3 R;
  R << c, 0, s,
       0, 1, 0,
       -s, 0, c;
  return R;
}

Mat3 rot_z(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Mat3 R;
  R << c, -s, 0,
       s, c, 0,
       0, 0, 1;
  return R;
}

Frame frame_from(const XyzZyx& pose) {
  return {rot_z(pose.rz) * rot_y(pose.ry) * rot_x(pose.rx), Vec3(pose.x, pose.y, pose.z)};
}

XyzZyx xyz_zyx_of(const Frame& frame) {
  const Mat3& R = frame.R;
  XyzZyx pose;
  pose.x = frame.p.x();
  pose.y = frame.p.y();
  pose.z = frame.p.z();
  // R = Rz(a) Ry(b) Rx(c): R20 = -sin b, R21 = cos b sin c, R22 = cos b cos c,
  // R10 = sin a cos b, R00 = cos a cos b.
  const double cos_b = std::hypot(R(0, 0), R(1, 0));
  pose.ry = std::atan2(-R(2, 0), cos_b);
  if (cos_b > 1e-12) {
    pose.rz = std::atan2(R(1, 0), R(0, 0));
    pose.rx = std::atan2(R(2, 1), R(2, 2));
  } else {
    // Gimbal lock: only rz -+ rx is defined; put it all in rz.
    pose.rx = 0;
    pose.rz = std::atan2(-R(0, 1), R(1, 1));
  }
  return pose;
}

Vec3 rotation_vector(const Mat3& R) {
  // The skew part of R is 2 sin(angle) * axis, exact to the last bit for small angles, where
  // acos((trace - 1) / 2) would lose half the digits; atan2 takes the angle from it.
  const Vec3 skew(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  const double sin_angle = 0.5 * skew.norm();
  const double cos_angle = 0.5 * (R.trace() - 1);
  if (cos_angle > 0 && sin_angle < 1e-3) {
    // angle / sin(angle) = asin(s) / s as a series: exact to 1e-24 here, and no atan2 on
    // the path every converging solver step takes.
    const double s2 = sin_angle * sin_angle;
    return skew * (0.5 * (1 + s2 * (1.0 / 6 + s2 * (3.0 / 40 + s2 * (5.0 / 112)))));
  }
  if (cos_angle > -0.9) return skew * (0.5 * std::atan2(sin_angle, cos_angle) / sin_angle);
  // Near a half turn the skew part vanishes: take the axis from the unit quaternion
  // (Shepperd's method in Eigen) instead.
  const Eigen::AngleAxisd axis_angle(Eigen::Quaterniond(R).normalized());
  return axis_angle.angle() * axis_angle.axis();
}

}  // namespace weldc
