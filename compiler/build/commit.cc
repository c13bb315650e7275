#include "compiler/build/commit.h"

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string_view>
#include <utility>

#include <fmt/format.h>

#include "compiler/build/remember.h"

namespace weldc {

bool folder_unchanged(BlockWork& bw, const ReadOld& read, Disk& disk, const std::filesystem::path& block_dir) {
  std::vector<std::string> order;
  bool all_reused = bw.old.has_value();
  // What the folder is to hold, and nothing else: a file added to it (an old job, a folder of
  // a robot system no longer in the block) has it written again.
  std::set<std::string> expected = {kBuildCacheFile};
  for (const Work& w : bw.work) {
    order.push_back(w.section->id.text);
    all_reused = all_reused && w.reused;
    bw.reused += w.reused ? 1 : 0;
    if (!w.reused || !w.output) continue;  // a refused section writes nothing
    const std::string robot = file_stem(w.section->robot.text);
    expected.insert(robot + "/");
    for (const SectionOutput::Target& t : w.output->targets) {
      for (const OutputFile& f : t.files) expected.insert(robot + "/" + f.name);
    }
  }
  if (!all_reused || order != bw.old->order || !block_files_intact(*bw.old, read)) return false;
  for (const auto& [name, hash] : bw.old->block_files.items()) {
    expected.insert(name);
    if (const size_t slash = name.rfind('/'); slash != std::string::npos) expected.insert(name.substr(0, slash + 1));
  }
  const std::optional<std::vector<std::string>> listed = disk.list_folder(block_dir);
  return listed && std::set<std::string>(listed->begin(), listed->end()) == expected;
}

void refuse_names_too_long(Work& w, const NameLimits& limits, const std::string& out_dir, const std::string& block) {
  auto refuse = [&](const std::string& why) {
    Diagnostic& d = w.diags.error(DiagId::E0714, w.section->id.span,
                                  fmt::format("section '{}' cannot be written: {}", shortened(w.section->id.text), why));
    d.notes.push_back("the other sections of the block are written");
    d.help = "give the section (or its robot system) a shorter name";
    w.job.reset();
    w.output.reset();
    w.record.reset();
    w.old_record.reset();
  };
  const std::string folder = file_stem(w.section->robot.text);
  if (folder.size() > limits.name) {
    return refuse(fmt::format("its robot system's folder '{}' is {} bytes long, and a file name here can be {} at most",
                              shortened(folder), folder.size(), limits.name));
  }
  const std::string staged = first_staged_folder_name(file_stem(block));
  const size_t base = out_dir.size() + 1 + staged.size() + 1 + folder.size() + 1;
  if (!w.output) return;
  for (const SectionOutput::Target& target : w.output->targets) {
    for (const OutputFile& f : target.files) {
      if (f.name.size() > limits.name) {
        return refuse(fmt::format("the name of its {} file '{}' is {} bytes long, and a file name here can be {} at most",
                                  target.target, shortened(f.name), f.name.size(), limits.name));
      }
      if (base + f.name.size() > limits.path) {
        return refuse(fmt::format("the path of its {} file is {} bytes long, and a path here can be {} at most",
                                  target.target, base + f.name.size(), limits.path));
      }
    }
  }
}

void add_cache_file(BlockFolder& folder, std::vector<Work>& work, const Seal& seal) {
  std::vector<std::string> records;
  for (Work& w : work) {
    if (w.record) records.push_back(std::move(*w.record));
    else if (w.reused && w.old_record) records.push_back(w.old_record->dump());
  }
  std::map<std::string, std::string_view> own;
  for (const std::string& name : folder.own) own[name] = folder.files.at(name);
  folder.files[kBuildCacheFile] = cache_file(records, own, seal);
}

void commit_block(BlockWork& bw, BlockFolder folder, Disk& disk, const std::string& out_dir, FolderCommitter& committer,
                  bool describe) {
  std::set<std::string> unchanged;  // the reused sections' job files, as read back
  for (const Work& w : bw.work) {
    if (!w.reused) continue;
    for (const SectionOutput::Target& t : w.output->targets) {
      for (const OutputFile& f : t.files) unchanged.insert(file_stem(w.section->robot.text) + "/" + f.name);
    }
  }
  const std::string name = file_stem(bw.block->name.text);
  std::optional<StagedFolder> staged = stage_folder(disk, out_dir, name, folder.files, &bw.error, &bw.output_notes, unchanged);
  if (!staged) return;
  const std::filesystem::path block_dir = std::filesystem::path(out_dir) / name;
  committer.commit(std::move(*staged), [&bw, &disk, describe, block_dir](PlacedFolder placed) {
    bw.written = placed.written;
    bw.error = std::move(placed.error);
    for (std::string& w : placed.warnings) bw.output_notes.warnings.push_back(std::move(w));
    if (bw.written && describe) bw.placed_folder_hash = folder_description_hash(disk, block_dir);
  });
}

}  // namespace weldc
