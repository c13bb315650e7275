// weldc teach: a standard program's teach block as a pendant records it.
#include <algorithm>
#include <cmath>
#include <map>

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include "compiler/driver/commands.h"
#include "compiler/build/disk.h"
#include "compiler/front/format.h"
#include "compiler/front/workspace.h"
#include "compiler/lower/pendant.h"
#include "compiler/lower/section_job.h"
#include "compiler/sema/robots.h"
#include "compiler/sema/scope.h"
#include "weldc/runtime/ik.h"
#include "weldc/runtime/kinematics.h"

namespace weldc {

using Json = nlohmann::ordered_json;
namespace {

// A teaching point and the joints teach gives it (a fixed point's as written), as the
// controller counts them.
struct Taught {
  const ast::TeachPoint* point;
  Joints joints;
};

std::string_view span_text(const std::string& text, Span s) {
  return std::string_view(text).substr(s.begin, s.end - s.begin);
}

// The file's text with each bound point's joints replaced by those taught (inserted after
// `at H1` where it had none); everything else, comments and layout, as it was.
std::string with_joints(const std::string& text, const std::vector<Taught>& taught) {
  std::string out;
  size_t done = 0;
  for (const Taught& t : taught) {
    if (!t.point->at) continue;
    const bool written = t.point->joints != nullptr;
    const size_t from = written ? t.point->joints->span.begin : t.point->at->span.end;
    const size_t to = written ? t.point->joints->span.end : from;
    out += text.substr(done, from - done);
    if (!written) out += ' ';
    out += joints_text(t.joints);
    done = to;
  }
  return out + text.substr(done);
}

// The arm a run teaches on: the program's taught-on robot, or another model's (--robot), with
// the `teach on` block the program has for it (if any).
struct Arm {
  RobotModel robot;
  const ast::TeachVariant* variant = nullptr;
  bool other() const { return !robot.model.empty() && variant_model; }
  bool variant_model = false;  // another model than the program's: a `teach on` block is written
};

// The written point of `variant` named `name`, if it has one.
const ast::TeachPoint* variant_point(const ast::TeachVariant* variant, const std::string& name) {
  if (!variant) return nullptr;
  for (const ast::TeachPoint& t : variant->points) {
    if (t.name.text == name) return &t;
  }
  return nullptr;
}

// The `teach on MODEL { ... }` block of `taught`, indented as a program's items.
std::string variant_block(const std::string& model, const std::vector<Taught>& taught) {
  std::string block = fmt::format("teach on {} {{\n", model);
  for (const Taught& t : taught) {
    block += fmt::format("    {}{} {}\n", t.point->name.text, t.point->at ? " at " + t.point->at->text : " fixed",
                         joints_text(t.joints));
  }
  return block + "  }";
}

}  // namespace

int run_teach(const std::vector<std::string>& files, const std::string& program_name, const TeachOptions& teach,
              const CommonOptions& options, std::ostream& out, std::ostream& err) {
  if (teach.in_place && teach.check) return usage_error(err, "teach", "--in-place and --check: give one of them");
  std::map<std::string, Frame> torch;  // rotation only
  for (const std::string& t : teach.torches) {
    const size_t eq = t.find('=');
    std::string why;
    const auto angles = eq == std::string::npos ? std::nullopt : numbers(t.substr(eq + 1), 3, &why);
    if (!angles) return usage_error(err, "teach", fmt::format("--torch '{}' needs POINT=rz,ry,rx (degrees)", t));
    torch[t.substr(0, eq)] = frame_from({0, 0, 0, deg((*angles)[0]), deg((*angles)[1]), deg((*angles)[2])});
  }
  Diagnostics diags;
  Workspace ws(diags, stdlib_of(options));
  ws.set_teaching(true);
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
  Arm arm{*model};
  if (!teach.robot.empty()) {
    const int files_of_the_program = ws.sources().size();  // the program's file and what it imports
    const std::optional<RobotModel> other = robot_from_argument(ws, teach.robot);
    if (!other) return report(diags, ws.sources(), options, out, err);
    if (other->model == model->model) {
      return usage_error(err, "teach",
                         fmt::format("--robot {}: program '{}' is taught on '{}' itself: teach it without --robot",
                                     teach.robot, p.name.text, model->model));
    }
    // The block names the model: the program's file must see it, or it would not check.
    if (const Declared<ast::Robot> named = ws.robot(other->model); !named || named.file >= files_of_the_program) {
      return usage_error(err, "teach",
                         fmt::format("--robot {}: the file of program '{}' does not import robot '{}', which its `teach on` "
                                     "block would name: add `import robots/{}` (or the file that declares it)",
                                     teach.robot, p.name.text, other->model, other->model));
    }
    arm = Arm{*other};
    arm.variant_model = true;
    for (const ast::TeachVariant& v : p.variants) {
      if (const auto named = robot_model(ws, v.robot.text, v.robot.span); named && named->model == other->model) arm.variant = &v;
    }
  }
  const Kinematics taught_on(*model), kinematics(arm.robot);
  Evaluator eval = constant_evaluator(diags);
  // A point's joints as written (the controller's values), or nothing.
  auto written = [&](const ast::TeachPoint* t) -> std::optional<Joints> {
    if (!t || !t->joints) return std::nullopt;
    const Value v = *eval.eval(*t->joints);
    Joints q;
    for (int i = 0; i < kAxes; ++i) q[i] = v.x[i];
    return q;
  };

  std::vector<Taught> taught;
  // On another arm the jog starts where a carried point is solved from: its home.
  std::optional<Joints> previous;
  if (arm.other()) {
    const auto home = arm.robot.homes.find(1);
    previous = home != arm.robot.homes.end() ? home->second : middle_of_ranges(arm.robot);
  }
  // A program's joints are the controller's values, as its pendant records them; the jog
  // runs in the model's.
  const JointConvention& counted = arm.robot.controller;
  for (const ast::TeachPoint& t : p.teach) {
    // The torch pose the main teach gives the point: where it is carried from.
    const std::optional<Joints> main = written(&t);
    const std::optional<Frame> main_tip =
        main ? std::optional<Frame>(taught_on.tip(model->controller.to_model(*main))) : std::nullopt;
    Joints shown = Joints::Zero();
    if (!arm.other()) {
      if (main) shown = *main;
    } else if (const std::optional<Joints> own = written(variant_point(arm.variant, t.name.text)); own && !t.at) {
      shown = *own;  // a fixed point taught on this arm stays as written
    } else if (!t.at) {
      if (!main_tip) return usage_error(err, "teach", fmt::format("'{}' has no joints in the teach to carry", t.name.text));
      const IkResult r = carry(kinematics, *main_tip, IkOptions{});
      if (!r.ok()) {
        fmt::print(err, "weldc teach: error: fixed point '{}' carried to '{}': {}\n", t.name.text, arm.robot.name, r.describe());
        return 1;
      }
      shown = round_as_pendant(counted.to_controller(r.joints));
    }
    if (t.at) {
      const auto it = torch.find(t.name.text);
      std::optional<Mat3> orientation;
      if (it != torch.end()) {
        orientation = it->second.R;
      } else if (arm.other() && main_tip) {
        orientation = main_tip->R;  // the torch as the main teach holds it
      }
      if (!orientation) {
        return usage_error(err, "teach", fmt::format("'{}' is bound to '{}': give its torch, --torch {}=rz,ry,rx",
                                                     t.name.text, t.at->text, t.name.text));
      }
      const Value& h = hpoints->at(t.at->text);
      const Frame target{*orientation, Eigen::Vector3d(h.x[0], h.x[1], h.x[2])};
      const IkResult r = jog(kinematics, previous, target);
      if (!r.ok()) {
        fmt::print(err, "weldc teach: error: '{}' at '{}' on '{}': {}\n", t.name.text, t.at->text, arm.robot.name,
                   r.describe());
        return 1;
      }
      // Rounded as a pendant shows them; the torch pose kept is that of the rounded joints.
      shown = round_as_pendant(counted.to_controller(r.joints));
    }
    previous = counted.to_model(shown);
    taught.push_back({&t, shown});
  }

  if (teach.in_place || teach.check) {
    const SourceFile& file = ws.sources().file(p.name.span.file);
    std::string rewritten;
    if (!arm.other()) {
      rewritten = with_joints(file.text(), taught);
    } else if (arm.variant) {
      rewritten = file.text().substr(0, arm.variant->span.begin) + variant_block(arm.robot.model, taught) +
                  file.text().substr(arm.variant->span.end);
    } else {
      // A new block after the teach: on a line of its own, indented as the teach.
      const size_t after = p.teach_span.end;
      rewritten = file.text().substr(0, after) + "\n  " + variant_block(arm.robot.model, taught) + file.text().substr(after);
    }
    // A file kept in weldc fmt's layout stays in it: the joints written can widen the teach
    // table's columns.
    if (const ast::File* parsed = ws.file(p.name.span.file); parsed && format(*parsed, file) == file.text()) {
      SourceManager sources;
      Diagnostics ignored;
      if (std::optional<std::string> formatted = format_source(sources, sources.add(file.path(), rewritten), ignored)) {
        rewritten = std::move(*formatted);
      }
    }
    if (rewritten == file.text()) return 0;
    if (teach.check) {
      fmt::print(out, "{}: program '{}' is not what weldc teaches now{}:\n", file.path(), p.name.text,
                 arm.other() ? fmt::format(" on '{}'", arm.robot.model) : "");
      for (const Taught& t : taught) {
        const ast::TeachPoint* point = arm.other() ? variant_point(arm.variant, t.point->name.text) : t.point;
        if (!arm.other() && !t.point->at) continue;
        const std::string now = joints_text(t.joints);
        const std::string was = point && point->joints ? std::string(span_text(file.text(), point->joints->span)) : "";
        if (was == now) continue;
        fmt::print(out, "  {} {}: {}, taught now {}\n", t.point->name.text,
                   t.point->at ? "at " + t.point->at->text : std::string("fixed"), was.empty() ? "not taught yet" : was, now);
      }
      return 1;
    }
    RealDisk disk;
    std::string error;
    if (!write_file_atomically(disk, file.path(), rewritten, &error)) {
      diags.error(DiagId::E0709, {}, error);
      return report(diags, ws.sources(), options, out, err);
    }
    return 0;
  }
  if (options.format == OutputFormat::kJson) {
    // One document: the points, and the run's diagnostics as every command gives them.
    Json points = Json::array();
    for (const Taught& t : taught) {
      Json point{{"name", t.point->name.text},
                 {"at", t.point->at ? Json(t.point->at->text) : Json(nullptr)},
                 {"joints_deg", Json::array()}};
      for (int i = 0; i < kAxes; ++i) point["joints_deg"].push_back(std::round(to_deg(t.joints[i]) * 100) / 100 + 0.0);
      points.push_back(std::move(point));
    }
    const Json j{{"program", p.name.text},
                 {"taught_on", arm.other() ? arm.robot.model : model->name},
                 {"points", points},
                 {"diagnostics", Json::parse(render_json(diags, ws.sources()))["diagnostics"]}};
    out << j.dump(2) << "\n";
    return 0;
  }
  if (arm.other()) {
    out << "  " << variant_block(arm.robot.model, taught) << "\n";
    return 0;
  }
  out << "  teach {\n";
  for (const Taught& t : taught) {
    out << fmt::format("    {}{} {}\n", t.point->name.text, t.point->at ? " at " + t.point->at->text : " fixed",
                       joints_text(t.joints));
  }
  out << "  }\n";
  return 0;
}

}  // namespace weldc
