#include "compiler/driver/compile.h"

#include <atomic>
#include <cmath>
#include <functional>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <utility>

#include <unistd.h>

#include <fmt/compile.h>
#include <fmt/format.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include "compiler/backends/backend.h"
#include "compiler/driver/build_cache.h"
#include "compiler/driver/json_text.h"
#include "compiler/driver/readback.h"
#include "compiler/driver/view.h"
#include "compiler/front/parallel.h"
#include "compiler/front/workspace.h"
#include "compiler/lower/lower.h"
#include "compiler/lower/section_job.h"
#include "compiler/sema/check.h"
#include "compiler/sema/robots.h"

namespace weldc {
namespace {

using Json = nlohmann::ordered_json;

// One section of a block, from the manifest to its files.
struct Work {
  const ast::BlockSection* section = nullptr;
  SectionInputs inputs;
  bool resolved = false;     // its type, rules, program and robot are usable
  Diagnostics diags;         // its own, merged in manifest order at the end
  std::optional<job::Job> job;     // until its block is written
  std::optional<SectionOutput> output;  // what it puts in its block's folder
  SectionScene scene;  // --view: what its picture is drawn from
  // Incremental builds: its key, what the old output's cache file said of it, and what the
  // new one will (none: compiled every time).
  std::string key;
  std::optional<Json> old_record;  // a reused section's: its line of the new cache file too
  std::optional<std::string> record;  // a compiled section's line of the new cache file
  bool reused = false;
  std::vector<Diagnostic> replayed;  // a reused section's messages, as its compile gave them
};

// Two blocks whose output folders would be one (`B21P` twice, `a b.csv` and `a_b.csv`, `G1`
// and `g1` on a file system that ignores case): the second would overwrite the first, so
// neither is written, each said at its name.
void drop_blocks_sharing_a_folder(Diagnostics& diags, std::vector<const ast::Block*>& blocks) {
  std::map<std::string, std::vector<const ast::Block*>> by_folder;
  for (const ast::Block* b : blocks) by_folder[section_id_key(file_stem(b->name.text))].push_back(b);
  std::set<const ast::Block*> dropped;
  for (const auto& entry : by_folder) {
    const std::vector<const ast::Block*>& same = entry.second;
    if (same.size() < 2) continue;
    for (size_t i = 1; i < same.size(); ++i) {
      if (same[i]->name.text == same[0]->name.text) continue;  // declared twice: E0201 says so
      Diagnostic& d = diags.error(DiagId::E0713, same[i]->name.span,
                                  fmt::format("block '{}' would write the output folder '{}' that block '{}' writes",
                                              same[i]->name.text, file_stem(same[i]->name.text), same[0]->name.text));
      d.secondary.push_back({same[0]->name.span, "the other block"});
      d.notes.push_back("neither is written: one would overwrite the other (folders are told apart without case, "
                        "and characters a file name cannot hold become '_')");
      d.help = "give the blocks names that differ in more than case or punctuation";
    }
    dropped.insert(same.begin(), same.end());
  }
  std::erase_if(blocks, [&](const ast::Block* b) { return dropped.count(b) > 0; });
}

// The declarations a block's sections share, checked and prepared once.
class Resources {
 public:
  // `robot_for_all`, if given, welds every section in place of its own robot system.
  Resources(Workspace& ws, const std::vector<int>& given, const CompileOptions& options,
            const RobotModel* robot_for_all = nullptr)
      : ws_(ws), options_(options) {
    if (robot_for_all != nullptr) {
      robot_for_all_ = std::make_unique<LoadedSystem>(LoadedSystem{Kinematics(*robot_for_all), {}, {}, std::nullopt, 0.1});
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

  std::vector<const ast::Block*> blocks;

  // Resolves what a section needs, or reports to `w.diags` why it cannot be compiled.
  void resolve(Work& w) {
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
    const ast::Program* program = nullptr;
    if (s.program) {
      const Declared<ast::Program> named = ws_.program(s.program->text);
      if (!named) {
        unknown_declaration(ws_, diags, s.program->span, fmt::format("unknown standard program '{}'", s.program->text));
        return;
      }
      if (named.decl->section.text != s.type.text) {
        diags.error(DiagId::E0204, s.program->span,
                    fmt::format("program '{}' is for section type '{}', not '{}'", s.program->text,
                                named.decl->section.text, s.type.text));
        return;
      }
      program = named.decl;
    } else {
      const std::vector<const ast::Program*> candidates = ws_.programs_for(s.type.text);
      if (candidates.empty()) {
        cannot(fmt::format("there is no standard program for section type '{}'", s.type.text)).help =
            fmt::format("import one, or name one on the section: section {} : {} {{ ... }} robot {} program NAME",
                        s.id.text, s.type.text, s.robot.text);
        return;
      }
      if (candidates.size() > 1) {
        cannot(fmt::format("section type '{}' has {} standard programs", s.type.text, candidates.size())).help =
            fmt::format("name one: ... program {}", candidates[0]->name.text);
        return;
      }
      program = candidates[0];
    }
    const job::Program* lowered = lowered_program(*program);
    if (lowered == nullptr) {
      Diagnostic& d = cannot(fmt::format("its standard program '{}' has errors", program->name.text));
      d.secondary.push_back({program->name.span, "the program: its errors are reported where they are"});
      d.notes.push_back("a program is checked on its standard member: an error there may lie in its section type's "
                        "or its rules' file, where it is reported");
      return;
    }
    const LoadedSystem* robot = robot_system(s.robot, diags);
    if (robot == nullptr) return;
    w.inputs.section = &s;
    w.inputs.type = type.decl;
    w.inputs.parameters = checked_parameters_of(*type.decl);
    w.inputs.rules = rules.decl;
    w.inputs.program = lowered;
    w.inputs.robot = &robot->kinematics;
    w.inputs.controller = {robot->kinematics.robot().limits, robot->controller.pulses_per_degree,
                           robot->controller.tip_tolerance_mm};
    if (robot->uncertainty) w.inputs.uncertainty = &*robot->uncertainty;
    w.inputs.accuracy_tolerance_mm = options_.accuracy_tolerance_mm.value_or(robot->accuracy_tolerance_mm);
    if (options_.simulate) w.inputs.simulation = &robot->simulation;
    w.resolved = true;
  }

 private:
  template <typename T>
  static std::string kind() {
    if constexpr (std::is_same_v<T, ast::Robot>) return "robot:";
    else if constexpr (std::is_same_v<T, ast::Section>) return "section:";
    else return "program:";
  }

  // A section type's parameters checked once for all its sections; none where they have
  // errors (each section then checks them in its own sink and says so).
  const SectionParameters* checked_parameters_of(const ast::Section& type) {
    const auto [it, inserted] = parameters_.try_emplace(&type);
    if (inserted) {
      Diagnostics scratch;
      it->second = checked_parameters(scratch, type);
    }
    return it->second ? &*it->second : nullptr;
  }

  const job::Program* lowered_program(const ast::Program& p) {
    const auto [it, inserted] = programs_.try_emplace(p.name.text);
    if (inserted && !bad_.count("program:" + p.name.text)) it->second = lower_program(ws_, p);
    return it->second ? &*it->second : nullptr;
  }

  // A robot system ready for the sections: its kinematics and its controller.
  struct LoadedSystem {
    Kinematics kinematics;
    ControllerSettings controller;
    SimulationOptions simulation;
    std::optional<ModelUncertainty> uncertainty;
    double accuracy_tolerance_mm = 0.1;
  };

  const LoadedSystem* robot_system(const ast::Name& name, Diagnostics& diags) {
    if (robot_for_all_) return robot_for_all_.get();
    const Declared<ast::Robot> robot = ws_.robot(name.text);
    if (!robot) {
      Diagnostic& d = unknown_declaration(ws_, diags, name.span, fmt::format("unknown robot system '{}'", name.text));
      if (auto near = closest(name.text, ws_.robot_names())) d.help = fmt::format("did you mean '{}'?", *near);
      return nullptr;
    }
    const auto [it, inserted] = robots_.try_emplace(name.text);
    if (inserted && !bad_.count("robot:" + name.text)) {
      if (auto system = weldc::robot_system(ws_, *robot.decl)) {
        SimulationOptions simulation;
        simulation.limits.clearance_mm = options_.clearance_mm;
        const Placement placement = options_.placement.value_or(system->placement);
        if (placement.offset_mm > 0 || placement.turn_rad > 0) simulation.placement = placement;
        it->second = std::make_unique<LoadedSystem>(LoadedSystem{Kinematics(system->model), system->controller, simulation,
                                                                 system->uncertainty, system->accuracy_tolerance_mm});
      }
    }
    if (!it->second) {
      diags.error(DiagId::E0706, name.span, fmt::format("robot system '{}' has errors", name.text));
    }
    return it->second.get();
  }

  Workspace& ws_;
  const CompileOptions& options_;
  std::set<std::string> bad_;  // "kind:name" of declarations with errors
  std::map<std::string, std::optional<job::Program>> programs_;
  std::map<const ast::Section*, std::optional<SectionParameters>> parameters_;
  std::map<std::string, std::unique_ptr<LoadedSystem>> robots_;
  std::unique_ptr<LoadedSystem> robot_for_all_;
};

// The longest file name and path the file system holding the output folder takes (POSIX's
// minimums where it will not say): a longer one would fail the block's whole write.
struct NameLimits {
  size_t name = 255;
  size_t path = 4095;
};

NameLimits name_limits(const std::string& dir) {
  NameLimits limits;
  if (const long n = ::pathconf(dir.c_str(), _PC_NAME_MAX); n > 0) limits.name = static_cast<size_t>(n);
  if (const long n = ::pathconf(dir.c_str(), _PC_PATH_MAX); n > 0) limits.path = static_cast<size_t>(n) - 1;
  return limits;
}

// The hidden name a block's folder is written under, at its longest.
std::string staged_folder(const std::string& block) { return staged_folder_name(file_stem(block), kStagedFolders - 1); }

// A name in a message: its start and its end (a file's extension), when it is too long to
// print whole.
std::string shortened(const std::string& name) {
  return name.size() <= 40 ? name : name.substr(0, 24) + "..." + name.substr(name.size() - 8);
}

// Where a section's files are written: its robot system's folder and each file's name must
// fit the file system, or the block's write fails as a whole; so the section is refused.
void refuse_names_too_long(Work& w, const NameLimits& limits, const std::string& out_dir, const std::string& block) {
  auto refuse = [&](const std::string& why) {
    Diagnostic& d = w.diags.error(DiagId::E0714, w.section->id.span,
                                  fmt::format("section '{}' cannot be written: {}", shortened(w.section->id.text), why));
    d.notes.push_back("the other sections of the block are written");
    d.help = "give the section (or its robot system) a shorter name";
    w.job.reset();
    w.output.reset();
    w.record.reset();
    w.old_record.reset();
  };
  const std::string folder = file_stem(w.section->robot.text);
  if (folder.size() > limits.name) {
    return refuse(fmt::format("its robot system's folder '{}' is {} bytes long, and a file name here can be {} at most",
                              shortened(folder), folder.size(), limits.name));
  }
  const size_t base = out_dir.size() + 1 + staged_folder(block).size() + 1 + folder.size() + 1;
  if (!w.output) return;
  for (const SectionOutput::Target& target : w.output->targets) {
    for (const OutputFile& f : target.files) {
      if (f.name.size() > limits.name) {
        return refuse(fmt::format("the name of its {} file '{}' is {} bytes long, and a file name here can be {} at most",
                                  target.target, shortened(f.name), f.name.size(), limits.name));
      }
      if (base + f.name.size() > limits.path) {
        return refuse(fmt::format("the path of its {} file is {} bytes long, and a path here can be {} at most",
                                  target.target, base + f.name.size(), limits.path));
      }
    }
  }
}

// To a tenth, as a person reads it: 122.1, not 122.10000000000001.
double tenths(double v) { return std::round(v * 10) / 10; }

// 5123.4 s as "1 h 25 min 23 s"; under a minute as "42.1 s".
std::string duration(double seconds) {
  if (seconds < 60) return fmt::format("{:.1f} s", seconds);
  const long s = std::lround(seconds);
  if (s < 3600) return fmt::format("{} min {:02} s", s / 60, s % 60);
  return fmt::format("{} h {:02} min {:02} s", s / 3600, (s % 3600) / 60, s % 60);
}

// A teaching point's entry in index.json: its name, whether it was retargeted, the tip's pose
// and the joints in degrees.
void write_point(JsonText& json, const job::Point& p) {
  const XyzZyx pose = xyz_zyx_of(p.tip);
  json.begin_object();
  json.key("name");
  json.value(p.name);
  json.key("kind");
  json.value(p.retargeted ? "retargeted" : "fixed");
  json.key("pose");
  json.begin_array();
  for (const double v : {pose.x, pose.y, pose.z, to_deg(pose.rz), to_deg(pose.ry), to_deg(pose.rx)}) json.value(v);
  json.end_array();
  json.key("joints_deg");
  json.begin_array();
  for (int i = 0; i < kAxes; ++i) json.value(to_deg(p.joints[i]));
  json.end_array();
  json.end_object();
}

// A number, or null where there is none.
void value_or_null(JsonText& json, const std::optional<double>& v) {
  if (v) json.value(*v);
  else json.null();
}

// What a compiled section puts in its block's folder: its files per target, each with its
// entry of index.json, and its line of the summaries.
SectionOutput section_output(const job::Job& j, std::vector<std::pair<const Backend*, std::vector<OutputFile>>> files,
                             const std::vector<double>& written_deviation_mm) {
  SectionOutput out;
  out.program = j.program->name;
  const auto& sim = j.simulation;
  out.simulated = sim.has_value();
  out.cycle_s = sim ? sim->cycle_s : j.estimated_cycle_s;
  out.arc_s = sim ? sim->arc_time_s : j.arc_time_s;
  if (sim && sim->nearest.measured()) out.clearance_mm = sim->nearest.mm;
  const std::string folder = file_stem(j.robot);
  for (size_t t = 0; t < files.size(); ++t) {
    auto& [target, outputs] = files[t];
    // At the depth of index.json's entries (docs/compile.md lists the fields).
    JsonText entry(2);
    entry.reserve(512 + 600 * j.points.size());  // an entry takes some 540 bytes a point
    entry.begin_object();
    for (const auto& [key, text] : {std::pair<const char*, std::string_view>{"section", j.section},
                                    {"type", j.program->section_type},
                                    {"program", j.program->name},
                                    {"robot", j.robot},
                                    {"target", target->name()}}) {
      entry.key(key);
      entry.value(text);
    }
    entry.key("files");
    entry.begin_array();
    for (const OutputFile& f : outputs) entry.value(folder + "/" + f.name);
    entry.end_array();
    if (sim) {
      entry.key("simulated_cycle_s");
      entry.value(tenths(sim->cycle_s));
      entry.key("min_clearance_mm");
      value_or_null(entry, sim->nearest.measured() ? std::optional(tenths(sim->nearest.mm)) : std::nullopt);
      if (sim->nearest.measured()) {
        entry.key("min_clearance_between");
        entry.begin_array();
        entry.value(sim->nearest.part);
        entry.value(sim->nearest.other);
        entry.end_array();
        entry.key("min_clearance_at");
        entry.value(sim->nearest_at);
      }
      entry.key("placement");
      if (sim->placement.empty()) entry.null();
      else entry.value(sim->placement);
    } else {
      entry.key("estimated_cycle_s");
      entry.value(tenths(j.estimated_cycle_s));
    }
    entry.key("written_tip_deviation_mm");
    entry.value(std::round(written_deviation_mm[t] * 1e6) / 1e6);
    entry.key("predicted_tip_error_mm");
    value_or_null(entry, j.predicted_tip_error_mm ? std::optional(std::round(*j.predicted_tip_error_mm * 1e3) / 1e3)
                                                  : std::nullopt);
    entry.key("points");
    entry.begin_array();
    for (const job::Point& p : j.points) write_point(entry, p);
    entry.end_array();
    entry.end_object();
    out.targets.push_back(SectionOutput::Target{std::string(target->name()), std::move(outputs), "    " + entry.text()});
  }
  return out;
}

// What an incremental build needs to reuse sections and remember them: null (weldc simulate,
// weldc view, or a weldc that cannot identify itself) compiles every section and keeps nothing.
struct Incremental {
  const Workspace& ws;
  const std::vector<int>& manifests;
  SectionKeys keys;
  bool reuse = true;  // false: --rebuild, the sections compiled anew and remembered
  Disk& disk;
  std::string out_dir;
};

// Compiles one resolved section and emits it for every target, or reuses what the old output
// kept of it; a target that refuses it leaves the section with no files at all. Whatever goes
// wrong in here stays in this section: an exception (a bug in weldc) becomes its error, and
// the other sections go on.
void compile_one(Work& w, const std::vector<const Backend*>& targets, const Incremental* incremental,
                 const std::string& block_folder) {
  if (!w.resolved) return;
  const size_t resolved_messages = w.diags.all().size();
  if (incremental != nullptr && incremental->reuse && w.old_record) {
    const std::filesystem::path folder = std::filesystem::path(incremental->out_dir) / block_folder;
    const ReadOld read = [&](const std::string& relative) { return incremental->disk.read_file(folder / relative); };
    if (std::optional<CachedSection> cached =
            reuse_record(*w.old_record, w.key, *w.section, incremental->ws, file_stem(w.section->robot.text), read)) {
      w.replayed = std::move(cached->diagnostics);
      w.output = std::move(cached->output);
      w.reused = true;
      return;
    }
  }
  try {
    w.job = compile_section(w.inputs, w.diags);
    std::vector<std::pair<const Backend*, std::vector<OutputFile>>> files;  // per target
    std::vector<double> written_deviation_mm;  // per target: the worst tip error of the joints as written
    for (const Backend* target : targets) {
      if (!w.job) break;
      auto emitted = target->emit(*w.job, w.diags, w.section->id.span);
      const std::optional<double> deviation =
          emitted ? written_deviation(*w.job, *target, *emitted, *w.inputs.robot, w.diags, w.section->id.span)
                  : std::nullopt;
      if (!deviation) {
        w.job.reset();
        break;
      }
      files.emplace_back(target, std::move(*emitted));
      written_deviation_mm.push_back(*deviation);
    }
    if (w.job) w.output = section_output(*w.job, std::move(files), written_deviation_mm);
  } catch (const std::exception& e) {
    w.job.reset();
    w.output.reset();
    w.diags.error(DiagId::E0711, w.section->id.span,
                  fmt::format("section '{}': internal error in weldc: {}", w.section->id.text, e.what()))
        .help = "please report it with this section; the other sections are compiled";
    return;  // not remembered: the next run tries again
  }
  if (incremental == nullptr) return;
  CachedSection cached{w.key, w.output, {}};
  cached.diagnostics.assign(w.diags.all().begin() + static_cast<std::ptrdiff_t>(resolved_messages), w.diags.all().end());
  w.record = section_record(cached, *w.section, incremental->ws, incremental->manifests);
}

// The files of one block's folder, by name, and which of them are the block's own rather than
// a section's.
struct BlockFolder {
  std::map<std::string, std::string> files;
  std::vector<std::string> own;  // index.json, a summary per robot system, the block's summary
};

// The files of one block: the jobs, index.json, a summary per robot system, and the block's
// summary: every robot system's total and the block's welding time. The sections' job files
// are moved out of their outputs, which nothing reads after: a block's jobs are megabytes.
BlockFolder block_files(const ast::Block& block, std::vector<Work>& work) {
  BlockFolder folder;
  std::map<std::string, std::string>& files = folder.files;
  // As nlohmann's dump(2) of {"block", "jobs", "failed"} writes it, the entries as they are,
  // into the file's text as they come (a block's index.json is a megabyte: not copied again).
  std::string index = "{\n  \"block\": " + Json(block.name.text).dump() + ",\n  \"jobs\": ";
  size_t entries_size = 0;
  for (const Work& w : work) {
    if (!w.output) continue;
    for (const SectionOutput::Target& target : w.output->targets) entries_size += target.entry.size() + 2;
  }
  index.reserve(index.size() + entries_size + 64);  // grown once, not copied a dozen times
  bool no_jobs = true;
  Json failed = Json::array();
  std::vector<std::string> robot_order;
  std::map<std::string, std::vector<const Work*>> by_robot;
  for (Work& w : work) {
    const std::string& robot = w.section->robot.text;
    if (!by_robot.count(robot)) robot_order.push_back(robot);
    by_robot[robot].push_back(&w);
    if (!w.output) {
      failed.push_back(w.section->id.text);
      continue;
    }
    const std::string robot_folder = file_stem(robot);
    for (SectionOutput::Target& target : w.output->targets) {
      for (OutputFile& f : target.files) files[robot_folder + "/" + f.name] = std::move(f.contents);
      index += no_jobs ? "[\n" : ",\n";
      index += target.entry;
      no_jobs = false;
    }
  }
  index += no_jobs ? "[]" : "\n  ]";
  index += ",\n  \"failed\": " + dump_nested(failed, 2) + "\n}\n";
  files["index.json"] = std::move(index);
  folder.own.push_back("index.json");

  // The robot systems weld at once, each its jobs one after another: the block takes as long
  // as the longest of them.
  std::string block_text = fmt::format("block {}: {} robot {}, welding at once\n\n", block.name.text, robot_order.size(),
                                       robot_order.size() == 1 ? "system" : "systems");
  block_text += fmt::format("{:<12} {:>5} {:>8} {:>18} {:>18}\n", "robot", "jobs", "refused", "cycle", "arc");
  double longest = 0;
  std::string longest_robot;
  for (const std::string& robot : robot_order) {
    std::string text = fmt::format("{}: block {}, jobs in welding order\n\n", robot, block.name.text);
    // Simulated jobs (compile --simulate) say their least clearance too.
    const std::vector<const Work*>& jobs_of_robot = by_robot[robot];
    const bool simulated =
        std::any_of(jobs_of_robot.begin(), jobs_of_robot.end(), [](const Work* w) { return w->output.has_value(); }) &&
        std::all_of(jobs_of_robot.begin(), jobs_of_robot.end(), [](const Work* w) { return !w->output || w->output->simulated; });
    // Columns as wide as their longest name, at least as wide as the usual ones.
    size_t id_width = 12, type_width = 20, program_width = 24;
    for (const Work* w : jobs_of_robot) {
      id_width = std::max(id_width, w->section->id.text.size());
      type_width = std::max(type_width, w->section->type.text.size());
      if (w->output) program_width = std::max(program_width, w->output->program.size());
    }
    text += fmt::format("{:>4}  {:<{}} {:<{}} {:<{}} {:>10} {:>10}{}\n", "#", "section", id_width, "type", type_width,
                        "program", program_width, "cycle s", "arc s", simulated ? "  clearance mm" : "");
    double cycle = 0, arc = 0;
    int compiled = 0, refused = 0, n = 0;
    for (const Work* w : by_robot[robot]) {
      ++n;
      if (!w->output) {
        ++refused;
        fmt::format_to(std::back_inserter(text), FMT_COMPILE("{:>4}  {:<{}} {:<{}} refused: see the compiler's messages\n"), n,
                       w->section->id.text, id_width, w->section->type.text, type_width);
        continue;
      }
      ++compiled;
      const SectionOutput& job = *w->output;
      cycle += job.cycle_s;
      arc += job.arc_s;
      std::string clearance;
      if (job.simulated) clearance = fmt::format("  {:>12}", job.clearance_mm ? fmt::format("{:.1f}", *job.clearance_mm) : "-");
      // A line a section: its format compiled, not parsed again for each of a ship's sections.
      fmt::format_to(std::back_inserter(text), FMT_COMPILE("{:>4}  {:<{}} {:<{}} {:<{}} {:>10.1f} {:>10.1f}{}\n"), n,
                     w->section->id.text, id_width, w->section->type.text, type_width, job.program, program_width, job.cycle_s,
                     job.arc_s, clearance);
    }
    text += fmt::format("\ntotal: {} jobs{}, cycle {} (arc {}), {}\n", compiled,
                        refused ? fmt::format(", {} refused", refused) : "", duration(cycle), duration(arc),
                        simulated ? "simulated" : "home moves not counted");
    files[file_stem(robot) + "/summary.txt"] = text;
    folder.own.push_back(file_stem(robot) + "/summary.txt");
    block_text += fmt::format("{:<12} {:>5} {:>8} {:>18} {:>18}\n", robot, compiled, refused, duration(cycle), duration(arc));
    if (cycle > longest) longest = cycle, longest_robot = robot;
  }
  if (!longest_robot.empty()) {
    block_text += fmt::format("\nthe block's welding time: {}, of '{}' (the robot systems weld at once)\n", duration(longest),
                              longest_robot);
  }
  files["summary.txt"] = block_text;
  folder.own.push_back("summary.txt");
  return folder;
}

// The hash of a block folder's description, as the block list keeps it: none for a folder
// that cannot be described.
std::optional<std::string> folder_description_hash(Disk& disk, const std::filesystem::path& dir) {
  const std::optional<std::string> described = disk.describe_folder(dir);
  if (!described) return std::nullopt;
  return content_hash(*described);
}

struct BlockWork {
  const ast::Block* block = nullptr;  // none for a block passed over unread
  const Workspace::SkippedBlock* skipped = nullptr;  // that block
  std::string folder_hash;  // its folder's description's hash, as checked
  // Written, in an incremental build: the hash of its folder's description once put in place,
  // for the block list (taken by the thread that placed it, not at the end of the run).
  std::optional<std::string> placed_folder_hash;
  size_t sections = 0;
  std::vector<Work> work;  // a section each, in manifest order, while the block is compiled
  std::vector<Diagnostic> messages;  // then what its sections said, in manifest order
  int compiled = 0;
  bool written = false;
  std::string error;  // why not written
  ReplaceNotes output_notes;
  int reused = 0;          // sections taken from the old output
  bool unchanged = false;  // every file as the old output has it: nothing written
  std::optional<OldBuild> old;  // what the old output's cache file says
  Json report;        // weldc simulate: the block's jobs as simulated
  std::string view_error;  // --view: why its page was not written

  const std::string& name() const { return block ? block->name.text : skipped->name; }
  // Where it is in its manifest (a table's block has no span of its own; its name has one).
  Span place() const { return block ? block->name.span : skipped->span; }

  // Once the block is written: its sections' messages kept, the rest let go.
  void keep_messages_only() {
    for (Work& w : work) {
      messages.insert(messages.end(), w.diags.all().begin(), w.diags.all().end());
      messages.insert(messages.end(), w.replayed.begin(), w.replayed.end());
    }
    std::vector<Work>().swap(work);
  }
};

// The page of a block's sections as far as each got (--view).
std::string block_view(const ast::Block& block, const std::vector<Work>& work) {
  std::vector<ViewSection> sections;
  for (const Work& w : work) {
    ViewSection& v = sections.emplace_back();
    v.id = w.section->id.text;
    v.type = w.section->type.text;
    v.robot = w.section->robot.text;
    if (w.resolved) {
      v.program = w.inputs.program;
      v.robot_system = w.inputs.robot;
      v.scene = &w.scene;
    }
    if (w.job && w.job->simulation) v.simulation = &*w.job->simulation;
    for (const Diagnostic& d : w.diags.all()) {
      if (d.severity() == Severity::Error) {
        v.refusal = d.message;
        break;
      }
    }
  }
  return view_page(block.name.text, sections);
}

// weldc simulate's report of a block: per section, what its simulation found, or that it was
// refused (the diagnostics say why).
Json simulation_report(const ast::Block& block, const std::vector<Work>& work) {
  Json jobs = Json::array();
  for (const Work& w : work) {
    Json entry{{"section", w.section->id.text}, {"type", w.section->type.text}, {"robot", w.section->robot.text}};
    if (!w.job || !w.job->simulation) {
      entry["refused"] = true;
      jobs.push_back(std::move(entry));
      continue;
    }
    const job::Simulation& sim = *w.job->simulation;
    entry["program"] = w.job->program->name;
    entry["simulated_cycle_s"] = tenths(sim.cycle_s);
    entry["arc_s"] = tenths(sim.arc_time_s);
    entry["samples"] = sim.samples;
    entry["min_clearance_mm"] = sim.nearest.measured() ? Json(tenths(sim.nearest.mm)) : Json(nullptr);
    if (sim.nearest.measured()) {
      entry["min_clearance_between"] = {sim.nearest.part, sim.nearest.other};
      entry["min_clearance_at"] = sim.nearest_at;
    }
    entry["least_singular_value"] = std::round(sim.least_singular_value * 1e4) / 1e4;
    entry["placement"] = sim.placement.empty() ? Json(nullptr) : Json(sim.placement);
    jobs.push_back(std::move(entry));
  }
  return Json{{"block", block.name.text}, {"jobs", jobs}};
}

std::string simulation_text(const Json& report) {
  std::string text = fmt::format("block {}\n", report["block"].get<std::string>());
  for (const Json& j : report["jobs"]) {
    text += fmt::format("  {:<12} {:<18} {:<8} ", j["section"].get<std::string>(), j["type"].get<std::string>(),
                        j["robot"].get<std::string>());
    if (j.contains("refused")) {
      text += "refused: see the messages\n";
      continue;
    }
    text += fmt::format("cycle {:.1f} s (arc {:.1f} s), margin {:.3f}", j["simulated_cycle_s"].get<double>(),
                        j["arc_s"].get<double>(), j["least_singular_value"].get<double>());
    if (!j["min_clearance_mm"].is_null()) {
      text += fmt::format(", clearance {:.1f} mm ({} to {}, {})", j["min_clearance_mm"].get<double>(),
                          j["min_clearance_between"][0].get<std::string>(), j["min_clearance_between"][1].get<std::string>(),
                          j["min_clearance_at"].get<std::string>());
    }
    if (!j["placement"].is_null()) {
      const std::string placement = j["placement"].get<std::string>();
      text += placement == "robust" ? ", placement robust" : ", placement fails (see the warning)";
    }
    text += "\n";
  }
  return text;
}

// Every option that changes what a section compiles to, spelt out for its key.
std::string options_key(const CompileOptions& options, const std::vector<const Backend*>& targets) {
  std::string key = "targets";
  for (const Backend* t : targets) key += fmt::format(" {}", t->name());
  key += fmt::format("; simulate {}; clearance {:.17g}; strict {}", options.simulate, options.clearance_mm,
                     options.common.strict);
  if (options.placement) key += fmt::format("; placement {:.17g} {:.17g}", options.placement->offset_mm, options.placement->turn_rad);
  if (options.accuracy_tolerance_mm) key += fmt::format("; accuracy {:.17g}", *options.accuracy_tolerance_mm);
  return key;
}

// The sections of a block (all, or the one `only` names), each resolved or with the reason it
// cannot be.
std::vector<Work> resolve_block(const ast::Block& block, Resources& resources, const std::string& only) {
  std::vector<Work> work;
  std::map<std::string, const ast::Name*> ids;  // by section_id_key
  for (const ast::BlockSection& s : block.sections) {
    if (!only.empty() && s.id.text != only) continue;
    Work& w = work.emplace_back();
    w.section = &s;
    w.inputs.block = block.name.text;
    if (const auto [it, inserted] = ids.emplace(section_id_key(s.id.text), &s.id); !inserted) {
      report_id_collision(w.diags, s.id, *it->second);
      continue;
    }
    resources.resolve(w);
  }
  return work;
}

}  // namespace

WeldingPostures welding_postures(Workspace& ws, const std::vector<int>& manifests, const RobotModel& robot) {
  CompileOptions options;
  options.simulate = false;
  Resources resources(ws, manifests, options, &robot);
  WeldingPostures out;
  for (const ast::Block* block : resources.blocks) {
    for (Work& w : resolve_block(*block, resources, "")) {
      ++out.sections;
      std::optional<job::Job> job;
      if (w.resolved) job = compile_section(w.inputs, w.diags);
      if (!job) {
        out.refused.push_back(w.section->id.text);
        continue;
      }
      for (const job::Point& p : job->points) {
        if (p.retargeted) out.joints.push_back(p.joints);
      }
    }
  }
  return out;
}

namespace {

// The list of blocks an incremental compile may pass over unread, as the output folder has it.
struct OldBlockList {
  std::string text;  // the file, to write it again only when it changes
  BlockList list;
};

// The blocks of the files given, in the order the files have them: those parsed and those
// passed over.
std::vector<BlockWork> blocks_in_order(const Workspace& ws, const std::vector<int>& given,
                                       const std::vector<const ast::Block*>& parsed) {
  std::vector<BlockWork> blocks;
  for (const ast::Block* b : parsed) blocks.emplace_back().block = b;
  for (const int source : given) {
    for (const Workspace::SkippedBlock& b : ws.skipped_blocks(source)) blocks.emplace_back().skipped = &b;
  }
  auto order = [&](const BlockWork& bw) {
    const Span s = bw.place();
    return std::pair(std::find(given.begin(), given.end(), s.file) - given.begin(), s.begin);
  };
  std::stable_sort(blocks.begin(), blocks.end(), [&](const BlockWork& a, const BlockWork& b) { return order(a) < order(b); });
  return blocks;
}

// Whether the blocks passed over unread can be, now that the rest is parsed: the run's other
// inputs as when they were listed, no two blocks of the files sharing a folder, and every
// passed-over block's folder as it was written. Each one's folder hash is noted.
bool passed_over_rightly(const Workspace& ws, const std::vector<int>& given, const BlockList& listed,
                         const std::string& run, std::vector<BlockWork>& blocks, Disk& disk, const std::string& out_dir,
                         int threads) {
  if (run != listed.run) return false;
  std::set<std::string> folders;
  for (const int source : given) {
    for (const ast::Declaration& decl : ws.file(source)->declarations) {
      const ast::Block* b = std::get_if<ast::Block>(&decl);
      if (b != nullptr && !folders.insert(section_id_key(file_stem(b->name.text))).second) return false;
    }
    for (const Workspace::SkippedBlock& b : ws.skipped_blocks(source)) {
      if (!folders.insert(section_id_key(file_stem(b.name))).second) return false;
    }
  }
  std::atomic<bool> intact{true};
  parallel_for(blocks.size(), threads, [&](size_t i) {
    BlockWork& bw = blocks[i];
    if (!bw.skipped || !intact) return;
    const std::optional<std::string> hash = folder_description_hash(disk, std::filesystem::path(out_dir) / file_stem(bw.name()));
    bw.folder_hash = hash.value_or("");
    if (!hash || bw.folder_hash != listed.blocks.at(bw.name()).folder) intact = false;
  });
  return intact;
}

// What the output folder's block list is to say after this run: the blocks passed over as
// they were, and each block written or left as it was whose sections all compiled without a
// message (none for a run with messages of its own: see BlockList).
BlockList block_list_after(const Workspace& ws, const std::string& run, const std::vector<BlockWork>& blocks,
                           const BlockList* listed, Disk& disk, const std::string& out_dir, int threads) {
  std::vector<std::optional<ListedBlock>> listing(blocks.size());
  parallel_for(blocks.size(), threads, [&](size_t i) {
    const BlockWork& bw = blocks[i];
    if (bw.skipped) {
      listing[i] = {listed->blocks.at(bw.name()).text, bw.sections, bw.folder_hash};
      return;
    }
    const SourceFile& file = ws.sources().file(bw.place().file);
    const bool clean = bw.written && bw.messages.empty() && bw.output_notes.warnings.empty() &&
                       bw.compiled == static_cast<int>(bw.sections);
    if (!clean || std::filesystem::path(file.path()).extension() == ".csv") return;
    // Left as it was (not placed by this run): described now.
    std::optional<std::string> folder = bw.placed_folder_hash;
    if (!folder) folder = folder_description_hash(disk, std::filesystem::path(out_dir) / file_stem(bw.name()));
    if (!folder) return;
    const Span span = bw.block->span;
    listing[i] = {content_hash(std::string_view(file.text()).substr(span.begin, span.end - span.begin)), bw.sections,
                  std::move(*folder)};
  });
  BlockList list{run, {}};
  for (size_t i = 0; i < blocks.size(); ++i) {
    if (listing[i]) list.blocks[blocks[i].name()] = std::move(*listing[i]);
  }
  return list;
}

// One compile. With `pass_over`, the blocks the old block list names are passed over unread
// where their text is as listed; none (nothing written, nothing said) when that turns out not
// to hold, for the caller to compile again reading every block.
std::optional<int> compile_blocks(const std::vector<std::string>& paths, const CompileOptions& options, Disk& disk,
                                  const OldBlockList* old_list, bool pass_over, std::ostream& out, std::ostream& err) {
  std::vector<const Backend*> targets;
  for (const std::string& name : options.targets) {
    const Backend* b = backend_named(name);
    if (b == nullptr) {
      std::string known;
      for (const std::string& k : backend_names()) known += (known.empty() ? "" : ", ") + k;
      fmt::print(err, "weldc compile: error: unknown target '{}' (this weldc has: {})\nRun with --help for more information.\n",
                 name, known);
      return 2;
    }
    if (std::find(targets.begin(), targets.end(), b) != targets.end()) continue;
    // Two variants of one format (tp and tp:r30ib) would write the same files.
    auto format = [](std::string_view target) { return target.substr(0, target.find(':')); };
    for (const Backend* other : targets) {
      if (format(other->name()) != format(b->name())) continue;
      fmt::print(err, "weldc compile: error: targets '{}' and '{}' write the same files: give one of them\n"
                      "Run with --help for more information.\n", other->name(), b->name());
      return 2;
    }
    targets.push_back(b);
  }
  const int threads = threads_or_all(options.threads);

  Diagnostics diags;
  Workspace ws(diags, stdlib_of(options.common));
  ws.set_parse_threads(threads);
  if (pass_over) {
    ws.set_block_filter([&](std::string_view name, std::string_view text) {
      const auto it = old_list->list.blocks.find(std::string(name));
      return it != old_list->list.blocks.end() && it->second.text == content_hash(text);
    });
  }
  std::vector<int> given;
  for (const std::string& path : paths) given.push_back(ws.load(path));
  auto report = [&] {
    if (options.common.format == OutputFormat::kJson) {
      out << render_json(diags, ws.sources());
    } else {
      err << render_text(diags, ws.sources());
    }
  };
  if (std::find(given.begin(), given.end(), -1) != given.end()) {
    report();
    return 1;
  }
  Resources resources(ws, given, options);
  // A table that lacks a parameter's column: a warning, or (--strict) no output for it.
  ws.set_strict_tables(options.common.strict);
  bool passed_over = false;  // some blocks were not parsed: the old block list names them
  for (const int source : given) passed_over = passed_over || !ws.skipped_blocks(source).empty();
  const bool manifests = !resources.blocks.empty() || passed_over;
  std::erase_if(resources.blocks, [&](const ast::Block* b) {
    const bool columns = check_table_columns(ws, *b);
    return !check_table_units(ws, *b) || !columns;
  });
  drop_blocks_sharing_a_folder(diags, resources.blocks);
  if (!manifests) {
    diags.error(DiagId::E0401, {}, "no block manifest among the files given").help =
        "weldc compile MANIFEST: a .weld file with a 'block', or a .csv table";
  }

  std::string error;
  const bool any_blocks = !resources.blocks.empty() || passed_over;
  if (any_blocks && !options.report_only && !disk.make_dirs(options.out_dir, &error)) {
    diags.error(DiagId::E0709, {}, error);
    report();
    return 1;
  }
  const NameLimits limits = name_limits(options.out_dir);
  std::erase_if(resources.blocks, [&](const ast::Block* b) {
    const size_t hidden = staged_folder(b->name.text).size();
    if (options.report_only || hidden <= limits.name) return false;
    diags.error(DiagId::E0714, b->name.span,
                fmt::format("block '{}' cannot be written: its folder's name is {} bytes long, and the hidden name "
                            "it is written under first would be {}, more than the {} a file name can be here",
                            shortened(b->name.text), file_stem(b->name.text).size(), hidden, limits.name))
        .help = "give the block a shorter name";
    return true;
  });
  // Two runs writing into one folder would write the same hidden folders: the second waits.
  std::unique_ptr<Disk::Hold> hold;
  if (any_blocks && !options.report_only) {
    hold = disk.hold_folder(options.out_dir, [&] {
      fmt::print(err, "weldc: waiting for another weldc that is writing into '{}'\n", options.out_dir);
      err.flush();
    }, &error);
    if (!hold) {
      diags.error(DiagId::E0709, {}, error);
      report();
      return 1;
    }
  }

  // weldc simulate writes nothing to remember; --view needs every job, so reuses none.
  std::optional<Incremental> incremental;
  if (!options.report_only) {
    if (std::optional<SectionKeys> keys = SectionKeys::make(ws, given, options_key(options, targets))) {
      incremental.emplace(Incremental{ws, given, std::move(*keys), !options.rebuild && options.view_dir.empty(), disk,
                                      options.out_dir});
    }
  }
  const bool keep_jobs = options.report_only || !options.view_dir.empty();

  std::vector<BlockWork> blocks = blocks_in_order(ws, given, resources.blocks);
  if (passed_over &&
      (!incremental || !incremental->reuse ||
       !passed_over_rightly(ws, given, old_list->list, incremental->keys.run(), blocks, disk, options.out_dir, threads))) {
    return std::nullopt;
  }

  // Resolving fills the shared caches (each program lowered, each robot system loaded, their
  // messages said once), so it is done first, serially and in manifest order, for the same
  // messages in the same order on any thread count. Its sections are dropped and resolved again,
  // from the caches, when their block is compiled: a ship's sections are never all in memory.
  size_t total = 0, sections_passed_over = 0;
  for (BlockWork& bw : blocks) {
    if (bw.skipped) {
      // Its sections all compiled, as they were: the folder is what this run would write.
      bw.sections = old_list->list.blocks.at(bw.name()).sections;
      bw.compiled = bw.reused = static_cast<int>(bw.sections);
      bw.written = bw.unchanged = true;
      sections_passed_over += bw.sections;
    } else {
      bw.sections = resolve_block(*bw.block, resources, options.section).size();
    }
    total += bw.sections;
  }
  std::mutex resolving;
  auto resolve = [&](BlockWork& bw) {
    {
      const std::lock_guard<std::mutex> lock(resolving);
      bw.work = resolve_block(*bw.block, resources, options.section);
    }
    if (!options.view_dir.empty()) {
      for (Work& w : bw.work) w.inputs.scene = &w.scene;  // the vector is final: the addresses hold
    }
  };
  if (!options.section.empty() && total == 0 && !resources.blocks.empty()) {
    diags.error(DiagId::E0200, {}, fmt::format("no section '{}' in the manifest", options.section));
  }
  std::atomic<size_t> done{sections_passed_over};
  // A block's sections resolved, their keys, and what its old output's cache file says of them.
  auto prepare_block = [&](BlockWork& bw) {
    resolve(bw);
    if (!incremental) return;
    for (Work& w : bw.work) {
      if (w.resolved) w.key = incremental->keys.key(*bw.block, *w.section);
    }
    if (!incremental->reuse) return;
    const std::optional<std::string> text =
        disk.read_file(std::filesystem::path(options.out_dir) / file_stem(bw.block->name.text) / kBuildCacheFile);
    if (text) bw.old = read_cache_file(*text);
    if (!bw.old) return;
    for (Work& w : bw.work) {
      const auto it = bw.old->records.find(w.section->id.text);
      if (it != bw.old->records.end() && w.resolved) w.old_record = std::move(it->second);
    }
  };
  auto compile_block_section = [&](BlockWork& bw, Work& w) {
    compile_one(w, targets, incremental ? &*incremental : nullptr, file_stem(bw.block->name.text));
    if (!keep_jobs) w.job.reset();
    ++done;
  };
  // The blocks' folders are put in place from a thread of its own, several to a sync, while
  // the next blocks compile; the summary below waits for all of them.
  std::optional<FolderCommitter> committer;
  if (!options.report_only) committer.emplace(disk);
  auto finish_block = [&](BlockWork& bw) {
    if (!options.view_dir.empty()) {
      if (!write_view(disk, options.view_dir, file_stem(bw.block->name.text), block_view(*bw.block, bw.work),
                      &bw.view_error)) {
        bw.view_error = fmt::format("the view of block '{}' not written: {}", bw.block->name.text, bw.view_error);
      }
      for (Work& w : bw.work) w.scene = {};
    }
    if (options.report_only) {
      bw.report = simulation_report(*bw.block, bw.work);
      for (Work& w : bw.work) bw.compiled += w.job ? 1 : 0;
      bw.keep_messages_only();
      return;
    }
    const std::string folder = file_stem(bw.block->name.text);
    const std::filesystem::path block_dir = std::filesystem::path(options.out_dir) / folder;
    const ReadOld read = [&](const std::string& relative) { return disk.read_file(block_dir / relative); };
    if (incremental) {
      // Every section reused, in the same order, and the block's own files as the old build
      // wrote them: the folder is already what this run would write.
      std::vector<std::string> order;
      bool all_reused = bw.old.has_value();
      for (const Work& w : bw.work) {
        order.push_back(w.section->id.text);
        all_reused = all_reused && w.reused;
        bw.reused += w.reused ? 1 : 0;
      }
      bw.unchanged = all_reused && order == bw.old->order && block_files_intact(*bw.old, read);
    }
    if (!bw.unchanged) {
      if (bw.reused > 0) {
        // The reused sections' entries of index.json, from the old one; a section whose
        // entries are not as its record says is compiled after all.
        const IndexEntries old_index = index_entries(read("index.json").value_or(""));
        for (Work& w : bw.work) {
          if (!w.reused || reuse_entries(*w.output, w.section->id.text, *w.old_record, old_index)) continue;
          w.output.reset();
          w.record.reset();
          w.old_record.reset();  // compiled, not reused again
          w.replayed.clear();
          w.reused = false;
          --bw.reused;
          compile_one(w, targets, &*incremental, folder);
          if (!keep_jobs) w.job.reset();
        }
      }
      for (Work& w : bw.work) refuse_names_too_long(w, limits, options.out_dir, bw.block->name.text);
      BlockFolder block_folder = block_files(*bw.block, bw.work);
      std::map<std::string, std::string>& files = block_folder.files;
      if (incremental) {
        std::vector<std::string> records;
        for (Work& w : bw.work) {
          if (w.record) records.push_back(std::move(*w.record));
          else if (w.reused && w.old_record) records.push_back(w.old_record->dump());
        }
        std::map<std::string, std::string_view> own;
        for (const std::string& name : block_folder.own) own[name] = files.at(name);
        files[kBuildCacheFile] = cache_file(records, own);
      }
      std::set<std::string> unchanged;  // the reused sections' job files, as read back
      for (const Work& w : bw.work) {
        if (!w.reused) continue;
        for (const SectionOutput::Target& t : w.output->targets) {
          for (const OutputFile& f : t.files) unchanged.insert(file_stem(w.section->robot.text) + "/" + f.name);
        }
      }
      std::optional<StagedFolder> staged =
          stage_folder(disk, options.out_dir, folder, files, &bw.error, &bw.output_notes, unchanged);
      if (staged) {
        const bool describe = incremental.has_value();
        committer->commit(std::move(*staged), [&bw, &disk, describe, block_dir](PlacedFolder placed) {
          bw.written = placed.written;
          bw.error = std::move(placed.error);
          for (std::string& w : placed.warnings) bw.output_notes.warnings.push_back(std::move(w));
          if (bw.written && describe) bw.placed_folder_hash = folder_description_hash(disk, block_dir);
        });
      }
    }
    bw.old.reset();
    if (bw.unchanged) bw.written = true;
    for (Work& w : bw.work) {
      if (w.output) ++bw.compiled;
    }
    bw.keep_messages_only();  // the files are written
  };
  std::function<void()> progress;
  if (options.progress) {
    progress = [&] {
      fmt::print(err, "\rweldc: compiling: {}/{} sections", done.load(), total);
      err.flush();
    };
  }
  const auto to_compile = static_cast<size_t>(std::count_if(blocks.begin(), blocks.end(), [](const BlockWork& bw) { return !bw.skipped; }));
  if (to_compile >= static_cast<size_t>(threads)) {
    // A ship: a block per thread at a time, so that only that many are in memory.
    parallel_for(blocks.size(), threads, [&](size_t b) {
      if (blocks[b].skipped) return;
      prepare_block(blocks[b]);
      for (Work& w : blocks[b].work) compile_block_section(blocks[b], w);
      finish_block(blocks[b]);
    }, progress);
  } else {
    for (BlockWork& bw : blocks) {
      if (bw.skipped) continue;
      prepare_block(bw);
      parallel_for(bw.work.size(), threads, [&](size_t i) { compile_block_section(bw, bw.work[i]); }, progress);
      finish_block(bw);
    }
  }
  if (committer) committer->wait();
  if (options.progress) fmt::print(err, "\r\x1b[K");

  // The block list as this run leaves the folder. Messages of the run's own (not its blocks')
  // would not be said again by a run that passes blocks over: then none is listed.
  if (incremental && any_blocks && options.view_dir.empty() && options.section.empty()) {
    const std::filesystem::path path = std::filesystem::path(options.out_dir) / kBlockListFile;
    const BlockList list = diags.all().empty() ? block_list_after(ws, incremental->keys.run(), blocks,
                                                                  old_list ? &old_list->list : nullptr, disk,
                                                                  options.out_dir, threads)
                                               : BlockList{};
    const std::string text = block_list_file(list);
    std::string ignored;  // a list not written costs the next run its time, nothing else
    if (list.blocks.empty()) {
      if (old_list != nullptr) disk.remove_all(path, &ignored);
    } else if (old_list == nullptr || text != old_list->text) {
      write_file_atomically(disk, path, text, &ignored);
    }
  }

  std::string summary;
  bool refused = false;
  Json reports = Json::array();
  for (const BlockWork& bw : blocks) {
    for (const Diagnostic& d : bw.messages) diags.report(d);
    const std::string& name = bw.name();
    if (!bw.view_error.empty()) diags.error(DiagId::E0709, bw.block->name.span, bw.view_error);
    if (options.report_only) {
      if (bw.compiled < static_cast<int>(bw.sections)) refused = true;
      reports.push_back(bw.report);
      summary += simulation_text(bw.report);
      continue;
    }
    for (const std::string& w : bw.output_notes.warnings) diags.warning(DiagId::W0709, bw.block->name.span, w);
    if (!bw.written) {
      diags.error(DiagId::E0709, bw.block->name.span, fmt::format("block '{}' not written: {}", name, bw.error))
          .notes.push_back("its output folder is as it was before this run");
      continue;
    }
    const size_t count = bw.sections;
    if (bw.compiled < static_cast<int>(count)) refused = true;
    summary += fmt::format("block {}: {} of {} sections compiled{}{}{} -> {}\n", name, bw.compiled, count,
                           bw.compiled < static_cast<int>(count) ? fmt::format(", {} refused", count - bw.compiled) : "",
                           bw.reused > 0 ? fmt::format(", {} reused", bw.reused) : "",
                           bw.unchanged ? ", its folder unchanged" : "",
                           (std::filesystem::path(options.out_dir) / file_stem(name)).string());
  }
  if (options.report_only && options.common.format == OutputFormat::kJson) {
    out << Json{{"blocks", reports}, {"diagnostics", Json::parse(render_json(diags, ws.sources()))}}.dump(2) << "\n";
  } else {
    report();
    if (options.common.format == OutputFormat::kText) out << summary;
  }
  return diags.has_errors() || refused ? 1 : 0;
}

}  // namespace

int run_compile(const std::vector<std::string>& paths, const CompileOptions& options, std::ostream& out,
                std::ostream& err) {
  RealDisk real_disk;
  Disk& disk = options.disk != nullptr ? *options.disk : real_disk;
  std::optional<OldBlockList> old_list;
  if (!options.report_only) {
    if (std::optional<std::string> text = disk.read_file(std::filesystem::path(options.out_dir) / kBlockListFile)) {
      BlockList list = read_block_list(*text).value_or(BlockList{});
      old_list.emplace(OldBlockList{std::move(*text), std::move(list)});
    }
  }
  // Blocks are passed over unread only where every one of them would be reused in any case.
  if (old_list && !old_list->list.blocks.empty() && !options.rebuild && options.view_dir.empty() &&
      options.section.empty()) {
    if (const std::optional<int> code = compile_blocks(paths, options, disk, &*old_list, true, out, err)) return *code;
  }
  return *compile_blocks(paths, options, disk, old_list ? &*old_list : nullptr, false, out, err);
}

int run_simulate(const std::vector<std::string>& files, CompileOptions options, std::ostream& out, std::ostream& err) {
  options.simulate = true;
  options.report_only = true;
  options.targets.clear();
  return run_compile(files, options, out, err);
}

int run_view(const std::vector<std::string>& files, CompileOptions options, std::ostream& out, std::ostream& err) {
  if (options.view_dir.empty()) options.view_dir = "view";
  return run_simulate(files, std::move(options), out, err);
}

}  // namespace weldc
