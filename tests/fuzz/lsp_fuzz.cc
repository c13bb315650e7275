// libFuzzer target: any bytes as what an editor sends `weldc lsp` on its standard input,
// after an `initialize` (so that every method is reached): the server answers or goes on,
// never crashes, never hangs, and ends when its input does. Its messages are read with the
// server's bounds on size and depth. Built by tests/fuzz/run.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "compiler/lsp/lsp.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string initialize = [] {
    const std::string body = R"({"jsonrpc":"2.0","id":0,"method":"initialize","params":{}})";
    return "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
  }();
  std::istringstream in(initialize + std::string(reinterpret_cast<const char*>(data), size));
  std::ostringstream out;
  const int code = weldc::run_lsp(in, out, {WELDC_SOURCE_DIR "/stdlib"});
  if (code != 0 && code != 1) __builtin_trap();
  return 0;
}
