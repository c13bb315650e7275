// libFuzzer target: any bytes through the parser and the checker, as `weldc check` would
// see them in a file; and whatever checks clean through `weldc compile` with every target and
// its paths simulated (where that is bounded), since what check accepts must never crash
// compile; and whatever parses through `weldc fmt`, whose text must parse again and format to
// itself. Built by tests/fuzz/run with clang's
// -fsanitize=fuzzer,address,undefined.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "compiler/backends/backend.h"
#include "compiler/driver/commands.h"
#include "compiler/build/build.h"
#include "compiler/front/format.h"

namespace {

// weldc fmt on the bytes, if they parse: its text parses and is its own format.
void format_twice(const std::string& text) {
  weldc::SourceManager sources;
  weldc::Diagnostics diags;
  const std::optional<std::string> once = weldc::format_source(sources, sources.add("fuzz.weld", text), diags);
  if (!once) return;
  const std::optional<std::string> twice = weldc::format_source(sources, sources.add("fuzz.weld", *once), diags);
  if (!twice || *twice != *once) __builtin_trap();
}

size_t occurrences(const std::string& text, const std::string& word) {
  size_t n = 0;
  for (size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + word.size())) ++n;
  return n;
}

// Every back-end but one variant of each format (two, tp and tp:r30ib, would write the same
// files: a usage error), which one by the input's size.
std::vector<std::string> one_variant_of_each_format(size_t size) {
  std::map<std::string, std::vector<std::string>> variants;
  for (const std::string& name : weldc::backend_names()) variants[name.substr(0, name.find(':'))].push_back(name);
  std::vector<std::string> out;
  for (const auto& [format, names] : variants) out.push_back(names[size % names.size()]);
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  format_twice(text);
  // Through real files, so that reading, UTF-8 checks, imports and all are exercised; the
  // same bytes as a weld file and as a CSV manifest.
  static const std::string stem =
      (std::filesystem::temp_directory_path() / ("weldc-fuzz-" + std::to_string(::getpid()))).string();
  for (const char* extension : {".weld", ".csv"}) {
    const std::string path = stem + extension;
    std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), size);
    weldc::CommonOptions options;
    std::ostringstream out, err;
    const int code = weldc::run_check({path}, options, out, err);
    if (code != 0 && code != 1) __builtin_trap();  // a file is never a usage error
    if (code != 0) continue;
    static weldc::DiscardingDisk disk;
    weldc::CompileOptions compile;
    compile.threads = 1;
    // The path simulation too, where the input's work is bounded well within the fuzzer's
    // timeout: a section's simulation is some 30 ms under the sanitizers, but a move's samples
    // grow with its weave (up to the 10 000 periods the simulator follows, 0.2 s here) and a
    // job's with its moves. At most four sections and four weaving moves of the input's own
    // (the standard library's weave at their real speeds): under 4 s.
    compile.simulate = occurrences(text, "section") <= 4 && occurrences(text, "weave") <= 4;
    compile.targets = one_variant_of_each_format(size);
    compile.disk = &disk;
    const int compiled = weldc::run_compile({path}, compile, out, err);
    // Never a usage error either: the options are the harness's own.
    if (compiled < 0 || compiled > 1) __builtin_trap();
    // An internal error is a crash caught: the fuzzer must see it as one.
    if (err.str().find("[E0711]") != std::string::npos) __builtin_trap();
  }
  return 0;
}
