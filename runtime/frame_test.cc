#include "weldc/runtime/frame.h"

#include <gtest/gtest.h>

namespace weldc {
namespace {

TEST(Frame, ElementaryRotationsTurnTheAxesTheRightWay) {
  // A quarter turn about z takes x to y; about x takes y to z; about y takes z to x.
  EXPECT_TRUE((rot_z(deg(90)) * Vec3::UnitX()).isApprox(Vec3::UnitY(), 1e-15));
  EXPECT_TRUE((rot_x(deg(90)) * Vec3::UnitY()).isApprox(Vec3::UnitZ(), 1e-15));
  EXPECT_TRUE((rot_y(deg(90)) * Vec3::UnitZ()).isApprox(Vec3::UnitX(), 1e-15));
}

TEST(Frame, PoseIsTransRotzRotyRotx) {
  const XyzZyx pose{1, 2, 3, deg(30), deg(-20), deg(10)};
  const Frame f = frame_from(pose);
  EXPECT_TRUE(f.R.isApprox(rot_z(deg(30)) * rot_y(deg(-20)) * rot_x(deg(10)), 1e-15));
  EXPECT_EQ(f.p, Vec3(1, 2, 3));
}

TEST(Frame, ZyxAnglesRoundTrip) {
  for (double rz : {-170.0, -45.0, 0.0, 90.0, 179.0}) {
    for (double ry : {-89.0, -18.0, 0.0, 60.0}) {
      for (double rx : {-120.0, 0.0, 0.279, 150.0}) {
        const XyzZyx in{10, -20, 30, deg(rz), deg(ry), deg(rx)};
        const XyzZyx out = xyz_zyx_of(frame_from(in));
        EXPECT_NEAR(out.rz, in.rz, 1e-12) << rz << " " << ry << " " << rx;
        EXPECT_NEAR(out.ry, in.ry, 1e-12);
        EXPECT_NEAR(out.rx, in.rx, 1e-12);
        EXPECT_EQ(out.x, 10);
      }
    }
  }
}

TEST(Frame, ZyxAtGimbalLockKeepsTheRotation) {
  const Frame f = frame_from({0, 0, 0, deg(40), deg(90), deg(15)});
  const XyzZyx out = xyz_zyx_of(f);
  EXPECT_EQ(out.rx, 0);
  EXPECT_TRUE(frame_from(out).R.isApprox(f.R, 1e-12));
}

TEST(Frame, InverseUndoesTheFrame) {
  const Frame f = frame_from({428.174, 814.422, 343.116, deg(-90.369), deg(-1.256), deg(0.279)});
  const Frame identity = f * f.inverse();
  EXPECT_TRUE(identity.R.isApprox(Mat3::Identity(), 1e-15));
  EXPECT_LT(identity.p.norm(), 1e-12);
}

TEST(Frame, RotationVectorKeepsTinyAnglesExact) {
  const Vec3 axis = Vec3(1, -2, 0.5).normalized();
  for (double angle : {1e-14, 1e-10, 1e-6, 0.3, 3.0}) {
    const Mat3 R = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    const Vec3 w = rotation_vector(R);
    EXPECT_NEAR(w.norm(), angle, angle * 1e-9) << angle;
    EXPECT_TRUE(w.normalized().isApprox(axis, 1e-6)) << angle;
  }
}

TEST(Frame, RotationVectorNearHalfTurn) {
  const Vec3 axis = Vec3(0.2, 0.3, -1).normalized();
  const Mat3 R = Eigen::AngleAxisd(kPi - 1e-9, axis).toRotationMatrix();
  EXPECT_NEAR(rotation_vector(R).norm(), kPi - 1e-9, 1e-12);
}

}  // namespace
}  // namespace weldc
