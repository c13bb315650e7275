// Compile throughput: `weldc compile` of the example block B21P (248 sections, 1 488
// retargeted teaching points), with files kept in memory so that the disk is not what is
// measured; `weldc lint` of the standard library over its ranges on the six example systems;
// weldc lsp's round trip, weldc fmt's formatting and weldc calibrate --plan's planning. The anchor, in the same run: `weldc check` of the same manifest (read, parse,
// check), the front end alone. Reports sections/s and IK solves/s. The whole ship is
// tests/bench/ship (a script: it writes to disk and measures peak memory).
#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include "compiler/driver/calibrate.h"
#include "compiler/calibrate/measurements.h"
#include "compiler/calibrate/system_file.h"
#include "compiler/calibrate/touch_plan.h"
#include "compiler/driver/commands.h"
#include "compiler/build/build.h"
#include "compiler/lsp/lsp.h"
#include "compiler/front/format.h"
#include "compiler/sema/robots.h"
#include "compiler/lint/lint.h"
#include "compiler/plan/plan.h"
#include "compiler/plan/random_blocks.h"
#include "compiler/plan/random_problems.h"

namespace {

// Keeps nothing; counts the retargeted points in what index.json would say.
class NullDisk : public weldc::DiscardingDisk {
 public:
  bool write_file(const std::filesystem::path& path, const std::string& contents, std::string*) override {
    if (path.filename() == "index.json") {
      size_t n = 0;
      for (size_t at = contents.find("\"retargeted\""); at != std::string::npos; at = contents.find("\"retargeted\"", at + 1)) ++n;
      retargeted = n;
    }
    return true;
  }
  std::atomic<size_t> retargeted{0};
};

const std::string kManifest = WELDC_SOURCE_DIR "/examples/blocks/B21P.weld";
constexpr int kSections = 248;

void BM_CheckBlock(benchmark::State& state) {
  weldc::CommonOptions options;
  options.stdlib = {WELDC_SOURCE_DIR "/stdlib"};
  for (auto _ : state) {
    std::ostringstream out, err;
    if (weldc::run_check({kManifest}, options, out, err) != 0) state.SkipWithError("check failed");
  }
  state.counters["sections/s"] = benchmark::Counter(kSections, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_CheckBlock)->Unit(benchmark::kMillisecond)->UseRealTime();

// A message to weldc lsp, framed as the protocol frames it; and a session's start: the
// server initialized and the document `uri` opened with `text`.
std::string framed(const nlohmann::json& m) {
  const std::string body = m.dump();
  return "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
}
std::string opening(const std::string& uri, const std::string& text) {
  return framed({{"jsonrpc", "2.0"}, {"id", 1}, {"method", "initialize"}, {"params", nlohmann::json::object()}}) +
         framed({{"jsonrpc", "2.0"}, {"method", "textDocument/didOpen"},
                 {"params", {{"textDocument", {{"uri", uri}, {"languageId", "weld"}, {"version", 1}, {"text", text}}}}}});
}

// weldc lsp with a document open: the round trip from an edit (one character, as an editor
// sends it: incremental) to its diagnostics, ten edits and the opening per session; items/s is
// round trips per second. The example block (248 sections; the middle digit of a depth), and
// a standard program of the stdlib (a letter of its first comment: its values are its standard
// member's), which is linted too, as the server lints a document holding one.
void lsp_round_trip(benchmark::State& state, const std::string& path, const std::string& anchor, const char* edits[2]) {
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = text.find(anchor);
  const int line = static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  const int character = static_cast<int>(at - (at == 0 ? -1 : text.rfind('\n', at)) - 1 + anchor.size());
  const std::string uri = "file://" + path;
  std::string session = opening(uri, text);
  constexpr int kEdits = 10;
  for (int k = 0; k < kEdits; ++k) {
    const nlohmann::json range = {{"start", {{"line", line}, {"character", character}}},
                                  {"end", {{"line", line}, {"character", character + 1}}}};
    session += framed({{"jsonrpc", "2.0"}, {"method", "textDocument/didChange"},
                       {"params", {{"textDocument", {{"uri", uri}, {"version", k + 2}}},
                                   {"contentChanges", {{{"range", range}, {"text", edits[k % 2]}}}}}}});
  }
  session += framed({{"jsonrpc", "2.0"}, {"id", 2}, {"method", "shutdown"}}) + framed({{"jsonrpc", "2.0"}, {"method", "exit"}});
  for (auto _ : state) {
    std::istringstream input(session);
    std::ostringstream output;
    if (weldc::run_lsp(input, output, {WELDC_SOURCE_DIR "/stdlib"}) != 0) state.SkipWithError("weldc lsp failed");
    if (output.str().find("\"severity\":1") != std::string::npos) state.SkipWithError("the document has errors");
  }
  state.SetItemsProcessed(state.iterations() * (kEdits + 1));
}
void BM_LspDiagnosticsRoundTrip(benchmark::State& state) {
  const char* digits[2] = {"4", "3"};
  lsp_round_trip(state, kManifest, "depth = 3", digits);
}
BENCHMARK(BM_LspDiagnosticsRoundTrip)->Unit(benchmark::kMillisecond)->UseRealTime();
void BM_LspDiagnosticsRoundTripProgram(benchmark::State& state) {
  const char* letters[2] = {"X", "T"};
  lsp_round_trip(state, WELDC_SOURCE_DIR "/stdlib/programs/combined.weld", "// ", letters);
}
BENCHMARK(BM_LspDiagnosticsRoundTripProgram)->Unit(benchmark::kMillisecond)->UseRealTime();

// weldc lsp's outline (documentSymbol) and references on a block of `sections` sections (the
// example's lines again and again, each section renamed): a session that opens the document
// and asks ten times, against the anchor of the same session asking nothing (the open is a
// check of the block, whose diagnostics the server publishes). A request's cost is the
// difference over ten. The goal: linear, under 100 ms at 16 000 sections.
std::string big_block(int sections) {
  std::ifstream in(kManifest);
  std::string head, line;
  std::vector<std::string> lines;
  while (std::getline(in, line)) {
    if (line.starts_with("import ")) head += line + "\n";
    if (line.starts_with("  section ")) lines.push_back(line);
  }
  std::string text = head + "block BIG \"a big block\" {\n";
  for (int i = 0; i < sections; ++i) {
    const std::string& l = lines[static_cast<size_t>(i) % lines.size()];
    text += l.substr(0, 10) + "X" + std::to_string(i) + l.substr(10) + "\n";  // after "  section "
  }
  return text + "}\n";
}

void lsp_requests(benchmark::State& state, const std::string& method) {
  const int sections = static_cast<int>(state.range(0));
  const std::string text = big_block(sections);
  const std::string uri = "file://" WELDC_SOURCE_DIR "/examples/blocks/BIG.weld";
  std::string session = opening(uri, text);
  // The first section's type, where the section's line names it: `  section X0S45FG : vertical_fillet`.
  const size_t section_at = text.find("  section X0");
  const int line = static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(section_at), '\n'));
  const nlohmann::json at = {{"line", line}, {"character", 22}};
  const nlohmann::json on_id = {{"line", line}, {"character", 12}};  // the section's id: X0S45FG
  const int after_brace = static_cast<int>(text.find('{', section_at) - section_at + 1);
  const nlohmann::json whole_line = {{"start", {{"line", line}, {"character", 0}}}, {"end", {{"line", line + 1}, {"character", 0}}}};
  for (int k = 0; !method.empty() && k < 10; ++k) {
    nlohmann::json params = {{"textDocument", {{"uri", uri}}}};
    if (method == "textDocument/references") params.update({{"position", at}, {"context", {{"includeDeclaration", true}}}});
    if (method == "textDocument/hover" || method == "textDocument/definition" || method == "textDocument/documentHighlight" ||
        method == "textDocument/signatureHelp") {
      params["position"] = at;
    }
    if (method == "textDocument/completion") params["position"] = {{"line", line}, {"character", after_brace}};
    if (method == "textDocument/prepareRename") params["position"] = on_id;
    if (method == "textDocument/rename") params.update({{"position", on_id}, {"newName", "X0S45FGa"}});
    if (method == "textDocument/codeAction") params.update({{"range", whole_line}, {"context", {{"diagnostics", nlohmann::json::array()}}}});
    if (method == "textDocument/inlayHint") {
      params["range"] = {{"start", {{"line", 0}, {"character", 0}}}, {"end", {{"line", sections + 10}, {"character", 0}}}};
    }
    if (method == "workspace/symbol") params = {{"query", "S45"}};
    session += framed({{"jsonrpc", "2.0"}, {"id", 10 + k}, {"method", method}, {"params", params}});
  }
  session += framed({{"jsonrpc", "2.0"}, {"id", 2}, {"method", "shutdown"}}) + framed({{"jsonrpc", "2.0"}, {"method", "exit"}});
  size_t replied = 0;
  for (auto _ : state) {
    std::istringstream input(session);
    std::ostringstream output;
    if (weldc::run_lsp(input, output, {WELDC_SOURCE_DIR "/stdlib"}) != 0) state.SkipWithError("weldc lsp failed");
    if (output.str().find("\"error\":{") != std::string::npos) state.SkipWithError("a request was refused");
    replied = output.str().size();
  }
  state.counters["sections"] = sections;
  state.counters["reply_MB"] = static_cast<double>(replied) / 1e6;
}
void BM_LspOpenAnchor(benchmark::State& state) { lsp_requests(state, ""); }
BENCHMARK(BM_LspOpenAnchor)->Arg(248)->Arg(4000)->Arg(16000)->Unit(benchmark::kMillisecond)->UseRealTime();
// Every other request, ten times on the example block's 248 sections, against the anchor's 248
// and BM_CheckBlock (weldc check of the block) in the same run.
void BM_LspRequestTenTimes(benchmark::State& state, const char* method) { lsp_requests(state, method); }
BENCHMARK_CAPTURE(BM_LspRequestTenTimes, hover, "textDocument/hover")->Arg(248)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_LspRequestTenTimes, definition, "textDocument/definition")->Arg(248)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_LspRequestTenTimes, completion, "textDocument/completion")->Arg(248)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_LspRequestTenTimes, highlight, "textDocument/documentHighlight")->Arg(248)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_LspRequestTenTimes, folding, "textDocument/foldingRange")->Arg(248)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_LspRequestTenTimes, signature, "textDocument/signatureHelp")->Arg(248)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_LspRequestTenTimes, workspace_symbol, "workspace/symbol")->Arg(248)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_LspRequestTenTimes, prepare_rename, "textDocument/prepareRename")->Arg(248)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_LspRequestTenTimes, rename, "textDocument/rename")->Arg(248)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_LspRequestTenTimes, code_action, "textDocument/codeAction")->Arg(248)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_LspRequestTenTimes, semantic_tokens, "textDocument/semanticTokens/full")->Arg(248)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_LspRequestTenTimes, inlay_hints, "textDocument/inlayHint")->Arg(248)->Unit(benchmark::kMillisecond)->UseRealTime();
void BM_LspOutlineTenTimes(benchmark::State& state) { lsp_requests(state, "textDocument/documentSymbol"); }
BENCHMARK(BM_LspOutlineTenTimes)->Arg(4000)->Arg(16000)->Unit(benchmark::kMillisecond)->UseRealTime();
void BM_LspReferencesTenTimes(benchmark::State& state) { lsp_requests(state, "textDocument/references"); }
BENCHMARK(BM_LspReferencesTenTimes)->Arg(4000)->Arg(16000)->Unit(benchmark::kMillisecond)->UseRealTime();

// weldc fmt's work without the disk: files read once, then parsed and formatted each
// iteration; the example block (248 sections) alone, and every file of the standard library.
void format_files(benchmark::State& state, const std::vector<std::string>& files) {
  std::vector<std::string> texts;
  size_t bytes = 0;
  for (const std::string& f : files) {
    std::ifstream in(f);
    texts.emplace_back((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    bytes += texts.back().size();
  }
  for (auto _ : state) {
    weldc::SourceManager sources;
    weldc::Diagnostics diags;
    for (size_t i = 0; i < texts.size(); ++i) {
      const std::optional<std::string> out = weldc::format_source(sources, sources.add(files[i], texts[i]), diags);
      if (!out) state.SkipWithError("a file does not parse");
      benchmark::DoNotOptimize(out);
    }
  }
  state.counters["MB/s"] = benchmark::Counter(static_cast<double>(bytes) / 1e6, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["files"] = static_cast<double>(files.size());
}
// weldc calibrate --plan of 60 touches for B21P: the block compiled for mini6 (its 1 488
// postures), 2 500 candidate touches solved, the greedy choice, and what the plan, as many at
// random and a choice for O1 predict. One thread.
void BM_PlanTouches(benchmark::State& state) {
  for (auto _ : state) {
    weldc::Diagnostics diags;
    weldc::Workspace ws(diags, {WELDC_SOURCE_DIR "/stdlib"});
    const int manifest = ws.load(kManifest);
    const auto robot = weldc::robot_model(ws, "mini6");
    if (manifest < 0 || !robot) return state.SkipWithError("no manifest or robot");
    const auto plan = weldc::plan_calibration(ws, {manifest}, *robot, weldc::reference_jig(), 60, 0.05, 1);
    if (!plan || plan->touches.size() != 60) return state.SkipWithError("no plan");
    benchmark::DoNotOptimize(plan->predicted_mm);
  }
}
BENCHMARK(BM_PlanTouches)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_FormatBlock(benchmark::State& state) { format_files(state, {kManifest}); }
BENCHMARK(BM_FormatBlock)->Unit(benchmark::kMillisecond)->UseRealTime();
void BM_FormatStdlib(benchmark::State& state) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(WELDC_SOURCE_DIR "/stdlib")) {
    if (e.path().extension() == ".weld") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  format_files(state, files);
}
BENCHMARK(BM_FormatStdlib)->Unit(benchmark::kMillisecond)->UseRealTime();

// `weldc lint` of the whole standard library on the six robot systems of the example: every
// rule, the range rules compiling each program (its path simulated) at its type's corners and
// inside points on each system, and bisecting what fails; on 1 and 2 threads. Reports the range
// samples (sections compiled) per second.
void BM_LintStdlib(benchmark::State& state) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(WELDC_SOURCE_DIR "/stdlib/programs")) files.push_back(e.path().string());
  // B21P's carts (cart02 to cart06 beside the stdlib's cart01), not B22P's vendor arms: some
  // standard programs do not lint clean on those (docs/robots.md).
  for (const auto& e : fs::directory_iterator(WELDC_SOURCE_DIR "/examples/blocks/systems")) {
    if (e.path().filename().string().starts_with("cart")) files.push_back(e.path().string());
  }
  files.push_back(WELDC_SOURCE_DIR "/stdlib/robots/cart01.weld");
  std::sort(files.begin(), files.end());
  int compiled = 0;
  for (auto _ : state) {
    weldc::Diagnostics diags;
    weldc::Workspace ws(diags, {WELDC_SOURCE_DIR "/stdlib"});
    for (const std::string& f : files) ws.load(f);
    weldc::LintOptions options;
    options.range.threads = static_cast<int>(state.range(0));
    compiled = weldc::lint_programs(ws, options);
    if (diags.has_errors()) state.SkipWithError("the standard library does not lint clean");
  }
  state.counters["samples/s"] = benchmark::Counter(compiled, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["samples"] = compiled;
}
BENCHMARK(BM_LintStdlib)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CompileBlock(benchmark::State& state) {
  NullDisk disk;
  weldc::CompileOptions options;
  options.common.stdlib = {WELDC_SOURCE_DIR "/stdlib"};
  options.threads = static_cast<int>(state.range(0));
  options.disk = &disk;
  for (auto _ : state) {
    std::ostringstream out, err;
    if (weldc::run_compile({kManifest}, options, out, err) != 0) state.SkipWithError(err.str().c_str());
  }
  state.counters["sections/s"] = benchmark::Counter(kSections, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["IK/s"] = benchmark::Counter(static_cast<double>(disk.retargeted), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_CompileBlock)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// `weldc simulate` of the block: every job along its whole path, with collision checks and the
// placement tolerance. Sections the simulation refuses stop at their fault (the count is
// reported: `simulated` of 248).
void BM_SimulateBlock(benchmark::State& state) {
  weldc::CompileOptions options;
  options.common.stdlib = {WELDC_SOURCE_DIR "/stdlib"};
  options.common.format = weldc::OutputFormat::kJson;
  options.threads = static_cast<int>(state.range(0));
  double samples = 0, simulated = 0;
  for (auto _ : state) {
    std::ostringstream out, err;
    if (weldc::run_simulate({kManifest}, options, out, err) == 2) state.SkipWithError(err.str().c_str());
    samples = simulated = 0;
    const nlohmann::json report = nlohmann::json::parse(out.str());
    for (const auto& job : report["blocks"][0]["jobs"]) {
      if (job.contains("refused")) continue;
      samples += job["samples"].get<double>();
      ++simulated;
    }
  }
  state.counters["simulated"] = simulated;
  state.counters["samples/s"] = benchmark::Counter(samples, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["sections/s"] = benchmark::Counter(kSections, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_SimulateBlock)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// `weldc plan` of the block on its six systems, as a planner runs it: the first time, with its
// feasibility (1 476 compiles, each path simulated, twins once; each iteration's cache folder empty), and
// again, with what the last plan found remembered. The plan's finish time and its gap to the
// bound.
void production_plan(benchmark::State& state, bool remembered) {
  weldc::PlanOptions options;
  options.common.stdlib = {WELDC_SOURCE_DIR "/stdlib"};
  options.common.format = weldc::OutputFormat::kJson;
  options.threads = 2;
  const std::filesystem::path cache = std::filesystem::temp_directory_path() / ("weldc-plan-bench-" + std::to_string(getpid()));
  nlohmann::json report;
  auto run = [&] {
    std::ostringstream out, err;
    if (weldc::run_plan({kManifest}, options, out, err) != 0) state.SkipWithError(err.str().c_str());
    report = nlohmann::json::parse(out.str());
  };
  setenv("XDG_CACHE_HOME", cache.c_str(), 1);
  if (remembered) run();
  for (auto _ : state) {
    if (!remembered) {
      state.PauseTiming();
      std::filesystem::remove_all(cache / "weldc" / "plan");
      state.ResumeTiming();
    }
    run();
  }
  std::filesystem::remove_all(cache);
  state.counters["finish_s"] = report.value("finish_s", 0.0);
  state.counters["gap_%"] = 100 * report.value("gap", 0.0);
  state.counters["compiled"] = report["feasibility"].value("compiled", 0);
}
void BM_ProductionPlanBlock(benchmark::State& state) { production_plan(state, false); }
BENCHMARK(BM_ProductionPlanBlock)->Unit(benchmark::kMillisecond)->UseRealTime();
void BM_ProductionPlanBlockRemembered(benchmark::State& state) { production_plan(state, true); }
BENCHMARK(BM_ProductionPlanBlockRemembered)->Unit(benchmark::kMillisecond)->UseRealTime();

// The plan's search alone (longest first, then the local search) on twenty random blocks of
// 12 to 75 cells (50 to 300 sections) on 2 to 8 systems, some cells only some can weld.
void BM_ProductionPlanSearch(benchmark::State& state) {
  std::mt19937 rng(21);
  std::uniform_int_distribution<int> cells(50, 300), systems(2, 8);
  std::vector<weldc::plan::Problem> blocks;
  for (int b = 0; b < 20; ++b) blocks.push_back(weldc::plan::random_problem(rng, cells(rng) / 4, systems(rng), 4));
  double above = 0;
  for (auto _ : state) {
    above = 0;
    for (const weldc::plan::Problem& p : blocks) {
      const weldc::plan::Plan plan = weldc::plan::improved(p, weldc::plan::longest_first(p));
      above += plan.finish_s / weldc::plan::lower_bound(p) - 1;
    }
  }
  state.counters["blocks"] = 20;
  state.counters["mean_gap_%"] = 100 * above / 20;
}
BENCHMARK(BM_ProductionPlanSearch)->Unit(benchmark::kMillisecond)->UseRealTime();

// `weldc plan -j 2` of the planning test's twenty random blocks (50 to 300 sections, cells
// copied from B21P's, on 2 to 8 of the example's systems), each with its feasibility (nothing
// remembered; a section identical to another but for its id compiled once a system).
void BM_ProductionPlanRandomBlocks(benchmark::State& state) {
  const std::filesystem::path examples = WELDC_SOURCE_DIR "/examples/blocks";
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("weldc-plan-random-bench-" + std::to_string(getpid()));
  const std::vector<weldc::plan::ExampleCell> pool = weldc::plan::random_block_pool(examples);
  std::vector<std::pair<weldc::plan::RandomBlock, std::string>> blocks;
  for (int b = 0; b < 20; ++b) {
    weldc::plan::RandomBlock block = weldc::plan::numbered_random_block(b, pool);
    std::filesystem::create_directories(dir / block.name);
    const std::string manifest = weldc::plan::write_random_block(dir / block.name, examples, block).string();
    blocks.emplace_back(std::move(block), manifest);
  }
  setenv("XDG_CACHE_HOME", (dir / "cache").c_str(), 1);
  double sections = 0, compiled = 0, twins = 0, gap = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::filesystem::remove_all(dir / "cache");
    state.ResumeTiming();
    sections = compiled = twins = gap = 0;
    for (const auto& [block, manifest] : blocks) {
      weldc::PlanOptions options;
      options.common.stdlib = {WELDC_SOURCE_DIR "/stdlib"};
      options.common.format = weldc::OutputFormat::kJson;
      options.systems = block.systems;
      options.threads = 2;
      std::ostringstream out, err;
      if (weldc::run_plan({manifest}, options, out, err) != 0) state.SkipWithError(err.str().c_str());
      const nlohmann::json report = nlohmann::json::parse(out.str());
      sections += block.sections;
      compiled += report["feasibility"].value("compiled", 0);
      twins += report["feasibility"].value("twins", 0);
      gap += report.value("gap", 0.0);
    }
  }
  std::filesystem::remove_all(dir);
  state.counters["sections"] = sections;
  state.counters["compiled"] = compiled;
  state.counters["twins"] = twins;
  state.counters["mean_gap_%"] = 100 * gap / 20;
}
BENCHMARK(BM_ProductionPlanRandomBlocks)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
