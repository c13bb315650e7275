// weldc fk and weldc ik: a robot's forward and inverse kinematics at the command line.
#include <cmath>

#include <nlohmann/json.hpp>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "compiler/driver/commands.h"
#include "compiler/front/workspace.h"
#include "compiler/sema/robots.h"
#include "weldc/runtime/ik.h"
#include "weldc/runtime/kinematics.h"

namespace weldc {
namespace {

using Json = nlohmann::ordered_json;

Json array_of(const Joints& q) {
  Json a = Json::array();
  for (int i = 0; i < kAxes; ++i) a.push_back(q[i]);
  return a;
}

Joints degrees_of(const Joints& q) {
  Joints out;
  for (int i = 0; i < kAxes; ++i) out[i] = to_deg(q[i]);
  return out;
}

std::string list(const Joints& q, int decimals) {
  std::string out;
  for (int i = 0; i < kAxes; ++i) out += fmt::format("{}{:.{}f}", i ? " " : "", q[i], decimals);
  return out;
}

// The first of `values[first, first + count)` beyond `limit` (in the option's unit), said as
// a usage error's message: such a number is a typo or an attack, and its sine and cosine are
// noise (1e308 degrees gave a pose of NaNs).
std::optional<std::string> beyond(const std::vector<double>& values, size_t first, size_t count, double limit,
                                  const std::string& unit, const std::string& what) {
  for (size_t i = first; i < first + count; ++i) {
    if (std::abs(values[i]) > limit) {
      return fmt::format("{:g} {} is no {}: beyond +-{:g} {}", values[i], unit, what, limit, unit);
    }
  }
  return std::nullopt;
}

// Ten turns of a joint, a kilometre of [W]: beyond any robot on a cart.
constexpr double kMaxTurnsDeg = 3600;
constexpr double kMaxReachMm = 1e6;

std::optional<std::string> beyond_angles(const std::vector<double>& values, size_t first, size_t count, bool radians,
                                         const std::string& what) {
  return radians ? beyond(values, first, count, deg(kMaxTurnsDeg), "rad", what)
                 : beyond(values, first, count, kMaxTurnsDeg, "deg", what);
}

// The model's joints of joints given as `as` counts them, and back.
Joints model_joints(const RobotModel& robot, const Joints& given, JointsAs as) {
  return as == JointsAs::kController ? robot.controller.to_model(given) : given;
}
Joints counted_joints(const RobotModel& robot, const Joints& q, JointsAs as) {
  return as == JointsAs::kController ? robot.controller.to_controller(q) : q;
}

// What the joints printed are, where the robot's controller counts them otherwise than its
// model: said, so that neither is taken for the other.
std::optional<std::string> counted_as(const RobotModel& robot, JointsAs as) {
  if (robot.controller.identity()) return std::nullopt;
  return as == JointsAs::kController ? "controller" : "model";
}

}  // namespace

int run_fk(const std::string& robot, const std::string& joints, bool radians, JointsAs as, const CommonOptions& options,
           std::ostream& out, std::ostream& err) {
  std::string why;
  const auto values = numbers(joints, kAxes, &why);
  if (!values) return usage_error(err, "fk", "--joints needs " + why);
  if (const auto bad = beyond_angles(*values, 0, kAxes, radians, "joint angle")) return usage_error(err, "fk", "--joints: " + *bad);
  Diagnostics diags;
  Workspace ws(diags, stdlib_of(options));
  const std::optional<RobotModel> model = robot_from_argument(ws, robot);
  if (!model) return report(diags, ws.sources(), options, out, err);
  const Joints q = model_joints(*model, joints_from(*values, radians), as);
  const Frame tip = Kinematics(*model).tip(q);
  const XyzZyx pose = xyz_zyx_of(tip);
  if (const auto outside = joint_outside_limits(*model, q)) {
    // The ranges are the controller's: said in its values, whichever way the joints were given.
    const JointRange& range = model->limits[*outside];
    const bool model_counted = as == JointsAs::kModel && !model->controller.identity();
    diags.warning(DiagId::W0900, {}, fmt::format("joint {} at {:g} deg{} is outside the range {:g} .. {:g} deg of '{}'",
                                                 *outside + 1, to_deg(model->controller.controller_value(q, *outside)),
                                                 model_counted ? " (as its controller counts it)" : "", to_deg(range.min),
                                                 to_deg(range.max), model->name));
  }
  if (options.format == OutputFormat::kJson) {
    // One document: the pose, and the run's diagnostics as every command gives them.
    Json j;
    j["position_mm"] = {tip.p.x(), tip.p.y(), tip.p.z()};
    Json rotation = Json::array();
    for (int r = 0; r < 3; ++r) rotation.push_back({tip.R(r, 0), tip.R(r, 1), tip.R(r, 2)});
    j["rotation"] = rotation;
    j["pose"] = {pose.x, pose.y, pose.z, to_deg(pose.rz), to_deg(pose.ry), to_deg(pose.rx)};
    j["diagnostics"] = Json::parse(render_json(diags, ws.sources()))["diagnostics"];
    out << j.dump(2) << "\n";
    return 0;
  }
  fmt::print(out, "robot        {}\n", model->name);
  fmt::print(out, "position     {:.4f} {:.4f} {:.4f} mm\n", tip.p.x(), tip.p.y(), tip.p.z());
  fmt::print(out, "pose         {:.4f} {:.4f} {:.4f} mm  {:.4f} {:.4f} {:.4f} deg (x y z rz ry rx)\n", pose.x, pose.y,
             pose.z, to_deg(pose.rz), to_deg(pose.ry), to_deg(pose.rx));
  for (int r = 0; r < 3; ++r) {
    fmt::print(out, "{}  {:10.7f} {:10.7f} {:10.7f}\n", r == 0 ? "rotation   " : "           ", tip.R(r, 0), tip.R(r, 1),
               tip.R(r, 2));
  }
  return report(diags, ws.sources(), options, out, err);
}

int run_ik(const std::string& robot, const std::string& pose_text, const IkStartText& start, bool radians, JointsAs as,
           const CommonOptions& options, std::ostream& out, std::ostream& err) {
  std::string why;
  const auto pose = numbers(pose_text, 6, &why);
  if (!pose) return usage_error(err, "ik", "--pose needs " + why + ": x,y,z,rz,ry,rx");
  if (const auto bad = beyond(*pose, 0, 3, kMaxReachMm, "mm", "position in [W]")) return usage_error(err, "ik", "--pose: " + *bad);
  if (const auto bad = beyond_angles(*pose, 3, 3, radians, "angle of a pose")) return usage_error(err, "ik", "--pose: " + *bad);
  if (!start.seed.empty() && !start.near.empty()) {
    return usage_error(err, "ik", "--seed and --near exclude each other: give one");
  }
  const bool near = !start.near.empty();
  const std::string& seed_text = near ? start.near : start.seed;
  const char* seed_option = near ? "--near" : "--seed";
  std::optional<std::vector<double>> seed;
  if (!seed_text.empty()) {
    seed = numbers(seed_text, kAxes, &why);
    if (!seed) return usage_error(err, "ik", fmt::format("{} needs {}", seed_option, why));
    if (const auto bad = beyond_angles(*seed, 0, kAxes, radians, "joint angle")) {
      return usage_error(err, "ik", fmt::format("{}: {}", seed_option, *bad));
    }
  }
  Diagnostics diags;
  Workspace ws(diags, stdlib_of(options));
  const std::optional<RobotModel> model = robot_from_argument(ws, robot);
  if (!model) return report(diags, ws.sources(), options, out, err);
  const auto angle = [&](double v) { return radians ? v : deg(v); };
  const Frame target = frame_from({(*pose)[0], (*pose)[1], (*pose)[2], angle((*pose)[3]), angle((*pose)[4]),
                                   angle((*pose)[5])});
  const Kinematics kinematics(*model);
  // Near a rough posture, any configuration will do: the nearest of those the walks from the
  // posture and from the ideal arm's solutions reach, else the first of the spread restarts.
  IkOptions any_configuration;
  any_configuration.restarts = 64;
  any_configuration.keep_nearest = true;
  const Joints start_at = seed ? model_joints(*model, joints_from(*seed, radians), as) : Joints::Zero();
  const IkResult r = !seed ? solve_ik_seedless(kinematics, target)
                     : near ? solve_ik_nearest(kinematics, target, start_at, any_configuration)
                            : solve_ik(kinematics, target, start_at);
  const Joints answer = counted_joints(*model, r.joints, as);
  const std::optional<std::string> counted = counted_as(*model, as);
  if (options.format == OutputFormat::kJson) {
    Json j;
    if (r.ok()) {
      j["joints_deg"] = array_of(degrees_of(answer));
      if (counted) j["joints_as"] = *counted;
      j["iterations"] = r.iterations;
      j["position_error_mm"] = r.position_error_mm;
      j["orientation_error_rad"] = r.orientation_error_rad;
    } else {
      j["status"] = to_string(r.status);
      j["reason"] = r.describe();
      j["iterations"] = r.iterations;
      if (r.status == IkStatus::kUnreachable) j["reach_shortfall_mm"] = r.reach_shortfall_mm;
      if (r.status == IkStatus::kJointLimit) {
        j["joint"] = r.joint + 1;
        j["limit_excess_deg"] = to_deg(r.limit_excess_rad);
      }
      if (r.status == IkStatus::kSingular || r.status == IkStatus::kSingularStop) {
        j["smallest_singular_value"] = r.smallest_singular_value;
      }
    }
    out << j.dump(2) << "\n";
  } else if (r.ok()) {
    fmt::print(out, "joints       {} deg{}\n", list(degrees_of(answer), 4), counted ? fmt::format(" ({})", *counted) : "");
    fmt::print(out, "iterations   {}\n", r.iterations);
    fmt::print(out, "errors       {:.3g} mm, {:.3g} rad\n", r.position_error_mm, r.orientation_error_rad);
  }
  if (!r.ok()) fmt::print(err, "weldc ik: error: no solution on '{}': {}\n", model->name, r.describe());
  return r.ok() ? 0 : 1;
}

}  // namespace weldc
