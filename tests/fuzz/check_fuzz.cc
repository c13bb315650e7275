// libFuzzer target: any bytes through the parser and the checker, as `weldc check` would
// see them in a file. Built by tests/fuzz/run with clang's -fsanitize=fuzzer,address,undefined.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "compiler/driver/commands.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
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
  }
  return 0;
}
