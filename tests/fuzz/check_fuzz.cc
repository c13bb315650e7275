// libFuzzer target: any bytes through the parser and the checker, as `weldc check` would
// see them in a file; and whatever checks clean through `weldc compile` with every target,
// since what check accepts must never crash compile; and whatever parses through `weldc fmt`,
// whose text must parse again and format to itself. Built by tests/fuzz/run with clang's
// -fsanitize=fuzzer,address,undefined.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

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

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  format_twice(std::string(reinterpret_cast<const char*>(data), size));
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
    // Not the path simulation: under the fuzzer's sanitizers it takes seconds a section, past
    // the fuzzer's timeout for a block of two. What it is given is the job the compile makes,
    // which the tests simulate (under the sanitizers too).
    compile.simulate = false;
    compile.targets = weldc::backend_names();
    compile.disk = &disk;
    const int compiled = weldc::run_compile({path}, compile, out, err);
    if (compiled < 0 || compiled > 2) __builtin_trap();
    // An internal error is a crash caught: the fuzzer must see it as one.
    if (err.str().find("[E0711]") != std::string::npos) __builtin_trap();
  }
  return 0;
}
