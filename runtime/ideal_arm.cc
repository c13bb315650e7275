#include "weldc/runtime/ideal_arm.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace weldc {
namespace {

// How far a calibrated twist may be from the designed one, and joint 4's axis from joint 5's,
// for the arm to count as of the family: calibration moves them by a degree or two and a few
// millimetres; a design that differs by more than this is another design.
constexpr double kTwistTolerance_rad = deg(5);
constexpr double kAxisOffsetTolerance_mm = 10;
constexpr int kWristSamples = 64;
constexpr int kEdgeSamples = 16;  // between a sample and the edge of reach

// `angle` to the nearest multiple of a quarter turn, if it is within the tolerance of one.
std::optional<double> quarter_turn(double angle) {
  const double quarters = std::round(angle / (kPi / 2));
  if (std::abs(angle - quarters * (kPi / 2)) > kTwistTolerance_rad) return std::nullopt;
  return quarters * (kPi / 2);
}

Frame link_frame(const IdealArm& arm, int i, double theta) {
  return Frame{rot_z(theta), Vec3::Zero()} * arm.kinematics.link_constant(i);
}

// An angle as its cosine and sine: the arm's angles composed without a sine or an arc
// tangent, which the samples over joint 6's turn would otherwise spend most on.
struct Turn {
  double cos = 1, sin = 0;

  Turn operator*(const Turn& other) const {  // the sum of the two angles
    return {cos * other.cos - sin * other.sin, sin * other.cos + cos * other.sin};
  }
  Turn back() const { return {cos, -sin}; }  // the opposite angle
  double angle() const { return std::atan2(sin, cos); }
};

// The angle of the vector (x, y); 0 for the zero vector.
Turn direction_of(double x, double y) {
  const double length = std::sqrt(x * x + y * y);
  return length > 0 ? Turn{x / length, y / length} : Turn{};
}

// What the four arm configurations need of the first three links, worked out once.
struct ArmNumbers {
  double a1, d1, s1;  // joint 1: shoulder offset, height, sin(alpha_1) = +-1
  double lateral;     // the wrist centre's offset along the parallel axes: d_2 + d_3 + d_4 cos(alpha_3)
  double a2;          // the upper arm
  double forearm;     // from joint 3's axis to the wrist centre, across it: |(a_3, -d_4 sin(alpha_3))|
  Turn bend;          // the forearm's angle from joint 3's x axis
  Turn alpha3;        // the twist from joint 3's axis to joint 4's
};

ArmNumbers arm_numbers(const IdealArm& arm) {
  const auto& l = arm.kinematics.robot().links;
  ArmNumbers n;
  n.a1 = l[0].a;
  n.d1 = l[0].d;
  n.s1 = std::sin(l[0].alpha) > 0 ? 1 : -1;
  n.alpha3 = {std::cos(l[2].alpha), std::sin(l[2].alpha)};
  n.lateral = l[1].d + l[2].d + l[3].d * n.alpha3.cos;
  n.a2 = l[1].a;
  n.forearm = std::hypot(l[2].a, l[3].d * n.alpha3.sin);
  n.bend = direction_of(l[2].a, -n.alpha3.sin * l[3].d);
  return n;
}

// The link angles theta_1..3 (q + dtheta) that put the wrist centre (where joints 4 and 5
// meet) at a point, for one arm configuration: shoulder 0 or 1 (in front of joint 1's axis or
// behind it), elbow 0 or 1. Where the point is out of reach the arm is stretched toward it
// (the square root and the arc cosine clamped) and `reachable` is false: at the edge of
// reach itself the angles are exact.
struct ArmTurns {
  std::array<Turn, 3> theta;
  bool reachable;

  // Joint 4's axis, in [R]: z_3 = -sin(alpha_3) (-sin(theta_3) x_2 + cos(theta_3) y_2) +
  // cos(alpha_3) z_2, with x_1 = Rotz(theta_1) e_x, y_1 = s1 e_z and z_2 = z_1 =
  // s1 (sin(theta_1), -cos(theta_1), 0): it turns with theta_1 and theta_2 + theta_3 only.
  Vec3 axis4(const ArmNumbers& n) const {
    const Turn theta23 = theta[1] * theta[2];
    const double s = n.alpha3.sin, c = n.alpha3.cos * n.s1;
    return Vec3(s * theta23.sin * theta[0].cos + c * theta[0].sin,
                s * theta23.sin * theta[0].sin - c * theta[0].cos, -s * n.s1 * theta23.cos);
  }
};

ArmTurns arm_turns(const ArmNumbers& n, const Vec3& w, int shoulder, int elbow) {
  const double across_squared = w.x() * w.x() + w.y() * w.y() - n.lateral * n.lateral;
  const double across = std::sqrt(std::max(0.0, across_squared));
  // In the plane of the arm: out from joint 1's axis (rho) and up from the shoulder.
  const double rho = shoulder == 0 ? across : -across;
  const Turn theta1 = direction_of(w.x(), w.y()) * direction_of(rho, -n.s1 * n.lateral).back();
  const double x = rho - n.a1, y = n.s1 * (w.z() - n.d1);
  const double cos_stretch =
      (x * x + y * y - n.a2 * n.a2 - n.forearm * n.forearm) / (2 * n.a2 * n.forearm);
  const double cos_elbow = std::clamp(cos_stretch, -1.0, 1.0);
  const double sin_elbow = (elbow == 0 ? 1 : -1) * std::sqrt(1 - cos_elbow * cos_elbow);
  const Turn theta2 = direction_of(x, y) *
                      direction_of(n.a2 + n.forearm * cos_elbow, n.forearm * sin_elbow).back();
  const Turn theta3 = Turn{cos_elbow, sin_elbow} * n.bend.back();
  return {{theta1, theta2, theta3}, across_squared >= 0 && cos_stretch == cos_elbow};
}

// How far within reach the wrist centre is (mm^2; negative out of reach, 0 at the edge), a
// continuous measure of what ArmTurns::reachable says: it depends on the shoulder, not the
// elbow.
double reach_margin(const ArmNumbers& n, const Vec3& w, int shoulder) {
  const double across_squared = w.x() * w.x() + w.y() * w.y() - n.lateral * n.lateral;
  const double across = std::sqrt(std::max(0.0, across_squared));
  const double rho = shoulder == 0 ? across : -across;
  const double x = rho - n.a1, y = n.s1 * (w.z() - n.d1);
  const double stretch = 2 * n.a2 * n.forearm -
                         std::abs(x * x + y * y - n.a2 * n.a2 - n.forearm * n.forearm);
  return std::min(across_squared, stretch);
}

double wrapped(double angle) { return std::remainder(angle, 2 * kPi); }

// The joints of a solution whose joint 6 is at theta6, from joint 5's frame there (w).
Joints solution(const IdealArm& arm, const ArmNumbers& n, const Frame& w, double theta6,
                int shoulder, int elbow) {
  const ArmTurns arm_at = arm_turns(n, w.p, shoulder, elbow);
  std::array<double, 3> theta;
  for (int i = 0; i < 3; ++i) theta[i] = arm_at.theta[i].angle();
  Frame T;
  for (int i = 0; i < 3; ++i) T = T * link_frame(arm, i, theta[i]);
  // Joint 5's axis in joint 3's frame is Rotz(theta_4) Rotx(alpha_4) e_z.
  const Vec3 axis5 = T.R.transpose() * w.R.col(2);
  const auto& links = arm.kinematics.robot().links;
  const double s4 = std::sin(links[3].alpha);
  const double theta4 = std::atan2(s4 * axis5.x(), -s4 * axis5.y());
  T = T * link_frame(arm, 3, theta4);
  const Mat3 turn5 = T.R.transpose() * w.R;  // Rotz(theta_5)
  const double theta5 = std::atan2(turn5(1, 0), turn5(0, 0));
  const std::array<double, kAxes> link_angles = {theta[0], theta[1], theta[2],
                                                 theta4,   theta5,   theta6};
  Joints q;
  for (int i = 0; i < kAxes; ++i) q[i] = wrapped(link_angles[i] - links[i].dtheta);
  return q;
}

// A root of f between lo and hi (either may be the larger), where f changes sign: regula
// falsi with the Illinois halving, superlinear and never outside the bracket.
template <typename F>
double root_between(const F& f, double lo, double hi, double f_lo, double f_hi) {
  double root = lo;
  int side = 0;  // which end the last estimate replaced: -1 lo, +1 hi
  for (int iteration = 0; iteration < 48; ++iteration) {
    const double previous = root;
    root = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    // Each estimate moves by less than the last once it converges: below 1e-13 rad of joint
    // 6 is below what the pose's 1e-9 needs.
    if (iteration > 0 && std::abs(root - previous) < 1e-13) break;
    const double value = f(root);
    if (value == 0) break;
    // The end kept twice running has its value halved, so that it is let go in turn.
    if ((value < 0) == (f_hi < 0)) {
      hi = root;
      f_hi = value;
      if (side == 1) f_lo /= 2;
      side = 1;
    } else {
      lo = root;
      f_lo = value;
      if (side == -1) f_hi /= 2;
      side = -1;
    }
  }
  return root;
}

// Where f is largest between lo and hi, for an f with one maximum there: golden section.
template <typename F>
double maximum_between(const F& f, double lo, double hi) {
  constexpr double kGolden = 0.6180339887498949;
  double a = hi - kGolden * (hi - lo), b = lo + kGolden * (hi - lo);
  double f_a = f(a), f_b = f(b);
  while (hi - lo > 1e-9) {
    if (f_a < f_b) {
      lo = a;
      a = b;
      f_a = f_b;
      b = lo + kGolden * (hi - lo);
      f_b = f(b);
    } else {
      hi = b;
      b = a;
      f_b = f_a;
      a = hi - kGolden * (hi - lo);
      f_a = f(a);
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace

std::optional<IdealArm> ideal_arm_of(const RobotModel& robot) {
  RobotModel ideal = robot;
  auto& links = ideal.links;
  for (HayatiLink& l : links) {
    if (std::abs(l.beta) > kTwistTolerance_rad) return std::nullopt;
    l.beta = 0;
  }
  const std::optional<double> alpha1 = quarter_turn(links[0].alpha);
  if (!alpha1 || std::abs(std::sin(*alpha1)) < 0.5) return std::nullopt;  // not 0 or a half turn
  links[0].alpha = *alpha1;
  // Joint 4's axis may lean out of the arm's plane (the wrist centre then lies a constant
  // distance along the parallel axes): only the closed form's divisions need it to lean across.
  if (std::abs(std::sin(links[2].alpha)) < 0.5) return std::nullopt;
  if (std::abs(links[1].alpha) > kTwistTolerance_rad) return std::nullopt;
  links[1].alpha = 0;
  if (std::abs(links[3].a) > kAxisOffsetTolerance_mm) return std::nullopt;
  links[3].a = 0;
  // Joint 4's angle is read from joint 5's axis as it leans from joint 4's: it must lean.
  if (std::abs(std::sin(links[3].alpha)) < 0.5) return std::nullopt;
  if (links[1].a <= 0 || std::hypot(links[2].a, links[3].d) <= 0) return std::nullopt;  // no elbow
  Kinematics kinematics(std::move(ideal));
  const Frame base = kinematics.base();
  return IdealArm{std::move(kinematics), base};
}

std::vector<Joints> ideal_solutions(const IdealArm& arm, const Frame& target, double reach_slack_mm) {
  const ArmNumbers n = arm_numbers(arm);
  // The flange in [R], and joint 6's frame before its turn: T_06 * C_6^-1 = T_05 * Rotz(theta_6).
  const Kinematics& k = arm.kinematics;
  const Frame flange = arm.base.inverse() * target * k.tool().inverse();
  const Frame before6 = flange * k.link_constant(5).inverse();
  const Frame undo5 = k.link_constant(4).inverse();
  const double cos_alpha4 = std::cos(k.robot().links[3].alpha);

  // For joint 6 at theta_6: T_05 * C_5^-1 = T_04 * Rotz(theta_5), whose origin is the wrist
  // centre and whose z is joint 5's axis. Joint 5's axis must make the angle alpha_4 with
  // joint 4's, which the arm's configuration fixes: that is the one equation in theta_6.
  struct Wrist {
    double theta6;
    Frame w;
  };
  auto wrist = [&](double theta6) {
    return Wrist{theta6, before6 * Frame{rot_z(-theta6), Vec3::Zero()} * undo5};
  };
  auto equation = [&](const Wrist& at, int shoulder, int elbow) {
    return arm_turns(n, at.w.p, shoulder, elbow).axis4(n).dot(at.w.R.col(2)) - cos_alpha4;
  };
  auto margin = [&](const Wrist& at, int shoulder) { return reach_margin(n, at.w.p, shoulder); };

  // From -pi to pi, both ends: the last stretch ends where the first begins, a turn on.
  std::array<Wrist, kWristSamples + 1> samples;
  const double step = 2 * kPi / kWristSamples;
  for (int k = 0; k <= kWristSamples; ++k) samples[k] = wrist(-kPi + k * step);

  std::vector<Joints> out;
  for (int shoulder = 0; shoulder < 2; ++shoulder) {
    // Each pair of neighbouring samples within reach is a stretch to look for a root in.
    // Where the wrist centre leaves reach (or comes back) between two, the configuration
    // ends at the edge, meeting its neighbour, and the equation turns steeply just inside:
    // from the sample within reach to the edge is sampled again, densest at the edge.
    std::array<double, kWristSamples + 1> margins;
    std::array<bool, kWristSamples + 1> within;
    for (int k = 0; k <= kWristSamples; ++k) {
      margins[k] = margin(samples[k], shoulder);
      within[k] = margins[k] >= 0;
    }
    std::vector<std::vector<Wrist>> to_edge;
    for (int k = 0; k < kWristSamples; ++k) {
      if (within[k] == within[k + 1]) continue;
      const Wrist& start = within[k] ? samples[k] : samples[k + 1];
      const Wrist& beyond = within[k] ? samples[k + 1] : samples[k];
      const double edge = root_between([&](double t) { return margin(wrist(t), shoulder); },
                                       start.theta6, beyond.theta6,
                                       within[k] ? margins[k] : margins[k + 1],
                                       within[k] ? margins[k + 1] : margins[k]);
      std::vector<Wrist> dense = {start};
      for (int j = 1; j <= kEdgeSamples; ++j) {
        const double nearer = 1 - std::pow(1 - static_cast<double>(j) / kEdgeSamples, 2);
        dense.push_back(wrist(start.theta6 + (edge - start.theta6) * nearer));
      }
      // With a slack, on past the edge to the sample out of reach.
      if (reach_slack_mm > 0) dense.push_back(beyond);
      to_edge.push_back(std::move(dense));
    }
    for (int elbow = 0; elbow < 2; ++elbow) {
      auto value = [&](double theta6) { return equation(wrist(theta6), shoulder, elbow); };
      // A root between two points where the equation changes sign; a stretch can hold a
      // jump rather than a root: only what meets the pose (within the slack) counts. Out of
      // reach, where the elbow is straight, both elbows give the same near miss: it is kept once.
      auto look_between = [&](const Wrist& a, const Wrist& b, double f_a, double f_b) {
        if ((f_a < 0) == (f_b < 0)) return;
        const double theta6 = root_between(value, a.theta6, b.theta6, f_a, f_b);
        const Joints q = solution(arm, n, wrist(theta6).w, theta6, shoulder, elbow);
        const Frame tip = k.tip(q);
        if ((tip.p - target.p).norm() > std::max(1e-6, reach_slack_mm) ||
            rotation_vector(tip.R * target.R.transpose()).norm() > 1e-9) {
          return;
        }
        for (const Joints& found : out) {
          if ((found - q).cwiseAbs().maxCoeff() < 1e-9) return;
        }
        out.push_back(q);
      };
      std::array<double, kWristSamples + 1> f;
      for (int k = 0; k <= kWristSamples; ++k) f[k] = equation(samples[k], shoulder, elbow);
      for (int k = 0; k < kWristSamples; ++k) {
        if ((within[k] && within[k + 1]) || (reach_slack_mm > 0 && !within[k] && !within[k + 1])) {
          look_between(samples[k], samples[k + 1], f[k], f[k + 1]);
        }
      }
      // Two roots closer than the samples (two solutions a few degrees apart, near a
      // singularity) leave no change of sign, but the equation turns back toward zero
      // between its neighbours: where it does, its turning point tells.
      for (int k = 1; k <= kWristSamples; ++k) {
        const int next = k < kWristSamples ? k + 1 : 1;  // a turn on, past pi
        if (!within[k - 1] || !within[k] || !within[next]) continue;
        const double towards_zero = f[k] < 0 ? 1 : -1;
        const double here = towards_zero * f[k];
        if (here < towards_zero * f[k - 1] || here < towards_zero * f[next]) continue;
        if ((f[k - 1] < 0) != (f[k] < 0) || (f[next] < 0) != (f[k] < 0)) continue;
        const double lo = samples[k - 1].theta6, hi = samples[k].theta6 + step;
        const double turning =
            maximum_between([&](double t) { return towards_zero * value(t); }, lo, hi);
        const double f_turning = value(turning);
        if ((f_turning < 0) == (f[k] < 0)) continue;
        look_between(samples[k - 1], wrist(turning), f[k - 1], f_turning);
        look_between(wrist(turning), wrist(hi), f_turning, f[next]);
      }
      for (const std::vector<Wrist>& dense : to_edge) {
        double before = equation(dense[0], shoulder, elbow);
        for (size_t j = 1; j < dense.size(); ++j) {
          const double after = equation(dense[j], shoulder, elbow);
          look_between(dense[j - 1], dense[j], before, after);
          before = after;
        }
      }
    }
  }
  return out;
}

}  // namespace weldc
