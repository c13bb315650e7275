#include "compiler/build/remember.h"

#include <utility>

#include "compiler/build/disk.h"
#include "compiler/build/names.h"
#include "compiler/front/parallel.h"

namespace weldc {
namespace {

// What the block list is to say: see remember_blocks.
BlockList block_list_after(const Workspace& ws, const std::string& run, const std::vector<BlockWork>& blocks,
                           const BlockList* listed, Disk& disk, const std::string& out_dir, int threads) {
  std::vector<std::optional<ListedBlock>> listing(blocks.size());
  parallel_for(blocks.size(), threads, [&](size_t i) {
    const BlockWork& bw = blocks[i];
    if (bw.skipped) {
      listing[i] = {listed->blocks.at(bw.name()).text, bw.sections, bw.folder_hash};
      return;
    }
    const SourceFile& file = ws.sources().file(bw.place().file);
    const bool clean = bw.written && bw.messages.empty() && bw.output_notes.warnings.empty() &&
                       bw.compiled == static_cast<int>(bw.sections);
    if (!clean || std::filesystem::path(file.path()).extension() == ".csv") return;
    // Left as it was (not placed by this run): described now.
    std::optional<std::string> folder = bw.placed_folder_hash;
    if (!folder) folder = folder_description_hash(disk, std::filesystem::path(out_dir) / file_stem(bw.name()));
    if (!folder) return;
    const Span span = bw.block->span;
    listing[i] = {content_hash(std::string_view(file.text()).substr(span.begin, span.end - span.begin)), bw.sections,
                  std::move(*folder)};
  });
  BlockList list{run, {}};
  for (size_t i = 0; i < blocks.size(); ++i) {
    if (listing[i]) list.blocks[blocks[i].name()] = std::move(*listing[i]);
  }
  return list;
}

}  // namespace

std::optional<OldBlockList> read_old_block_list(Disk& disk, const std::string& out_dir, const Seal& seal) {
  std::optional<std::string> text = disk.read_file(std::filesystem::path(out_dir) / kBlockListFile);
  if (!text) return std::nullopt;
  BlockList list = read_block_list(*text, seal).value_or(BlockList{});
  return OldBlockList{std::move(*text), std::move(list)};
}

std::optional<std::string> folder_description_hash(Disk& disk, const std::filesystem::path& dir) {
  const std::optional<std::string> described = disk.describe_folder(dir);
  if (!described) return std::nullopt;
  return content_hash(*described);
}

void remember_blocks(const Workspace& ws, const std::string& run, const std::vector<BlockWork>& blocks,
                     const OldBlockList* old_list, bool run_had_messages, Disk& disk, const std::string& out_dir,
                     int threads, const Seal& seal) {
  const std::filesystem::path path = std::filesystem::path(out_dir) / kBlockListFile;
  const BlockList list = run_had_messages ? BlockList{}
                                          : block_list_after(ws, run, blocks, old_list ? &old_list->list : nullptr, disk,
                                                             out_dir, threads);
  const std::string text = block_list_file(list, seal);
  std::string ignored;  // a list not written costs the next run its time, nothing else
  if (list.blocks.empty()) {
    if (old_list != nullptr) disk.remove_all(path, &ignored);
  } else if (old_list == nullptr || text != old_list->text) {
    write_file_atomically(disk, path, text, &ignored);
  }
}

}  // namespace weldc
