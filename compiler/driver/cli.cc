// The command line: CLI11 reads the arguments, and each command's function does the work.
#include "compiler/driver/cli.h"

#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "compiler/driver/calibrate.h"
#include "compiler/driver/commands.h"
#include "compiler/driver/compile.h"
#include "compiler/driver/fmt.h"
#include "compiler/driver/import.h"
#include "compiler/driver/import_ocx.h"
#include "compiler/driver/urdf.h"
#include "compiler/deploy/deploy.h"
#include "compiler/plan/plan.h"
#include "compiler/lsp/lsp.h"
#include "compiler/driver/table2.h"

namespace weldc {

int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err, bool terminal) {
  CLI::App app{"weldc: compiles arc-welding robot programs for ship blocks", "weldc"};
  app.require_subcommand(1);
  app.set_version_flag("--version", [] {
    std::vector<std::string> dirs;
    for (const auto& dir : stdlib_search_path()) dirs.push_back(dir.string());
    return fmt::format("weldc {}\nthe standard library is searched in {}", WELDC_VERSION, fmt::join(dirs, ", "));
  });

  std::string format = "text";
  std::vector<std::string> stdlib;

  std::vector<std::string> files;
  bool verbose = false;
  CLI::App* check = app.add_subcommand("check", "parse and type-check weld files; exit 0 / 1 / 2");
  check->add_option("files", files, "the .weld files")->required();
  check->add_flag("--verbose", verbose, "also say where the standard library is searched, and every file read");
  bool strict = false;
  check->add_flag("--strict", strict, "a CSV manifest without the column of a parameter is an error, not a warning");
  add_common(check, &format, &stdlib);

  std::vector<std::string> linted;
  LintCommandOptions lint_options;
  std::string lint_format = "text", deny;
  CLI::App* lint = app.add_subcommand("lint", "standard programs against the lint rules (docs/lint.md); exit 0 / 1 / 2");
  lint->add_option("files", linted, "the .weld files (programs, rules, section types, or a block manifest) and .job files")->required();
  lint->add_option("--format", lint_format, "output: text (default), json or sarif (SARIF 2.1.0)")
      ->check(CLI::IsMember({"text", "json", "sarif"}));
  lint->add_option("--sarif-root", lint_options.sarif_root,
                   "with --format=sarif: the folder the files are named relative to, as %SRCROOT% (default: the current one)");
  lint->add_option("--deny", deny, "'warnings': a warning fails the run too")->check(CLI::IsMember({"warnings"}));
  lint->add_option("--rule", lint_options.rules, "only these rules' findings: ID,... (docs/lint.md)")
      ->delimiter(',')
      ->allow_extra_args(false);
  lint->add_option("--robots", lint_options.robots,
                   "the robot systems the range rules try: SYS,... (default: every system the files load); "
                   "for .job files, the one that runs them")
      ->delimiter(',')
      ->allow_extra_args(false);
  lint->add_flag("--margins", lint_options.margins,
                 "a note for each program and robot system: the least margins it keeps over its range");
  lint->add_option("-j,--jobs", lint_options.threads, "threads (default: one per core)")->check(CLI::Range(1, 256));
  lint->add_option("--stdlib", stdlib,
                   "a folder searched for the standard library before $WELDC_STDLIB and the built-in one "
                   "(repeatable, first found wins)")
      ->allow_extra_args(false);

  std::string robot, joints, pose, seed, near;
  bool radians = false;
  JointsAs joints_as = JointsAs::kController;
  const std::map<std::string, JointsAs> joints_as_names = {{"controller", JointsAs::kController}, {"model", JointsAs::kModel}};
  const char* joints_as_help =
      "how the joints are counted: as the robot's controller counts them (its pendant, its jobs; the default) or as its model";
  CLI::App* fk = app.add_subcommand("fk", "forward kinematics: the torch tip's pose in [W] for given joints");
  fk->add_option("--robot", robot, "a robot model or system: a standard-library name (mini6, cart01) or a .weld file")
      ->required();
  fk->add_option("--joints", joints, "j1,j2,j3,j4,j5,j6 (degrees, or radians with --rad)")->required();
  fk->add_flag("--rad", radians, "the joints are in radians");
  fk->add_option("--joints-as", joints_as, joints_as_help)->transform(CLI::CheckedTransformer(joints_as_names, CLI::ignore_case));
  add_common(fk, &format, &stdlib);

  CLI::App* ik = app.add_subcommand("ik", "calibrated inverse kinematics: the joints for a torch-tip pose in [W]");
  ik->add_option("--robot", robot, "a robot model or system: a standard-library name (mini6, cart01) or a .weld file")
      ->required();
  ik->add_option("--pose", pose, "x,y,z,rz,ry,rx: mm, and degrees (radians with --rad)")->required();
  ik->add_option("--seed", seed, "j1,...,j6 to start from, keeping its configuration (degrees, or radians with --rad); none: search");
  ik->add_option("--near", near, "j1,...,j6 a rough posture: the solution nearest it, in any configuration");
  ik->add_flag("--rad", radians, "the angles are in radians");
  ik->add_option("--joints-as", joints_as, joints_as_help)->transform(CLI::CheckedTransformer(joints_as_names, CLI::ignore_case));
  add_common(ik, &format, &stdlib);

  const std::vector<Subcommand> build_commands = add_build_commands(app, &format, &stdlib, &strict, terminal);

  std::vector<std::string> planned;
  PlanOptions plan_options;
  CLI::App* plan = app.add_subcommand(
      "plan", "which robot system welds which section of a block, in what order, and when it is done (docs/plan.md)");
  plan->add_option("manifest", planned, "the block manifest (.weld or .csv), then any .weld files its robots or section types are in")
      ->required();
  plan->add_option("--systems", plan_options.systems, "the robot systems it may use: NAME,... (default: those the sections name)")
      ->delimiter(',')
      ->allow_extra_args(false);
  plan->add_option("-o,--output", plan_options.output, "the manifest as planned: each section's robot set, every other byte kept");
  plan->add_option("--svg", plan_options.svg, "the plan's chart: a Gantt chart of the robots, and the block's cells by robot");
  plan->add_option("-j,--jobs", plan_options.threads, "threads (default: one per core)")->check(CLI::Range(1, 256));
  plan->add_option("--time-limit", plan_options.time_limit_s, "seconds CBC may take to prove the lower bound (default 10)")
      ->check(CLI::PositiveNumber);
  add_common(plan, &format, &stdlib);

  std::vector<std::string> sketched;
  std::string sketch_program, sketch_output;
  CLI::App* sketch = app.add_subcommand(
      "sketch", "a standard program on its standard member as an SVG: plates, H-points, the simulated tip path");
  sketch->add_option("files", sketched, "the .weld files with the program")->required();
  sketch->add_option("--program", sketch_program, "the standard program")->required();
  sketch->add_option("-o,--output", sketch_output, "the SVG file (default: the standard output)");
  add_common(sketch, &format, &stdlib);

  std::string program;
  TeachOptions teach_options;
  CLI::App* teach = app.add_subcommand(
      "teach", "a standard program's teach block, its bound points' joints from IK on its standard member");
  teach->add_option("files", files, "the .weld files with the program")->required();
  teach->add_option("--program", program, "the standard program")->required();
  teach->add_option("--torch", teach_options.torches, "POINT=rz,ry,rx: a bound point's torch orientation in [W], degrees")
      ->allow_extra_args(false);
  teach->add_option("--robot", teach_options.robot,
                    "teach it on an arm of another model (a standard-library name or a .weld file): its `teach on` block");
  teach->add_flag("--in-place", teach_options.in_place,
                  "write the joints into the program's file (comments and layout kept) instead of printing");
  teach->add_flag("--check", teach_options.check, "exit 1, naming each point, if the file's joints differ from a fresh teach");
  add_common(teach, &format, &stdlib);

  CalibrateOptions calibrate_options;
  CLI::App* calibrate = app.add_subcommand(
      "calibrate", "identify a robot system from touch measurements on a jig, or simulate such touches");
  calibrate->add_option("--robot", calibrate_options.robot, "the robot model to start from (its nominal values): mini6 or a file");
  calibrate->add_option("--measurements", calibrate_options.measurements, "the touches: CSV plane,value_mm,j1,...,j6 (degrees)");
  calibrate->add_option("-o,--output", calibrate_options.output,
                        "the robot system file to write (with --simulate: the CSV of touches)")
      ->required();
  calibrate->add_option("--report", calibrate_options.report, "also write the full report as JSON");
  calibrate->add_option("--name", calibrate_options.name, "the system's name (default: the output file's name)");
  calibrate->add_option("--date", calibrate_options.date, "the calibration's date, YYYY-MM-DD (default: today)");
  calibrate->add_option("--simulate", calibrate_options.simulate,
                        "a robot system: write simulated touches of it on the reference jig, and what they would give");
  calibrate->add_option("--plan", calibrate_options.plan,
                        "MANIFEST: plan --touches touches for --robot that predict the least tip error where it "
                        "welds the manifest's blocks, written to -o as a measurement table");
  calibrate->add_option("--system", calibrate_options.system, "with --plan: an earlier calibration of --robot to plan with");
  calibrate->add_option("--touches", calibrate_options.touches, "with --simulate or --plan: how many (default 90)");
  calibrate->add_option("--jig", calibrate_options.jig,
                        "with --simulate: the jig's faces, CSV plane,value_mm,x_min,...,z_max,approach (default: the reference jig)");
  calibrate->add_option("--noise", calibrate_options.noise_mm, "the touches' noise, mm (one sigma, default 0.05): the noise --simulate adds, or the measurements' own, "
                        "which the fit's residuals must be near");
  calibrate->add_option("--seed", calibrate_options.seed, "with --simulate: the pseudo-random sequence (default 1)");
  calibrate->add_option("--max-iterations", calibrate_options.max_iterations,
                        "of the identification (default 100); one that does not converge writes no file")
      ->check(CLI::Range(1, 10000));
  calibrate->add_flag("--force", calibrate_options.force,
                      "write the system file even if the identification did not converge (marked as such)");
  add_common(calibrate, &format, &stdlib);

  ImportOcxOptions ocx_options;
  CLI::App* import_ocx = app.add_subcommand("import-ocx", "a ship's 3D model in OCX: its weld seams, and the sections they make as a block manifest");
  import_ocx->add_option("model", ocx_options.model, "the OCX file (.3docx)")->required();
  import_ocx->add_option("--panel", ocx_options.panels, "only the parts of this panel (its name or id; repeatable)");
  import_ocx->add_option("--region", ocx_options.region, "x0..x1,y0..y1,z0..z1: only the seams whose middle is in it (mm, the model's frame)");
  import_ocx->add_option("-o,--output", ocx_options.output, "write the sections found as this block manifest (.weld)");
  import_ocx->add_option("--block", ocx_options.block, "the manifest's block name (default: the output file's name)");
  import_ocx->add_option("--robot", ocx_options.robot, "the stdlib robot the sections name (default cart01; weldc plan assigns them)");
  import_ocx->add_option("--seams", ocx_options.seams, "write the seams to this CSV file");
  import_ocx->add_option("--gravity", ocx_options.gravity, "X,Y,Z: down in the model's frame as the block is welded (default 0,0,-1)");
  add_common(import_ocx, &format, &stdlib);

  ImportUrdfOptions urdf_options;
  CLI::App* import_urdf = app.add_subcommand("import-urdf", "a robot model from a URDF file: its chain of six revolute joints, exactly");
  import_urdf->add_option("urdf", urdf_options.urdf, "the .urdf file")->required();
  import_urdf->add_option("--base", urdf_options.chain.base, "the chain's first link (default: the URDF's root)");
  import_urdf->add_option("--tip", urdf_options.chain.tip, "its last link (default: the leaf of the only chain)");
  import_urdf->add_option("--name", urdf_options.chain.name, "the robot's name (default: the URDF's)");
  import_urdf->add_option("--package-path", urdf_options.chain.package_paths,
                          "a folder package:// meshes are looked for in, before $ROS_PACKAGE_PATH's (repeatable)");
  import_urdf->add_option("-o,--output", urdf_options.output, "the .weld file to write")->required();
  add_common(import_urdf, &format, &stdlib);

  std::string export_robot, export_output;
  CLI::App* export_urdf = app.add_subcommand("export-urdf", "a robot model or system as URDF, for RViz and MoveIt");
  export_urdf->add_option("robot", export_robot, "a robot model or system: a standard-library name or a .weld file")->required();
  export_urdf->add_option("-o,--output", export_output, "the .urdf file to write")->required();
  add_common(export_urdf, &format, &stdlib);

  ImportOptions import_options;
  CLI::App* import = app.add_subcommand(
      "import", "make a standard program of a job in the reference format, as a pendant exports it");
  import->add_option("job", import_options.job, "the .job file")->required();
  import->add_option("files", import_options.files, "further .weld files with the section type and its rules");
  import->add_option("--section", import_options.section, "the section type it welds")->required();
  import->add_option("--taught-on", import_options.taught_on, "the robot it was taught on: mini6 or a file")->required();
  import->add_option("--name", import_options.name, "the program's name")->required();
  import->add_option("--bind", import_options.bind, "T01=H1: a teaching point bound to an H-point (the others stay fixed)")
      ->allow_extra_args(false);
  import->add_option("-o,--output", import_options.output, "the .weld file to write (default: standard output)");
  add_common(import, &format, &stdlib);

  CLI::App* lsp = app.add_subcommand(
      "lsp", "a language server on stdin/stdout for editors: diagnostics as you type, hover, definition, completion (docs/editors.md)");
  lsp->add_option("--stdlib", stdlib, "a folder searched for the standard library first (repeatable)")
      ->allow_extra_args(false);
  std::vector<std::string> formatted;
  FmtOptions fmt_options;
  CLI::App* fmt_command = app.add_subcommand(
      "fmt", "weld files in their canonical layout (docs/fmt.md), in place; exit 0 / 1 / 2");
  fmt_command->add_option("files", formatted, "the .weld files, or folders of them")->required();
  fmt_command->add_flag("--check", fmt_options.check, "write nothing; list the files that would change, exit 1 if any");
  fmt_command->add_flag("--diff", fmt_options.diff, "write nothing; print what would change as a unified diff");
  std::string deployed;
  std::vector<std::string> deploy_systems;
  std::string deploy_netrc, deploy_cacert;
  DeployOptions deploy_options;
  CLI::App* deploy = app.add_subcommand(
      "deploy", "a compiled block's jobs to each robot system's controller, each file read back and compared (docs/deploy.md)");
  deploy->add_option("block", deployed, "the block's folder as weldc compile wrote it: OUTDIR/BLOCK")->required();
  deploy->add_option("--system", deploy_systems, "only these robot systems: NAME,...")->delimiter(',')->allow_extra_args(false);
  deploy->add_option("--netrc", deploy_netrc, "the credentials file (default $NETRC, else ~/.netrc); others may not read it");
  deploy->add_option("--cacert", deploy_cacert, "ftps://: the certificates a controller's is checked against (default the system's)");
  deploy->add_flag("--dry-run", deploy_options.dry_run, "say what would be sent and pruned; send nothing");
  deploy->add_flag("--prune", deploy_options.prune, "remove this block's jobs that an earlier deploy sent and the block no longer has");
  deploy->add_option("--format", format, "output: text (default) or json (the log)")->check(CLI::IsMember({"text", "json"}));
  CLI::App* table2 = app.add_subcommand(
      "table2", "reproduce the paper's Table 2: calibrated IK of cart01 from the paper's start");
  table2->add_option("--stdlib", stdlib, "a folder searched for the standard library first")->allow_extra_args(false);

  try {
    // CLI11 takes the arguments last first, without the program's name.
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    // CLI11 reports --help as a "success" error: exit 0 there, 2 for real usage errors.
    const int code = app.exit(e, out, err);
    return code == 0 ? 0 : 2;
  }
  CommonOptions options;
  options.format = format == "json" ? OutputFormat::kJson : OutputFormat::kText;
  options.stdlib = stdlib;
  options.verbose = verbose;
  options.strict = strict;
  if (*check) return run_check(files, options, out, err);
  if (*lint) {
    lint_options.common = options;
    lint_options.common.format = lint_format == "json" ? OutputFormat::kJson : OutputFormat::kText;
    lint_options.sarif = lint_format == "sarif";
    lint_options.deny_warnings = !deny.empty();
    return run_lint(linted, lint_options, out, err);
  }
  if (*fk) return run_fk(robot, joints, radians, joints_as, options, out, err);
  if (*ik) return run_ik(robot, pose, {seed, near}, radians, joints_as, options, out, err);
  for (const Subcommand& command : build_commands) {
    if (*command.app) return command.run(options, out, err);
  }
  if (*plan) {
    plan_options.common = options;
    return run_plan(planned, plan_options, out, err);
  }
  if (*sketch) return run_sketch(sketched, sketch_program, sketch_output, options, out, err);
  if (*calibrate) {
    calibrate_options.common = options;
    return run_calibrate(calibrate_options, out, err);
  }
  if (*import_ocx) {
    ocx_options.common = options;
    return run_import_ocx(ocx_options, out, err);
  }
  if (*import_urdf) {
    urdf_options.common = options;
    return run_import_urdf(urdf_options, out, err);
  }
  if (*export_urdf) return run_export_urdf(export_robot, export_output, options, out, err);
  if (*import) {
    import_options.common = options;
    return run_import(import_options, out, err);
  }
  if (*teach) return run_teach(files, program, teach_options, options, out, err);
  if (*table2) {
    return run_table2(stdlib_search_path(stdlib), out, err);
  }
  if (*lsp) return run_lsp(std::cin, out, stdlib_search_path(stdlib));
  if (*deploy) {
    deploy_options.systems = deploy_systems;
    if (!deploy_netrc.empty()) deploy_options.netrc = deploy_netrc;
    if (!deploy_cacert.empty()) deploy_options.cacert = deploy_cacert;
    deploy_options.format = options.format;
    return run_deploy(deployed, deploy_options, out, err);
  }
  if (*fmt_command) {
    RealDisk disk;
    return run_fmt(formatted, fmt_options, options, disk, out, err);
  }
  return 2;
}

}  // namespace weldc
