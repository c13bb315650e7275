#include "compiler/driver/output.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <utility>
#include <system_error>

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <stdio.h>  // renameat2
#include <sys/file.h>
#include <unistd.h>

#include <fmt/format.h>

namespace weldc {

namespace fs = std::filesystem;

namespace {

bool failed(const std::error_code& ec, std::string_view what, const fs::path& path, std::string* error) {
  if (!ec) return false;
  *error = fmt::format("cannot {} '{}': {}", what, path.string(), ec.message());
  return true;
}

}  // namespace

bool RealDisk::make_dirs(const fs::path& dir, std::string* error) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  return !failed(ec, "create folder", dir, error);
}

bool RealDisk::write_file(const fs::path& path, const std::string& contents, std::string* error) {
  // POSIX calls, so that the reason is the errno of the call that failed (a stream's close may
  // overwrite it, and "cannot write: Success" helps nobody).
  auto fail = [&](int code) {
    *error = fmt::format("cannot write '{}': {}", path.string(), std::strerror(code));
    return false;
  };
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return fail(errno);
  for (size_t done = 0; done < contents.size();) {
    const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int code = errno;
      ::close(fd);
      return fail(code);
    }
    done += static_cast<size_t>(n);
  }
  if (::close(fd) != 0) return fail(errno);
  return true;
}

std::optional<std::string> RealDisk::read_file(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  std::string contents;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      ::close(fd);
      return std::nullopt;
    }
    if (n == 0) break;
    contents.append(buffer, static_cast<size_t>(n));
  }
  ::close(fd);
  return contents;
}

namespace {

// Adds to `entries` one for each thing in the open folder `fd` (closed here) and, within each
// folder in it, for each of its own: one stat a thing, by its name in its folder.
bool describe_entries(int fd, const std::string& prefix, std::vector<std::string>& entries) {
  DIR* dir = ::fdopendir(fd);
  if (dir == nullptr) {
    ::close(fd);
    return false;
  }
  bool ok = true;
  while (const dirent* e = ::readdir(dir)) {
    const std::string_view name = e->d_name;
    if (name == "." || name == "..") continue;
    struct stat st {};
    if (::fstatat(::dirfd(dir), e->d_name, &st, AT_SYMLINK_NOFOLLOW) != 0) {
      ok = false;
      break;
    }
    const std::string path = prefix + e->d_name;
    // The name, a NUL (no name holds one), then the numbers as they are: compared, not read.
    const int64_t numbers[] = {st.st_mode,        st.st_size,         static_cast<int64_t>(st.st_ino),
                               st.st_mtim.tv_sec, st.st_mtim.tv_nsec, st.st_ctim.tv_sec,
                               st.st_ctim.tv_nsec};
    std::string& entry = entries.emplace_back(path);
    entry += '\0';
    entry.append(reinterpret_cast<const char*>(numbers), sizeof numbers);
    if (S_ISDIR(st.st_mode)) {
      const int sub = ::openat(::dirfd(dir), e->d_name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
      if (sub < 0 || !describe_entries(sub, path + "/", entries)) {
        ok = false;
        break;
      }
    }
  }
  ::closedir(dir);
  return ok;
}

}  // namespace

std::optional<std::string> RealDisk::describe_folder(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  std::vector<std::string> entries;
  if (fd < 0 || !describe_entries(fd, "", entries)) return std::nullopt;
  std::sort(entries.begin(), entries.end());  // the order readdir gives may change
  std::string description;
  for (const std::string& e : entries) description += e;  // each of a known length after its NUL
  return description;
}

namespace {

// fsync or syncfs of what `path` names, its errno the reason when it fails (a full disk may
// only say so here, when the file system allocates what was written).
bool synced(const fs::path& path, bool whole_file_system, std::string* error) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  int result = fd < 0 ? -1 : whole_file_system ? ::syncfs(fd) : ::fsync(fd);
  const int code = errno;
  if (fd >= 0) ::close(fd);
  if (result == 0) return true;
  *error = fmt::format("cannot make '{}' durable: {}", path.string(), std::strerror(code));
  return false;
}

}  // namespace

bool RealDisk::sync(const fs::path& path, std::string* error) { return synced(path, false, error); }

bool RealDisk::sync_file_system(const fs::path& path, std::string* error) { return synced(path, true, error); }

bool RealDisk::rename(const fs::path& from, const fs::path& to, std::string* error) {
  std::error_code ec;
  fs::rename(from, to, ec);
  return !failed(ec, "rename", from, error);
}

bool RealDisk::link(const fs::path& from, const fs::path& to, std::string* error) {
  struct stat st {};
  if (::lstat(from.c_str(), &st) != 0 || !S_ISREG(st.st_mode) || st.st_nlink != 1) {
    *error = fmt::format("'{}' is not a file of its own", from.string());
    return false;
  }
  std::error_code ec;
  fs::create_hard_link(from, to, ec);
  return !failed(ec, "link", to, error);
}

Disk::Exchange RealDisk::exchange(const fs::path& a, const fs::path& b, std::string* error) {
  if (::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0) return Exchange::kDone;
  // A file system without the exchange (some network and older ones) says so with one of these.
  if (errno == EINVAL || errno == ENOSYS || errno == ENOTSUP) return Exchange::kUnsupported;
  *error = fmt::format("cannot swap '{}' and '{}': {}", a.string(), b.string(), std::strerror(errno));
  return Exchange::kFailed;
}

bool RealDisk::remove_all(const fs::path& path, std::string* error) {
  std::error_code ec;
  fs::remove_all(path, ec);
  return !failed(ec, "remove", path, error);
}

bool RealDisk::exists(const fs::path& path) {
  std::error_code ec;
  return fs::exists(fs::symlink_status(path, ec));
}

bool RealDisk::holds_other_than_a_file(const fs::path& path) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(path, ec);
  return fs::exists(status) && !fs::is_regular_file(status);
}

namespace {

// flock(2) on the folder itself: no lock file to leave behind, and released by the kernel
// when the process ends, however it ends.
class FolderLock : public Disk::Hold {
 public:
  explicit FolderLock(int fd) : fd_(fd) {}
  ~FolderLock() override { ::close(fd_); }

 private:
  int fd_;
};

}  // namespace

std::unique_ptr<Disk::Hold> RealDisk::hold_folder(const fs::path& dir, const std::function<void()>& waiting,
                                                  std::string* error) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  auto fail = [&](std::string_view what) -> std::unique_ptr<Hold> {
    *error = fmt::format("cannot {} '{}': {}", what, dir.string(), std::strerror(errno));
    if (fd >= 0) ::close(fd);
    return nullptr;
  };
  if (fd < 0) return fail("open the output folder");
  if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return std::make_unique<FolderLock>(fd);
  if (errno != EWOULDBLOCK) return fail("lock the output folder");
  if (waiting) waiting();
  int result;
  do {
    result = ::flock(fd, LOCK_EX);
  } while (result != 0 && errno == EINTR);
  if (result != 0) return fail("lock the output folder");
  return std::make_unique<FolderLock>(fd);
}

bool write_file_atomically(Disk& disk, const fs::path& path, const std::string& contents, std::string* error) {
  if (disk.holds_other_than_a_file(path)) {
    *error = fmt::format("cannot write '{}': it is not a regular file (a folder, a device, a pipe or a symlink), "
                         "which weldc does not replace", path.string());
    return false;
  }
  // Beside the target, so that the rename stays on one file system; named after this process
  // so that two runs, or a user's own `X.tmp`, are never written over.
  static std::atomic<unsigned> serial{0};
  fs::path temporary;
  do {
    temporary = fmt::format("{}.weldc-{}-{}.tmp", path.string(), ::getpid(), serial++);
  } while (disk.exists(temporary));
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (disk.write_file(temporary, contents, error) && disk.sync(temporary, error) && disk.rename(temporary, path, error)) {
    return disk.sync(folder, error);
  }
  std::string ignored;
  disk.remove_all(temporary, &ignored);
  return false;
}

std::string staged_folder_name(const std::string& folder, int n) {
  return n == 0 ? "." + folder + ".new" : fmt::format(".{}.new-{}", folder, n);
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
  // Left-overs of runs that were killed, or whose old folder could not be removed. One that
  // cannot be removed now is said, and skipped: it must not stop every later run.
  auto clear = [&](const fs::path& leftover) {
    if (!disk.exists(leftover)) return true;
    std::string why;
    if (disk.remove_all(leftover, &why)) return true;
    notes->warnings.push_back(fmt::format("{}; it is left from an earlier run: remove it by hand", why));
    return false;
  };
  clear(previous);
  fs::path staged;
  for (int n = 0; n < kStagedFolders && staged.empty(); ++n) {
    const fs::path name = parent / staged_folder_name(folder, n);
    if (clear(name)) staged = name;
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
