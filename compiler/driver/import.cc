#include "compiler/driver/import.h"

#include <cmath>
#include <filesystem>
#include <map>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "compiler/backends/ref_reader.h"
#include "compiler/build/disk.h"
#include "compiler/front/workspace.h"
#include "compiler/sema/check.h"
#include "compiler/sema/robots.h"

namespace weldc {
namespace {

namespace fs = std::filesystem;

// A number as a person writes it: 20, 12.5, -0.25.
std::string plain(double v) {
  const double rounded = std::round(v * 10000) / 10000;
  return fmt::format("{:g}", rounded == 0 ? 0.0 : rounded);
}

std::string speed(const job::Speed& s) {
  return s.percent ? fmt::format("speed {} %", plain(s.value * 100)) : fmt::format("speed {} mm/s", plain(s.value));
}

std::string instruction(const job::Instruction& in, const job::Program& p) {
  auto name = [&p](const job::Target& t) { return job::target_name(p, t); };
  return std::visit(
      [&](const auto& o) -> std::string {
        using T = std::decay_t<decltype(o)>;
        auto pl = [](int n) { return n ? fmt::format(" pl {}", n) : std::string(); };
        if constexpr (std::is_same_v<T, job::Home>) {
          return fmt::format("home {} {}", o.number, speed(o.speed));
        } else if constexpr (std::is_same_v<T, job::MoveJ>) {
          return fmt::format("movej {} {}{}", name(o.target), speed(o.speed), pl(o.pl));
        } else if constexpr (std::is_same_v<T, job::MoveL>) {
          return fmt::format("movel {} {}{}", name(o.target), o.weave ? "weave" : speed(o.speed), pl(o.pl));
        } else if constexpr (std::is_same_v<T, job::MoveC>) {
          return fmt::format("movec {} {} {}", name(o.via), name(o.target), o.weave ? "weave" : speed(o.speed));
        } else if constexpr (std::is_same_v<T, job::IMov>) {
          return fmt::format("imov ({}, {}, {}) mm {}", plain(o.offset_mm.x()), plain(o.offset_mm.y()),
                             plain(o.offset_mm.z()), speed(o.speed));
        } else if constexpr (std::is_same_v<T, job::Touch>) {
          return fmt::format("touch {}{} {} within {} mm -> {}", o.sign > 0 ? '+' : '-', "xyz"[o.axis], speed(o.speed),
                             plain(o.within_mm), job::variable_name(o.result));
        } else if constexpr (std::is_same_v<T, job::GetP>) {
          return fmt::format("getp {}", job::variable_name(o.result));
        } else if constexpr (std::is_same_v<T, job::ArcOn>) {
          return fmt::format("arc on {}", p.conditions[o.condition].name);
        } else {
          static_assert(std::is_same_v<T, job::ArcOff>);
          return fmt::format("arc off end {}", o.end);
        }
      },
      in.op);
}

}  // namespace

int run_import(const ImportOptions& o, std::ostream& out, std::ostream& err) {
  auto usage = [&](const std::string& message) {
    fmt::print(err, "weldc import: error: {}\nRun with --help for more information.\n", message);
    return 2;
  };
  std::map<std::string, std::string> bound;  // T point -> H-point
  for (const std::string& b : o.bind) {
    const size_t eq = b.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == b.size()) return usage(fmt::format("--bind '{}' needs T01=H1", b));
    bound[b.substr(0, eq)] = b.substr(eq + 1);
  }
  Diagnostics diags;
  Workspace ws(diags, stdlib_of(o.common));
  auto fail = [&] {
    err << render_text(diags, ws.sources());
    return 1;
  };
  for (const std::string& f : o.files) {
    if (ws.load(f) < 0) return fail();
  }
  if (!ws.rules_for(o.section) && ws.load_stdlib("rules/" + o.section) < 0) return fail();
  const Declared<ast::Section> type = ws.section(o.section);
  const Declared<ast::Rules> rules = ws.rules_for(o.section);
  if (!type || !rules) {
    diags.error(DiagId::E0200, {}, fmt::format("no section type '{}' with rules among the files given or the stdlib", o.section));
    return fail();
  }
  const auto robot = robot_from_argument(ws, o.taught_on);
  if (!robot) return fail();
  const int source = ws.read_data(o.job);
  if (source < 0) return fail();
  const auto job = read_ref_job(ws.sources(), source, diags);
  if (!job) return fail();

  // The standard member: the type's defaults (the engineer writes the member's dimensions).
  const ast::Fields none;
  const auto values = parameter_values(diags, *type.decl, none, "the section type's defaults");
  const auto scope = values ? section_scope(diags, *type.decl, *values) : std::nullopt;
  const auto hpoints = scope ? rule_points(diags, *rules.decl, *scope) : std::nullopt;
  if (!hpoints) return fail();
  for (const auto& [t, h] : bound) {
    const std::string& name = t;  // a lambda cannot capture a structured binding before C++20 in clang 14
    const bool known_point =
        std::any_of(job->points.begin(), job->points.end(), [&name](const job::Point& p) { return p.name == name; });
    if (!known_point) diags.error(DiagId::E0200, {}, fmt::format("--bind {}={}: the job has no teaching point '{}'", t, h, t));
    if (!hpoints->count(h)) {
      diags.error(DiagId::E0502, {}, fmt::format("--bind {}={}: the rules for '{}' define no H-point '{}'", t, h, o.section, h));
    }
  }
  for (const job::Point& p : job->points) {
    // The file holds the controller's values, as the program's teach block does.
    if (const auto j = joint_outside_limits(*robot, robot->controller.to_model(p.joints))) {
      diags.error(DiagId::E0303, {}, fmt::format("teaching point '{}' has joint {} beyond the limits of '{}'", p.name, *j + 1, robot->name));
    }
  }
  if (diags.has_errors()) return fail();

  std::string text = fmt::format(
      "// {}: imported by weldc import from \"{}\", taught on {}.\n"
      "// Write the standard member's dimensions into 'proven on' (these are the type's defaults),\n"
      "// and each condition's welding values.\n",
      o.name, o.job, robot->name);
  text += fmt::format("import rules/{}\nimport robots/{}\n\n", o.section, robot->name);
  text += fmt::format("program {} for {} \"imported from {}\" {{\n  proven on {{ ", o.name, o.section,
                      fs::path(o.job).filename().string());
  bool first = true;
  for (const ast::SectionItem& item : type.decl->items) {
    const ast::Param* param = std::get_if<ast::Param>(&item);
    if (param == nullptr) continue;
    const Value& v = values->at(param->name.text);
    const std::string unit = canonical_unit(v.dimension);
    const bool angle = v.dimension == Dimension::of(Dimension::kAngle);
    text += fmt::format("{}{} = {}{}", first ? "" : ", ", param->name.text, plain(angle ? to_deg(v.x[0]) : v.x[0]),
                        angle ? " deg" : unit.empty() ? "" : " " + unit);
    first = false;
  }
  text += fmt::format(" }}\n  taught on {}\n  teach {{\n", robot->name);
  for (const job::Point& p : job->points) {
    std::string joints;
    for (int i = 0; i < kAxes; ++i) joints += fmt::format("{}{:.4f}", i ? ", " : "", to_deg(p.joints[i]) + 0.0);
    const auto b = bound.find(p.name);
    text += fmt::format("    {} {} joints({}) deg\n", p.name, b == bound.end() ? "fixed" : "at " + b->second, joints);
  }
  text += "  }\n";
  for (const job::Condition& c : job->program.conditions) {
    text += fmt::format("  condition {} {{ file = {} }}{}\n", c.name, c.number,
                        c.weave_width_mm ? "  // weaves: give its speed, weave_width and weave_frequency" : "");
  }
  text += "  do {\n";
  for (const job::Instruction& in : job->program.body) text += "    " + instruction(in, job->program) + "\n";
  text += "  }\n}\n";

  if (o.output.empty()) {
    out << text;
    return 0;
  }
  RealDisk disk;
  std::string error;
  if (!write_file_atomically(disk, o.output, text, &error)) {
    diags.error(DiagId::E0709, {}, error);
    return fail();
  }
  fmt::print(out, "wrote {}: program '{}' for '{}', {} teaching points ({} bound)\n", o.output, o.name, o.section,
             job->points.size(), bound.size());
  return 0;
}

}  // namespace weldc
