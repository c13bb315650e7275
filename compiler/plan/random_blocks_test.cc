#include "compiler/plan/random_blocks.h"

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "compiler/build/build.h"
#include "compiler/plan/plan.h"
#include "tests/test_files.h"

namespace weldc {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const fs::path kExamples = WELDC_SOURCE_DIR "/examples/blocks";

struct Planned {
  int code;
  std::string out, err;
};

// `weldc plan` of `manifest` on `block`'s systems, on `threads` threads, remembering nothing
// from an earlier plan (its cache folder its own), into `planned`.
Planned plan_block(const fs::path& manifest, const plan::RandomBlock& block, int threads, const fs::path& planned) {
  setenv("XDG_CACHE_HOME", (planned.parent_path() / fmt::format("cache{}", threads)).c_str(), 1);
  PlanOptions options;
  options.common.stdlib = {WELDC_SOURCE_DIR "/stdlib"};
  options.common.format = OutputFormat::kJson;
  options.systems = block.systems;
  options.threads = threads;
  options.output = planned.string();
  std::ostringstream out, err;
  const int code = run_plan({manifest.string()}, options, out, err);
  return {code, out.str(), err.str()};
}

// A compiled job as its robot's summary lists it.
struct PlannedJob {
  std::string section, cell;
  double cycle_s, start_s, end_s;
};
std::vector<PlannedJob> planned_jobs(const std::string& summary) {
  std::vector<PlannedJob> jobs;
  std::istringstream lines(summary);
  // "   3  C004S2  girder_foot  girder_foot_std  98.1  40.2  6.9  C004  1112.3  1210.4"
  const std::regex job(R"(\s+\d+\s+(\w+)\s+\w+\s+\w+\s+([0-9.]+)\s+[0-9.]+\s+\S+\s+(\w+)\s+([0-9.]+)\s+([0-9.]+))");
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_match(line, m, job)) jobs.push_back({m[1], m[3], std::stod(m[2]), std::stod(m[4]), std::stod(m[5])});
  }
  return jobs;
}

class RandomBlock : public testing::TestWithParam<int> {};

// Twenty random blocks of 50 to 300 sections on 2 to 8 systems, each through the whole
// pipeline: planned (every section compiled on every candidate), the planned manifest
// compiled, every section on its planned robot; no robot in two places at once, one placement
// a cell, every precedence kept, the finish time the report gives the one the compiled jobs and
// the moves add up to, the gap to the bound said; the same plan on one thread and on two.
TEST_P(RandomBlock, IsPlannedFeasiblyAndTheSameOnAnyThreadCount) {
  const plan::RandomBlock block = plan::numbered_random_block(GetParam(), plan::random_block_pool(kExamples));
  const std::string& name = block.name;
  const int sections = block.sections, systems = static_cast<int>(block.systems.size());
  const fs::path dir = testing_files::scratch("weldc-plan-random-" + name);
  const fs::path manifest = plan::write_random_block(dir, kExamples, block);

  const Planned one = plan_block(manifest, block, 1, dir / "PLANNED1.weld");
  ASSERT_EQ(one.code, 0) << one.err << one.out;
  const Planned two = plan_block(manifest, block, 2, dir / "PLANNED2.weld");
  ASSERT_EQ(two.code, 0) << two.err;
  const std::string planned = testing_files::read(dir / "PLANNED1.weld");
  EXPECT_EQ(planned, testing_files::read(dir / "PLANNED2.weld")) << "the planned manifest, on one thread and on two";
  Json report = Json::parse(one.out), again = Json::parse(two.out);
  EXPECT_EQ(report, again) << "the report, on one thread and on two";
  // Feasibility: every section on every system, each distinct one compiled once a system.
  const Json& feasibility = report["feasibility"];
  EXPECT_EQ(feasibility["remembered"], 0);
  EXPECT_EQ(feasibility["compiled"].get<int>() + feasibility["twins"].get<int>(), sections * systems);
  EXPECT_LE(feasibility["compiled"].get<int>(), 15 * systems) << "the pool's 15 sections, once a system";
  EXPECT_TRUE(report["cannot_be_welded"].empty()) << report["cannot_be_welded"].dump();
  EXPECT_EQ(report["sections"], sections);
  EXPECT_EQ(report["cells"], block.cells);
  EXPECT_GE(report["finish_s"].get<double>(), report["lower_bound_s"].get<double>());
  EXPECT_TRUE(report["gap"].is_number()) << report.dump();
  EXPECT_LE(report["finish_s"].get<double>(), report["longest_first_s"].get<double>());

  // The planned manifest compiled: every section on the robot the plan gave it.
  CompileOptions compile;
  compile.out_dir = (dir / "out").string();
  compile.common.stdlib = {WELDC_SOURCE_DIR "/stdlib"};
  std::ostringstream out, err;
  ASSERT_EQ(run_compile({(dir / "PLANNED1.weld").string()}, compile, out, err), 0) << err.str();
  EXPECT_NE(out.str().find(fmt::format("{} of {} sections compiled", sections, sections)), std::string::npos) << out.str();

  // The manifest's sections' types and its cells' places (x, y in mm).
  std::map<std::string, std::string> type_of;
  std::map<std::string, std::pair<double, double>> place_of;
  {
    std::istringstream lines(block.manifest);
    const std::regex section(R"(  section (\w+) : (\w+) .*)"), cell(R"(  cell (\w+) \{ x = (-?\d+) mm, y = (-?\d+) mm \})");
    for (std::string line; std::getline(lines, line);) {
      std::smatch m;
      if (std::regex_match(line, m, section)) type_of[m[1]] = m[2];
      if (std::regex_match(line, m, cell)) place_of[m[1]] = {std::stod(m[2]), std::stod(m[3])};
    }
  }
  std::set<std::string> welded, cells_placed;
  double finish = 0;
  for (const Json& robot : report["robots"]) {
    const std::string system = robot["system"];
    if (robot["cells"].empty()) continue;  // no jobs: no folder
    const std::vector<PlannedJob> jobs = planned_jobs(testing_files::read(dir / "out" / name / system / "summary.txt"));
    std::vector<std::string> planned_order;
    for (const Json& cell : robot["cells"]) {
      EXPECT_TRUE(cells_placed.insert(cell["cell"]).second) << cell["cell"] << ": one placement a cell";
      for (const Json& s : cell["sections"]) planned_order.push_back(s);
    }
    ASSERT_EQ(jobs.size(), planned_order.size()) << system;
    // The finish time recomputed: a cart move (300 s and 100 mm/s, the defaults) before each
    // cell, then its jobs back to back, each as long as its compiled cycle (to 0.1 s).
    double clock = 0, rounding = 0.1;
    for (size_t n = 0; n < jobs.size(); ++n) {
      const PlannedJob& job = jobs[n];
      EXPECT_EQ(job.section, planned_order[n]) << system << ": the jobs in the planned order";
      EXPECT_TRUE(welded.insert(job.section).second) << job.section << " twice";
      if (n == 0 || job.cell != jobs[n - 1].cell) {
        const double distance = n == 0 ? 0 : std::hypot(place_of.at(job.cell).first - place_of.at(jobs[n - 1].cell).first,
                                                        place_of.at(job.cell).second - place_of.at(jobs[n - 1].cell).second);
        clock += 300 + distance / 100;
      }
      EXPECT_GE(job.start_s, n == 0 ? 0 : jobs[n - 1].end_s - 0.05) << system << ": a job before the last one ends";
      EXPECT_NEAR(job.start_s, clock, rounding + 0.1) << system << " " << job.section;
      clock += job.cycle_s;
      rounding += 0.05;
    }
    EXPECT_NEAR(robot["weld_s"].get<double>() + robot["move_s"].get<double>(), clock, rounding) << system;
    finish = std::max(finish, clock);
    // Each cell's sections in an order that keeps the precedences.
    for (const Json& cell : robot["cells"]) {
      std::set<std::string> seen;
      for (const Json& s : cell["sections"]) {
        for (const auto& [first, then] : block.before) {
          if (type_of.at(s) == first) {
            EXPECT_FALSE(seen.count(then)) << cell.dump() << ": a " << first << " after a " << then;
          }
        }
        seen.insert(type_of.at(s));
      }
    }
  }
  EXPECT_EQ(static_cast<int>(welded.size()), sections) << "every section welded once";
  EXPECT_EQ(static_cast<int>(cells_placed.size()), block.cells);
  EXPECT_NEAR(report["finish_s"].get<double>(), finish, 0.05 * sections + 0.1) << "the finish time, recomputed";
}

INSTANTIATE_TEST_SUITE_P(Twenty, RandomBlock, testing::Range(0, 20));

}  // namespace
}  // namespace weldc
