// Front-end throughput: `weldc check` (read, parse, resolve, type-check, evaluate) on a
// generated block manifest of 10 000 sections. Reports MB/s and sections/s.
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "compiler/driver/commands.h"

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

}  // namespace

BENCHMARK_MAIN();
