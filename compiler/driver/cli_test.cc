#include "compiler/driver/cli.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "compiler/front/workspace.h"
#include "tests/stl_files.h"

namespace weldc {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int code;
  std::string out, err;
};

CliRun weldc(const std::vector<std::string>& args) {
  fs::current_path(WELDC_SOURCE_DIR);
  std::ostringstream out, err;
  const int code = run_cli(args, out, err, false);
  return {code, out.str(), err.str()};
}

TEST(Cli, HelpListsEveryCommandAndEveryTarget) {
  const CliRun help = weldc({"--help"});
  EXPECT_EQ(help.code, 0);
  for (const char* command : {"check", "lint", "fk", "ik", "compile", "simulate", "view", "sketch", "teach", "calibrate", "import", "table2"}) {
    EXPECT_NE(help.out.find(std::string("\n  ") + command + " "), std::string::npos) << command << "\n" << help.out;
  }
  const CliRun compile = weldc({"compile", "--help"});
  EXPECT_EQ(compile.code, 0);
  EXPECT_NE(compile.out.find("(default ref): ref, inform, inform:cm_min, krl, rapid, tp, tp:r30ib, urscript"), std::string::npos) << compile.out;
}

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(weldc({}).code, 2);
  EXPECT_EQ(weldc({"check"}).code, 2) << "no files";
  EXPECT_EQ(weldc({"fk", "--robot", "mini6"}).code, 2) << "no joints";
  const CliRun bad_jobs = weldc({"compile", "examples/blocks/B21P.weld", "-j", "0"});
  EXPECT_EQ(bad_jobs.code, 2);
  const CliRun bad_target = weldc({"compile", "examples/blocks/B21P.weld", "--target", "ref,vax"});
  EXPECT_EQ(bad_target.code, 2);
  EXPECT_EQ(bad_target.err,
            "weldc compile: error: unknown target 'vax' (this weldc has: ref, inform, inform:cm_min, krl, rapid, tp, tp:r30ib, urscript)\n"
            "Run with --help for more information.\n");
}

// A number no robot could have is refused before any kinematics: 1e308 degrees once gave a
// pose of NaNs and exit 0.
TEST(Cli, KinematicsRefuseNumbersNoRobotHas) {
  const CliRun fk = weldc({"fk", "--robot", "cart01", "--joints", "1e308,0,0,0,0,0"});
  EXPECT_EQ(fk.code, 2);
  EXPECT_EQ(fk.out, "");
  EXPECT_EQ(fk.err, "weldc fk: error: --joints: 1e+308 deg is no joint angle: beyond +-3600 deg\n"
                    "Run with --help for more information.\n");
  const CliRun ik = weldc({"ik", "--robot", "cart01", "--pose", "1e308,0,0,0,0,0"});
  EXPECT_EQ(ik.code, 2);
  EXPECT_EQ(ik.err, "weldc ik: error: --pose: 1e+308 mm is no position in [W]: beyond +-1e+06 mm\n"
                    "Run with --help for more information.\n");
  EXPECT_EQ(weldc({"ik", "--robot", "cart01", "--pose", "400,700,-100,0,0,1e9"}).code, 2);
  EXPECT_EQ(weldc({"fk", "--robot", "cart01", "--joints", "100,0,0,0,0,0", "--rad"}).code, 2) << "100 rad: 16 turns";
  EXPECT_EQ(weldc({"fk", "--robot", "cart01", "--joints", "10,-20,30,-40,50,-60"}).code, 0);
}

// An option that takes a list takes one value each time it is given: `--stdlib DIR` before
// the manifest once swallowed the manifest.
TEST(Cli, AListOptionTakesOneValueEachTime) {
  const CliRun check = weldc({"check", "--stdlib", "stdlib", "tests/cases/blocks/ok_block.weld"});
  EXPECT_EQ(check.code, 0) << check.err;
  EXPECT_EQ(check.err, "");
  const fs::path out = fs::temp_directory_path() / ("weldc-cli-" + std::to_string(getpid()));
  const CliRun compile = weldc({"compile", "--stdlib", "stdlib", "--stdlib", "stdlib",
                                "tests/cases/compile/lib/movej_to_variable.weld", "-o", out.string()});
  EXPECT_EQ(compile.code, 0) << compile.err;
  EXPECT_TRUE(fs::exists(out / "MOVEJ/cart01/S1.job"));
  fs::remove_all(out);
}

TEST(Cli, JsonGoesToStandardOutput) {
  const CliRun run = weldc({"check", "--format=json", "tests/cases/units/fail_unknown_unit.weld"});
  EXPECT_EQ(run.code, 1);
  EXPECT_EQ(run.err, "");
  EXPECT_TRUE(run.out.starts_with("{\n  \"diagnostics\": [")) << run.out;
}

// weldc lint: its exit codes, --deny warnings, --rule, and JSON as every command writes it.
TEST(Lint, ExitsByTheFindingsAndFiltersByRule) {
  const CliRun clean = weldc({"lint", "stdlib/programs/vertical_fillet.weld"});
  EXPECT_EQ(clean.code, 0) << clean.err;
  EXPECT_EQ(clean.err, "");
  const CliRun warned = weldc({"lint", "tests/cases/lint/warn_unused.weld"});
  EXPECT_EQ(warned.code, 0) << "warnings alone pass";
  EXPECT_NE(warned.err.find("[unused-point]"), std::string::npos) << warned.err;
  EXPECT_EQ(weldc({"lint", "--deny", "warnings", "tests/cases/lint/warn_unused.weld"}).code, 1);
  const CliRun only = weldc({"lint", "--rule", "unused-condition", "tests/cases/lint/warn_unused.weld"});
  EXPECT_EQ(only.err.find("[unused-point]"), std::string::npos) << only.err;
  EXPECT_NE(only.err.find("[unused-condition]"), std::string::npos) << only.err;
  EXPECT_EQ(weldc({"lint", "tests/cases/lint/fail_speed.weld"}).code, 1);
  const CliRun unknown = weldc({"lint", "--rule", "unused-pointe", "tests/cases/lint/warn_unused.weld"});
  EXPECT_EQ(unknown.code, 2);
  EXPECT_EQ(unknown.err,
            "weldc lint: error: --rule: 'unused-pointe' is no lint rule (docs/lint.md lists them)\n"
            "Run with --help for more information.\n");
  const CliRun json = weldc({"lint", "--format=json", "tests/cases/lint/warn_unused.weld"});
  EXPECT_EQ(json.code, 0);
  const nlohmann::json j = nlohmann::json::parse(json.out);
  ASSERT_EQ(j["diagnostics"].size(), 2u) << json.out;
  EXPECT_EQ(j["diagnostics"][0]["id"], "unused-point");
  EXPECT_EQ(j["diagnostics"][0]["severity"], "warning");
  EXPECT_EQ(j["warnings"], 2);
}

// The standard library's search path: --stdlib folders first (in order), then $WELDC_STDLIB's,
// then the built-in one, each folder once; the first that has a file wins.
TEST(SearchPath, StdlibFoldersComeBeforeTheBuiltInOneAndHideNothing) {
  const fs::path mine = fs::temp_directory_path() / "weldc_search_path_test";
  fs::remove_all(mine);
  fs::create_directories(mine / "robots");
  // A model of one's own beside the standard library's, and a mini6 that is not the built-in one.
  std::ofstream(mine / "robots/mini7.weld") << "import robots/mini6\n";
  std::ofstream(mine / "robots/mini6.weld") << "robot mini6 {\n";
  setenv("WELDC_STDLIB", "/nowhere/a:/nowhere/b", 1);
  fs::current_path(WELDC_SOURCE_DIR);
  const std::vector<fs::path> path = stdlib_search_path({mine.string(), "stdlib"});
  unsetenv("WELDC_STDLIB");
  ASSERT_EQ(path.size(), 4u) << "'stdlib' from the source folder is the built-in one, searched once";
  EXPECT_EQ(path[0], mine);
  EXPECT_EQ(path[1], fs::path("stdlib"));
  EXPECT_EQ(path[2], fs::path("/nowhere/a"));
  EXPECT_EQ(path[3], fs::path("/nowhere/b"));

  const fs::path file = mine / "uses.weld";
  std::ofstream(file) << "import robots/mini7\nimport rules/boxing\n";
  const CliRun first = weldc({"check", "--verbose", "--stdlib", mine.string(), file.string()});
  EXPECT_EQ(first.code, 1) << "its own mini6 comes first, and is broken: " << first.err;
  EXPECT_NE(first.err.find((mine / "robots/mini6.weld").string() + ":2:1: error:"), std::string::npos) << first.err;
  EXPECT_NE(first.err.find("weldc check: the standard library is searched in " + mine.string() + ", " WELDC_SOURCE_DIR "/stdlib\n"),
            std::string::npos) << first.err;
  EXPECT_NE(first.err.find("weldc check: read " WELDC_SOURCE_DIR "/stdlib/rules/boxing.weld\n"), std::string::npos)
      << "the built-in library is still there: " << first.err;
  fs::remove(mine / "robots/mini6.weld");
  const CliRun then = weldc({"check", "--stdlib", mine.string(), file.string()});
  EXPECT_EQ(then.code, 0) << then.err;

  const CliRun version = weldc({"--version"});
  EXPECT_EQ(version.code, 0);
  EXPECT_EQ(version.out, "weldc " WELDC_VERSION_FOR_TEST "\nthe standard library is searched in " WELDC_SOURCE_DIR "/stdlib\n");
  fs::remove_all(mine);
}

// A table without a parameter's column: its rows take the default with a warning, or, with
// --strict, the block is refused and nothing of it is written.
TEST(Compile, StrictRefusesATableWithoutAParametersColumn) {
  const fs::path out = fs::temp_directory_path() / "weldc_strict_test";
  fs::remove_all(out);
  const CliRun lenient = weldc({"compile", "tests/cases/csv/warn_missing_columns.csv", "-o", out.string()});
  EXPECT_EQ(lenient.code, 0) << lenient.err;
  EXPECT_NE(lenient.err.find("[W0600]"), std::string::npos) << lenient.err;
  EXPECT_TRUE(fs::exists(out / "warn_missing_columns/cart01/S1.job"));
  fs::remove_all(out);
  const CliRun strict = weldc({"compile", "tests/cases/csv/warn_missing_columns.csv", "--strict", "-o", out.string()});
  EXPECT_EQ(strict.code, 1);
  EXPECT_NE(strict.err.find("[E0603]"), std::string::npos) << strict.err;
  EXPECT_FALSE(fs::exists(out / "warn_missing_columns")) << "nothing of the block is written";
  fs::remove_all(out);
}

// Blocks that would write one folder are neither written: with G1, g1 and G1 again, nothing
// at all (the second of two once overwrote the first, exit 0). A block of its own beside them
// still is.
TEST(Compile, BlocksSharingAFolderAreNotWritten) {
  const fs::path out = fs::temp_directory_path() / ("weldc-one-folder-" + std::to_string(getpid()));
  fs::remove_all(out);
  const CliRun run = weldc({"compile", "tests/cases/compile/fail_blocks_one_folder.weld", "-o", out.string()});
  EXPECT_EQ(run.code, 1);
  EXPECT_NE(run.err.find("[E0713]"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(out / "G1"));
  EXPECT_FALSE(fs::exists(out / "g1"));
  const CliRun tables = weldc({"compile", "tests/cases/compile/lib/a+b.csv", "tests/cases/compile/lib/a_b.csv",
                               "tests/cases/csv/warn_missing_columns.csv", "-o", out.string()});
  EXPECT_EQ(tables.code, 1);
  EXPECT_FALSE(fs::exists(out / "a_b"));
  EXPECT_TRUE(fs::exists(out / "warn_missing_columns/cart01/S1.job")) << tables.err;
  fs::remove_all(out);
}

// --robots: the systems the range rules try, the files' or the standard library's.
TEST(Lint, RangeRulesTryTheRobotSystemsNamed) {
  const CliRun unknown = weldc({"lint", "stdlib/programs/vertical_fillet.weld", "--robots", "cart01,cart99"});
  EXPECT_EQ(unknown.code, 2);
  EXPECT_EQ(unknown.err,
            "weldc lint: error: --robots: no robot system 'cart99' in the files or the standard library\n"
            "Run with --help for more information.\n");
  // A program file alone loads no robot system: no range rule runs, so no margin is told.
  EXPECT_EQ(weldc({"lint", "stdlib/programs/vertical_fillet.weld", "--margins"}).err, "");
  const CliRun named = weldc({"lint", "stdlib/programs/vertical_fillet.weld", "examples/blocks/systems/cart03.weld",
                              "--margins", "--robots", "cart01", "--format=json"});
  EXPECT_EQ(named.code, 0) << named.err;
  const nlohmann::json j = nlohmann::json::parse(named.out);
  ASSERT_EQ(j["diagnostics"].size(), 1u) << "cart03 is loaded, but not named: " << named.out;
  EXPECT_EQ(j["diagnostics"][0]["id"], "range-margin");
  EXPECT_EQ(j["diagnostics"][0]["severity"], "note");
  EXPECT_NE(j["diagnostics"][0]["message"].get<std::string>().find("on 'cart01' over its range"), std::string::npos);
}

// The jobs weldc compile writes lint clean on the robot system they were written for, the
// weaves among them (whose travel speed the format leaves to the weave file).
TEST(Lint, TheExampleBlocksJobsLintClean) {
  int linted = 0;
  for (const auto& e : fs::recursive_directory_iterator(WELDC_SOURCE_DIR "/tests/golden/compile/B21P")) {
    if (e.path().extension() != ".job") continue;
    const std::string system = e.path().parent_path().filename().string();
    std::vector<std::string> args = {"lint", e.path().string(), "--robots", system};
    if (system != "cart01") args.push_back("examples/blocks/systems/" + system + ".weld");
    const CliRun run = weldc(args);
    EXPECT_EQ(run.code, 0) << e.path() << "\n" << run.err;
    EXPECT_EQ(run.err, "") << e.path();
    ++linted;
  }
  EXPECT_EQ(linted, 8) << "a job of each section type";
  const CliRun two = weldc({"lint", "tests/cases/lint/lib/pendant.job", "--robots", "cart01,cart02"});
  EXPECT_EQ(two.code, 2);
  EXPECT_EQ(two.err,
            "weldc lint: error: --robots: a reference job does not say which robot system runs it: name that one system "
            "(--robots SYS), not 2\n"
            "Run with --help for more information.\n");
}

// The range rules spread their samples over threads; what they find does not depend on how many.
TEST(Lint, FindsTheSameOnAnyThreadCount) {
  const CliRun one = weldc({"lint", "tests/cases/lint/fail_range_path.weld", "--robots", "cart01", "--margins", "-j", "1"});
  const CliRun two = weldc({"lint", "tests/cases/lint/fail_range_path.weld", "--robots", "cart01", "--margins", "-j", "2"});
  EXPECT_EQ(one.code, 1);
  EXPECT_EQ(two.code, 1);
  EXPECT_NE(one.err.find("[range-path]"), std::string::npos) << one.err;
  EXPECT_NE(one.err.find("[range-margin]"), std::string::npos) << one.err;
  EXPECT_EQ(one.err, two.err);
}

// weldc simulate: the report alone, every section's line, and no folder written.
TEST(Simulate, ReportsEveryJobAndWritesNothing) {
  fs::remove_all(WELDC_SOURCE_DIR "/out/SIMULATED");
  const CliRun text = weldc({"simulate", "tests/cases/compile/fail_simulated_path.weld", "--stdlib", "stdlib", "-j", "2",
                             "--placement", "6mm,0deg"});
  EXPECT_EQ(text.code, 1) << "three sections are refused";
  EXPECT_FALSE(fs::exists(WELDC_SOURCE_DIR "/out/SIMULATED")) << "compile's default folder";
  EXPECT_NE(text.out.find("block SIMULATED\n  FAST         boxing             cart01   refused: see the messages\n"),
            std::string::npos) << text.out;
  EXPECT_NE(text.out.find("  SHORT        vertical_fillet    cart01   cycle "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("placement fails (see the warning)\n"), std::string::npos) << text.out;
  EXPECT_NE(text.err.find("[E0721]"), std::string::npos) << text.err;
  EXPECT_NE(text.err.find("[E0724]"), std::string::npos) << text.err;

  const CliRun json = weldc({"simulate", "tests/cases/compile/fail_simulated_path.weld", "--stdlib", "stdlib",
                             "--section", "SHORT", "--placement", "6mm,0deg", "--format=json"});
  EXPECT_EQ(json.code, 0) << "a placement that fails is a warning";
  const auto report = nlohmann::json::parse(json.out);
  ASSERT_EQ(report["blocks"][0]["jobs"].size(), 1u);
  const auto& job = report["blocks"][0]["jobs"][0];
  EXPECT_EQ(job["section"], "SHORT");
  EXPECT_GE(job["min_clearance_mm"].get<double>(), 4.5);
  EXPECT_EQ(job["placement"].get<std::string>().rfind("fails: with the cart off by (", 0), 0u) << job.dump();
  EXPECT_EQ(report["diagnostics"]["warnings"], 1);

  const CliRun unknown = weldc({"simulate", "tests/cases/compile/fail_simulated_path.weld", "--stdlib", "stdlib",
                                "--section", "S99"});
  EXPECT_EQ(unknown.code, 1);
  EXPECT_NE(unknown.err.find("error: no section 'S99' in the manifest [E0200]"), std::string::npos) << unknown.err;
}

// weldc sketch: the program's standard member drawn, its H-points named, its path in welds,
// moves and touches, and a refusal of the simulation marked, not reported as an error.
TEST(Sketch, DrawsThePlatesTheHPointsAndThePath) {
  const CliRun vf = weldc({"sketch", "stdlib/programs/vertical_fillet.weld", "--program", "vertical_fillet_std",
                           "--stdlib", "stdlib"});
  EXPECT_EQ(vf.code, 0) << vf.err;
  EXPECT_EQ(vf.out.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  for (const char* h : {">H1<", ">H2<", ">H3<", ">H4<"}) EXPECT_NE(vf.out.find(h), std::string::npos) << h;
  for (const char* colour : {"stroke=\"#d22\"", "stroke=\"#36c\"", "stroke=\"#2a2\""}) {
    EXPECT_NE(vf.out.find(colour), std::string::npos) << colour;
  }
  EXPECT_EQ(vf.out.find("the simulation stops here"), std::string::npos);
  const CliRun fast = weldc({"sketch", "tests/cases/compile/fail_simulated_path.weld", "--program", "bx_fast", "--stdlib", "stdlib"});
  EXPECT_EQ(fast.code, 0) << fast.err;
  EXPECT_NE(fast.out.find("x: the simulation stops here: movel T01 (line 21)"), std::string::npos)
      << fast.out.substr(fast.out.size() - 400);
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The data a page of weldc view draws from: the JSON weldc inlines in it.
nlohmann::json page_data(const std::string& page) {
  const std::string start = "const WELDC = ";
  const size_t from = page.find(start) + start.size();
  std::string json = page.substr(from, page.find(";\n", from) - from);
  for (size_t at = json.find("<\\/"); at != std::string::npos; at = json.find("<\\/", at)) json.erase(at + 1, 1);
  return nlohmann::json::parse(json);
}

// weldc view: a page per block with three.js beside it, each section's plates, points, path
// and robot in its data, a refused section with its reason and where; the same page on one
// thread as on two.
TEST(View, WritesAPagePerBlockWithThreeJsBeside) {
  const fs::path out = fs::temp_directory_path() / ("weldc-view-" + std::to_string(getpid()));
  fs::remove_all(out);
  const CliRun run = weldc({"view", "tests/cases/compile/fail_simulated_path.weld", "--stdlib", "stdlib", "-o",
                            out.string(), "-j", "1"});
  EXPECT_EQ(run.code, 1) << "sections are refused, and the page shows them";
  EXPECT_NE(run.out.find("block SIMULATED\n"), std::string::npos) << "the simulation's report too";
  const std::string page = read_file(out / "SIMULATED.html");
  EXPECT_EQ(read_file(out / "three/three.min.js"), read_file(WELDC_THREE_JS_DIR "/three.min.js"));
  EXPECT_TRUE(fs::exists(out / "three/OrbitControls.js"));
  EXPECT_TRUE(fs::exists(out / "three/CSS2DRenderer.js"));
  EXPECT_NE(page.find("<script src=\"three/three.min.js\"></script>"), std::string::npos);

  const nlohmann::json data = page_data(page);
  EXPECT_EQ(data["block"], "SIMULATED");
  ASSERT_EQ(data["sections"].size(), 4u);
  const auto& vf = data["sections"][3];
  EXPECT_EQ(vf["id"], "SHORT");
  EXPECT_TRUE(vf["refusal"].is_null());
  EXPECT_EQ(vf["plates"].size(), 3u) << "floor, girder and bottom";
  EXPECT_EQ(vf["hpoints"].size(), 4u);
  EXPECT_EQ(vf["points"].size(), 3u) << "T00 to T02";
  ASSERT_EQ(vf["touches"].size(), 1u);
  EXPECT_EQ(vf["touches"][0]["within_mm"], 33);
  EXPECT_FALSE(vf["touches"][0]["contact"].is_null());
  EXPECT_GE(vf["nearest"]["mm"].get<double>(), 4.5);
  const auto& path = vf["path"];
  EXPECT_EQ(path["q"].size(), 6 * path["t"].size());
  EXPECT_EQ(path["p"].size(), 3 * path["t"].size());
  EXPECT_LE(path["t"].size(), 700u) << "at most 600 samples and each segment's ends";
  EXPECT_TRUE(data["robots"].contains("cart01"));
  EXPECT_EQ(data["robots"]["cart01"]["links"].size(), 6u);

  const auto& refused = data["sections"][0];
  EXPECT_EQ(refused["id"], "FAST");
  EXPECT_EQ(refused["refusal"].get<std::string>().rfind("section 'FAST': movel T01 (line 21), 15% along: joint 1", 0), 0u)
      << refused["refusal"];
  EXPECT_EQ(refused["refused_at"].size(), 3u);

  const fs::path twice = out / "again";
  weldc({"view", "tests/cases/compile/fail_simulated_path.weld", "--stdlib", "stdlib", "-o", twice.string(), "-j", "2"});
  EXPECT_EQ(read_file(twice / "SIMULATED.html"), page) << "deterministic, whatever the thread count";

  const CliRun no_simulation =
      weldc({"compile", "tests/cases/compile/fail_simulated_path.weld", "--no-simulate", "--view", out.string()});
  EXPECT_EQ(no_simulation.code, 2);
  EXPECT_NE(no_simulation.err.find("--view shows the simulated jobs: it cannot go with --no-simulate"), std::string::npos)
      << no_simulation.err;
  fs::remove_all(out);
}

// weldc view draws a robot's links by the meshes its file names, where it finds them: a ROS
// package's (--package-path), one beside the robot's file (ASCII STL); the page carries each
// file's bytes for three.js's STL loader. Those it cannot draw are said in one warning, and
// their links drawn by capsules.
TEST(View, DrawsALinkByTheMeshTheRobotNames) {
  const fs::path dir = fs::temp_directory_path() / ("weldc-view-meshes-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "packages/demo_support/meshes");
  const std::string arm = stl_files::binary_stl(stl_files::box(Vec3(0.35, 0.08, 0.08)));
  const std::string base = stl_files::ascii_stl(stl_files::cube(300));
  std::ofstream(dir / "packages/demo_support/meshes/upper_arm.stl", std::ios::binary) << arm;
  std::ofstream(dir / "base.stl") << base;
  std::ofstream(dir / "meshed.weld") << R"(import robots/mini6

system meshed : mini6 calibrated 2026-12-24 from "a robot drawn by its meshes" {
  mesh link 2 { file = "package://demo_support/meshes/upper_arm.stl", pose = pose(-350 mm, 0 mm, 0 mm, 0 deg, 0 deg, 0 deg), scale = (1000, 1000, 1000) }
  mesh link 3 { file = "forearm.stl" }
  mesh base { file = "base.stl" }
}
)";
  std::ofstream(dir / "block.weld") << R"(import programs/vertical_fillet
import "meshed.weld"

block MESHED {
  section S1 : vertical_fillet { depth = 309 mm, floor_t = 13 mm, girder_t = 16 mm, scallop = 35 mm, seam = 240 mm } robot meshed
}
)";
  const CliRun run = weldc({"view", (dir / "block.weld").string(), "--stdlib", "stdlib", "--package-path",
                            (dir / "packages").string(), "-o", (dir / "view").string()});
  EXPECT_LE(run.code, 1) << run.err;
  EXPECT_NE(run.err.find("meshed.weld:5:24: warning: robot system 'meshed': its links are drawn by their capsules where "
                         "its meshes are not: 'forearm.stl' (not found) [W0704]"),
            std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("= note: looked for at " + (dir / "forearm.stl").string()), std::string::npos) << run.err;
  EXPECT_TRUE(fs::exists(dir / "view/three/STLLoader.js"));
  const nlohmann::json meshes = page_data(read_file(dir / "view/MESHED.html"))["robots"]["meshed"]["meshes"];
  ASSERT_EQ(meshes.size(), 2u) << "link 2's and the base's";
  EXPECT_EQ(meshes[0]["link"], 2);
  EXPECT_EQ(meshes[0]["scale"], nlohmann::json::parse("[1000.0, 1000.0, 1000.0]"));
  EXPECT_EQ(meshes[0]["pose"][9], -350) << "the mesh's origin in link 2's frame";
  EXPECT_EQ(meshes[1]["link"], 0);
  EXPECT_EQ(meshes[0]["stl"].get<std::string>().size(), (arm.size() + 2) / 3 * 4) << "the file's bytes in base64";
  EXPECT_EQ(meshes[0]["stl"].get<std::string>().substr(0, 8), "ICAgICAg") << "its header's spaces";
  EXPECT_EQ(meshes[1]["stl"].get<std::string>().substr(0, 8), "c29saWQg") << "'solid '";

  const CliRun unfound = weldc({"view", (dir / "block.weld").string(), "--stdlib", "stdlib", "-o", (dir / "bare").string()});
  EXPECT_NE(unfound.err.find("'upper_arm.stl' (not found), 'forearm.stl' (not found) [W0704]"), std::string::npos)
      << "without the package's folder: " << unfound.err;
  EXPECT_EQ(page_data(read_file(dir / "bare/MESHED.html"))["robots"]["meshed"]["meshes"].size(), 1u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace weldc
