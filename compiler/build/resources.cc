#include "compiler/build/resources.h"

#include <algorithm>
#include <filesystem>
#include <type_traits>
#include <variant>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "compiler/front/file_reader.h"
#include "compiler/lower/lower.h"
#include "compiler/sema/check.h"
#include "compiler/urdf/mesh.h"

namespace weldc {
namespace {

// The largest mesh file a page carries (base64 in the page, a third larger): a robot's
// collision meshes are some hundred kilobytes, its finest visual ones a few megabytes.
constexpr size_t kMostMeshBytes = size_t{32} << 20;

template <typename T>
std::string kind() {
  if constexpr (std::is_same_v<T, ast::Robot>) return "robot:";
  else if constexpr (std::is_same_v<T, ast::Section>) return "section:";
  else return "program:";
}

}  // namespace

Resources::Resources(Workspace& ws, const std::vector<int>& given, const CompileOptions& options,
                     const RobotModel* robot_for_all)
    : ws_(ws), options_(options) {
  if (robot_for_all != nullptr) {
    robot_for_all_ = std::make_unique<LoadedSystem>(LoadedSystem{Kinematics(*robot_for_all), {}, {}, std::nullopt, 0.1, {}, {}, {}, std::nullopt});
  }
  for (int source = 0; source < ws.sources().size(); ++source) {
    const ast::File* file = ws.file(source);
    if (file == nullptr) continue;
    for (const ast::Declaration& decl : file->declarations) {
      if (std::holds_alternative<ast::Block>(decl)) continue;
      if (check_declaration(ws, decl)) continue;
      std::visit(
          [&](const auto& d) {
            using T = std::decay_t<decltype(d)>;
            if constexpr (std::is_same_v<T, ast::Rules>) bad_.insert("rules:" + d.section.text);
            else if constexpr (!std::is_same_v<T, ast::Block>) bad_.insert(kind<T>() + d.name.text);
          },
          decl);
    }
  }
  for (const int source : given) {
    for (const ast::Declaration& decl : ws.file(source)->declarations) {
      if (const ast::Block* b = std::get_if<ast::Block>(&decl)) blocks.push_back(b);
    }
  }
}

void Resources::resolve(Work& w, const ast::Name* robot_named) {
  const ast::BlockSection& s = *w.section;
  Diagnostics& diags = w.diags;
  auto cannot = [&](std::string why) -> Diagnostic& {
    return diags.error(DiagId::E0706, s.id.span, fmt::format("section '{}' cannot be compiled: {}", s.id.text, why));
  };
  const Declared<ast::Section> type = section_named(ws_, diags, s.type);
  if (!type) return;
  if (bad_.count("section:" + s.type.text)) {
    cannot(fmt::format("its section type '{}' has errors", s.type.text))
        .secondary.push_back({type.decl->name.span, "the section type: its errors are reported where they are"});
    return;
  }
  const Declared<ast::Rules> rules = ws_.rules_for(s.type.text);
  if (!rules) {
    cannot(fmt::format("there are no rules for section type '{}'", s.type.text)).help =
        fmt::format("import the file with 'rules for {}'", s.type.text);
    return;
  }
  if (bad_.count("rules:" + s.type.text)) {
    cannot(fmt::format("the rules for '{}' have errors", s.type.text))
        .secondary.push_back({rules.decl->section.span, "the rules: their errors are reported where they are"});
    return;
  }
  const ast::Program* program = program_of(s, diags);
  if (program == nullptr) return;
  const job::Program* lowered = lowered_program(*program);
  if (lowered == nullptr) {
    Diagnostic& d = cannot(fmt::format("its standard program '{}' has errors", program->name.text));
    d.secondary.push_back({program->name.span, "the program: its errors are reported where they are"});
    d.notes.push_back("a program is checked on its standard member: an error there may lie in its section type's "
                      "or its rules' file, where it is reported");
    return;
  }
  const LoadedSystem* robot = robot_system(robot_named ? *robot_named : s.robot, diags);
  if (robot == nullptr) return;
  w.inputs.section = &s;
  w.inputs.type = type.decl;
  w.inputs.parameters = checked_parameters_of(*type.decl);
  w.inputs.rules = rules.decl;
  w.inputs.program = lowered;
  w.inputs.robot = &robot->kinematics;
  w.inputs.carries = &carries_;
  w.inputs.controller = {robot->kinematics.robot().controller, robot->kinematics.robot().limits,
                         robot->controller.pulses_per_degree,  robot->controller.zero_pulse,
                         robot->controller.tip_tolerance_mm,   robot->controller.tool_frame,
                         robot->controller.user_frame,         frame_from(robot->kinematics.robot().base).inverse(),
                         robot->kinematics.robot().max_speed,  frame_from(robot->kinematics.robot().tool),
                         robot->controller.calls,              robot->controller.io};
  if (robot->uncertainty) w.inputs.uncertainty = &*robot->uncertainty;
  w.inputs.accuracy_tolerance_mm = options_.accuracy_tolerance_mm.value_or(robot->accuracy_tolerance_mm);
  if (options_.simulate) w.inputs.simulation = &robot->simulation;
  w.meshes = &robot->drawn;
  if (robot->address) w.controller = &*robot->address;
  w.resolved = true;
}

const ast::Program* Resources::program_of(const ast::BlockSection& s, Diagnostics& diags) {
  if (s.program) {
    const Declared<ast::Program> named = ws_.program(s.program->text);
    if (!named) {
      unknown_declaration(ws_, diags, s.program->span, fmt::format("unknown standard program '{}'", s.program->text));
      return nullptr;
    }
    if (named.decl->section.text != s.type.text) {
      diags.error(DiagId::E0204, s.program->span,
                  fmt::format("program '{}' is for section type '{}', not '{}'", s.program->text,
                              named.decl->section.text, s.type.text));
      return nullptr;
    }
    return named.decl;
  }
  auto cannot = [&](std::string why) -> Diagnostic& {
    return diags.error(DiagId::E0706, s.id.span, fmt::format("section '{}' cannot be compiled: {}", s.id.text, why));
  };
  const std::vector<const ast::Program*> candidates = ws_.programs_for(s.type.text);
  if (candidates.empty()) {
    cannot(fmt::format("there is no standard program for section type '{}'", s.type.text)).help =
        fmt::format("import one, or name one on the section: section {} : {} {{ ... }} robot {} program NAME",
                    s.id.text, s.type.text, s.robot.text);
    return nullptr;
  }
  if (candidates.size() > 1) {
    cannot(fmt::format("section type '{}' has {} standard programs", s.type.text, candidates.size())).help =
        fmt::format("name one: ... program {}", candidates[0]->name.text);
    return nullptr;
  }
  return candidates[0];
}

// A section type's parameters checked once for all its sections; none where they have
// errors (each section then checks them in its own sink and says so).
const SectionParameters* Resources::checked_parameters_of(const ast::Section& type) {
  const auto [it, inserted] = parameters_.try_emplace(&type);
  if (inserted) {
    Diagnostics scratch;
    it->second = checked_parameters(scratch, type);
  }
  return it->second ? &*it->second : nullptr;
}

const job::Program* Resources::lowered_program(const ast::Program& p) {
  const auto [it, inserted] = programs_.try_emplace(p.name.text);
  if (inserted && !bad_.count("program:" + p.name.text)) it->second = lower_program(ws_, p);
  return it->second ? &*it->second : nullptr;
}

void Resources::warn_of_systems_without_link_volumes(Diagnostics& diags) const {
  for (const auto& [name, system] : robots_) {
    if (!system) continue;
    const ArmVolume& volume = system->kinematics.robot().volume;
    if (std::any_of(volume.links.begin(), volume.links.end(), [](const auto& capsules) { return !capsules.empty(); })) continue;
    const bool torch_or_cart = !volume.torch.empty() || !volume.cart.empty();
    Diagnostic& d = diags.warning(
        DiagId::W0703, system->first_named,
        torch_or_cart ? fmt::format("robot system '{}' gives no volume for its links: the path simulation checks only its "
                                    "torch and its cart against the plates",
                                    name)
                      : fmt::format("robot system '{}' gives no volumes: the path simulation checks nothing of it against "
                                    "the plates",
                                    name));
    d.help = "describe the arm's links as capsules, `volume link N { from = ..., to = ..., radius = ... }` (docs/language.md)";
  }
}

void Resources::find_meshes(Diagnostics& diags) {
  for (const auto& [name, system] : robots_) {
    if (!system) continue;
    std::vector<std::string> missing, tried;
    Span first_missing;
    for (const RobotMesh& m : system->meshes) {
      const std::string file = std::filesystem::path(m.file).filename().string();
      std::vector<std::string> looked;
      const std::string path = find_mesh(m.file, options_.package_paths, m.written_in, looked);
      std::string bytes, why;
      if (path.empty()) {
        why = "not found";
        tried.insert(tried.end(), looked.begin(), looked.end());
      } else if (FileReader::Result read = read_regular_file(path, kMostMeshBytes); read.status == FileReader::Status::kTooLarge) {
        why = fmt::format("{} MB, more than a page carries", read.size >> 20);
      } else if (read.status != FileReader::Status::kRead) {
        why = "cannot be read";
      } else if (bytes = std::move(read.text); !parse_stl(bytes, &why)) {
        why = "not STL: " + why;
      }
      if (why.empty()) {
        system->drawn.push_back({m.link, frame_from(m.pose), m.scale, std::move(bytes)});
        continue;
      }
      if (missing.empty()) first_missing = m.span;
      missing.push_back(fmt::format("'{}' ({})", file, why));
    }
    if (missing.empty()) continue;
    std::string list;
    for (const std::string& m : missing) list += fmt::format("{}{}", list.empty() ? "" : ", ", m);
    Diagnostic& d = diags.warning(DiagId::W0704, first_missing,
                                  fmt::format("robot system '{}': its links are drawn by their capsules where its meshes "
                                              "are not: {}",
                                              name, list));
    if (!tried.empty()) {
      std::string where;
      for (const std::string& t : tried) where += fmt::format("{}{}", where.empty() ? "" : ", ", t);
      d.notes.push_back("looked for at " + where);
    }
    d.help = "give --package-path DIR (or $ROS_PACKAGE_PATH) for package:// meshes";
  }
}

const Resources::LoadedSystem* Resources::robot_system(const ast::Name& name, Diagnostics& diags) {
  if (robot_for_all_) return robot_for_all_.get();
  const Declared<ast::Robot> robot = ws_.robot(name.text);
  if (!robot) {
    Diagnostic& d = unknown_declaration(ws_, diags, name.span, fmt::format("unknown robot system '{}'", name.text));
    if (auto near = closest(name.text, ws_.robot_names())) d.help = fmt::format("did you mean '{}'?", *near);
    return nullptr;
  }
  const auto [it, inserted] = robots_.try_emplace(name.text);
  if (inserted && !bad_.count("robot:" + name.text)) {
    std::optional<RobotSystem> system = weldc::robot_system(ws_, *robot.decl);
    // A controller takes one of weldc's formats: known only here, where the back-ends are.
    if (system && system->address) {
      const std::vector<std::string> names = backend_names();
      const std::string& target = system->address->target;
      if (std::find(names.begin(), names.end(), target) == names.end()) {
        Diagnostic d{DiagId::E0200, system->address->target_span, fmt::format("unknown back-end '{}'", target), "", {}, {}, "", {}};
        if (auto near = closest(target, names)) d.help = fmt::format("did you mean '{}'?", *near);
        d.notes.push_back(fmt::format("the back-ends are {}", fmt::join(names, ", ")));
        refusals_[name.text] = std::move(d);
        system.reset();
      }
    }
    if (system) {
      SimulationOptions simulation;
      simulation.limits.clearance_mm = options_.clearance_mm;
      const Placement placement = options_.placement.value_or(system->placement);
      if (placement.offset_mm > 0 || placement.turn_rad > 0) simulation.placement = placement;
      it->second = std::make_unique<LoadedSystem>(LoadedSystem{Kinematics(system->model), system->controller, simulation,
                                                               system->uncertainty, system->accuracy_tolerance_mm, name.span,
                                                               system->meshes, {}, system->address});
    }
  }
  if (!it->second) {
    // What only the build can say of it (the checker has said the rest), with each section it
    // refuses: a repeat is counted once.
    if (const auto refusal = refusals_.find(name.text); refusal != refusals_.end()) diags.report(refusal->second);
    diags.error(DiagId::E0706, name.span, fmt::format("robot system '{}' has errors", name.text));
  }
  return it->second.get();
}

}  // namespace weldc
