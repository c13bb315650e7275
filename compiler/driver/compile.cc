#include "compiler/driver/compile.h"

#include <memory>
#include <optional>

#include "compiler/backends/backend.h"
#include "compiler/build/build.h"

namespace weldc {
namespace {

// What weldc simulate and weldc view share: the section, the clearance, the placement
// tolerance (parsed later, into `placement`), the threads.
void add_simulation(CLI::App* command, CompileOptions* options, std::string* placement) {
  command->add_option("--section", options->section, "only this section");
  command->add_option("--clearance", options->clearance_mm, "the clearance every solid keeps, mm (default 5)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--placement", *placement,
                      "OFFSET,TURN: the cart's placement tolerance, e.g. 8mm,1deg (default: each robot system's)");
  command->add_option("-j,--jobs", options->threads, "threads (default: one per core)")->check(CLI::Range(1, 256));
}

// --package-path, for the meshes a page draws robots with.
void add_package_path(CLI::App* command, CompileOptions* options) {
  command->add_option("--package-path", options->package_paths,
                      "with --view: a folder a robot's package:// meshes are looked for in, before $ROS_PACKAGE_PATH's "
                      "(repeatable)");
}

// --placement, if given, into `into`: false after a usage error.
bool parse_placement(const std::string& text, const char* command, std::optional<Placement>* into, std::ostream& err) {
  if (text.empty()) return true;
  std::string why;
  *into = placement_from(text, &why);
  if (!*into) usage_error(err, command, "--placement: " + why);
  return into->has_value();
}

// A command's options, as CLI11 fills them: they live as long as the command line.
struct BuildCommand {
  std::vector<std::string> manifests;
  CompileOptions options;
  std::string placement;
};

// The subcommand `name` of the block build, with the manifest and the files it needs, into `c`.
CLI::App* add_build_subcommand(CLI::App& app, const char* name, const char* description, BuildCommand& c) {
  CLI::App* command = app.add_subcommand(name, description);
  command->add_option("manifest", c.manifests,
                      "the block manifest (.weld or .csv), then any .weld files its robots or section types are in")
      ->required();
  return command;
}

// What runs weldc simulate or view (`run`) once parsed: the shared options and the placement.
RunCommand simulating(std::shared_ptr<BuildCommand> c, const char* name,
                      int (*run)(const std::vector<std::string>&, CompileOptions, std::ostream&, std::ostream&)) {
  return [c, name, run](const CommonOptions& common, std::ostream& out, std::ostream& err) {
    c->options.common = common;
    for (const std::string& folder : ros_package_path()) c->options.package_paths.push_back(folder);
    if (!parse_placement(c->placement, name, &c->options.placement, err)) return 2;
    return run(c->manifests, c->options, out, err);
  };
}

Subcommand add_compile(CLI::App& app, std::string* format, std::vector<std::string>* stdlib, bool* strict,
                       bool terminal) {
  struct Compile : BuildCommand {
    std::string targets = "ref";
    bool no_simulate = false;
  };
  auto c = std::make_shared<Compile>();
  CLI::App* compile = add_build_subcommand(
      app, "compile", "compile a block manifest into job files, with each robot system's calibrated IK", *c);
  compile->add_option("-o,--output", c->options.out_dir, "the output folder (default: out)");
  compile->add_flag("--strict", *strict, "a CSV manifest without the column of a parameter is an error: no output for it");
  std::string target_list;
  for (const std::string& name : backend_names()) target_list += (target_list.empty() ? "" : ", ") + name;
  compile->add_option("--target", c->targets, "controller formats, comma-separated (default ref): " + target_list);
  compile->add_option("-j,--jobs", c->options.threads, "threads (default: one per core)")->check(CLI::Range(1, 256));
  compile->add_flag("--no-simulate", c->no_simulate,
                    "do not simulate the jobs' paths (limits, joint speeds, singularities, collisions, placement): "
                    "only the teaching points are checked");
  compile->add_option("--clearance", c->options.clearance_mm, "the clearance every solid keeps, mm (default 5)")
      ->check(CLI::NonNegativeNumber);
  compile->add_option("--placement", c->placement,
                      "OFFSET,TURN: the cart's placement tolerance, e.g. 8mm,1deg (default: each robot system's)");
  compile->add_option("--accuracy-tolerance", c->options.accuracy_tolerance_mm,
                      "warn of a section whose predicted tip error is above MM, RMS (default: each robot system's, 0.1)")
      ->check(CLI::PositiveNumber);
  compile->add_flag("--rebuild", c->options.rebuild,
                    "compile every section anew (by default a section whose inputs have not changed since the "
                    "output folder's last build is reused)");
  compile->add_option("--view", c->options.view_dir,
                      "also write a page per block into DIR that shows every section's simulated job");
  add_package_path(compile, &c->options);
  add_common(compile, format, stdlib);
  return {compile, [c, terminal](const CommonOptions& common, std::ostream& out, std::ostream& err) {
            CompileOptions& options = c->options;
            options.common = common;
            options.targets.clear();
            for (size_t begin = 0; begin <= c->targets.size();) {
              const size_t end = std::min(c->targets.find(',', begin), c->targets.size());
              options.targets.push_back(c->targets.substr(begin, end - begin));
              begin = end + 1;
            }
            options.progress = terminal;
            for (const std::string& folder : ros_package_path()) options.package_paths.push_back(folder);
            if (!parse_placement(c->placement, "compile", &options.placement, err)) return 2;
            options.simulate = !c->no_simulate;
            if (!options.view_dir.empty() && c->no_simulate) {
              return usage_error(err, "compile", "--view shows the simulated jobs: it cannot go with --no-simulate");
            }
            return run_compile(c->manifests, options, out, err);
          }};
}

Subcommand add_simulate(CLI::App& app, std::string* format, std::vector<std::string>* stdlib) {
  auto c = std::make_shared<BuildCommand>();
  CLI::App* simulate = add_build_subcommand(
      app, "simulate", "simulate every job of a block manifest along its whole path and report it, writing no job", *c);
  add_simulation(simulate, &c->options, &c->placement);
  simulate->add_option("--view", c->options.view_dir, "also write a page per block into DIR that shows every section's simulated job");
  add_package_path(simulate, &c->options);
  add_common(simulate, format, stdlib);
  return {simulate, simulating(c, "simulate", run_simulate)};
}

Subcommand add_view(CLI::App& app, std::string* format, std::vector<std::string>* stdlib) {
  auto c = std::make_shared<BuildCommand>();
  CLI::App* view = add_build_subcommand(
      app, "view", "simulate a block manifest and write a page per block that shows every section's job (opens with no network)",
      *c);
  view->add_option("-o,--output", c->options.view_dir, "the folder for the pages (default: view)");
  add_simulation(view, &c->options, &c->placement);
  add_package_path(view, &c->options);
  add_common(view, format, stdlib);
  return {view, simulating(c, "view", run_view)};
}

}  // namespace

void add_common(CLI::App* command, std::string* format, std::vector<std::string>* stdlib) {
  command->add_option("--format", *format, "output: text (default) or json")
      ->check(CLI::IsMember({"text", "json"}));
  command->add_option("--stdlib", *stdlib,
                      "a folder searched for the standard library before $WELDC_STDLIB and the built-in one "
                      "(repeatable, first found wins)")
      ->allow_extra_args(false);
}

std::vector<Subcommand> add_build_commands(CLI::App& app, std::string* format, std::vector<std::string>* stdlib,
                                           bool* strict, bool terminal) {
  std::vector<Subcommand> commands;
  commands.push_back(add_compile(app, format, stdlib, strict, terminal));
  commands.push_back(add_simulate(app, format, stdlib));
  commands.push_back(add_view(app, format, stdlib));
  return commands;
}

}  // namespace weldc
