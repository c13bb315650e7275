// The build's second stage: each section of a block compiled into its job and the files of
// every target (or reused from the old output where its inputs have not changed), on any
// thread, whatever goes wrong staying in that section.
#pragma once

#include <string>
#include <vector>

#include "compiler/backends/backend.h"
#include "compiler/build/build_cache.h"
#include "compiler/build/work.h"

namespace weldc {

// Compiles one resolved section and emits it for every target, or reuses what the old output
// kept of it; a target that refuses it leaves the section with no files at all. An exception
// (a bug in weldc) becomes the section's error (E0711), and the other sections go on.
// `block_folder`: the block's folder in the output folder, where a reused section's files are.
void compile_or_reuse(Work& w, const std::vector<const Backend*>& targets, const Incremental* incremental,
                      const std::string& block_folder);

// The block's reused sections whose entries of the old index.json (read by `read`) are not as
// their records say, compiled after all. `keep_jobs`: whether their jobs are kept (for a view).
void compile_stale_reuses(BlockWork& bw, const std::vector<const Backend*>& targets, const Incremental& incremental,
                          const std::string& block_folder, const ReadOld& read, bool keep_jobs);

}  // namespace weldc
