#include "weldc/runtime/kinematics.h"

#include <cmath>
#include <utility>

namespace weldc {

double arm_length(const RobotModel& robot) {
  double length = 0;
  for (const HayatiLink& l : robot.links) length += std::abs(l.a) + std::abs(l.d);
  return length > 0 ? length : 1.0;
}

Kinematics::Kinematics(RobotModel robot)
    : robot_(std::move(robot)),
      placement_(frame_from(robot_.base)),
      flange_(frame_from(robot_.flange)),
      base_(placement_ * frame_from(robot_.mount)),
      tool_(flange_ * frame_from(robot_.tool)) {
  for (int i = 0; i < kAxes; ++i) {
    const HayatiLink& l = robot_.links[i];
    link_constant_[i] = Frame{rot_x(l.alpha) * rot_y(l.beta), Vec3(l.a, 0, l.d)};
    cos_offset_[i] = std::cos(l.dtheta);
    sin_offset_[i] = std::sin(l.dtheta);
  }
}

void Kinematics::set_base(const XyzZyx& base) {
  robot_.base = base;
  placement_ = frame_from(base);
  base_ = placement_ * frame_from(robot_.mount);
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

// Inlined into each loop over the chain: as a call it cost over a quarter more, in its arguments,
// its frame built as the identity and then overwritten, and the copy back.
[[gnu::always_inline]] inline void Kinematics::then_link(int i, double c, double s, Frame* T) const {
  // T * Rotz(theta) turns T's x and y axes and keeps its z; C = Trans(a, 0, d) * Rotx(alpha)
  // * Roty(beta) then moves along the turned x and the z, and twists. Written out, with
  // beta = 0 (every link but one of a pair of parallel axes) Rotx's zeros skipped: 30
  // multiplications instead of the 52 of building A_i and multiplying.
  const Vec3 x = c * T->R.col(0) + s * T->R.col(1);
  const Vec3 y = c * T->R.col(1) - s * T->R.col(0);
  const Vec3 z = T->R.col(2);
  const HayatiLink& l = robot_.links[i];
  const Mat3& C = link_constant_[i].R;
  T->p = T->p + l.a * x + l.d * z;
  if (l.beta == 0) {
    T->R.col(0) = x;
    T->R.col(1) = C(1, 1) * y + C(2, 1) * z;
    T->R.col(2) = C(1, 2) * y + C(2, 2) * z;
  } else {
    for (int j = 0; j < 3; ++j) T->R.col(j) = C(0, j) * x + C(1, j) * y + C(2, j) * z;
  }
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

namespace {

// The Taylor coefficients 1/n! of sin (odd n) and cos (even n), folded at compile time (a
// division per term would cost more than sincos).
constexpr std::array<double, 8> kSinSeries = {1,          -1.0 / 6,         1.0 / 120,
                                              -1.0 / 5040, 1.0 / 362880,    -1.0 / 39916800,
                                              1.0 / 6227020800, -1.0 / 1307674368000};
constexpr std::array<double, 9> kCosSeries = {
    1,           -1.0 / 2,          1.0 / 24,           -1.0 / 720,         1.0 / 40320,
    -1.0 / 3628800, 1.0 / 479001600, -1.0 / 87178291200, 1.0 / 20922789888000};

// sin and cos of a + step from those of a, the step's own from their series to the
// x^(2 terms - 1) and x^(2 terms) terms by Horner's scheme.
template <int kTerms>
void advance_by_series(double step, double sin_a, double cos_a, double* sin, double* cos) {
  const double h = step * step;
  double sin_sum = kSinSeries[kTerms - 1], cos_sum = kCosSeries[kTerms];
  for (int k = kTerms - 2; k >= 0; --k) sin_sum = kSinSeries[k] + h * sin_sum;
  for (int k = kTerms - 1; k >= 0; --k) cos_sum = kCosSeries[k] + h * cos_sum;
  const double sin_step = step * sin_sum;
  *cos = cos_a * cos_sum - sin_a * sin_step;
  *sin = sin_a * cos_sum + cos_a * sin_step;
}

// Every joint's angles advanced by its step.
template <int kTerms>
void advance_by_series(const Joints& q, const LinkAngles& near, LinkAngles* out) {
  for (int i = 0; i < kAxes; ++i) {
    advance_by_series<kTerms>(q[i] - near.q[i], near.sin[i], near.cos[i], &out->sin[i],
                              &out->cos[i]);
  }
}

// sin and cos of k * pi / 128 for k = 0 .. 255, computed once in long double (extended
// precision on x86-64) and rounded to double: the points an angle is advanced from where no
// configuration near it is known.
struct SineGrid {
  static constexpr int kSize = 256;
  std::array<double, kSize> sin, cos;
  SineGrid() {
    const long double pi = 3.141592653589793238462643383279502884L;
    for (int k = 0; k < kSize; ++k) {
      sin[k] = static_cast<double>(std::sin(k * pi / 128));
      cos[k] = static_cast<double>(std::cos(k * pi / 128));
    }
  }
};

}  // namespace

LinkAngles Kinematics::link_angles_from_grid(const Joints& q) const {
  static const SineGrid grid;
  // Adding and taking away 1.5 * 2^52 rounds a double below 2^51 to the nearest integer
  // (std::nearbyint is a library call without SSE4.1).
  constexpr double kRound = 0x1.8p52;
  // pi / 128 in two parts (Cody and Waite's reduction): the first has its low 26 bits zero,
  // so that k times it is exact for |k| < 2^26; the second is the rest of pi / 128 to 53 bits.
  constexpr double kStepHigh = 0x1.921fb54p-6;
  constexpr double kStepLow = 0x1.10b4611a62633p-36;
  LinkAngles out;
  out.q = q;
  for (int i = 0; i < kAxes; ++i) {
    const double theta = q[i] + robot_.links[i].dtheta;
    // Beyond a thousand turns, or not a number: the library's sine and cosine.
    if (!(std::abs(theta) < 2000 * kPi)) return link_angles(q);
    const double k = (theta * (128 / kPi) + kRound) - kRound;
    // |step| <= pi / 256 < 1/64, where four terms of the series are within 2e-20.
    const double step = (theta - k * kStepHigh) - k * kStepLow;
    const int index = static_cast<int>(k) & (SineGrid::kSize - 1);
    advance_by_series<4>(step, grid.sin[index], grid.cos[index], &out.sin[i], &out.cos[i]);
  }
  return out;
}

LinkAngles Kinematics::link_angles(const Joints& q, const LinkAngles& near) const {
  LinkAngles out;
  out.q = q;
  // The series as far as the largest step needs for an error below 2e-20: to the x^15 and
  // x^16 terms at half a radian, the largest step an IK update takes; to x^7 and x^8 up to
  // 1/64 rad, and to x^3 and x^4 up to 1/4096 rad, the converging steps.
  const double largest = (q - near.q).cwiseAbs().maxCoeff();
  if (largest <= 0x1p-12) {
    advance_by_series<2>(q, near, &out);
  } else if (largest <= 0x1p-6) {
    advance_by_series<4>(q, near, &out);
  } else if (largest <= kAdvanceLimit_rad) {
    advance_by_series<8>(q, near, &out);
  } else {
    return link_angles(q);
  }
  return out;
}

Frame Kinematics::flange(const LinkAngles& angles, JointAxes* axes) const {
  // Joint i turns about the z axis of the frame before A_i, through that frame's origin.
  Frame T = base_;
#pragma GCC unroll 6
  for (int i = 0; i < kAxes; ++i) {
    axes->axis[i] = T.R.col(2);
    axes->origin[i] = T.p;
    then_link(i, angles.cos[i], angles.sin[i], &T);
  }
  return T;
}

// The forward kinematics from scratch take their angles from the grid, as a seed's do: to the
// same last bit or one past it, at a third of the library's sine and cosine.
Frame Kinematics::flange(const Joints& q) const {
  const LinkAngles angles = link_angles_from_grid(q);
  Frame T = base_;
  for (int i = 0; i < kAxes; ++i) then_link(i, angles.cos[i], angles.sin[i], &T);
  return T;
}

Frame Kinematics::tip(const Joints& q) const { return flange(q) * tool_; }

std::array<Frame, kAxes + 2> Kinematics::frames(const Joints& q) const {
  return frames(link_angles_from_grid(q));
}

std::array<Frame, kAxes + 2> Kinematics::frames(const LinkAngles& angles) const {
  std::array<Frame, kAxes + 2> out;
  out[0] = base_;
  for (int i = 0; i < kAxes; ++i) {
    out[i + 1] = out[i];
    then_link(i, angles.cos[i], angles.sin[i], &out[i + 1]);
  }
  out[kAxes + 1] = out[kAxes] * tool_;
  return out;
}

Frame Kinematics::flange(const Joints& q, JointAxes* axes) const {
  return flange(link_angles_from_grid(q), axes);
}

Jacobian jacobian_of(const JointAxes& axes, const Vec3& point, double position_scale) {
  Jacobian J;
  for (int i = 0; i < kAxes; ++i) {
    // The lever arm scaled before the cross product: scaled after, GCC paired the products
    // through the stack, and the stalled loads cost ~4 % of a solve.
    J.col(i).head<3>() = axes.axis[i].cross((point - axes.origin[i]) * position_scale);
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
