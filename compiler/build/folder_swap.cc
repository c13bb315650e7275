#include "compiler/build/folder_swap.h"

#include <algorithm>
#include <system_error>
#include <utility>

#include <fmt/format.h>

namespace weldc {

namespace fs = std::filesystem;

std::string staged_folder_name(const std::string& folder, int n) {
  return n == 0 ? "." + folder + ".new" : fmt::format(".{}.new-{}", folder, n);
}

void clear_leftovers(Disk& disk, const fs::path& parent, const std::string& folder, ReplaceNotes* notes) {
  // One that cannot be removed now is said, and skipped: it must not stop every later run.
  auto clear = [&](const fs::path& leftover) {
    if (!disk.exists(leftover)) return;
    std::string why;
    if (disk.remove_all(leftover, &why)) return;
    notes->warnings.push_back(fmt::format("{}; it is left from an earlier run: remove it by hand", why));
  };
  clear(parent / ("." + folder + ".old"));
  for (int n = 0; n < kStagedFolders; ++n) clear(parent / staged_folder_name(folder, n));
}

std::optional<StagedFolder> stage_folder(Disk& disk, const fs::path& parent, const std::string& folder,
                                        const std::map<std::string, std::string>& files, std::string* error,
                                        ReplaceNotes* notes, const std::set<std::string>& unchanged) {
  const fs::path target = parent / folder;
  const fs::path previous = parent / ("." + folder + ".old");
  std::string ignored;
  // A swap of two renames (on a file system without the exchange, or by an earlier weldc) that was
  // stopped between them leaves no folder but the old one under its hidden name: put it back.
  if (!disk.exists(target) && disk.exists(previous)) {
    if (!disk.rename(previous, target, error)) return std::nullopt;
    notes->warnings.push_back(fmt::format("'{}' was missing and its earlier output was at '{}', left by a run stopped "
                                          "while swapping it: it is put back before being replaced",
                                          target.string(), previous.string()));
  }
  clear_leftovers(disk, parent, folder, notes);
  fs::path staged;
  for (int n = 0; n < kStagedFolders && staged.empty(); ++n) {
    const fs::path name = parent / staged_folder_name(folder, n);
    if (!disk.exists(name)) staged = name;
  }
  if (staged.empty()) {
    *error = fmt::format("ten hidden folders '.{}.new*' left from earlier runs cannot be removed", folder);
    return std::nullopt;
  }

  auto abandon = [&]() -> std::optional<StagedFolder> {
    disk.remove_all(staged, &ignored);
    return std::nullopt;
  };
  if (!disk.make_dirs(staged, error)) return abandon();
  std::set<fs::path> made = {staged};
  for (const auto& [name, contents] : files) {
    const fs::path path = staged / name;
    if (made.insert(path.parent_path()).second && !disk.make_dirs(path.parent_path(), error)) return abandon();
    std::string not_linked;
    if (unchanged.count(name) && disk.link(target / name, path, &not_linked)) continue;
    if (!disk.write_file(path, contents, error)) return abandon();
  }
  return StagedFolder{parent, folder, staged, {}};
}

namespace {

// Swaps a staged folder, already durable, in for its block's folder: one step where the file
// system has the exchange, two renames where not (a run stopped between them is undone by the
// next, in stage_folder). False, with *error, if the old folder is still in place.
bool swap_in(Disk& disk, StagedFolder& s, std::string* error) {
  const fs::path target = s.parent / s.folder;
  if (!disk.exists(target)) return disk.rename(s.staged, target, error);
  std::string ignored;
  switch (disk.exchange(s.staged, target, error)) {
    case Disk::Exchange::kDone:
      s.old_output = s.staged;  // the new folder took the old one's name and the old one the hidden name
      return true;
    case Disk::Exchange::kFailed:
      return false;
    case Disk::Exchange::kUnsupported:
      break;
  }
  const fs::path previous = s.parent / ("." + s.folder + ".old");
  if (!disk.rename(target, previous, error)) return false;
  if (!disk.rename(s.staged, target, error)) {
    disk.rename(previous, target, &ignored);
    return false;
  }
  s.old_output = previous;
  return true;
}

}  // namespace

std::vector<PlacedFolder> put_in_place(Disk& disk, std::vector<StagedFolder> staged) {
  std::vector<PlacedFolder> placed(staged.size());
  if (staged.empty()) return placed;
  std::string ignored;
  // Everything written, durable before it is swapped in: one call for all the folders, where
  // a sync per file would cost a disk flush per job.
  std::string error;
  if (!disk.sync_file_system(staged.front().staged, &error)) {
    for (size_t i = 0; i < staged.size(); ++i) {
      disk.remove_all(staged[i].staged, &ignored);
      placed[i].error = error;
    }
    return placed;
  }
  std::set<fs::path> parents;
  for (size_t i = 0; i < staged.size(); ++i) {
    placed[i].written = swap_in(disk, staged[i], &placed[i].error);
    if (placed[i].written) parents.insert(staged[i].parent);
    else disk.remove_all(staged[i].staged, &ignored);
  }
  // The swaps themselves durable: after a power cut the folders hold the new output. Once
  // swapped in, a failure here cannot be undone, only said.
  for (const fs::path& parent : parents) {
    std::string why;
    if (disk.sync(parent, &why)) continue;
    for (size_t i = 0; i < staged.size(); ++i) {
      if (placed[i].written && staged[i].parent == parent) {
        placed[i].warnings.push_back(fmt::format("the new output is in place, but may not survive a power cut: {}", why));
      }
    }
  }
  for (size_t i = 0; i < staged.size(); ++i) {
    std::string why;
    if (!placed[i].written || staged[i].old_output.empty() || disk.remove_all(staged[i].old_output, &why)) continue;
    placed[i].warnings.push_back(fmt::format("the new output is in place, but its old one is left at '{}': {}; "
                                             "remove it by hand", staged[i].old_output.string(), why));
  }
  return placed;
}

bool replace_folder(Disk& disk, const fs::path& parent, const std::string& folder,
                    const std::map<std::string, std::string>& files, std::string* error, ReplaceNotes* notes,
                    const std::set<std::string>& unchanged) {
  std::optional<StagedFolder> staged = stage_folder(disk, parent, folder, files, error, notes, unchanged);
  if (!staged) return false;
  std::vector<StagedFolder> one;
  one.push_back(std::move(*staged));
  PlacedFolder placed = std::move(put_in_place(disk, std::move(one)).front());
  notes->warnings.insert(notes->warnings.end(), placed.warnings.begin(), placed.warnings.end());
  if (!placed.written) *error = placed.error;
  return placed.written;
}

FolderCommitter::FolderCommitter(Disk& disk, std::chrono::milliseconds gather)
    : disk_(disk), gather_(gather), thread_([this] { run(); }) {}

FolderCommitter::~FolderCommitter() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void FolderCommitter::commit(StagedFolder staged, Placed placed) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    waiting_.push_back({std::move(staged), std::move(placed)});
    ++given_;
  }
  changed_.notify_all();
}

void FolderCommitter::wait() {
  std::unique_lock<std::mutex> lock(mutex_);
  finishing_ = true;
  changed_.notify_all();
  changed_.wait(lock, [&] { return done_ == given_; });
}

void FolderCommitter::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stopping_ || !waiting_.empty(); });
    if (waiting_.empty()) return;  // stopping, and nothing left to do
    changed_.wait_for(lock, gather_,
                      [&] { return stopping_ || finishing_ || waiting_.size() >= kGatherFolders; });
    std::vector<Waiting> batch;
    batch.swap(waiting_);
    lock.unlock();
    std::vector<StagedFolder> staged;
    for (Waiting& w : batch) staged.push_back(std::move(w.staged));
    std::vector<PlacedFolder> placed = put_in_place(disk_, std::move(staged));
    for (size_t i = 0; i < batch.size(); ++i) batch[i].placed(std::move(placed[i]));
    lock.lock();
    done_ += batch.size();
    changed_.notify_all();
  }
}

}  // namespace weldc
