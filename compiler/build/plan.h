// The build's first stage: which blocks and sections a run builds, in what order, and what
// the old block list lets it pass over unread.
#pragma once

#include <mutex>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "compiler/backends/backend.h"
#include "compiler/build/names.h"
#include "compiler/build/options.h"
#include "compiler/build/remember.h"
#include "compiler/build/resources.h"
#include "compiler/build/work.h"
#include "compiler/front/workspace.h"

namespace weldc {

// The back-ends `names` names, each once; none after a usage error printed to `err` (an unknown
// target, or two variants of one format, which would write the same files).
std::optional<std::vector<const Backend*>> targets_named(const std::vector<std::string>& names, std::ostream& err);

// Every option that changes what a section compiles to, spelt out for its key.
std::string options_key(const CompileOptions& options, const std::vector<const Backend*>& targets);

// What the files given hold: manifests at all (blocks parsed, or passed over unread), and
// whether some were passed over. The parsed blocks that cannot be built are dropped from
// `resources.blocks`, each said: a table's columns or units wrong, two blocks sharing a
// folder; no manifest at all is an error (E0401).
struct Manifests {
  bool any = false;
  bool passed_over = false;
};
Manifests check_manifests(Workspace& ws, Diagnostics& diags, const std::vector<int>& given, Resources& resources,
                          bool strict);

// Drops the blocks whose folder's hidden name (the name it is staged under) would be longer
// than a file name can be where the output goes, each said (E0714).
void drop_blocks_too_long_to_stage(Diagnostics& diags, std::vector<const ast::Block*>& blocks, const NameLimits& limits);

// The blocks of the files given, in the order the files have them: those parsed and those
// passed over.
std::vector<BlockWork> blocks_in_order(const Workspace& ws, const std::vector<int>& given,
                                       const std::vector<const ast::Block*>& parsed);

// Whether the blocks passed over unread can be, now that the rest is parsed: the run's other
// inputs as when they were listed, no two blocks of the files sharing a folder, and every
// passed-over block's folder as it was written. Each one's folder hash is noted.
bool passed_over_rightly(const Workspace& ws, const std::vector<int>& given, const BlockList& listed,
                         const std::string& run, std::vector<BlockWork>& blocks, Disk& disk, const std::string& out_dir,
                         int threads);

// The sections of a block (all, or the one `only` names), each resolved or with the reason it
// cannot be.
std::vector<Work> resolve_block(const ast::Block& block, Resources& resources, const std::string& only);

// Counts the sections of every block, in manifest order: a parsed block's by resolving them
// (which fills the shared caches serially, for the same messages in the same order on any
// thread count, and drops them again: a ship's sections are never all in memory); a block
// passed over as the list has it, all compiled and its folder as it is. Returns the total,
// and in `passed_over` those of the blocks passed over.
size_t count_sections(std::vector<BlockWork>& blocks, Resources& resources, const BlockList* listed,
                      const std::string& only, size_t* passed_over);

// A block's sections resolved again from the caches (under `resolving`: the caches are
// shared), with their keys and what the old output's cache file says of them.
void prepare_block(BlockWork& bw, Resources& resources, std::mutex& resolving, const CompileOptions& options,
                   const Incremental* incremental, Disk& disk);

}  // namespace weldc
