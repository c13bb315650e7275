#include "compiler/plan/plan.h"

#include <cstdlib>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "compiler/build/build.h"
#include "tests/test_files.h"

namespace weldc {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const fs::path kExamples = WELDC_SOURCE_DIR "/examples/blocks";

// The sections of B21P in `cells`, with the cells' declarations, as a manifest of its own
// beside the example's systems (written into `dir`, whose systems/ are the example's).
fs::path small_block(const fs::path& dir, const std::set<std::string>& cells) {
  fs::create_directories(dir);
  fs::copy(kExamples / "systems", dir / "systems", fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  std::istringstream example(testing_files::read(kExamples / "B21P.weld"));
  const std::regex cell_line(R"(  cell (\w+) .*)"), section_line(R"(  section .* cell (\w+))");
  std::string manifest, line;
  while (std::getline(example, line)) {
    std::smatch m;
    if ((std::regex_match(line, m, cell_line) || std::regex_match(line, m, section_line)) && !cells.count(m[1])) continue;
    manifest += line + "\n";
  }
  // In every cell, its horizontal fillets before its combined sections (a precedence).
  manifest.replace(manifest.find("  cell "), 0, "  weld horizontal_fillet before combined\n");
  std::ofstream(dir / "SMALL.weld") << manifest;
  return dir / "SMALL.weld";
}

// A mini6 with a shorter arm on its cart: it reaches none of the sections.
void short_arm(const fs::path& file) {
  std::ofstream(file) << "import robots/mini6\n\n"
                         "system short01 : mini6 calibrated 2026-12-24 from \"test: a shorter arm\" {\n"
                         "  link 2 { a = 300 mm }\n  link 4 { d = 310 mm }\n"
                         "  base = pose(428.174 mm, 814.422 mm, 343.116 mm, -90.369 deg, -1.256 deg, 0.279 deg)\n"
                         "  tool = pose(0.287 mm, 2.941 mm, 428.771 mm, 0 deg, -18 deg, 0 deg)\n}\n";
}

struct Planned {
  int code;
  std::string out, err;
};
Planned plan(const std::vector<std::string>& files, PlanOptions options) {
  options.common.stdlib = {WELDC_SOURCE_DIR "/stdlib"};
  std::ostringstream out, err;
  const int code = run_plan(files, options, out, err);
  return {code, out.str(), err.str()};
}

// Every line but its robot system and its place in that system's order, the manifest as it was.
std::string without_robots(const std::string& text) {
  return std::regex_replace(text, std::regex(R"( robot \w+| order \d+)"), "");
}

// Four cells of B21P (19 sections) on three of its systems: each section planned once, on a
// system it compiled on; each robot's cells back to back with their moves, the finish time the
// latest end; the planned manifest the same but for its robot systems, compiling whole; the
// same plan, byte for byte, on one thread and on two.
TEST(Plan, ASmallBlockIsPlannedWholeTimedRightAndCompiles) {
  const fs::path dir = testing_files::scratch("weldc-plan");
  setenv("XDG_CACHE_HOME", (dir / "cache").c_str(), 1);  // what plans remember: this test's own
  const fs::path manifest = small_block(dir, {"B45G", "B45L1", "B45L2", "B45C"});
  PlanOptions options;
  options.systems = {"cart01", "cart02", "cart03"};
  options.common.format = OutputFormat::kJson;
  options.output = (dir / "PLANNED.weld").string();
  options.svg = (dir / "plan.svg").string();
  options.threads = 1;
  const Planned one = plan({manifest.string()}, options);
  ASSERT_EQ(one.code, 0) << one.err;
  const std::string planned_one = testing_files::read(dir / "PLANNED.weld");
  const std::string svg_one = testing_files::read(dir / "plan.svg");
  // Again, on two threads: the same plan, byte for byte, each section on each system as the
  // last plan found it; then one section's value edited: its candidates compiled again.
  options.threads = 2;
  const Planned two = plan({manifest.string()}, options);
  Json first_report = Json::parse(one.out), second_report = Json::parse(two.out);
  EXPECT_EQ(first_report["feasibility"], Json::parse(R"({"compiled": 57, "remembered": 0, "twins": 0})"));
  EXPECT_EQ(second_report["feasibility"], Json::parse(R"({"compiled": 0, "remembered": 57, "twins": 0})"));
  first_report.erase("feasibility");
  second_report.erase("feasibility");
  EXPECT_EQ(first_report, second_report);
  EXPECT_EQ(planned_one, testing_files::read(dir / "PLANNED.weld"));
  EXPECT_EQ(svg_one, testing_files::read(dir / "plan.svg"));
  {
    std::string text = testing_files::read(manifest);
    const std::string value = "seam = 235 mm } robot cart01 cell B45G";
    ASSERT_NE(text.find(value), std::string::npos);
    text.replace(text.find(value), 13, "seam = 236 mm");
    const fs::path edited = dir / "EDITED.weld";
    std::ofstream(edited) << text;
    PlanOptions again = options;
    again.output.clear();
    again.svg.clear();
    EXPECT_EQ(Json::parse(plan({edited.string()}, again).out)["feasibility"], Json::parse(R"({"compiled": 57, "remembered": 0, "twins": 0})"))
        << "another manifest file: nothing remembered of it";
    EXPECT_EQ(Json::parse(plan({edited.string()}, again).out)["feasibility"], Json::parse(R"({"compiled": 0, "remembered": 57, "twins": 0})"));
    text.replace(text.find("seam = 236 mm"), 13, "seam = 237 mm");
    std::ofstream(edited) << text;
    EXPECT_EQ(Json::parse(plan({edited.string()}, again).out)["feasibility"], Json::parse(R"({"compiled": 3, "remembered": 54, "twins": 0})"));
  }

  const Json& report = first_report;
  EXPECT_EQ(report["sections"], 19);
  EXPECT_EQ(report["cells"], 4);
  std::map<std::string, std::string> robot_of;
  double finish = 0;
  for (const Json& robot : report["robots"]) {
    double last_end = 0;
    for (const Json& cell : robot["cells"]) {
      EXPECT_GE(cell["start_s"].get<double>(), last_end + 300 - 0.1) << "a move to each cell: at least its setup";
      last_end = cell["end_s"];
      for (const Json& s : cell["sections"]) EXPECT_TRUE(robot_of.emplace(s, robot["system"]).second) << s << " twice";
    }
    EXPECT_NEAR(last_end, robot["weld_s"].get<double>() + robot["move_s"].get<double>(), 0.2);
    EXPECT_NEAR(robot["idle_s"].get<double>(), report["finish_s"].get<double>() - last_end, 0.2);
    finish = std::max(finish, last_end);
  }
  EXPECT_EQ(robot_of.size(), 19u);
  EXPECT_NEAR(report["finish_s"].get<double>(), finish, 0.1);
  EXPECT_GE(report["finish_s"].get<double>(), report["lower_bound_s"].get<double>());
  EXPECT_LE(report["finish_s"].get<double>(), report["longest_first_s"].get<double>());
  EXPECT_TRUE(report["cannot_be_welded"].empty());

  // The chart: a bar a section (its type in its title) and a move before each cell of each
  // robot, the finish marked, the four cells from above, each in its robot's colour.
  const auto count = [&](const std::string& pattern) {
    const std::regex re(pattern);
    return std::distance(std::sregex_iterator(svg_one.begin(), svg_one.end(), re), std::sregex_iterator());
  };
  EXPECT_EQ(count(R"(<title>S\w+ \(\w+\) \d+-\d+ s</title>)"), 19);
  EXPECT_EQ(count(R"(<title>move to B45\w+ \d+-\d+ s</title>)"), 4);
  EXPECT_EQ(count(R"(<title>B45\w+: cart0\d</title>)"), 4);
  const long finish_min = std::lround(report["finish_s"].get<double>() / 60);
  EXPECT_NE(svg_one.find(fmt::format(">done {}:{:02}</text>", finish_min / 60, finish_min % 60)), std::string::npos);
  EXPECT_TRUE(svg_one.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""));
  EXPECT_TRUE(svg_one.ends_with("</svg>\n"));

  // Each cell's sections in the plan's order keep the precedence.
  std::map<std::string, std::string> type_of;
  {
    std::istringstream text(testing_files::read(manifest));
    for (std::string line; std::getline(text, line);) {
      std::smatch m;
      if (std::regex_search(line, m, std::regex(R"(section (\w+) : (\w+))"))) type_of[m[1]] = m[2];
    }
  }
  int combined_seen = 0;
  for (const Json& robot : report["robots"]) {
    for (const Json& cell : robot["cells"]) {
      bool combined = false;
      for (const Json& s : cell["sections"]) {
        if (type_of.at(s) == "combined") combined = true, ++combined_seen;
        if (type_of.at(s) == "horizontal_fillet") {
          EXPECT_FALSE(combined) << cell.dump() << ": a horizontal fillet after a combined one";
        }
      }
    }
  }
  EXPECT_EQ(combined_seen, 6);  // both faces of each floor at L1 and L2

  // The manifest as it was, but for each section's robot and its place in that robot's order.
  EXPECT_EQ(without_robots(planned_one), without_robots(testing_files::read(manifest)));
  std::map<std::string, std::map<int, std::string>> order_of;
  std::istringstream lines(planned_one);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (!std::regex_search(line, m, std::regex(R"(section (\w+) .* robot (\w+) cell \w+ order (\d+)$)"))) continue;
    EXPECT_EQ(robot_of.at(m[1]), m[2]) << line;
    EXPECT_TRUE(order_of[m[2]].emplace(std::stoi(m[3]), m[1]).second) << line;
  }
  for (const Json& robot : report["robots"]) {
    std::vector<std::string> sections;
    for (const Json& cell : robot["cells"]) {
      for (const Json& s : cell["sections"]) sections.push_back(s);
    }
    std::vector<std::string> written;
    for (const auto& [place, section] : order_of[robot["system"]]) {
      EXPECT_EQ(place, static_cast<int>(written.size()) + 1);
      written.push_back(section);
    }
    EXPECT_EQ(written, sections) << robot["system"] << ": the order written is the plan's";
  }
  CompileOptions compile;
  compile.out_dir = (dir / "out").string();
  compile.view_dir = (dir / "view").string();
  compile.common.stdlib = {WELDC_SOURCE_DIR "/stdlib"};
  std::ostringstream out, err;
  EXPECT_EQ(run_compile({(dir / "PLANNED.weld").string()}, compile, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("19 of 19 sections compiled"), std::string::npos) << out.str();
  // Its summaries as planned: the same finish time, the jobs in the planned order.
  EXPECT_NE(testing_files::read(dir / "out/B21P/summary.txt").find("as planned, with the carts' moves between cells: done at "),
            std::string::npos);
  double latest = 0;
  for (const Json& robot : report["robots"]) {
    if (robot["cells"].empty()) continue;  // no jobs: no folder
    const std::string text = testing_files::read(dir / "out/B21P" / robot["system"].get<std::string>() / "summary.txt");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(text, m, std::regex(R"(planned: done at .* \(([0-9.]+) s\), the moves included)"))) << text;
    EXPECT_NEAR(std::stod(m[1]), robot["weld_s"].get<double>() + robot["move_s"].get<double>(), 0.2) << text;
    latest = std::max(latest, std::stod(m[1]));
  }
  EXPECT_NEAR(latest, report["finish_s"].get<double>(), 0.2);
  const Json& first = report["robots"][0];
  const std::string robot_summary = testing_files::read(dir / "out/B21P" / first["system"].get<std::string>() / "summary.txt");
  const std::string first_section = first["cells"][0]["sections"][0];
  EXPECT_NE(robot_summary.find("   1  " + first_section + " "), std::string::npos) << robot_summary;
  // Its page (--view) has the plan's tab: the chart, a bar a section at its planned time.
  const std::string page = testing_files::read(dir / "view/B21P.html");
  EXPECT_NE(page.find(R"("plan_svg":"\u003csvg xmlns=)"), std::string::npos);
  const std::regex bar(R"(\\u003ctitle>S\w+ \(\w+\) \d+-\d+ s\\u003c/title>)");
  EXPECT_EQ(std::distance(std::sregex_iterator(page.begin(), page.end(), bar), std::sregex_iterator()), 19);
  EXPECT_NE(page.find(fmt::format("\\u003ctitle>{} ({}) {}-", first_section, type_of.at(first_section),
                                  std::lround(first["cells"][0]["start_s"].get<double>()))),
            std::string::npos)
      << "the first section at the plan's start";
}

// A table (a CSV manifest) planned: its robot column set and an order column added, every
// other byte as it was; planned again, the same table.
TEST(Plan, ATableIsPlannedIntoItsColumns) {
  const fs::path dir = testing_files::scratch("weldc-plan-table");
  setenv("XDG_CACHE_HOME", (dir / "cache").c_str(), 1);
  fs::copy(kExamples / "systems", dir / "systems", fs::copy_options::recursive);
  std::istringstream example(testing_files::read(kExamples / "B21P.csv"));
  std::string table, line;
  for (int n = 0; std::getline(example, line) && n < 6; ++n) table += line + "\n";
  std::ofstream(dir / "B45.csv") << table;
  std::vector<std::string> files{(dir / "B45.csv").string()};
  for (const char* s : {"cart02", "cart03"}) files.push_back((dir / "systems" / (std::string(s) + ".weld")).string());
  PlanOptions options;
  options.systems = {"cart01", "cart02", "cart03"};
  options.output = (dir / "PLANNED.csv").string();
  const Planned first = plan(files, options);
  ASSERT_EQ(first.code, 0) << first.err << first.out;
  const std::string planned = testing_files::read(dir / "PLANNED.csv");
  std::istringstream rows(planned), given(table);
  std::string row, was;
  std::getline(rows, row);
  std::getline(given, was);
  EXPECT_EQ(row, was + ",order");
  std::map<std::string, std::set<int>> places;
  while (std::getline(rows, row) && std::getline(given, was)) {
    std::smatch m;
    ASSERT_TRUE(std::regex_match(row, m, std::regex(R"(([^,]+),([^,]+),(cart0[123]),(.*),(\d+))"))) << row;
    EXPECT_EQ(std::regex_replace(row, std::regex(R"(^([^,]+,[^,]+,)cart0\d(,.*),\d+$)"), "$1$2"),
              std::regex_replace(was, std::regex(R"(^([^,]+,[^,]+,)cart0\d(,.*)$)"), "$1$2"));
    EXPECT_TRUE(places[m[3]].insert(std::stoi(m[5])).second) << row;
  }
  files[0] = (dir / "PLANNED.csv").string();
  options.output = (dir / "AGAIN.csv").string();
  const Planned again = plan(files, options);
  ASSERT_EQ(again.code, 0) << again.err << again.out;
  EXPECT_EQ(testing_files::read(dir / "AGAIN.csv"), planned);
}

// Sections no candidate can weld: listed with each system's reason, the rest planned, the
// manifest written with every section (those keep their robot, after its planned ones); exit 1.
TEST(Plan, SectionsNoSystemCanWeldAreListedAndKept) {
  const fs::path dir = testing_files::scratch("weldc-plan-unweldable");
  setenv("XDG_CACHE_HOME", (dir / "cache").c_str(), 1);
  const fs::path manifest = small_block(dir, {"B45G"});
  {
    // A twin of its collar plate (the same but for its id): compiled once, said of each.
    std::string text = testing_files::read(manifest);
    const size_t at = text.find("  section S45FL1C : "), end = text.find('\n', at) + 1;
    text.insert(end, "  section S45TWIN" + text.substr(at + 17, end - at - 17));
    std::ofstream(manifest) << text;
  }
  // Joint 1 no further than 5 deg positive: the collar plates need more.
  std::ofstream(dir / "lefty.weld") << "import robots/mini6\n\n"
                                       "system lefty : mini6 calibrated 2026-12-24 from \"test: joint 1 to one side\" {\n"
                                       "  joint 1 { range = -170 deg .. 5 deg }\n"
                                       "  base = pose(428.174 mm, 814.422 mm, 343.116 mm, -90.369 deg, -1.256 deg, 0.279 deg)\n"
                                       "  tool = pose(0.287 mm, 2.941 mm, 428.771 mm, 0 deg, -18 deg, 0 deg)\n}\n";
  PlanOptions options;
  options.systems = {"lefty"};
  options.output = (dir / "PLANNED.weld").string();
  options.common.format = OutputFormat::kJson;
  const Planned run = plan({manifest.string(), (dir / "lefty.weld").string()}, options);
  EXPECT_EQ(run.code, 1) << run.err;
  const Json report = Json::parse(run.out);
  const Json& cannot = report["cannot_be_welded"];
  ASSERT_FALSE(cannot.empty());
  std::set<std::string> unplanned;
  for (const Json& c : cannot) {
    unplanned.insert(c["section"].get<std::string>());
    EXPECT_TRUE(c["reasons"]["lefty"].get<std::string>().starts_with("section '" + c["section"].get<std::string>() + "': "))
        << c.dump();
  }
  EXPECT_TRUE(unplanned.count("S45FL1C") && unplanned.count("S45TWIN"));
  EXPECT_EQ(report["feasibility"]["twins"], 1);
  size_t planned = 0;
  for (const Json& cell : report["robots"][0]["cells"]) {
    for (const Json& s : cell["sections"]) {
      ++planned;
      EXPECT_FALSE(unplanned.count(s)) << s;
    }
  }
  EXPECT_EQ(planned + unplanned.size(), 9u);  // cell B45G's eight and the twin
  // Every section in the manifest written: the unplanned on their own robots, after the
  // robots' planned sections.
  const std::string text = testing_files::read(dir / "PLANNED.weld"), given = testing_files::read(manifest);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), std::count(given.begin(), given.end(), '\n'));
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (!std::regex_search(line, m, std::regex(R"(section (\w+) .* robot (\w+) cell \w+ order (\d+)$)"))) continue;
    if (unplanned.count(m[1])) {
      EXPECT_NE(m[2], "lefty") << line;
      EXPECT_GT(std::stoi(m[3]), 0) << line;
    } else {
      EXPECT_EQ(m[2], "lefty") << line;
      EXPECT_LE(std::stoi(m[3]), static_cast<int>(planned)) << line;
    }
  }
}

// A system that can weld none of the block: listed with each section's reason where another
// can; refused where it is the only one. A system that does not exist, and a manifest with an
// error: refused, nothing written.
TEST(Plan, WhatCannotBePlannedIsSaid) {
  const fs::path dir = testing_files::scratch("weldc-plan-refused");
  setenv("XDG_CACHE_HOME", (dir / "cache").c_str(), 1);
  const fs::path manifest = small_block(dir, {"B45C"});
  short_arm(dir / "short01.weld");
  PlanOptions options;
  options.systems = {"cart01", "cart02", "short01"};
  options.output = (dir / "PLANNED.weld").string();
  const Planned both = plan({manifest.string(), (dir / "short01.weld").string()}, options);
  EXPECT_EQ(both.code, 0) << both.err;
  EXPECT_NE(both.out.find("short01: 0 cells, welding 0 s, moving 0 s"), std::string::npos) << both.out;
  EXPECT_NE(both.out.find("the manifest's assignment: "), std::string::npos) << both.out;

  options.systems = {"short01"};
  fs::remove(dir / "PLANNED.weld");
  const Planned alone = plan({manifest.string(), (dir / "short01.weld").string()}, options);
  EXPECT_EQ(alone.code, 1);
  EXPECT_NE(alone.err.find("error: no robot system of the plan can weld any section of block 'B21P' [E0730]"), std::string::npos)
      << alone.err;
  EXPECT_NE(alone.err.find("= note: the systems tried: short01"), std::string::npos) << alone.err;
  EXPECT_FALSE(fs::exists(dir / "PLANNED.weld"));

  options.systems = {"cart09"};
  const Planned unknown = plan({manifest.string()}, options);
  EXPECT_EQ(unknown.code, 1);
  EXPECT_EQ(unknown.err, "weldc: error: --systems: there is no robot system 'cart09' [E0200]\n  = help: did you mean 'cart01'?\n1 error\n");

  std::string text = testing_files::read(manifest);
  text.replace(text.find("cell B45C\n"), 10, "cell B45X\n");
  std::ofstream(manifest) << text;
  options.systems = {};
  const Planned wrong = plan({manifest.string()}, options);
  EXPECT_EQ(wrong.code, 1);
  EXPECT_NE(wrong.err.find("error: unknown cell 'B45X' [E0200]"), std::string::npos) << wrong.err;
  EXPECT_FALSE(fs::exists(dir / "PLANNED.weld"));
}

}  // namespace
}  // namespace weldc
