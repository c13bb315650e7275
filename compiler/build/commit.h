// The build's fourth stage: a block's files into its output folder, all at once (staged under
// a hidden name, swapped in, made durable by the committer's shared sync), or left as they are
// where the old output is already what this run would write.
#pragma once

#include <string>
#include <vector>

#include "compiler/backends/backend.h"
#include "compiler/build/emit.h"
#include "compiler/build/folder_swap.h"
#include "compiler/build/names.h"
#include "compiler/build/work.h"

namespace weldc {

// Whether the block's folder `block_dir` is already what this run would write: every section
// reused, in the same order, the block's own files as the old build wrote them, and no other
// file or folder in it. Counts the reused sections into `bw.reused`.
bool folder_unchanged(BlockWork& bw, const ReadOld& read, Disk& disk, const std::filesystem::path& block_dir);

// Where a section's files are written: its robot system's folder and each file's name must
// fit the file system, or the block's write fails as a whole; so the section is refused (E0714).
void refuse_names_too_long(Work& w, const NameLimits& limits, const std::string& out_dir, const std::string& block);

// The block's cache file among its files (an incremental build): a record per section, and
// the hashes of the block's own files, sealed.
void add_cache_file(BlockFolder& folder, std::vector<Work>& work, const Seal& seal);

// Stages the block's folder and hands it to the committer, which puts it in place and says so
// in `bw` (written, or why not; with `describe`, its description's hash for the block list).
// The reused sections' job files are linked from the old folder, not written again.
void commit_block(BlockWork& bw, BlockFolder folder, Disk& disk, const std::string& out_dir, FolderCommitter& committer,
                  bool describe);

}  // namespace weldc
