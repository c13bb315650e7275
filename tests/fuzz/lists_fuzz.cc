// libFuzzer target: any bytes as the lists weldc reads back from an output folder (a block's
// cache file and the folder's block list, each sealed with this user's key as weldc seals
// them, so that the reading behind the seal is what is fuzzed; and a block's index.json, whose
// entries are found in the text): read, or refused as no list, never a crash (a list nested
// 200 000 deep once took the stack). Built by tests/fuzz/run.
#include <cstddef>
#include <cstdint>
#include <string>

#include "compiler/build/build_cache.h"
#include "compiler/build/seal.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const weldc::Seal& seal = *weldc::Seal::mine();
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::string sealed = seal.sealed(bytes);
  if (const auto old = weldc::read_cache_file(sealed, seal)) {
    for (const std::string& section : old->order) {
      if (!old->records.count(section)) __builtin_trap();  // every section read has its record
    }
  }
  (void)weldc::read_block_list(sealed, seal);
  (void)weldc::index_entries(bytes);
  return 0;
}
