// weldc compile end to end, on examples/blocks: golden job files, every retargeted point
// put back through its system's forward kinematics, the error manifest, thread-count
// independence, and output that is never partial or stale.
//
// WELDC_BLESS=1 rewrites the golden files in tests/golden/compile from what weldc writes
// now: review the diff.
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <future>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <regex>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "compiler/backends/backend.h"
#include "compiler/build/build_cache.h"
#include "compiler/build/build.h"
#include "compiler/driver/fmt.h"
#include "tests/test_files.h"
#include "compiler/front/format_testing.h"
#include "compiler/front/workspace.h"
#include "compiler/lower/section_job.h"
#include "compiler/sema/check.h"
#include "compiler/sema/robots.h"
#include "weldc/runtime/ik.h"
#include "weldc/runtime/kinematics.h"

namespace weldc {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const fs::path kRoot = WELDC_SOURCE_DIR;

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every file under `dir`, by its path relative to it.
// Every file in `dir`, but the output folder's block list: it describes the folders as the
// file system holds them (inodes and times), which no two builds share.
std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file() && e.path() != dir / kBlockListFile) out[fs::relative(e.path(), dir).string()] = read(e.path());
  }
  return out;
}

// The names in `dir`, but the block list.
std::vector<std::string> folders_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename() != kBlockListFile) names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// The same less the incremental builds' cache file, whose keys tell apart what was compiled
// from other files (a table and a .weld manifest, a file and its formatted copy).
std::map<std::string, std::string> output_tree(const fs::path& dir) {
  std::map<std::string, std::string> out = tree(dir);
  std::erase_if(out, [](const auto& file) {
    return fs::path(file.first).filename() == kBuildCacheFile;
  });
  return out;
}

// A folder of its own for each test, not made yet: the compile makes it.
fs::path scratch() {
  const fs::path dir = testing_files::scratch("weldc-compile");
  fs::remove(dir);
  return dir;
}

struct CompileRun {
  int code;
  std::string out, err;
};

// Tests of what the path simulation does not change (the job files, the writes) pass
// `simulate` false: the simulation is the slow part of a compile, and has tests of its own.
CompileRun compile(const std::vector<std::string>& files, const fs::path& out_dir, int threads = 2, Disk* disk = nullptr,
                   std::vector<std::string> targets = {"ref"}, bool simulate = true, bool rebuild = false) {
  // Paths print as given: relative to the repository, the same on every machine.
  fs::current_path(kRoot);
  CompileOptions options;
  options.out_dir = out_dir.string();
  options.threads = threads;
  options.common.stdlib = {"stdlib"};
  options.disk = disk;
  options.targets = std::move(targets);
  options.simulate = simulate;
  options.rebuild = rebuild;
  std::ostringstream out, err;
  const int code = run_compile(files, options, out, err);
  return {code, out.str(), err.str()};
}

void expect_golden(const std::string& actual, const fs::path& relative) {
  const fs::path expected = kRoot / "tests/golden/compile" / relative;
  if (const char* bless = std::getenv("WELDC_BLESS"); bless && std::string(bless) == "1") {
    fs::create_directories(expected.parent_path());
    std::ofstream(expected, std::ios::binary) << actual;
    return;
  }
  ASSERT_TRUE(fs::exists(expected)) << "no " << expected << "; run with WELDC_BLESS=1 to write it";
  EXPECT_EQ(actual, read(expected)) << "differs from " << expected;
}

// The example block's sections (examples/blocks/generate.py), over its six robot systems.
constexpr int kSections = 248;

TEST(CompileExample, CompilesEveryOneOfItsSectionsAsTheGoldenFilesSay) {
  const fs::path out = scratch();
  const CompileRun run = compile({"examples/blocks/B21P.weld"}, out);
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(run.out, fmt::format("block B21P: {} of {} sections compiled -> ", kSections, kSections) + (out / "B21P").string() + "\n");
  const auto files = tree(out / "B21P");
  // One job a section, a summary per robot, the block's summary, the index, the cache file.
  EXPECT_EQ(files.size(), size_t{kSections} + 6u + 1u + 1u + 1u);
  for (const char* f : {"cart01/S45FG.job", "cart01/S45FL1.job", "cart02/S46AL1.job", "cart03/S48FL3H.job",
                        "cart01/S45FGM.job", "cart01/S45FGF.job", "cart01/S45FB.job", "cart01/S45FL1C.job",
                        "cart01/summary.txt", "summary.txt"}) {
    ASSERT_TRUE(files.count(f)) << f;
    expect_golden(files.at(f), fs::path("B21P") / f);
  }
  const Json index = Json::parse(files.at("index.json"));
  EXPECT_EQ(files.at("index.json"), nlohmann::ordered_json::parse(files.at("index.json")).dump(2) + "\n")
      << "a JSON dump with two-space indents";
  EXPECT_EQ(index["block"], "B21P");
  ASSERT_EQ(index["jobs"].size(), size_t{kSections});
  const Json& first = index["jobs"][0];
  EXPECT_EQ(first["section"], "S45FG");
  EXPECT_EQ(first["type"], "vertical_fillet");
  EXPECT_EQ(first["program"], "vertical_fillet_std");
  EXPECT_EQ(first["robot"], "cart01");
  EXPECT_EQ(first["target"], "ref");
  EXPECT_EQ(first["files"], Json::array({"cart01/S45FG.job"}));
  EXPECT_GT(first["simulated_cycle_s"].get<double>(), 0) << "simulated, by default";
  EXPECT_FALSE(first.contains("estimated_cycle_s")) << "the simulation's cycle replaces the estimate";
  EXPECT_GE(first["min_clearance_mm"].get<double>(), 4.5);
  EXPECT_EQ(first["placement"], "robust");
  for (const Json& job : index["jobs"]) EXPECT_EQ(job["placement"], "robust") << job["section"];
  EXPECT_EQ(first["points"][0]["name"], "T00");
  EXPECT_EQ(first["points"][0]["kind"], "fixed");
  EXPECT_EQ(first["points"][1]["kind"], "retargeted");
  EXPECT_EQ(first["points"][1]["pose"].size(), 6u);
  EXPECT_EQ(first["points"][1]["joints_deg"].size(), 6u);
  EXPECT_EQ(index["failed"], Json::array());
}

TEST(CompileExample, TheCsvTableGivesTheSameOutputAsTheWeldManifest) {
  const fs::path out = scratch();
  ASSERT_EQ(compile({"examples/blocks/B21P.weld"}, out / "weld", 2, nullptr, {"ref"}, false).code, 0);
  std::vector<std::string> files = {"examples/blocks/B21P.csv"};
  for (int n = 2; n <= 6; ++n) files.push_back("examples/blocks/systems/cart0" + std::to_string(n) + ".weld");
  const CompileRun run = compile(files, out / "csv", 2, nullptr, {"ref"}, false);
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(output_tree(out / "weld"), output_tree(out / "csv"));
}

// `values` (six numbers between `separator`s, degrees) are the index point's joints, each
// rounded down or up to the format's `step`.
void expect_within_step(const std::string& values, char separator, const Json& point, double step) {
  std::istringstream in(values);
  for (int i = 0; i < 6; ++i) {
    double v = 0;
    ASSERT_TRUE(in >> v) << values;
    if (i < 5) {
      char c = 0;
      in >> c;
      ASSERT_EQ(c, separator) << values;
    }
    EXPECT_LE(std::abs(v - point["joints_deg"][i].get<double>()), step + 1e-9) << point["name"] << ": " << values;
  }
}

// The joints as the files write them (rounded to each format's decimals or pulses), read
// back here from the reference format and driven through each system's FK: the tip lands
// within the default tolerance of where the index says, and index.json reports that deviation.
TEST(CompileExample, WrittenJointsKeepTheTipWithinTheTolerance) {
  const fs::path out = scratch();
  const CompileRun run = compile({"examples/blocks/B21P.weld"}, out, 2, nullptr, {"ref", "inform", "krl", "rapid", "tp"}, false);
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(run.err.find("warning"), std::string::npos) << run.err;
  const auto files = tree(out / "B21P");
  const Json index = Json::parse(files.at("index.json"));
  Diagnostics diags;
  Workspace ws(diags, {"stdlib"});
  ASSERT_GE(ws.load("examples/blocks/B21P.weld"), 0);
  std::map<std::string, double> worst;  // per target
  for (const Json& job : index["jobs"]) {
    const double reported = job["written_tip_deviation_mm"].get<double>();
    EXPECT_LE(reported, 0.05) << job["section"] << " " << job["target"];
    worst[job["target"]] = std::max(worst[job["target"]], reported);
    if (job["target"] != "ref") continue;
    const Kinematics system(*robot_model(ws, job["robot"].get<std::string>()));
    std::istringstream text(files.at(job["files"][0].get<std::string>()));
    double deviation = 0;
    size_t k = 0;
    for (std::string line; std::getline(text, line);) {
      if (!line.starts_with("T")) continue;
      std::istringstream words(line.substr(line.find('=') + 1));
      Joints q;
      for (int i = 0; i < kAxes; ++i) words >> q[i];
      const Json& pose = job["points"][k++]["pose"];
      deviation = std::max(deviation, (system.tip(q).p - Eigen::Vector3d(pose[0], pose[1], pose[2])).norm());
    }
    EXPECT_EQ(k, job["points"].size());
    EXPECT_NEAR(deviation, reported, 2e-6) << job["section"];
  }
  for (const auto& [target, mm] : worst) std::cout << target << ": worst written tip deviation " << mm << " mm\n";
  EXPECT_GT(worst["ref"], 0.001) << "four decimals of a radian do move the tip";
}

// Every retargeted point's joints, through its system's FK, land on the rule's H-point with
// the orientation taught: computed here again from the manifest, independently of compile.
TEST(CompileExample, RetargetedJointsMeetTheRulesPositionAndTheTaughtOrientation) {
  const fs::path out = scratch();
  ASSERT_EQ(compile({"examples/blocks/B21P.weld"}, out, 2, nullptr, {"ref"}, false).code, 0);
  const Json index = Json::parse(read(out / "B21P/index.json"));

  Diagnostics diags;
  Workspace ws(diags, {"stdlib"});
  ASSERT_GE(ws.load("examples/blocks/B21P.weld"), 0);
  const ast::Block& block = *ws.block("B21P").decl;
  std::map<std::string, const ast::BlockSection*> sections;
  for (const ast::BlockSection& s : block.sections) sections[s.id.text] = &s;

  int checked = 0;
  double worst_mm = 0, worst_rad = 0, lowest_sigma = 1e9;
  for (const Json& job : index["jobs"]) {
    const ast::BlockSection& s = *sections.at(job["section"].get<std::string>());
    const ast::Section& type = *ws.section(s.type.text).decl;
    const auto values = parameter_values(diags, type, s.values, "test");
    const auto scope = section_scope(diags, type, *values);
    const auto hpoints = rule_points(diags, *ws.rules_for(s.type.text).decl, *scope);
    const ast::Program& program = *ws.programs_for(s.type.text).at(0);
    const Kinematics system(*robot_model(ws, s.robot.text));
    const Kinematics taught_on(*robot_model(ws, program.taught_on->text));
    Evaluator eval = constant_evaluator(diags);
    ASSERT_EQ(job["points"].size(), program.teach.size());
    for (size_t k = 0; k < program.teach.size(); ++k) {
      const ast::TeachPoint& t = program.teach[k];
      const Json& point = job["points"][k];
      Joints q;
      for (int i = 0; i < kAxes; ++i) q[i] = deg(point["joints_deg"][i].get<double>());
      const Frame reached = system.tip(q);
      const Value taught_joints = *eval.eval(*t.joints);
      Joints taught;
      for (int i = 0; i < kAxes; ++i) taught[i] = taught_joints.x[i];
      if (!t.at) {
        EXPECT_EQ(point["kind"], "fixed");
        EXPECT_LT((q - taught).norm(), 1e-12) << "a fixed point is copied";
        continue;
      }
      EXPECT_EQ(point["kind"], "retargeted");
      const Value& h = hpoints->at(t.at->text);
      const double mm = (reached.p - Eigen::Vector3d(h.x[0], h.x[1], h.x[2])).norm();
      const double rad = rotation_vector(taught_on.tip(taught).R.transpose() * reached.R).norm();
      EXPECT_LT(mm, 1e-6) << s.id.text << " " << t.name.text;
      EXPECT_LT(rad, 1e-9) << s.id.text << " " << t.name.text;
      lowest_sigma = std::min(lowest_sigma, smallest_singular_value(system, q));
      worst_mm = std::max(worst_mm, mm);
      worst_rad = std::max(worst_rad, rad);
      ++checked;
    }
  }
  EXPECT_EQ(diags.error_count(), 0);
  EXPECT_GT(checked, 1000);
  EXPECT_GE(lowest_sigma, RetargetLimits{}.singularity_margin);
  std::cout << checked << " retargeted points; worst " << worst_mm << " mm, " << worst_rad
            << " rad; lowest smallest singular value " << lowest_sigma << "\n";
}

TEST(CompileExample, OneThreadAndTwoGiveTheSameBytes) {
  const fs::path out = scratch();
  ASSERT_EQ(compile({"examples/blocks/B21P.weld"}, out / "j1", 1).code, 0);
  ASSERT_EQ(compile({"examples/blocks/B21P.weld"}, out / "j2", 2).code, 0);
  ASSERT_EQ(compile({"examples/blocks/B21P.weld"}, out / "j7", 7).code, 0);
  const auto one = tree(out / "j1");
  EXPECT_EQ(one.size(), size_t{kSections} + 9u);  // the jobs, six robot summaries, the block's, index.json, the cache
  EXPECT_EQ(one, tree(out / "j2"));
  EXPECT_EQ(one, tree(out / "j7"));
}

// weldc fmt changes the layout and nothing else: the example block and the standard library,
// their layout scrambled, compile to the same files before and after they are formatted, and
// to the same job files as the originals.
TEST(CompileExample, AFormattedCopyCompilesToTheSameJobs) {
  const fs::path out = scratch();
  const fs::path copy = out / "copy";
  for (const char* dir : {"stdlib", "examples/blocks"}) {
    for (const auto& e : fs::recursive_directory_iterator(kRoot / dir)) {
      if (!e.is_regular_file()) continue;
      const fs::path to = copy / dir / fs::relative(e.path(), kRoot / dir);
      fs::create_directories(to.parent_path());
      const std::string text = read(e.path());
      std::ofstream(to, std::ios::binary)
          << (e.path().extension() == ".weld" ? format_testing::mangled(text, static_cast<uint32_t>(text.size())) : text);
    }
  }
  auto compile_copy = [&](const fs::path& into) {
    fs::current_path(copy);
    CompileOptions options;
    options.out_dir = into.string();
    options.common.stdlib = {"stdlib"};
    options.simulate = false;
    std::ostringstream ignored;
    const int code = run_compile({"examples/blocks/B21P.weld"}, options, ignored, ignored);
    fs::current_path(kRoot);
    return code;
  };
  ASSERT_EQ(compile_copy(out / "mangled"), 0);
  RealDisk disk;
  std::ostringstream fmt_out, fmt_err;
  fs::current_path(copy);
  ASSERT_EQ(run_fmt({"stdlib", "examples"}, {}, {}, disk, fmt_out, fmt_err), 0) << fmt_err.str();
  ASSERT_EQ(run_fmt({"stdlib", "examples"}, {true, false}, {}, disk, fmt_out, fmt_err), 0) << fmt_out.str();
  fs::current_path(kRoot);
  ASSERT_EQ(compile_copy(out / "formatted"), 0);
  const auto formatted = output_tree(out / "formatted");
  EXPECT_EQ(formatted.size(), size_t{kSections} + 8u);
  EXPECT_EQ(formatted, output_tree(out / "mangled"));
  ASSERT_EQ(compile({"examples/blocks/B21P.weld"}, out / "original", 2, nullptr, {"ref"}, false).code, 0);
  const auto original = tree(out / "original");
  for (const auto& [name, text] : formatted) {
    if (name.ends_with(".job")) {
      EXPECT_EQ(text, original.at(name)) << name;
    }
  }
  // And the formatted copy is the repository's text again, which is kept formatted.
  EXPECT_EQ(read(copy / "stdlib/programs/boxing.weld"), read(kRoot / "stdlib/programs/boxing.weld"));
  EXPECT_EQ(read(copy / "examples/blocks/B21P.weld"), read(kRoot / "examples/blocks/B21P.weld"));
}

TEST(CompileErrors, ABlockWithEverySectionRefusedHasAnIndexWithNoJobs) {
  const fs::path out = scratch();
  fs::create_directories(out);
  const fs::path manifest = out / "refused.weld";
  std::ofstream(manifest) << "import programs/horizontal_fillet\nimport robots/cart01\n\nblock BX {\n"
                             "  section S45FL1H : horizontal_fillet { depth = 480 mm, floor_t = 12 mm, length = 550 mm } robot cart01\n}\n";
  const CompileRun run = compile({manifest.string()}, out / "out", 2, nullptr, {"ref"}, false);
  EXPECT_EQ(run.code, 1);
  EXPECT_EQ(run.out, "block BX: 0 of 1 sections compiled, 1 refused -> " + (out / "out/BX").string() + "\n");
  EXPECT_EQ(read(out / "out/BX/index.json"), "{\n  \"block\": \"BX\",\n  \"jobs\": [],\n  \"failed\": [\n    \"S45FL1H\"\n  ]\n}\n");
}

// A robot system that says where its controller takes its jobs has that address in index.json,
// as compiled (what weldc deploy reads); a system naming a back-end weldc has not is refused.
TEST(CompileOutput, IndexJsonRecordsEachControllersAddress) {
  const fs::path out = scratch();
  fs::create_directories(out);
  const fs::path manifest = out / "addressed.weld";
  std::ofstream(manifest) << "import programs/vertical_fillet\nimport robots/mini6\n\n"
                             "system cell_a : mini6 calibrated 2026-11-02 from \"test\" {\n"
                             "  controller { url = \"ftp://10.0.0.11:21/md:/\", target = \"ref\" }\n}\n\n"
                             "system cell_b : mini6 calibrated 2026-11-02 from \"test\" {\n"
                             "  controller { url = \"sftp://10.0.0.12/jobs/\", target = \"tq\" }\n}\n\n"
                             "block BA {\n"
                             "  section S1 : vertical_fillet { depth = 330 mm } robot cell_a\n"
                             "  section S2 : vertical_fillet { depth = 340 mm } robot cell_b\n}\n";
  const CompileRun run = compile({manifest.string()}, out / "out", 2, nullptr, {"ref"}, false);
  EXPECT_EQ(run.code, 1);
  EXPECT_NE(run.err.find(manifest.string() + ":9:57: error: unknown back-end 'tq' [E0200]"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("= help: did you mean 'tp'?"), std::string::npos) << run.err;
  const Json index = Json::parse(read(out / "out/BA/index.json"));
  EXPECT_EQ(index["controllers"], Json::parse(R"({"cell_a": {"url": "ftp://10.0.0.11:21/md:/", "target": "ref"}})"));
  EXPECT_EQ(index["failed"], Json::array({"S2"}));
}

TEST(CompileErrors, RefusesTheBadSectionsPreciselyAndCompilesTheOthers) {
  const fs::path out = scratch();
  const CompileRun run = compile({"examples/blocks/errors/B21P-errors.weld"}, out);
  EXPECT_EQ(run.code, 1);
  expect_golden(run.err, "B21P-errors.stderr");
  EXPECT_EQ(run.out, "block B21PX: 2 of 5 sections compiled, 3 refused -> " + (out / "B21PX").string() + "\n");
  const auto files = tree(out / "B21PX");
  std::vector<std::string> names;
  for (const auto& [name, _] : files) names.push_back(name);
  EXPECT_EQ(names, (std::vector<std::string>{".weldc-cache.json", "cart01/S45AL1.job", "cart01/S45FG.job",
                                             "cart01/summary.txt", "cart07/summary.txt", "index.json", "summary.txt"}));
  const Json index = Json::parse(files.at("index.json"));
  EXPECT_EQ(index["failed"], Json::array({"S45FL1H", "S46AL6", "S46FG"}));
  EXPECT_EQ(files.at("index.json"), nlohmann::ordered_json::parse(files.at("index.json")).dump(2) + "\n")
      << "a JSON dump with two-space indents";

  // Again: the refused sections are remembered too, and refused with the same messages.
  const CompileRun again = compile({"examples/blocks/errors/B21P-errors.weld"}, out);
  EXPECT_EQ(again.code, 1);
  EXPECT_EQ(again.err, run.err);
  EXPECT_EQ(again.out, "block B21PX: 2 of 5 sections compiled, 3 refused, 5 reused, its folder unchanged -> " +
                           (out / "B21PX").string() + "\n");
}

TEST(CompileErrors, ATouchThatWouldFindNoPlateRefusesTheSection) {
  const fs::path out = scratch();
  const CompileRun run = compile({"tests/cases/compile/ok_short_touch.weld"}, out);
  EXPECT_EQ(run.code, 1);
  EXPECT_EQ(run.err,
            "tests/cases/compile/ok_short_touch.weld:22:11: error: section 'S1': touch -y from (670.0, 280.0, -285.0) mm "
            "finds no plate within 15 mm: the nearest, 'floor', is 30.0 mm away [E0705]\n"
            "22 |   section S1 : vertical_fillet { depth = 330 mm } robot cart01 program vf_short_touch\n"
            "   |           ^^ welded by 'cart01'\n"
            "16 |     touch -y speed 10 mm/s within 15 mm -> P30\n"
            "   |     ------------------------------------------ this touch\n"
            "   = note: the touch would fail on the controller: move its start, or lengthen its search\n"
            "1 error\n");
  EXPECT_EQ(tree(out / "SHORT").count("cart01/S1.job"), 0u);
}

// A robot system that gives its links no volume compiles, but every simulating run says that
// its arm is checked against nothing, once, where the manifest first names it.
TEST(CompileWarnings, ARobotWithoutLinkVolumesIsWarnedOfOnEveryRun) {
  const fs::path out = scratch();
  const std::string warning =
      "tests/cases/compile/ok_bare_robot.weld:34:57: warning: robot system 'bare6' gives no volume for its links: the path "
      "simulation checks only its torch and its cart against the plates [W0703]\n"
      "34 |   section S1 : vertical_fillet { depth = 330 mm } robot bare6\n"
      "   |                                                         ^^^^^\n"
      "   = help: describe the arm's links as capsules, `volume link N { from = ..., to = ..., radius = ... }` "
      "(docs/language.md)\n"
      "1 warning\n";
  for (int run_number = 0; run_number < 2; ++run_number) {
    const CompileRun run = compile({"tests/cases/compile/ok_bare_robot.weld"}, out);
    EXPECT_EQ(run.code, 0) << run.err;
    EXPECT_EQ(run.err, warning) << "run " << run_number;
  }
  const CompileRun unsimulated = compile({"tests/cases/compile/ok_bare_robot.weld"}, out, 2, nullptr, {"ref"}, false);
  EXPECT_EQ(unsimulated.err, "") << "nothing is simulated, so nothing is left unchecked";
}

// A disk that fails the n-th file write, as a full disk or a killed run would.
class FailingDisk : public RealDisk {
 public:
  explicit FailingDisk(int fail_at) : fail_at_(fail_at) {}
  bool write_file(const fs::path& path, const std::string& contents, std::string* error) override {
    if (++writes_ == fail_at_) {
      // Half the file, then the failure: what a full disk leaves.
      RealDisk::write_file(path, contents.substr(0, contents.size() / 2), error);
      *error = "cannot write '" + path.filename().string() + "': No space left on device";
      return false;
    }
    return RealDisk::write_file(path, contents, error);
  }

 private:
  int fail_at_;
  int writes_ = 0;
};

TEST(CompileOutput, AFailingWriteLeavesNoPartialFileAndTheEarlierOutputAsItWas) {
  const fs::path out = scratch();
  FailingDisk first_run(50);
  const CompileRun failed = compile({"examples/blocks/B21P.weld"}, out, 2, &first_run, {"ref"}, false);
  EXPECT_EQ(failed.code, 1);
  EXPECT_NE(failed.err.find("error: block 'B21P' not written: cannot write 'S"), std::string::npos) << failed.err;
  EXPECT_NE(failed.err.find("No space left on device [E0709]"), std::string::npos) << failed.err;
  EXPECT_EQ(tree(out), (std::map<std::string, std::string>{})) << "nothing at all, not even a hidden folder";

  ASSERT_EQ(compile({"examples/blocks/B21P.weld"}, out, 2, nullptr, {"ref"}, false).code, 0);
  const auto good = tree(out);
  FailingDisk second_run(120);
  EXPECT_EQ(compile({"examples/blocks/B21P.weld"}, out, 2, &second_run, {"ref"}, false, /*rebuild=*/true).code, 1);
  EXPECT_EQ(tree(out), good);
}

TEST(CompileOutput, ARecompiledBlockKeepsNoFileOfAnEarlierRun) {
  const fs::path out = scratch();
  ASSERT_EQ(compile({"examples/blocks/B21P.weld"}, out, 2, nullptr, {"ref"}, false).code, 0);
  // The same block, now with one section that does not compile and one gone.
  const fs::path manifest = out.string() + "-manifest.weld";
  std::ofstream(manifest) << "import programs/vertical_fillet\nimport robots/cart01\n"
                             "block B21P \"smaller\" {\n"
                             "  section S45FG : vertical_fillet { depth = 309 mm } robot cart01\n"
                             "  section S45FL1 : vertical_fillet { depth = 500 mm } robot cart01\n"
                             "}\n";
  const CompileRun run = compile({manifest.string()}, out);
  EXPECT_EQ(run.code, 1);
  const auto files = tree(out);
  std::vector<std::string> names;
  for (const auto& [name, _] : files) names.push_back(name);
  EXPECT_EQ(names, (std::vector<std::string>{"B21P/.weldc-cache.json", "B21P/cart01/S45FG.job",
                                             "B21P/cart01/summary.txt", "B21P/index.json", "B21P/summary.txt"}));
  fs::remove(manifest);
}

// A small block of its own for the tests of how a folder is replaced: quick to compile.
fs::path small_manifest(const fs::path& out, int sections = 3) {
  const fs::path manifest = out.string() + "-manifest.weld";
  std::ofstream file(manifest);
  file << "import programs/vertical_fillet\nimport robots/cart01\nblock SWAP \"swapped\" {\n";
  for (int i = 0; i < sections; ++i) {
    file << fmt::format("  section S{} : vertical_fillet {{ depth = {} mm }} robot cart01\n", i, 300 + 5 * i);
  }
  file << "}\n";
  return manifest;
}

// Whatever weldc leaves in `out`: the block's folder must list exactly its index's files.
void expect_folder_is_its_index(const fs::path& block) {
  std::set<std::string> listed = {"index.json", "summary.txt", kBuildCacheFile};
  const Json index = Json::parse(read(block / "index.json"));
  for (const Json& job : index["jobs"]) {
    for (const Json& f : job["files"]) listed.insert(f.get<std::string>());
    listed.insert(job["robot"].get<std::string>() + "/summary.txt");
  }
  std::set<std::string> present;
  for (const auto& [name, _] : tree(block)) present.insert(name);
  EXPECT_EQ(present, listed);
}

// A run killed between the two renames of the old swap (or of a file system without the
// exchange) left no block folder, only the hidden old and new ones. The next run puts the
// old output back, says so, and then replaces it: the output is never simply gone.
TEST(CompileOutput, AHalfDoneSwapOfAnEarlierRunIsUndoneNotDeleted) {
  const fs::path out = scratch();
  const fs::path manifest = small_manifest(out);
  ASSERT_EQ(compile({manifest.string()}, out, 2, nullptr, {"ref"}, false).code, 0);
  const auto good = tree(out / "SWAP");
  fs::rename(out / "SWAP", out / ".SWAP.old");
  fs::create_directories(out / ".SWAP.new/cart01");
  std::ofstream(out / ".SWAP.new/cart01/S0.job") << "half";

  // A disk that fails the first write: the old output must survive it, put back.
  FailingDisk full(1);
  const CompileRun failed = compile({manifest.string()}, out, 2, &full, {"ref"}, false);
  EXPECT_EQ(failed.code, 1);
  EXPECT_EQ(failed.err.substr(0, failed.err.find('\n')),
            fmt::format("{}:3:7: warning: '{}/SWAP' was missing and its earlier output was at '{}/.SWAP.old', left by a "
                        "run stopped while swapping it: it is put back before being replaced [W0709]",
                        manifest.string(), out.string(), out.string()));
  std::map<std::string, std::string> restored;
  for (const auto& [name, contents] : good) restored["SWAP/" + name] = contents;
  EXPECT_EQ(tree(out), restored);

  const CompileRun run = compile({manifest.string()}, out, 2, nullptr, {"ref"}, false);
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(tree(out / "SWAP"), good);
  EXPECT_EQ(folders_in(out), std::vector<std::string>{"SWAP"}) << "no hidden folder left";
  fs::remove(manifest);
}

// A disk on which the old output cannot be removed once swapped out (a file in it held
// read-only, on a file system that says so). The new output is in place, the run says
// what was left where, and no later run fails because of it.
class StickyDisk : public RealDisk {
 public:
  bool remove_all(const fs::path& path, std::string* error) override {
    if (path.filename().string().starts_with(".SWAP.new")) {
      *error = "cannot remove '" + path.string() + "': Operation not permitted";
      return false;
    }
    return RealDisk::remove_all(path, error);
  }
};

TEST(CompileOutput, AnOldFolderThatCannotBeRemovedIsSaidAndStopsNoLaterRun) {
  const fs::path out = scratch();
  const fs::path manifest = small_manifest(out);
  ASSERT_EQ(compile({manifest.string()}, out, 2, nullptr, {"ref"}, false).code, 0);
  StickyDisk sticky;
  const CompileRun second = compile({small_manifest(out, 2).string()}, out, 2, &sticky, {"ref"}, false);
  EXPECT_EQ(second.code, 0);
  EXPECT_EQ(second.err.substr(0, second.err.find('\n')),
            fmt::format("{}:3:7: warning: the new output is in place, but its old one is left at '{}/.SWAP.new': "
                        "cannot remove '{}/.SWAP.new': Operation not permitted; remove it by hand [W0709]",
                        manifest.string(), out.string(), out.string()));
  EXPECT_EQ(tree(out / "SWAP").count("cart01/S2.job"), 0u) << "the new output, of two sections";
  EXPECT_EQ(tree(out / ".SWAP.new").count("cart01/S2.job"), 1u) << "the old one, of three";

  const CompileRun third = compile({small_manifest(out, 1).string()}, out, 2, &sticky, {"ref"}, false);
  EXPECT_EQ(third.code, 0);
  EXPECT_NE(third.err.find(fmt::format("warning: cannot remove '{}/.SWAP.new': Operation not permitted; it is left "
                                       "from an earlier run: remove it by hand [W0709]", out.string())),
            std::string::npos)
      << third.err;
  expect_folder_is_its_index(out / "SWAP");
  EXPECT_EQ(tree(out / "SWAP").count("cart01/S1.job"), 0u);
  fs::remove(manifest);
}

// A file system without the one-step exchange: two renames, and a failed second one puts
// the old folder back.
class NoExchangeDisk : public RealDisk {
 public:
  explicit NoExchangeDisk(bool fail_second_rename) : fail_(fail_second_rename) {}
  Exchange exchange(const fs::path&, const fs::path&, std::string*) override { return Exchange::kUnsupported; }
  bool rename(const fs::path& from, const fs::path& to, std::string* error) override {
    if (fail_ && from.filename() == ".SWAP.new") {
      *error = "cannot rename '" + from.string() + "': Input/output error";
      return false;
    }
    return RealDisk::rename(from, to, error);
  }

 private:
  bool fail_;
};

TEST(CompileOutput, WithoutTheExchangeTwoRenamesStillLeaveTheOldOutputOrTheNew) {
  const fs::path out = scratch();
  const fs::path manifest = small_manifest(out);
  ASSERT_EQ(compile({manifest.string()}, out, 2, nullptr, {"ref"}, false).code, 0);
  const auto good = tree(out);
  NoExchangeDisk failing(true);
  EXPECT_EQ(compile({small_manifest(out, 2).string()}, out, 2, &failing, {"ref"}, false).code, 1);
  EXPECT_EQ(tree(out), good);
  NoExchangeDisk working(false);
  EXPECT_EQ(compile({small_manifest(out, 2).string()}, out, 2, &working, {"ref"}, false).code, 0);
  expect_folder_is_its_index(out / "SWAP");
  EXPECT_EQ(folders_in(out), std::vector<std::string>{"SWAP"}) << "no hidden folder left";
  fs::remove(manifest);
}

// A second run into the same folder waits for the first (it wrote the same hidden folders
// and, 5 times in 20, left a block folder with half its index's files).
class WatchedDisk : public RealDisk {
 public:
  std::unique_ptr<Hold> hold_folder(const fs::path& dir, const std::function<void()>& waiting,
                                    std::string* error) override {
    return RealDisk::hold_folder(dir, [&] {
      waiting();
      waited.set_value();
    }, error);
  }
  std::promise<void> waited;
};

TEST(CompileOutput, ASecondRunIntoTheSameFolderWaitsForTheFirst) {
  const fs::path out = scratch();
  const fs::path manifest = small_manifest(out);
  fs::create_directories(out);
  RealDisk disk;
  std::string error;
  auto first = disk.hold_folder(out, {}, &error);
  ASSERT_NE(first, nullptr) << error;
  WatchedDisk watched;
  std::future<void> waited = watched.waited.get_future();
  CompileRun second;
  std::thread run([&] { second = compile({manifest.string()}, out, 1, &watched, {"ref"}, false); });
  ASSERT_EQ(waited.wait_for(std::chrono::seconds(60)), std::future_status::ready);
  EXPECT_FALSE(fs::exists(out / "SWAP")) << "nothing written while the other run holds the folder";
  first.reset();
  run.join();
  EXPECT_EQ(second.code, 0) << second.err;
  EXPECT_EQ(second.err, fmt::format("weldc: waiting for another weldc that is writing into '{}'\n", out.string()));
  expect_folder_is_its_index(out / "SWAP");

  // And two runs at once, of blocks of one name but different sections: one wins, whole.
  for (int round = 0; round < 4; ++round) {
    const fs::path other = small_manifest(out.string() + "-other", 5);
    CompileRun a, b;
    std::thread ta([&] { a = compile({manifest.string()}, out, 1, nullptr, {"ref"}, false); });
    std::thread tb([&] { b = compile({other.string()}, out, 1, nullptr, {"ref"}, false); });
    ta.join();
    tb.join();
    EXPECT_EQ(a.code, 0) << a.err;
    EXPECT_EQ(b.code, 0) << b.err;
    expect_folder_is_its_index(out / "SWAP");
    fs::remove(other);
  }
  fs::remove(manifest);
}

// Every FANUC TP file of the block: its structure holds, and its joints are the index's.
TEST(CompileTargets, TpFilesAreWellFormedAndCarryTheIndexJoints) {
  const fs::path out = scratch();
  const CompileRun run = compile({"examples/blocks/B21P.weld"}, out, 2, nullptr, {"ref", "tp"}, false);
  ASSERT_EQ(run.code, 0) << run.err;
  const auto files = tree(out / "B21P");
  EXPECT_EQ(files.size(), 2 * size_t{kSections} + 6u + 1u + 1u + 1u);
  for (const char* f : {"cart01/S45FG.ls", "cart01/S45FL1.ls"}) expect_golden(files.at(f), fs::path("B21P") / f);

  const Json index = Json::parse(files.at("index.json"));
  ASSERT_EQ(index["jobs"].size(), 2 * size_t{kSections});
  int checked = 0;
  for (const Json& job : index["jobs"]) {
    if (job["target"] != "tp") continue;
    const std::string& text = files.at(job["files"][0].get<std::string>());
    std::istringstream in(text);
    std::string line;
    std::vector<std::string> sections, appl;
    bool welds = false;
    int numbered = 0, line_count = -1;
    std::set<int> used, defined;
    std::map<int, std::vector<double>> joints;
    std::string section;
    int current = 0;
    while (std::getline(in, line)) {
      if (line[0] == '/') {
        section = line.substr(0, line.find(' '));
        sections.push_back(section);
        continue;
      }
      if (section == "/ATTR" && line.starts_with("LINE_COUNT")) line_count = std::stoi(line.substr(line.find('=') + 1));
      if (section == "/ATTR" && line.starts_with("COMMENT")) {
        // COMMENT\t\t= "vertical_ cart01";: at most the 16 characters the controller holds, the robot whole.
        const std::string comment = line.substr(line.find('"') + 1, line.rfind('"') - line.find('"') - 1);
        EXPECT_LE(comment.size(), 16u) << line;
        EXPECT_TRUE(comment.ends_with(" " + job["robot"].get<std::string>())) << line;
      }
      if (section == "/APPL") appl.push_back(line);
      if (line.find("Arc Start[") != std::string::npos) welds = true;
      if (section == "/MN" && line.find(':') != std::string::npos && line.substr(0, line.find(':')).find_first_not_of(' ') != std::string::npos) {
        EXPECT_EQ(std::stoi(line.substr(0, line.find(':'))), ++numbered) << line;
      }
      if (section == "/MN") {
        for (size_t at = line.find(" P["); at != std::string::npos; at = line.find(" P[", at + 1)) used.insert(std::stoi(line.substr(at + 3)));
        // As the pendant writes them: no bare negative constant in a call, four spaces before
        // a motion's ';'.
        if (line.find("CALL ") != std::string::npos) {
          for (size_t at = line.find('-'); at != std::string::npos; at = line.find('-', at + 1)) EXPECT_EQ(line[at - 1], '(') << line;
        }
        const char instruction = line.size() > line.find(':') + 1 ? line[line.find(':') + 1] : ' ';
        if (instruction == 'J' || instruction == 'L') {
          EXPECT_TRUE(line.ends_with("    ;")) << line;
        }
      }
      if (section == "/POS" && line.starts_with("P[")) {
        current = std::stoi(line.substr(2));
        defined.insert(current);
      }
      if (section == "/POS" && line.find("deg") != std::string::npos && line.find('J') != std::string::npos) {
        // \tJ1=     0.000 deg,\tJ2= ...: the values after each "Jn=".
        std::istringstream values(line);
        for (std::string w; values >> w;) {
          double v;
          if (w[0] == 'J' && w.back() == '=' && values >> v) joints[current].push_back(v);
        }
      }
    }
    // Every ArcTool program says that it uses the arc, and on which equipment.
    ASSERT_TRUE(welds);
    EXPECT_EQ(sections, (std::vector<std::string>{"/PROG", "/ATTR", "/APPL", "/MN", "/POS", "/END"}));
    EXPECT_EQ(appl, (std::vector<std::string>{"  ARC : TRUE ;", "  ARC Welding Equipment : 1,*,*,*,*;"}));
    EXPECT_EQ(line_count, numbered);
    for (int p : used) EXPECT_TRUE(defined.count(p)) << "P[" << p << "] is used and not defined";
    const Json& points = job["points"];
    for (size_t k = 0; k < points.size(); ++k) {
      ASSERT_EQ(joints[static_cast<int>(k) + 1].size(), 6u);
      for (int i = 0; i < 6; ++i) {
        // Rounded down or up to the 0.001 deg the format writes (where the tip moves least).
        EXPECT_NEAR(joints[static_cast<int>(k) + 1][i], points[k]["joints_deg"][i].get<double>(), 0.001 + 1e-9);
      }
    }
    ++checked;
  }
  EXPECT_EQ(checked, kSections);
}

// Every INFORM job of the block: CRLF lines, the header in its order, NPOS that counts the
// positions, and pulses that are the index's joints times mini6's pulses per degree.
TEST(CompileTargets, InformJobsAreWellFormedAndCarryTheIndexJointsAsPulses) {
  const fs::path out = scratch();
  const CompileRun run = compile({"examples/blocks/B21P.weld"}, out, 2, nullptr, {"inform"}, false);
  ASSERT_EQ(run.code, 0) << run.err;
  const auto files = tree(out / "B21P");
  for (const char* f : {"cart01/S45FG.JBI", "cart01/S45FL1.JBI"}) expect_golden(files.at(f), fs::path("B21P") / f);
  const double per_degree[6] = {1365.33, 1365.33, 1137.78, 682.67, 682.67, 455.11};  // stdlib/robots/mini6.weld
  const Json index = Json::parse(files.at("index.json"));
  int checked = 0;
  for (const Json& job : index["jobs"]) {
    ASSERT_EQ(job["target"], "inform");
    const std::string& text = files.at(job["files"][0].get<std::string>());
    ASSERT_TRUE(text.ends_with("END\r\n"));
    std::vector<std::string> lines;
    for (size_t begin = 0; begin < text.size();) {
      const size_t end = text.find("\r\n", begin);
      ASSERT_NE(end, std::string::npos);
      lines.push_back(text.substr(begin, end - begin));
      EXPECT_EQ(lines.back().find('\n'), std::string::npos) << "a bare LF";
      begin = end + 2;
    }
    const size_t n = job["points"].size();
    EXPECT_EQ(lines[0], "/JOB");
    EXPECT_EQ(lines[1], "//NAME " + job["section"].get<std::string>());
    EXPECT_EQ(lines[2], "//POS");
    EXPECT_EQ(lines[3], fmt::format("///NPOS {},0,0,0,0,0", n));
    EXPECT_EQ(lines[5], "///POSTYPE PULSE");
    EXPECT_EQ(lines[6], "///PULSE");
    for (size_t k = 0; k < n; ++k) {
      // C0000k=p1,...,p6: each the joint in pulses, rounded down or up (where the tip moves least).
      const std::string prefix = fmt::format("C{:05}=", k);
      ASSERT_TRUE(lines[7 + k].starts_with(prefix)) << lines[7 + k];
      std::istringstream values(lines[7 + k].substr(prefix.size()));
      for (int i = 0; i < 6; ++i) {
        long pulses = 0;
        char comma = 0;
        ASSERT_TRUE(values >> pulses) << lines[7 + k];
        if (i < 5) values >> comma;
        EXPECT_LE(std::abs(pulses - job["points"][k]["joints_deg"][i].get<double>() * per_degree[i]), 1.0 + 1e-6)
            << lines[7 + k];
      }
    }
    EXPECT_EQ(lines[7 + n], "//INST");
    EXPECT_TRUE(lines[8 + n].starts_with("///DATE "));
    EXPECT_TRUE(lines[9 + n].starts_with("///COMM "));
    EXPECT_LE(lines[9 + n].size(), std::string("///COMM ").size() + 32) << "a job comment holds 32 characters";
    EXPECT_EQ(lines[4], "///TOOL 1") << "the systems' tool_frame";
    EXPECT_EQ(lines[10 + n], "///ATTR SC,RW");
    EXPECT_EQ(lines[11 + n], "///GROUP1 RB1");
    EXPECT_EQ(lines[12 + n], "NOP");
    EXPECT_EQ(lines[13 + n], "'V= IN MM/S") << "the speed unit the controller must be set to";
    // P090 is global: before an incremental move it is made a base-frame position (GETS),
    // then all six of its elements are set.
    for (size_t k = 0; k < lines.size(); ++k) {
      if (!lines[k].starts_with("IMOV ")) continue;
      ASSERT_GE(k, 7u);
      EXPECT_TRUE(lines[k].starts_with("IMOV P090 V=")) << lines[k];
      EXPECT_EQ(lines[k - 7], "GETS PX090 $PX001");
      for (int e = 1; e <= 6; ++e) EXPECT_TRUE(lines[k - 7 + e].starts_with(fmt::format("SETE P090 ({}) ", e)));
      for (int e = 4; e <= 6; ++e) EXPECT_EQ(lines[k - 7 + e], fmt::format("SETE P090 ({}) 0", e));
    }
    EXPECT_EQ(lines.back(), "END");
    ++checked;
  }
  EXPECT_EQ(checked, kSections);
}

// Every RAPID module of the block: MODULE/PROC framing, every arc started is ended, every
// identifier used is declared, and the jointtargets are the index's joints.
TEST(CompileTargets, RapidModulesAreWellFormedAndCarryTheIndexJoints) {
  const fs::path out = scratch();
  const CompileRun run = compile({"examples/blocks/B21P.weld"}, out, 2, nullptr, {"rapid"}, false);
  ASSERT_EQ(run.code, 0) << run.err;
  const auto files = tree(out / "B21P");
  for (const char* f : {"cart01/S45FG.mod", "cart01/S45FL1.mod"}) expect_golden(files.at(f), fs::path("B21P") / f);
  const Json index = Json::parse(files.at("index.json"));
  int checked = 0;
  std::set<std::string> routines;  // of the whole block, loadable into one task at once
  for (const Json& job : index["jobs"]) {
    const std::string& text = files.at(job["files"][0].get<std::string>());
    EXPECT_TRUE(text.starts_with("MODULE " + job["section"].get<std::string>() + "\n"));
    EXPECT_TRUE(text.ends_with("  ENDPROC\nENDMODULE\n"));
    // One global name per module, the section's routine; every datum LOCAL to its module.
    const std::string routine = "weld_" + job["section"].get<std::string>();
    EXPECT_NE(text.find("\n  PROC " + routine + "()\n"), std::string::npos);
    EXPECT_TRUE(routines.insert(routine).second) << routine << " twice";
    std::istringstream in(text);
    std::set<std::string> declared;
    int open_arcs = 0;
    for (std::string line; std::getline(in, line);) {
      std::istringstream words(line);
      std::string first, type, name;
      words >> first;
      EXPECT_FALSE(first == "CONST" || first == "VAR" || first == "PERS") << "a global datum: " << line;
      if (first == "LOCAL") {
        words >> first >> type >> name;
        declared.insert(name.substr(0, name.find_first_of(" ;")));
      }
      if (first == "ArcLStart") ++open_arcs;
      if (first == "ArcLEnd" || first == "ArcCEnd") --open_arcs;
      EXPECT_GE(open_arcs, 0) << line;
      EXPECT_LE(open_arcs, 1) << line;
      for (const char* prefix : {"jT", "pP", "vw"}) {
        for (size_t at = line.find(prefix); at != std::string::npos; at = line.find(prefix, at + 1)) {
          if (at > 0 && (std::isalnum(static_cast<unsigned char>(line[at - 1])) || line[at - 1] == '_')) continue;
          const size_t end = line.find_first_of(",;) ", at);
          const std::string id = line.substr(at, end - at);
          if (first != "CONST" && first != "VAR") {
            EXPECT_TRUE(declared.count(id)) << id << " in: " << line;
          }
        }
      }
    }
    EXPECT_EQ(open_arcs, 0);
    for (const Json& point : job["points"]) {
      const std::string prefix = fmt::format("LOCAL CONST jointtarget j{} := [[", point["name"].get<std::string>());
      const size_t at = text.find(prefix);
      ASSERT_NE(at, std::string::npos) << point["name"];
      expect_within_step(text.substr(at + prefix.size(), text.find(']', at) - at - prefix.size()), ',', point, 1e-4);
    }
    ++checked;
  }
  EXPECT_EQ(checked, kSections);
}

// Every KRL program of the block: a .src and a .dat of one name, DEF/END and DEFDAT/ENDDAT,
// every point the .src moves to declared in the .dat, E6AXIS values the index's joints.
TEST(CompileTargets, KrlProgramsAreWellFormedAndCarryTheIndexJoints) {
  const fs::path out = scratch();
  const CompileRun run = compile({"examples/blocks/B21P.weld"}, out, 2, nullptr, {"krl"}, false);
  ASSERT_EQ(run.code, 0) << run.err;
  const auto files = tree(out / "B21P");
  for (const char* f : {"cart01/S45FG.src", "cart01/S45FG.dat"}) expect_golden(files.at(f), fs::path("B21P") / f);
  const Json index = Json::parse(files.at("index.json"));
  int checked = 0;
  for (const Json& job : index["jobs"]) {
    const std::string name = job["section"].get<std::string>();
    ASSERT_EQ(job["files"].size(), 2u);
    const std::string& src = files.at(job["files"][0].get<std::string>());
    const std::string& dat = files.at(job["files"][1].get<std::string>());
    EXPECT_TRUE(src.starts_with("&ACCESS RVP\n&REL 1\nDEF " + name + "( )\n"));
    EXPECT_TRUE(src.ends_with("\nEND\n"));
    EXPECT_TRUE(dat.starts_with("&ACCESS RVP\n&REL 1\nDEFDAT " + name + "\n"));
    EXPECT_TRUE(dat.ends_with("\nENDDAT\n"));
    std::istringstream in(src);
    std::set<std::string> declared_routines;
    bool tool = false, base = false;
    for (std::string line; std::getline(in, line);) {
      line = line.substr(line.find_first_not_of(' '));
      if (line.starts_with("EXT ")) declared_routines.insert(line.substr(4, line.find('(') - 4));
      if (line == "BAS(#TOOL,1)") tool = true;
      if (line == "BAS(#BASE,1)") base = true;
      // Every motion runs with the torch's tool and the base [W] selected; every routine it
      // calls is declared.
      if (line.starts_with("PTP ") || line.starts_with("LIN") || line.starts_with("CIRC ")) {
        EXPECT_TRUE(tool && base) << line;
      }
      if (line.starts_with("W") && line.find('(') != std::string::npos) {
        EXPECT_TRUE(declared_routines.count(line.substr(0, line.find('(')))) << "no EXT for " << line;
      }
      for (size_t at = line.find('X'); at != std::string::npos; at = line.find('X', at + 1)) {
        if (at + 1 >= line.size() || (line[at + 1] != 'T' && line[at + 1] != 'P')) continue;
        if (at > 0 && (std::isalnum(static_cast<unsigned char>(line[at - 1])) || line[at - 1] == '_')) continue;
        const std::string id = line.substr(at, line.find_first_of(",)= ", at) - at);
        const bool declared = dat.find("DECL E6AXIS " + id + "=") != std::string::npos ||
                              dat.find("DECL E6POS " + id + "\n") != std::string::npos;
        EXPECT_TRUE(declared) << id << " is not declared in the .dat";
      }
    }
    for (const Json& point : job["points"]) {
      const std::string prefix = fmt::format("DECL E6AXIS X{}={{", point["name"].get<std::string>());
      const size_t at = dat.find(prefix);
      ASSERT_NE(at, std::string::npos) << point["name"];
      std::string axes = dat.substr(at + prefix.size(), dat.find(",E1", at) - at - prefix.size());
      for (int i = 1; i <= 6; ++i) axes.replace(axes.find(fmt::format("A{} ", i)), 3, "");
      expect_within_step(axes, ',', point, 1e-4);
    }
    ++checked;
  }
  EXPECT_EQ(checked, kSections);
}

// Every URScript file of the block: one def, every name a move or a call uses assigned before,
// the joint positions the index's, and every section compiled or refused for its weaving (the
// example's systems name no weave function).
TEST(CompileTargets, UrscriptFilesAreWellFormedAndCarryTheIndexJoints) {
  const fs::path out = scratch();
  const CompileRun run = compile({"examples/blocks/B21P.weld"}, out, 2, nullptr, {"urscript"}, false);
  EXPECT_EQ(run.code, 1);
  std::istringstream said(run.err);
  for (std::string line; std::getline(said, line);) {  // the first hundred shown
    if (line.find(": error: ") == std::string::npos) continue;
    EXPECT_NE(line.find("a weaving move: URScript has no weaving of its own, and 'cart0"), std::string::npos) << line;
  }
  const size_t summary = run.out.find("block B21P: ");  // "block B21P: 112 of 248 sections compiled, 136 refused"
  ASSERT_NE(summary, std::string::npos) << run.out;
  const std::vector<double> counts = numbers_in(std::string_view(run.out).substr(summary + 12, 60));
  ASSERT_GE(counts.size(), 3u);
  const int refused = static_cast<int>(counts[2]);
  const auto files = tree(out / "B21P");
  const Json index = Json::parse(files.at("index.json"));
  int checked = 0;
  for (const Json& job : index["jobs"]) {
    const std::string& text = files.at(job["files"][0].get<std::string>());
    const std::string name = job["section"].get<std::string>();
    EXPECT_TRUE(text.starts_with("def " + name + "():\n")) << name;
    EXPECT_TRUE(text.ends_with("\nend\n")) << name;
    std::set<std::string> assigned = {"section"};
    std::istringstream in(text);
    std::string def;
    std::getline(in, def);  // checked above
    for (std::string line; std::getline(in, line);) {
      if (line == "end" || line.starts_with("  #")) continue;
      line = line.substr(2);
      if (const size_t eq = line.find(" = "); eq != std::string::npos && line.find('(') > eq) {
        assigned.insert(line.substr(0, eq));
        line = line.substr(eq + 3);
      }
      // Every T.. and P.. a move or a call names is assigned above it.
      for (size_t at = line.find_first_of("TP"); at != std::string::npos; at = line.find_first_of("TP", at + 1)) {
        if (at > 0 && (std::isalnum(static_cast<unsigned char>(line[at - 1])) || line[at - 1] == '_')) continue;
        if (at + 1 >= line.size() || !std::isdigit(static_cast<unsigned char>(line[at + 1]))) continue;
        const std::string id = line.substr(at, line.find_first_of(",) ", at) - at);
        EXPECT_TRUE(assigned.count(id)) << id << " before it is assigned, in " << name << ": " << line;
      }
    }
    for (const Json& point : job["points"]) {
      const std::string prefix = fmt::format("\n  {} = [", point["name"].get<std::string>());
      const size_t at = text.find(prefix);
      ASSERT_NE(at, std::string::npos) << point["name"];
      std::istringstream values(text.substr(at + prefix.size(), text.find(']', at) - at - prefix.size()));
      for (int i = 0; i < 6; ++i) {
        double radians = 0;
        char comma = 0;
        ASSERT_TRUE(values >> radians);
        if (i < 5) values >> comma;
        EXPECT_NEAR(to_deg(radians), point["joints_deg"][i].get<double>(), to_deg(1e-6) + 1e-9) << name;
      }
    }
    ++checked;
  }
  EXPECT_EQ(checked + refused, kSections);
  EXPECT_GT(checked, 100);
}

// With every target at once: one joint solution for all of them, and the index lists each file.
TEST(CompileTargets, AllTargetsShareOneSolutionAndTheIndexListsEveryFile) {
  const fs::path out = scratch();
  const CompileRun run = compile({"examples/blocks/B21P.weld"}, out, 2, nullptr, {"ref", "inform", "krl", "rapid", "tp"}, false);
  ASSERT_EQ(run.code, 0) << run.err;
  const auto files = tree(out / "B21P");
  const Json index = Json::parse(files.at("index.json"));
  ASSERT_EQ(index["jobs"].size(), 5 * size_t{kSections});
  std::set<std::string> listed = {"index.json", kBuildCacheFile};
  for (size_t k = 0; k < index["jobs"].size(); k += 5) {
    const Json& first = index["jobs"][k];
    std::vector<std::string> targets;
    for (size_t t = 0; t < 5; ++t) {
      const Json& job = index["jobs"][k + t];
      EXPECT_EQ(job["section"], first["section"]);
      EXPECT_EQ(job["points"], first["points"]) << "every target of a section has the same joints";
      targets.push_back(job["target"]);
      for (const Json& f : job["files"]) {
        EXPECT_TRUE(files.count(f.get<std::string>())) << f;
        listed.insert(f.get<std::string>());
      }
    }
    EXPECT_EQ(targets, (std::vector<std::string>{"ref", "inform", "krl", "rapid", "tp"}));
  }
  for (const auto& [name, _] : files) {
    if (!name.ends_with("summary.txt")) {
      EXPECT_TRUE(listed.count(name)) << name << " is not in the index";
    }
  }
}

// --- incremental builds

// A copy of the standard library and the example's robot systems in a scratch folder, and a
// block of 14 of the example's sections on two robot systems (cart01 and cart02), edited by
// the tests: what a compile reuses is checked against a clean build of the same files.
struct Project {
  fs::path root;

  explicit Project(const fs::path& dir) : root(dir / "project") {
    for (const char* sub : {"stdlib", "examples/blocks/systems"}) {
      fs::create_directories(root / sub);
      fs::copy(kRoot / sub, root / sub, fs::copy_options::recursive);
    }
    std::istringstream example(read(kRoot / "examples/blocks/B21P.weld"));
    std::string manifest, line;
    int sections = 0;
    while (std::getline(example, line)) {
      if (line.starts_with("block ")) {
        manifest += "block SMALL \"14 of B21P's sections\" {\n";
      } else if (line.starts_with("  section ")) {
        if (sections < 8 || (sections >= 42 && sections < 48)) manifest += line + "\n";
        ++sections;
      } else if (line == "}") {
        manifest += "}\n";
      } else {
        manifest += line + "\n";
      }
    }
    write("examples/blocks/SMALL.weld", manifest);
  }

  void write(const std::string& relative, const std::string& text) const {
    std::ofstream(root / relative, std::ios::binary) << text;
  }
  // Replaces the first `from` in a file with `to`; the test fails if there is none.
  void edit(const std::string& relative, const std::string& from, const std::string& to) const {
    std::string text = read(root / relative);
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << "no '" << from << "' in " << relative;
    write(relative, text.replace(at, from.size(), to));
  }

  CompileRun compile(const fs::path& out, bool simulate = false, bool rebuild = false,
                     std::vector<std::string> targets = {"ref"}) const {
    fs::current_path(root);
    CompileOptions options;
    options.out_dir = out.string();
    options.common.stdlib = {"stdlib"};
    options.simulate = simulate;
    options.rebuild = rebuild;
    options.targets = std::move(targets);
    std::ostringstream o, e;
    const int code = run_compile({"examples/blocks/SMALL.weld"}, options, o, e);
    fs::current_path(kRoot);
    return {code, o.str(), e.str()};
  }
};

// What a run says of the block, for `reused` sections reused (by default, when all of them are,
// the folder is left as it was).
std::string said(const fs::path& out, int reused, std::optional<bool> left_as_it_was = std::nullopt) {
  const bool unchanged = left_as_it_was.value_or(reused == 14);
  return fmt::format("block SMALL: 14 of 14 sections compiled{}{} -> {}\n",
                     reused > 0 ? fmt::format(", {} reused", reused) : "", unchanged ? ", its folder unchanged" : "",
                     (out / "SMALL").string());
}

// Counts the files written.
class CountingDisk : public RealDisk {
 public:
  bool write_file(const fs::path& path, const std::string& contents, std::string* error) override {
    ++writes;
    return RealDisk::write_file(path, contents, error);
  }
  int writes = 0;
};

TEST(CompileIncremental, ASecondRunReusesEverySectionAndWritesNothing) {
  const fs::path out = scratch();
  const Project project(out);
  const CompileRun first = project.compile(out / "inc");
  ASSERT_EQ(first.code, 0) << first.err;
  EXPECT_EQ(first.out, said(out / "inc", 0));
  const auto built = tree(out / "inc");
  EXPECT_EQ(built.size(), 14u + 2u + 1u + 1u + 1u);  // the jobs, two robot summaries, the block's, index, cache
  // Each record is a line as dump() writes it: read back and dumped again, as a reused
  // section's is, it is the same text, so a rebuild's cache file is a clean build's.
  std::istringstream records(built.at("SMALL/.weldc-cache.json"));
  int lines = 0;
  for (std::string line; std::getline(records, line);) {
    if (!line.starts_with("{\"section\"")) continue;
    if (line.ends_with(',')) line.pop_back();
    EXPECT_EQ(nlohmann::ordered_json::parse(line).dump(), line);
    ++lines;
  }
  EXPECT_EQ(lines, 14);

  fs::current_path(project.root);
  CountingDisk disk;
  CompileOptions options;
  options.out_dir = (out / "inc").string();
  options.common.stdlib = {"stdlib"};
  options.simulate = false;
  options.disk = &disk;
  std::ostringstream o, e;
  EXPECT_EQ(run_compile({"examples/blocks/SMALL.weld"}, options, o, e), 0) << e.str();
  fs::current_path(kRoot);
  EXPECT_EQ(o.str(), said(out / "inc", 14));
  EXPECT_EQ(e.str(), "");
  EXPECT_EQ(disk.writes, 0);
  EXPECT_EQ(tree(out / "inc"), built);

  // --rebuild compiles every section, to the same bytes.
  const CompileRun rebuilt = project.compile(out / "inc", false, true);
  EXPECT_EQ(rebuilt.out, said(out / "inc", 0));
  EXPECT_EQ(tree(out / "inc"), built);
}

// After an edit of each kind of input, the incremental build's folder is byte for byte a clean
// build's (the cache file included), and reuses what the edit left alone.
TEST(CompileIncremental, AfterEachKindOfEditTheOutputIsACleanBuilds) {
  const fs::path out = scratch();
  const Project project(out);
  ASSERT_EQ(project.compile(out / "inc").code, 0);
  int step = 0;
  auto expect_as_clean = [&](int reused, const std::string& what, std::vector<std::string> targets = {"ref"},
                             std::optional<bool> unchanged = std::nullopt) {
    const CompileRun incremental = project.compile(out / "inc", false, false, targets);
    const fs::path clean = out / fmt::format("clean{}", ++step);
    const CompileRun fresh = project.compile(clean, false, false, targets);
    EXPECT_EQ(incremental.code, fresh.code) << what;
    EXPECT_EQ(incremental.err, fresh.err) << what;
    EXPECT_EQ(incremental.out, said(out / "inc", reused, unchanged)) << what;
    EXPECT_EQ(fresh.out, said(clean, 0)) << what;
    EXPECT_TRUE(tree(out / "inc" / "SMALL") == tree(clean / "SMALL")) << what << ": not a clean build's bytes";
  };

  project.edit("examples/blocks/SMALL.weld", "depth = 317.85 mm", "depth = 318 mm");
  expect_as_clean(13, "a section's value");
  project.edit("examples/blocks/SMALL.weld", "  section S45FG ", "  // the girder's foot next\n  section S45FG ");
  expect_as_clean(14, "a comment, the lines below it moved");
  project.edit("examples/blocks/SMALL.weld", "robot cart01 cell B45G\n  section S45FGM", "robot cart02 cell B45G\n  section S45FGM");
  expect_as_clean(13, "a section's robot system");
  project.edit("stdlib/programs/boxing.weld", "speed = 20 cm/min", "speed = 21 cm/min");
  expect_as_clean(0, "a standard program");
  project.edit("stdlib/rules/horizontal_fillet.weld", "//", "// edited\n//");
  expect_as_clean(0, "a rules file");
  project.edit("examples/blocks/systems/cart02.weld", "dtheta = -0.268 deg", "dtheta = -0.270 deg");
  expect_as_clean(0, "a robot system");
  expect_as_clean(0, "the targets", {"ref", "tp"});
  expect_as_clean(14, "the targets again", {"ref", "tp"});

  // Output edited by hand, or its cache: what is not as weldc wrote it is compiled again.
  project.write("../inc/SMALL/cart01/S45FGF.job", "edited\n");
  expect_as_clean(13, "a job file edited by hand", {"ref", "tp"});
  project.write("../inc/SMALL/cart02/summary.txt", "edited\n");
  expect_as_clean(14, "a summary edited by hand", {"ref", "tp"}, false);
  project.write("../inc/SMALL/index.json", "{}");
  expect_as_clean(0, "index.json edited by hand", {"ref", "tp"});
  project.write("../inc/SMALL/.weldc-cache.json", "{\"format\": 1, \"sections\": [{\"section\": \"S45FG\"}]}");
  expect_as_clean(0, "a damaged cache file", {"ref", "tp"});
  // A cache file that names a path for a job file: weldc writes only where a clean build would.
  // (The edit breaks the file's seal, so nothing of it is read at all.)
  std::string cache = read(out / "inc/SMALL/.weldc-cache.json");
  const std::string name = "\"name\":\"S45FGF.job\"";
  ASSERT_NE(cache.find(name), std::string::npos);
  project.write("../inc/SMALL/.weldc-cache.json", cache.replace(cache.find(name), name.size(), "\"name\":\"../../escape.job\""));
  fs::copy_file(out / "inc/SMALL/cart01/S45FGF.job", out / "inc/escape.job");
  expect_as_clean(0, "a cache file naming a path", {"ref", "tp"});
}

// A reused section says again what its compile said, where it now is; the summary of a
// simulated one (its cycle, its clearance) is a clean build's.
TEST(CompileIncremental, AReusedSectionSaysItsWarningsAgainWhereTheSectionNowIs) {
  const fs::path out = scratch();
  const fs::path manifest = out.string() + "-manifest.weld";
  std::string text = read(kRoot / "tests/cases/compile/warn_predicted_accuracy.weld");
  text.replace(text.find("\n}\n", text.find("block LOOSE")), 3,
               "\n  section S2 : vertical_fillet { depth = 340 mm } robot cart01\n}\n");
  std::ofstream(manifest) << text;
  const CompileRun first = compile({manifest.string()}, out / "inc");
  ASSERT_EQ(first.code, 0) << first.err;
  EXPECT_NE(first.err.find("warning: section 'S1': its calibration predicts"), std::string::npos) << first.err;

  std::ofstream(manifest) << "// moved down a line\n" << text;
  const CompileRun again = compile({manifest.string()}, out / "inc");
  const CompileRun clean = compile({manifest.string()}, out / "clean");
  EXPECT_EQ(again.out,
            "block LOOSE: 2 of 2 sections compiled, 2 reused, its folder unchanged -> " + (out / "inc/LOOSE").string() + "\n")
      << "no file says where a section is written: its cache record keeps the places from its start";
  EXPECT_EQ(again.err, clean.err);
  EXPECT_NE(again.err.find(manifest.string() + ":19:11: warning: section 'S1'"), std::string::npos) << again.err;
  EXPECT_EQ(tree(out / "inc/LOOSE"), tree(out / "clean/LOOSE"));
  EXPECT_NE(read(out / "inc/LOOSE/cart01/summary.txt").find("clearance mm"), std::string::npos) << "simulated";
  fs::remove(manifest);
}

TEST(CompileUsage, AnUnknownTargetIsAUsageError) {
  CompileOptions options;
  options.targets = {"ref", "kuka"};
  std::ostringstream out, err;
  EXPECT_EQ(run_compile({"examples/blocks/B21P.weld"}, options, out, err), 2);
  EXPECT_EQ(err.str(),
            "weldc compile: error: unknown target 'kuka' (this weldc has: ref, inform, inform:cm_min, krl, rapid, tp, tp:r30ib, urscript)\n"
            "Run with --help for more information.\n");
  // Two variants of one format would write the same files.
  options.targets = {"tp", "ref", "tp:r30ib"};
  std::ostringstream out2, err2;
  EXPECT_EQ(run_compile({"examples/blocks/B21P.weld"}, options, out2, err2), 2);
  EXPECT_EQ(err2.str(),
            "weldc compile: error: targets 'tp' and 'tp:r30ib' write the same files: give one of them\n"
            "Run with --help for more information.\n");
}

// Notes the files read.
class ReadingDisk : public RealDisk {
 public:
  std::optional<std::string> read_file(const fs::path& path) override {
    read.insert(path.lexically_relative(root).string());
    return RealDisk::read_file(path);
  }
  fs::path root;
  std::set<std::string> read;
};

// Two blocks of two sections, the first section's depth given.
std::string two_blocks(int depth) {
  return fmt::format("import programs/vertical_fillet\nimport robots/cart01\n"
                     "block A \"first\" {{\n"
                     "  section S0 : vertical_fillet {{ depth = {} mm }} robot cart01 // {{ in a comment\n"
                     "  section S1 : vertical_fillet {{ depth = 305 mm }} robot cart01\n"
                     "}}\n\n"
                     "block B \"second, with a brace in its text: }}\" {{\n"
                     "  section S0 : vertical_fillet {{ depth = 310 mm }} robot cart01\n"
                     "  section S1 : vertical_fillet {{ depth = 315 mm }} robot cart01\n"
                     "}}\n",
                     depth);
}

// A block of unchanged text, inputs and folder is passed over: its folder is not read, and the
// output is a clean build's all the same; a change the file system sees in its folder, even one
// that keeps a file's size and modification time, has it compiled again.
TEST(CompileIncremental, AnUnchangedBlockIsPassedOverUnread) {
  const fs::path out = scratch();
  const fs::path manifest = out.string() + "-manifest.weld";
  std::ofstream(manifest) << two_blocks(300);
  ASSERT_EQ(compile({manifest.string()}, out / "inc", 2, nullptr, {"ref"}, false).code, 0);
  auto said = [&](const std::string& block, int reused) {
    return fmt::format("block {}: 2 of 2 sections compiled, {} reused{} -> {}\n", block, reused,
                       reused == 2 ? ", its folder unchanged" : "", (out / "inc" / block).string());
  };
  auto expect_as_clean = [&](const std::string& what) {
    const CompileRun clean = compile({manifest.string()}, out / "clean", 2, nullptr, {"ref"}, false, true);
    EXPECT_EQ(tree(out / "inc"), tree(out / "clean")) << what;
  };

  auto inode = [](const fs::path& file) {
    struct stat st {};
    return ::stat(file.c_str(), &st) == 0 ? st.st_ino : 0;
  };
  const ino_t reused_job = inode(out / "inc/A/cart01/S1.job");
  std::ofstream(manifest) << two_blocks(301);
  ReadingDisk disk;
  disk.root = out / "inc";
  const CompileRun edited = compile({manifest.string()}, out / "inc", 2, &disk, {"ref"}, false);
  EXPECT_EQ(edited.code, 0) << edited.err;
  EXPECT_EQ(edited.out, said("A", 1) + said("B", 2));
  EXPECT_TRUE(disk.read.count("A/.weldc-cache.json"));
  EXPECT_FALSE(disk.read.count("B/.weldc-cache.json")) << "B is passed over";
  EXPECT_EQ(disk.read, (std::set<std::string>{kBlockListFile, "A/.weldc-cache.json", "A/cart01/S1.job", "A/index.json"}));
  expect_as_clean("one section of A changed");
  EXPECT_EQ(inode(out / "inc/A/cart01/S1.job"), reused_job) << "a reused job is linked into A's new folder, not rewritten";

  // A job file of B rewritten in place to the same size, its modification time set back.
  const fs::path job = out / "inc/B/cart01/S1.job";
  struct stat before {};
  ASSERT_EQ(::stat(job.c_str(), &before), 0);
  std::string text = read(job);
  text[0] = text[0] == '0' ? '1' : '0';
  std::fstream(job, std::ios::in | std::ios::out | std::ios::binary) << text;
  const struct timespec times[2] = {before.st_atim, before.st_mtim};
  ASSERT_EQ(::utimensat(AT_FDCWD, job.c_str(), times, 0), 0);
  const CompileRun touched = compile({manifest.string()}, out / "inc", 2, nullptr, {"ref"}, false);
  EXPECT_EQ(touched.out, said("A", 2) + said("B", 1));
  expect_as_clean("a job file of B edited by hand");

  // A reused job replaced by a link to a copy elsewhere: the rebuilt folder holds a file of its own.
  const fs::path copy = out / "copy.job";
  fs::copy_file(out / "inc/A/cart01/S1.job", copy);
  fs::remove(out / "inc/A/cart01/S1.job");
  fs::create_symlink(copy, out / "inc/A/cart01/S1.job");
  std::ofstream(manifest) << two_blocks(302);
  ASSERT_EQ(compile({manifest.string()}, out / "inc", 2, nullptr, {"ref"}, false).code, 0);
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(out / "inc/A/cart01/S1.job"))) << "not a link to a file elsewhere";
  expect_as_clean("a reused job that was a symlink");

  // A block added under B's name: the checker says so, as in a clean build.
  std::ofstream(manifest) << two_blocks(302) << "block B \"again\" {\n}\n";
  const CompileRun twice = compile({manifest.string()}, out / "inc", 2, nullptr, {"ref"}, false);
  const CompileRun twice_clean = compile({manifest.string()}, out / "clean2", 2, nullptr, {"ref"}, false);
  EXPECT_EQ(twice.code, twice_clean.code);
  EXPECT_EQ(twice.err, twice_clean.err);
  EXPECT_NE(twice.err.find("block 'B' is declared twice"), std::string::npos) << twice.err;
  fs::remove(manifest);
}

// The second example block, welded by a FANUC M-10iA, a UR10e, a Yaskawa MA1440, a KUKA KR 5 arc
// and an ABB IRB 1600, compiled to every target: each section compiled, or refused with its
// reason at its manifest line; the FANUC's, the Yaskawa's, the KUKA's and the ABB's every
// section on every format that holds what they give (INFORM
// needs encoder pulses, which only the Yaskawa's system gives; URScript a weave function, which
// only the UR10e's names).
//
// The path simulation is the same for every target: the reference format's compile runs it
// (the UR10e's refusals for a clearance are its), the others check what their formats hold.
TEST(Compile, TheVendorArmsBlockCompilesOrRefusesEachSectionToEveryTarget) {
  const fs::path out = scratch();
  for (const std::string& target : backend_names()) {
    const bool simulated = target == "ref";
    const CompileRun r = compile({"examples/blocks/B22P.weld"}, out / target, 2, nullptr, {target}, simulated);
    const auto index = nlohmann::json::parse(read(out / target / "B22P/index.json"));
    std::map<std::string, int> compiled;
    for (const auto& job : index["jobs"]) ++compiled[job["robot"].get<std::string>()];
    EXPECT_EQ(index["jobs"].size() + index["failed"].size(), 310u) << target;
    // Each refusal at its manifest line, as many as are shown (a compile shows the first 100).
    size_t refusals = 0;
    for (const auto& section : index["failed"]) {
      const std::regex refusal(fmt::format(R"(examples/blocks/B22P\.weld:\d+:\d+: error: section '{}': )", section.get<std::string>()));
      refusals += std::regex_search(r.err, refusal) ? 1 : 0;
    }
    EXPECT_EQ(refusals, std::min<size_t>(index["failed"].size(), Diagnostics::kMaxShown)) << target;
    if (target.starts_with("inform")) {
      EXPECT_EQ(compiled["ma1440_01"], 62) << target;
      EXPECT_EQ(index["jobs"].size(), 62u) << target;
      EXPECT_NE(r.err.find("'m10ia01' gives no pulses_per_degree for joint 1: INFORM writes joint targets in encoder pulses"),
                std::string::npos);
    } else if (target != "urscript") {
      EXPECT_EQ(compiled["m10ia01"], 62) << target;
      EXPECT_EQ(compiled["ma1440_01"], 62) << target;
      // The UR10e's combined sections: its link 3 passes the web 4.9 mm off, inside the clearance.
      EXPECT_EQ(compiled["ur10e01"], simulated ? 38 : 62) << target;
      EXPECT_EQ(compiled["kr5arc01"], 62) << target;
      EXPECT_EQ(compiled["irb1600_01"], 62) << target;
    } else {
      EXPECT_EQ(compiled["ur10e01"], 62) << "the UR10e names its weave function";
      EXPECT_LT(compiled["m10ia01"], 62) << "the FANUC's weaving sections";
    }
  }
}

}  // namespace
}  // namespace weldc
