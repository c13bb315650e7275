// Front-end throughput: `weldc check` (read, parse, resolve, type-check, evaluate) on a
// generated block manifest of 10 000 sections; and the parse alone of the ship's manifest
// (tests/bench/ship's: 380 copies of the example block B21P), against the anchor of PEGTL
// matching the grammar with nothing recorded. Reports MB/s and sections/s.
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <tao/pegtl.hpp>

#include "compiler/driver/commands.h"
#include "compiler/front/parse.h"
#include "grammar/weld.h"
#include "grammar/weld_errors.h"

namespace {

namespace fs = std::filesystem;

// A manifest of `sections` corner_v sections with dimensions varying as in a real block.
fs::path generated_manifest(int sections) {
  const fs::path path = fs::temp_directory_path() / fmt::format("weldc-bench-{}.weld", sections);
  std::mt19937 random(42);
  std::uniform_int_distribution<int> height(560, 880), thickness(9, 12);
  std::ofstream out(path);
  out << "import robots/cart01\n";
  out << "import \"" << WELDC_SOURCE_DIR << "/tests/cases/imports/lib/corner_v.weld\"\n\n";
  out << "block BENCH \"generated\" {\n";
  for (int i = 0; i < sections; ++i) {
    out << fmt::format("  section S{:05} : corner_v {{ height = {} mm, floor_t = {} mm, girder_t = {} mm }} robot cart01\n",
                       i, height(random), thickness(random), thickness(random));
  }
  out << "}\n";
  return path;
}

void BM_CheckManifest(benchmark::State& state) {
  const int sections = static_cast<int>(state.range(0));
  const fs::path manifest = generated_manifest(sections);
  weldc::CommonOptions options;
  options.stdlib = {WELDC_SOURCE_DIR "/stdlib"};
  for (auto _ : state) {
    std::ostringstream out, err;
    const int code = weldc::run_check({manifest.string()}, options, out, err);
    if (code != 0) state.SkipWithError(err.str().c_str());
  }
  const auto bytes = static_cast<double>(fs::file_size(manifest));
  state.counters["MB/s"] = benchmark::Counter(bytes / 1e6, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["sections/s"] = benchmark::Counter(sections, benchmark::Counter::kIsIterationInvariantRate);
  fs::remove(manifest);
}

BENCHMARK(BM_CheckManifest)->Arg(10000)->Unit(benchmark::kMillisecond);

// The ship's manifest as tests/bench/ship writes it: B21P's imports, then its block 380 times,
// renamed B000 .. B379.
const std::string& ship_manifest() {
  static const std::string text = [] {
    std::ifstream in(WELDC_SOURCE_DIR "/examples/blocks/B21P.weld");
    std::stringstream whole;
    whole << in.rdbuf();
    const std::string example = whole.str();
    const size_t block = example.find("\nblock B21P") + 1;
    std::string ship = example.substr(0, block);
    const std::string body = example.substr(block + std::string_view("block B21P").size());
    for (int b = 0; b < 380; ++b) ship += fmt::format("block B{:03}{}", b, body);
    return ship;
  }();
  return text;
}

void count_ship(benchmark::State& state) {
  state.counters["MB/s"] = benchmark::Counter(static_cast<double>(ship_manifest().size()) / 1e6,
                                              benchmark::Counter::kIsIterationInvariantRate);
}

// weldc's parse: the grammar's matches recorded and turned into the syntax tree, on one
// thread or in stretches on two.
void BM_ParseShip(benchmark::State& state) {
  weldc::SourceManager sources;
  const int source = sources.add("ship.weld", ship_manifest());
  const int threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    weldc::Diagnostics diags;
    std::optional<weldc::ast::File> file = weldc::parse(sources, source, diags, threads);
    if (!file || file->declarations.size() != 380) state.SkipWithError("the ship did not parse");
    benchmark::DoNotOptimize(file);
  }
  count_ship(state);
}
BENCHMARK(BM_ParseShip)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The anchor: PEGTL matching the same text against the grammar, nothing recorded or built.
void BM_ParseShip_anchor_grammar_match_only(benchmark::State& state) {
  namespace pegtl = tao::pegtl;
  const std::string& text = ship_manifest();
  for (auto _ : state) {
    pegtl::memory_input<pegtl::tracking_mode::lazy> in(text.data(), text.size(), "");
    if (!pegtl::parse<weldc::grammar::file, pegtl::nothing, weldc::grammar::control>(in)) {
      state.SkipWithError("the ship did not match");
    }
  }
  count_ship(state);
}
BENCHMARK(BM_ParseShip_anchor_grammar_match_only)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
