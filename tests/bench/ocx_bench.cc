// `weldc import-ocx`'s work on a 2 MB model (tests/ocx/ocx_writer.h's double bottom): the file
// read by libxml2 into the model, and the seams found; the whole command (read, seams, the
// sections recognised and checked against their types, the manifest formatted and written);
// against the anchor of libxml2 alone parsing the same text into its tree. The goal is a 2 MB
// model in under 1 s.
#include <benchmark/benchmark.h>
#include <libxml/parser.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "compiler/driver/import_ocx.h"
#include "compiler/ocx/read.h"
#include "compiler/ocx/seams.h"
#include "tests/ocx/ocx_writer.h"

namespace {

const std::string& model() {
  static const std::string text = weldc::testing_ocx::double_bottom(140);
  return text;
}

void BM_LibXml2Parse(benchmark::State& state) {
  const std::string& text = model();
  for (auto _ : state) {
    xmlDoc* doc = xmlReadMemory(text.data(), static_cast<int>(text.size()), nullptr, nullptr, XML_PARSE_NONET | XML_PARSE_BIG_LINES);
    if (doc == nullptr) state.SkipWithError("libxml2 does not read the model");
    xmlFreeDoc(doc);
  }
  state.counters["MB"] = static_cast<double>(text.size()) / 1e6;
}
BENCHMARK(BM_LibXml2Parse)->Unit(benchmark::kMillisecond);

void BM_ImportOcx(benchmark::State& state) {
  const std::string& text = model();
  size_t seams = 0;
  for (auto _ : state) {
    weldc::SourceManager sources;
    const int source = sources.add("double_bottom.3docx", text);
    weldc::Diagnostics diags;
    const std::optional<weldc::ocx::Model> m = weldc::ocx::read_ocx(sources, source, diags);
    if (!m) {
      state.SkipWithError("the model does not read");
      break;
    }
    seams = weldc::ocx::find_seams(*m, {}).size();
  }
  state.counters["MB"] = static_cast<double>(text.size()) / 1e6;
  state.counters["seams"] = static_cast<double>(seams);
}
BENCHMARK(BM_ImportOcx)->Unit(benchmark::kMillisecond);

void BM_ImportOcxCommand(benchmark::State& state) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "weldc-ocx-bench";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "double_bottom.3docx") << model();
  weldc::ImportOcxOptions options;
  options.model = (dir / "double_bottom.3docx").string();
  options.output = (dir / "DB.weld").string();
  options.common.stdlib = {WELDC_SOURCE_DIR "/stdlib"};
  for (auto _ : state) {
    std::ostringstream out, err;
    if (weldc::run_import_ocx(options, out, err) != 0) {
      state.SkipWithError(("import-ocx fails: " + err.str()).c_str());
      break;
    }
  }
  std::filesystem::remove_all(dir);
  state.counters["MB"] = static_cast<double>(model().size()) / 1e6;
}
BENCHMARK(BM_ImportOcxCommand)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
