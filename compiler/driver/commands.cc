#include "compiler/driver/commands.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "compiler/sema/check.h"
#include "compiler/sema/robots.h"
#include "compiler/front/workspace.h"
#include "runtime/ik.h"
#include "runtime/kinematics.h"

namespace weldc {
namespace {

using Json = nlohmann::ordered_json;

std::vector<std::filesystem::path> stdlib_of(const CommonOptions& options) {
  if (options.stdlib.empty()) return default_stdlib_path();
  return {options.stdlib.begin(), options.stdlib.end()};
}

// Writes the run's diagnostics; returns 1 if there were errors, else 0.
int report(const Diagnostics& diags, const SourceManager& sources, const CommonOptions& options,
           std::ostream& out, std::ostream& err) {
  if (options.format == OutputFormat::kJson) {
    out << render_json(diags, sources);
  } else {
    err << render_text(diags, sources);
  }
  return diags.has_errors() ? 1 : 0;
}

// "1.5,-2,3": exactly `count` finite numbers, or why not.
std::optional<std::vector<double>> numbers(const std::string& text, size_t count, std::string* why) {
  std::vector<double> out;
  size_t begin = 0;
  while (begin <= text.size()) {
    const size_t end = std::min(text.find(',', begin), text.size());
    std::string item = text.substr(begin, end - begin);
    item.erase(0, item.find_first_not_of(' '));
    item.erase(item.find_last_not_of(' ') + 1);
    double v = 0;
    const char* first = item.data();
    if (!item.empty() && item[0] == '+') ++first;
    const auto [ptr, ec] = std::from_chars(first, item.data() + item.size(), v);
    if (item.empty() || ec != std::errc() || ptr != item.data() + item.size() || !std::isfinite(v)) {
      *why = fmt::format("'{}' is not a number", item);
      return std::nullopt;
    }
    out.push_back(v);
    begin = end + 1;
  }
  if (out.size() != count) {
    *why = fmt::format("{} numbers, not {}", count, out.size());
    return std::nullopt;
  }
  return out;
}

int usage_error(std::ostream& err, const std::string& command, const std::string& message) {
  fmt::print(err, "weldc {}: error: {}\nRun with --help for more information.\n", command, message);
  return 2;
}

Joints joints_from(const std::vector<double>& v, bool radians) {
  Joints q;
  for (int i = 0; i < kAxes; ++i) q[i] = radians ? v[i] : deg(v[i]);
  return q;
}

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

// The joints at `target` reached as a pendant's jog reaches them: from `from` (if any) in
// small steps of the torch pose, each solved from the one before, so the arm keeps its
// configuration on the way instead of jumping to another branch.
std::optional<IkResult> jog(const Kinematics& kinematics, const std::optional<Joints>& from, const Frame& target) {
  if (!from) return solve_ik_seedless(kinematics, target);
  constexpr int kSteps = 50;
  const Frame start = kinematics.tip(*from);
  const Eigen::Vector3d turn = rotation_vector(start.R.transpose() * target.R);
  IkResult r;
  r.joints = *from;
  for (int k = 1; k <= kSteps; ++k) {
    const double s = static_cast<double>(k) / kSteps;
    Frame step;
    step.p = start.p + s * (target.p - start.p);
    step.R = start.R * Eigen::AngleAxisd(s * turn.norm(), turn.normalized()).toRotationMatrix();
    if (turn.norm() == 0) step.R = start.R;
    r = solve_ik(kinematics, step, r.joints);
    if (!r.ok()) return r;
  }
  return r;
}

}  // namespace

int run_check(const std::vector<std::string>& files, const CommonOptions& options, std::ostream& out,
              std::ostream& err) {
  Diagnostics diags;
  Workspace ws(diags, stdlib_of(options));
  std::vector<int> loaded;
  for (const std::string& f : files) loaded.push_back(ws.load(f));
  for (int source : loaded) {
    if (source >= 0) check_file(ws, source);
  }
  return report(diags, ws.sources(), options, out, err);
}

int run_fk(const std::string& robot, const std::string& joints, bool radians, const CommonOptions& options,
           std::ostream& out, std::ostream& err) {
  std::string why;
  const auto values = numbers(joints, kAxes, &why);
  if (!values) return usage_error(err, "fk", "--joints needs " + why);
  Diagnostics diags;
  Workspace ws(diags, stdlib_of(options));
  const std::optional<RobotModel> model = robot_from_argument(ws, robot);
  if (!model) return report(diags, ws.sources(), options, out, err);
  const Joints q = joints_from(*values, radians);
  const Frame tip = Kinematics(*model).tip(q);
  const XyzZyx pose = xyz_zyx_of(tip);
  if (options.format == OutputFormat::kJson) {
    Json j;
    j["position_mm"] = {tip.p.x(), tip.p.y(), tip.p.z()};
    Json rotation = Json::array();
    for (int r = 0; r < 3; ++r) rotation.push_back({tip.R(r, 0), tip.R(r, 1), tip.R(r, 2)});
    j["rotation"] = rotation;
    j["pose"] = {pose.x, pose.y, pose.z, to_deg(pose.rz), to_deg(pose.ry), to_deg(pose.rx)};
    out << j.dump(2) << "\n";
  } else {
    fmt::print(out, "robot        {}\n", model->name);
    fmt::print(out, "position     {:.4f} {:.4f} {:.4f} mm\n", tip.p.x(), tip.p.y(), tip.p.z());
    fmt::print(out, "pose         {:.4f} {:.4f} {:.4f} mm  {:.4f} {:.4f} {:.4f} deg (x y z rz ry rx)\n", pose.x,
               pose.y, pose.z, to_deg(pose.rz), to_deg(pose.ry), to_deg(pose.rx));
    for (int r = 0; r < 3; ++r) {
      fmt::print(out, "{}  {:10.7f} {:10.7f} {:10.7f}\n", r == 0 ? "rotation   " : "           ", tip.R(r, 0),
                 tip.R(r, 1), tip.R(r, 2));
    }
  }
  if (const auto outside = joint_outside_limits(*model, q)) {
    fmt::print(err, "weldc fk: warning: joint {} is outside its range\n", *outside + 1);
  }
  return 0;
}

int run_ik(const std::string& robot, const std::string& pose_text, const std::string& seed_text, bool radians,
           const CommonOptions& options, std::ostream& out, std::ostream& err) {
  std::string why;
  const auto pose = numbers(pose_text, 6, &why);
  if (!pose) return usage_error(err, "ik", "--pose needs " + why + ": x,y,z,rz,ry,rx");
  std::optional<std::vector<double>> seed;
  if (!seed_text.empty()) {
    seed = numbers(seed_text, kAxes, &why);
    if (!seed) return usage_error(err, "ik", "--seed needs " + why);
  }
  Diagnostics diags;
  Workspace ws(diags, stdlib_of(options));
  const std::optional<RobotModel> model = robot_from_argument(ws, robot);
  if (!model) return report(diags, ws.sources(), options, out, err);
  const auto angle = [&](double v) { return radians ? v : deg(v); };
  const Frame target = frame_from({(*pose)[0], (*pose)[1], (*pose)[2], angle((*pose)[3]), angle((*pose)[4]),
                                   angle((*pose)[5])});
  const Kinematics kinematics(*model);
  const IkResult r = seed ? solve_ik(kinematics, target, joints_from(*seed, radians))
                          : solve_ik_seedless(kinematics, target);
  if (options.format == OutputFormat::kJson) {
    Json j;
    if (r.ok()) {
      j["joints_deg"] = array_of(degrees_of(r.joints));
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
      if (r.status == IkStatus::kSingular) j["smallest_singular_value"] = r.smallest_singular_value;
    }
    out << j.dump(2) << "\n";
  } else if (r.ok()) {
    fmt::print(out, "joints       {} deg\n", list(degrees_of(r.joints), 4));
    fmt::print(out, "iterations   {}\n", r.iterations);
    fmt::print(out, "errors       {:.3g} mm, {:.3g} rad\n", r.position_error_mm, r.orientation_error_rad);
  }
  if (!r.ok()) fmt::print(err, "weldc ik: error: no solution on '{}': {}\n", model->name, r.describe());
  return r.ok() ? 0 : 1;
}

int run_teach(const std::vector<std::string>& files, const std::string& program_name,
              const std::vector<std::string>& torches, const CommonOptions& options, std::ostream& out,
              std::ostream& err) {
  std::map<std::string, Frame> torch;  // rotation only
  for (const std::string& t : torches) {
    const size_t eq = t.find('=');
    std::string why;
    const auto angles = eq == std::string::npos ? std::nullopt : numbers(t.substr(eq + 1), 3, &why);
    if (!angles) return usage_error(err, "teach", fmt::format("--torch '{}' needs POINT=rz,ry,rx (degrees)", t));
    torch[t.substr(0, eq)] = frame_from({0, 0, 0, deg((*angles)[0]), deg((*angles)[1]), deg((*angles)[2])});
  }
  Diagnostics diags;
  Workspace ws(diags, stdlib_of(options));
  for (const std::string& f : files) {
    if (const int source = ws.load(f); source >= 0) check_file(ws, source);
  }
  const Declared<ast::Program> program = ws.program(program_name);
  if (!diags.has_errors() && !program) {
    diags.error(DiagId::E0200, {}, fmt::format("no standard program '{}' in the files given", program_name));
  }
  if (diags.has_errors()) return report(diags, ws.sources(), options, out, err);
  const ast::Program& p = *program.decl;
  // The standard member's H-points (none for a program of fixed points only), and the robot
  // the program is taught on. The checks above have reported whatever is missing.
  const Declared<ast::Section> section = ws.section(p.section.text);
  const Declared<ast::Rules> rules = ws.rules_for(p.section.text);
  const bool bound = std::any_of(p.teach.begin(), p.teach.end(), [](const ast::TeachPoint& t) { return t.at.has_value(); });
  std::optional<Scope> hpoints = Scope{};
  if (bound) {
    if (!section || !rules || !p.proven_on) {
      diags.error(DiagId::E0706, p.name.span,
                  fmt::format("program '{}' binds points to H-points, but section type '{}' has no rules here", p.name.text,
                              p.section.text))
          .help = fmt::format("give the file with 'rules for {}' too", p.section.text);
      return report(diags, ws.sources(), options, out, err);
    }
    const auto values = parameter_values(diags, *section.decl, *p.proven_on, "the standard member");
    const auto scope = values ? section_scope(diags, *section.decl, *values, p.proven_on->span) : std::nullopt;
    hpoints = scope ? rule_points(diags, *rules.decl, *scope) : std::nullopt;
  }
  const std::optional<RobotModel> model =
      p.taught_on ? robot_model(ws, p.taught_on->text, p.taught_on->span) : std::nullopt;
  if (!hpoints || !model || diags.has_errors()) return report(diags, ws.sources(), options, out, err);
  const Kinematics kinematics(*model);
  Evaluator eval(diags, [](const std::string&) { return std::optional<Value>(); });

  std::string text = "  teach {\n";
  std::optional<Joints> previous;
  for (const ast::TeachPoint& t : p.teach) {
    const Value written = *eval.eval(*t.joints);
    Joints q;
    for (int i = 0; i < kAxes; ++i) q[i] = written.x[i];
    if (t.at) {
      const auto it = torch.find(t.name.text);
      if (it == torch.end()) {
        return usage_error(err, "teach", fmt::format("'{}' is bound to '{}': give its torch, --torch {}=rz,ry,rx",
                                                     t.name.text, t.at->text, t.name.text));
      }
      const Value& h = hpoints->at(t.at->text);
      const Frame target{it->second.R, Eigen::Vector3d(h.x[0], h.x[1], h.x[2])};
      std::optional<IkResult> r = jog(kinematics, previous, target);
      if (!r->ok()) {
        fmt::print(err, "weldc teach: error: '{}' at '{}' on '{}': {}\n", t.name.text, t.at->text, model->name,
                   r->describe());
        return 1;
      }
      // Rounded as a pendant shows them; the torch pose kept is that of the rounded joints.
      for (int i = 0; i < kAxes; ++i) q[i] = deg(std::round(to_deg(r->joints[i]) * 100) / 100);
    }
    previous = q;
    std::string joints;
    for (int i = 0; i < kAxes; ++i) joints += fmt::format("{}{:.2f}", i ? ", " : "", to_deg(q[i]) + 0.0);
    text += fmt::format("    {}{} joints({}) deg\n", t.name.text, t.at ? " at " + t.at->text : " fixed", joints);
  }
  text += "  }\n";
  out << text;
  return 0;
}

}  // namespace weldc
