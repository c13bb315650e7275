// Writing a block's output all at once: the new folder is written beside the
// old one under a hidden name and swapped in by one atomic exchange, so a reader (or a run
// killed at any moment) sees the old output or the new, never a partial file, and nothing
// stale from an earlier run survives.
#pragma once

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "compiler/build/disk.h"

namespace weldc {

// The hidden names a block's new folder is written under: `.B.new`, then `.B.new-1` ...
// `.B.new-9` where earlier runs left ones that cannot be removed.
inline constexpr int kStagedFolders = 10;
std::string staged_folder_name(const std::string& folder, int n);
// The first of them, which the file system must take for the folder to be written (the others
// are needed only where earlier runs left hidden folders that cannot be removed).
inline std::string first_staged_folder_name(const std::string& folder) { return staged_folder_name(folder, 0); }

// What replace_folder did besides its job: left-overs it could not remove (the output is
// right all the same), or an earlier run's half-done swap it undid. Sentences, for warnings.
struct ReplaceNotes {
  std::vector<std::string> warnings;
};

// Makes `parent/folder` hold exactly `files` (paths relative to it, '/'-separated), durably
// once it returns true: the new folder is written and synced (one syncfs) before it is
// swapped in, and `parent` synced after. Those of `files` named in `unchanged` are known to be
// in the folder already as they are: they are linked into the new folder rather than written
// again (written where Disk::link will not), which spares writing them and, for the old
// folder's removal, freeing them. On failure the folder is as it was before, and
// *error says what failed. The caller holds
// `parent` (hold_folder) so that no other run writes the same hidden names meanwhile.
// It is stage_folder then put_in_place, for one folder.
bool replace_folder(Disk& disk, const std::filesystem::path& parent, const std::string& folder,
                    const std::map<std::string, std::string>& files, std::string* error, ReplaceNotes* notes,
                    const std::set<std::string>& unchanged = {});

// Removes what runs that were killed, or whose old folder could not be removed, left beside
// `parent/folder`: its hidden `.folder.old` and `.folder.new*`. Where `parent/folder` itself
// is missing, call stage_folder instead: a `.folder.old` may then be its only output. One that
// cannot be removed is said in `notes`.
void clear_leftovers(Disk& disk, const std::filesystem::path& parent, const std::string& folder, ReplaceNotes* notes);

// A block's new folder written under its hidden name: not yet durable, not yet in place.
struct StagedFolder {
  std::filesystem::path parent;
  std::string folder;
  std::filesystem::path staged;
  std::filesystem::path old_output;  // once swapped in: where the old folder went
};

// replace_folder's first half: left-overs of earlier runs cleared, the files written under
// the hidden name. None, with *error, if that fails; then nothing is left of it.
std::optional<StagedFolder> stage_folder(Disk& disk, const std::filesystem::path& parent, const std::string& folder,
                                        const std::map<std::string, std::string>& files, std::string* error,
                                        ReplaceNotes* notes, const std::set<std::string>& unchanged = {});

// What became of a staged folder: in place (`written`, durable) or not, and why.
struct PlacedFolder {
  bool written = false;
  std::string error;                  // not written: why; its old folder is as it was
  std::vector<std::string> warnings;  // written, but: a folder left, durability in doubt
};

// replace_folder's second half, for any number of staged folders on one file system at once:
// one sync of the file system makes all of them durable, then each is swapped in, each parent
// synced once, and the old folders removed. A failed sync fails every one (each removed).
std::vector<PlacedFolder> put_in_place(Disk& disk, std::vector<StagedFolder> staged);

// Puts staged folders in place from a thread of its own, all those waiting at once
// (put_in_place), so that a compile goes on with its next blocks while the disk syncs, and a
// ship's blocks share their syncs. Each folder's `placed` is called on that thread once it
// is in place or refused; wait() returns when every folder given has been.
//
// A sync of the file system commits its journal, and every file being created meanwhile
// waits for it: given a folder, the committer gathers for up to `gather` (or until
// kGatherFolders wait) before it syncs. wait() ends the gathering at once.
class FolderCommitter {
 public:
  using Placed = std::function<void(PlacedFolder)>;
  // Measured on the ship (380 blocks to disk, two threads): with no gathering (337 syncs)
  // it took 8-12 % longer than with 200 ms (25 syncs); 50 ms (71) and 500 ms were between.
  static constexpr std::chrono::milliseconds kGather{200};
  static constexpr size_t kGatherFolders = 64;
  explicit FolderCommitter(Disk& disk, std::chrono::milliseconds gather = kGather);
  ~FolderCommitter();  // after what is waiting is done
  FolderCommitter(const FolderCommitter&) = delete;
  FolderCommitter& operator=(const FolderCommitter&) = delete;
  void commit(StagedFolder staged, Placed placed);
  void wait();

 private:
  struct Waiting {
    StagedFolder staged;
    Placed placed;
  };
  void run();

  Disk& disk_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Waiting> waiting_;
  size_t given_ = 0, done_ = 0;
  const std::chrono::milliseconds gather_;
  bool stopping_ = false;
  bool finishing_ = false;  // wait() was called: nothing more is coming
  std::thread thread_;  // last: started once the rest is ready
};

}  // namespace weldc
