// The build's last stage: the output folder's block list, which lets the next run pass over
// unread the blocks whose text, inputs and folders are as this run left them.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "compiler/build/build_cache.h"
#include "compiler/build/disk.h"
#include "compiler/build/work.h"
#include "compiler/front/workspace.h"

namespace weldc {

// The list of blocks an incremental compile may pass over unread, as the output folder has it.
struct OldBlockList {
  std::string text;  // the file, to write it again only when it changes
  BlockList list;
};

// The output folder's block list; none where there is none (a damaged one, or one not sealed
// with `seal`, reads as empty).
std::optional<OldBlockList> read_old_block_list(Disk& disk, const std::string& out_dir, const Seal& seal);

// The hash of a block folder's description, as the block list keeps it: none for a folder
// that cannot be described.
std::optional<std::string> folder_description_hash(Disk& disk, const std::filesystem::path& dir);

// Writes what the output folder's block list is to say after this run: the blocks passed over
// as they were, and each block written or left as it was whose sections all compiled without a
// message; none at all (the file removed) for a run with messages of its own, which a run that
// passes blocks over would not say again. A list not written costs the next run its time only.
void remember_blocks(const Workspace& ws, const std::string& run, const std::vector<BlockWork>& blocks,
                     const OldBlockList* old_list, bool run_had_messages, Disk& disk, const std::string& out_dir,
                     int threads, const Seal& seal);

}  // namespace weldc
