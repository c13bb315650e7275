// Test and benchmark support: random block manifests for `weldc plan` — cells that are copies of
// the example block B21P's, on a random choice of the example's robot systems — as the planning
// test of twenty random blocks and its benchmark write them.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

namespace weldc::plan {

// A cell of the example, its sections' declarations without their id, robot and cell
// (": vertical_fillet { depth = 309 mm, ... }").
struct ExampleCell {
  std::string name;
  std::vector<std::string> sections;
};

// The cells `names` of the example manifest `text` (B21P.weld), in that order.
inline std::vector<ExampleCell> example_cells(const std::string& text, const std::vector<std::string>& names) {
  std::vector<ExampleCell> cells;
  for (const std::string& name : names) cells.push_back({name, {}});
  std::istringstream lines(text);
  const std::regex section(R"(  section \w+ (: .*\}) robot \w+ cell (\w+))");
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (!std::regex_match(line, m, section)) continue;
    for (ExampleCell& c : cells) {
      if (c.name == m[2]) c.sections.push_back(m[1]);
    }
  }
  return cells;
}

// The robot systems a random block's are drawn from, each with the import that declares it in
// a folder laid out as examples/blocks (cart01 is the standard library's). The first six weld
// every section of the example; the others not all (slower, other arms, a taller cart).
inline const std::vector<std::pair<std::string, std::string>>& example_systems() {
  static const std::vector<std::pair<std::string, std::string>> systems{
      {"cart01", "robots/cart01"},
      {"cart02", "\"systems/cart02.weld\""},
      {"cart03", "\"systems/cart03.weld\""},
      {"cart04", "\"systems/cart04.weld\""},
      {"cart05", "\"systems/cart05.weld\""},
      {"cart06", "\"systems/cart06.weld\""},
      {"slow02", "\"mixed/slow02.weld\""},
      {"slow03", "\"mixed/slow03.weld\""},
      {"high01", "\"mixed/high01.weld\""},
      {"m10ia01", "\"systems/m10ia01.weld\""},
      {"ur10e01", "\"systems/ur10e01.weld\""}};
  return systems;
}

// The precedences a random block may ask for, each kept within a cell.
inline const std::vector<std::pair<std::string, std::string>>& example_precedences() {
  static const std::vector<std::pair<std::string, std::string>> precedences{
      {"horizontal_fillet", "combined"}, {"vertical_fillet", "girder_foot"}, {"bracket_toe", "collar_plate"}};
  return precedences;
}

struct RandomBlock {
  std::string name;
  std::string manifest;                                      // the block's file
  std::vector<std::string> systems;                          // the systems it is planned on
  std::vector<std::pair<std::string, std::string>> before;   // its precedences: types, first before second
  int sections = 0, cells = 0;
};

// Block `name`: `sections` sections in cells of 850 by 900 mm, each a copy of one of `pool`'s
// cells (its sections all, the last one cut short), on `systems` systems of example_systems()
// (one of the first six among them, so that every section has a system that welds it), each
// cell given to one of them at random; each of example_precedences() asked one time in two.
inline RandomBlock random_block(std::mt19937& rng, const std::string& name, const std::vector<ExampleCell>& pool, int sections,
                                int systems) {
  RandomBlock block;
  block.name = name;
  std::vector<std::pair<std::string, std::string>> chosen = example_systems();
  std::shuffle(chosen.begin(), chosen.end(), rng);
  chosen.resize(systems);
  if (std::none_of(chosen.begin(), chosen.end(), [](const auto& s) { return s.first.starts_with("cart"); })) {
    chosen.back() = example_systems()[std::uniform_int_distribution<int>(0, 5)(rng)];
  }
  std::sort(chosen.begin(), chosen.end());
  for (const auto& s : chosen) block.systems.push_back(s.first);
  for (const auto& p : example_precedences()) {
    if (std::bernoulli_distribution(0.5)(rng)) block.before.push_back(p);
  }

  std::string& text = block.manifest;
  text = fmt::format("// {}: a random block of {} sections on {} systems, written by a test.\n\n", name, sections, systems);
  for (const char* type : {"vertical_fillet", "horizontal_fillet", "boxing", "combined", "vertical_fillet_mirrored",
                           "girder_foot", "bracket_toe", "collar_plate"}) {
    text += fmt::format("import programs/{}\n", type);
  }
  for (const auto& s : chosen) text += fmt::format("import {}\n", s.second);
  text += fmt::format("\nblock {} {{\n", name);
  for (const auto& [first, then] : block.before) text += fmt::format("  weld {} before {}\n", first, then);
  std::string section_lines;
  std::uniform_int_distribution<size_t> kind(0, pool.size() - 1), robot(0, chosen.size() - 1);
  while (block.sections < sections) {
    const int c = block.cells++;
    const std::string cell = fmt::format("C{:03}", c);
    text += fmt::format("  cell {} {{ x = {} mm, y = {} mm }}\n", cell, 850 * (c % 10), 900 * (c / 10));
    const ExampleCell& copy = pool[kind(rng)];
    const std::string& system = chosen[robot(rng)].first;
    for (size_t n = 0; n < copy.sections.size() && block.sections < sections; ++n, ++block.sections) {
      section_lines += fmt::format("  section {}S{} {} robot {} cell {}\n", cell, n, copy.sections[n], system, cell);
    }
  }
  text += section_lines + "}\n";
  return block;
}

// The cells of B21P the random blocks copy: 15 sections of every type but boxing.
inline std::vector<ExampleCell> random_block_pool(const std::filesystem::path& examples) {
  std::ifstream file(examples / "B21P.weld");
  return example_cells(std::string(std::istreambuf_iterator<char>(file), {}), {"B45G", "B45C", "B45L1"});
}

// Random block `index` (of the test's and the benchmark's twenty): 50 to 300 sections on 2 to 8
// systems, named R00, R01, ...; the same block for the same index.
inline RandomBlock numbered_random_block(int index, const std::vector<ExampleCell>& pool) {
  std::mt19937 rng(4500 + index);
  const int sections = std::uniform_int_distribution<int>(50, 300)(rng), systems = std::uniform_int_distribution<int>(2, 8)(rng);
  return random_block(rng, fmt::format("R{:02}", index), pool, sections, systems);
}

// `block` written into `dir` beside copies of the example's systems (`examples`' folders
// systems/ and mixed/); its manifest's path.
inline std::filesystem::path write_random_block(const std::filesystem::path& dir, const std::filesystem::path& examples,
                                                const RandomBlock& block) {
  namespace fs = std::filesystem;
  for (const char* folder : {"systems", "mixed"}) {
    fs::copy(examples / folder, dir / folder, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  }
  const fs::path manifest = dir / (block.name + ".weld");
  std::ofstream(manifest) << block.manifest;
  return manifest;
}

}  // namespace weldc::plan
