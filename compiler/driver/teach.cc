// weldc teach: a standard program's teach block as a pendant records it.
#include <algorithm>
#include <cmath>
#include <map>

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include "compiler/driver/commands.h"
#include "compiler/front/workspace.h"
#include "compiler/sema/robots.h"
#include "compiler/sema/scope.h"
#include "runtime/ik.h"
#include "runtime/kinematics.h"

namespace weldc {

using Json = nlohmann::ordered_json;
namespace {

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
  const ast::Program* program = checked_program(ws, files, program_name);
  if (program == nullptr) return report(diags, ws.sources(), options, out, err);
  const ast::Program& p = *program;
  // Every --torch names a bound point: one that names none would be a torch silently unused.
  for (const auto& given : torch) {
    const std::string& name = given.first;  // clang 14 does not capture a structured binding in a lambda
    const auto point = std::find_if(p.teach.begin(), p.teach.end(), [&](const ast::TeachPoint& t) { return t.name.text == name; });
    if (point == p.teach.end()) {
      std::vector<std::string> names;
      for (const ast::TeachPoint& t : p.teach) names.push_back(t.name.text);
      const std::optional<std::string> near = closest(name, names);
      return usage_error(err, "teach",
                         fmt::format("--torch {}: program '{}' has no teaching point '{}'{}", name, p.name.text, name,
                                     near ? fmt::format(" (did you mean '{}'?)", *near) : ""));
    }
    if (!point->at) {
      return usage_error(err, "teach",
                         fmt::format("--torch {}: '{}' is a fixed point: its joints are kept as taught, it takes no torch",
                                     name, name));
    }
  }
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
    hpoints = standard_member_points(diags, *section.decl, *rules.decl, *p.proven_on);
  }
  const std::optional<RobotModel> model =
      p.taught_on ? robot_model(ws, p.taught_on->text, p.taught_on->span) : std::nullopt;
  if (!hpoints || !model || diags.has_errors()) return report(diags, ws.sources(), options, out, err);
  const Kinematics kinematics(*model);
  Evaluator eval(diags, [](const std::string&) { return std::optional<Value>(); });

  std::string text = "  teach {\n";
  Json points = Json::array();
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
    Json point{{"name", t.name.text}, {"at", t.at ? Json(t.at->text) : Json(nullptr)}, {"joints_deg", Json::array()}};
    for (int i = 0; i < kAxes; ++i) point["joints_deg"].push_back(std::round(to_deg(q[i]) * 100) / 100 + 0.0);
    points.push_back(std::move(point));
  }
  text += "  }\n";
  if (options.format == OutputFormat::kJson) {
    // One document: the points, and the run's diagnostics as every command gives them.
    const Json j{{"program", p.name.text},
                 {"taught_on", model->name},
                 {"points", points},
                 {"diagnostics", Json::parse(render_json(diags, ws.sources()))["diagnostics"]}};
    out << j.dump(2) << "\n";
    return 0;
  }
  out << text;
  return 0;
}

}  // namespace weldc
