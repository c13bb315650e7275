// The build's third stage: what a block's folder holds besides its jobs, and what weldc
// simulate and view show of it. A section's entry of index.json is emitted on its own thread
// (section_output); the block's files once all its sections are done (block_files): the jobs
// by robot system, index.json, a summary per robot system and the block's summary.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "compiler/backends/backend.h"
#include "compiler/build/build_cache.h"
#include "compiler/build/names.h"
#include "compiler/build/work.h"
#include "compiler/lower/job.h"

namespace weldc {

// What a compiled section puts in its block's folder: its files per target, each with its
// entry of index.json, and its line of the summaries.
SectionOutput section_output(const job::Job& j, std::vector<std::pair<const Backend*, std::vector<OutputFile>>> files,
                             const std::vector<double>& written_deviation_mm);

// The files of one block's folder, by name, and which of them are the block's own rather than
// a section's.
struct BlockFolder {
  std::map<std::string, std::string> files;
  std::vector<std::string> own;  // index.json, a summary per robot system, the block's summary
};

// The files of one block: the jobs, index.json, a summary per robot system, and the block's
// summary: every robot system's total and the block's welding time. The sections' job files
// are moved out of their outputs, which nothing reads after: a block's jobs are megabytes.
// A robot system whose folder's name is longer than `limits` allow, or is another system's
// but for case (its sections refused), has no folder: the block's summary counts its refusals.
BlockFolder block_files(const ast::Block& block, std::vector<Work>& work, const NameLimits& limits);

// The page of a block's sections as far as each got (--view).
std::string block_view(const ast::Block& block, const std::vector<Work>& work);

// weldc simulate's report of a block: per section, what its simulation found, or that it was
// refused (the diagnostics say why); and the same as text.
Json simulation_report(const ast::Block& block, const std::vector<Work>& work);
std::string simulation_text(const Json& report);

}  // namespace weldc
