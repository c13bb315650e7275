// Rigid transforms in the paper's conventions.
//
// A Frame maps coordinates of a child frame into its parent: p_parent = R * p_child + p.
// Lengths are millimetres and angles radians everywhere inside the runtime; conversions
// to degrees happen at the edges (CLI, files).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace weldc {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

struct Frame {
  Mat3 R = Mat3::Identity();
  Vec3 p = Vec3::Zero();

  Frame operator*(const Frame& child) const { return {R * child.R, R * child.p + p}; }
  Vec3 operator*(const Vec3& point) const { return R * point + p; }
  Frame inverse() const { return {R.transpose(), -(R.transpose() * p)}; }
};

// The six numbers of eqs. 1-2: Trans(x, y, z) * Rotz(rz) * Roty(ry) * Rotx(rx).
struct XyzZyx {
  double x = 0, y = 0, z = 0;     // mm
  double rz = 0, ry = 0, rx = 0;  // rad
};

Mat3 rot_x(double angle);
Mat3 rot_y(double angle);
Mat3 rot_z(double angle);

Frame frame_from(const XyzZyx& pose);

// The inverse of frame_from. ry is kept in [-pi/2, pi/2]; at ry = +-pi/2 (gimbal lock)
// rx is set to 0 and rz carries the whole rotation about the vertical.
XyzZyx xyz_zyx_of(const Frame& frame);

// The rotation vector w (axis * angle, angle in [0, pi]) with exp([w]x) = R.
// Accurate near 0 and near pi, where the textbook formula loses digits.
Vec3 rotation_vector(const Mat3& R);

constexpr double kPi = 3.14159265358979323846;
constexpr double deg(double degrees) { return degrees * kPi / 180.0; }
constexpr double to_deg(double radians) { return radians * 180.0 / kPi; }

}  // namespace weldc
