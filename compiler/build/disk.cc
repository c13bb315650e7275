#include "compiler/build/disk.h"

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

#include "compiler/front/file_reader.h"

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

bool RealDisk::make_own_folder(const fs::path& dir, std::string* error) {
  if (::mkdir(dir.c_str(), 0755) == 0) return true;
  const int code = errno;
  struct stat st {};
  if (code == EEXIST && ::lstat(dir.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) return true;
  *error = code == EEXIST ? fmt::format("cannot write into '{}': it is not a folder of its own (a link, or a file), "
                                        "which weldc does not write through",
                                        dir.string())
                          : fmt::format("cannot create folder '{}': {}", dir.string(), std::strerror(code));
  return false;
}

bool RealDisk::write_file(const fs::path& path, const std::string& contents, std::string* error) {
  // POSIX calls, so that the reason is the errno of the call that failed (a stream's close may
  // overwrite it, and "cannot write: Success" helps nobody).
  auto fail = [&](int code) {
    *error = fmt::format("cannot write '{}': {}", path.string(), std::strerror(code));
    return false;
  };
  // Never through a link at `path`: one planted there (at a temporary file's name, say) would
  // have weldc write wherever it points.
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0644);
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
  // What weldc wrote into an output folder is a regular file of its own, never a link (one to
  // /dev/zero grew a run to 11.6 GB), and never larger than a block's output can be.
  FileReader::Result r = read_regular_file(path, kMaxOutputFileBytes, /*follow_links=*/false);
  if (r.status != FileReader::Status::kRead) return std::nullopt;
  return std::move(r.text);
}

namespace {

// Adds to `entries` one for each thing in the open folder `fd` (closed here) and, within each
// folder in it, for each of its own: one stat a thing, by its name in its folder. With
// `numbers`, each entry is its path, a NUL and its stat's numbers; without, its path alone (a
// folder's with a '/').
bool describe_entries(int fd, const std::string& prefix, std::vector<std::string>& entries, bool numbers = true) {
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
    std::string& entry = entries.emplace_back(path);
    if (numbers) {
      // The name, a NUL (no name holds one), then the numbers as they are: compared, not read.
      const int64_t stat_numbers[] = {st.st_mode,        st.st_size,         static_cast<int64_t>(st.st_ino),
                                      st.st_mtim.tv_sec, st.st_mtim.tv_nsec, st.st_ctim.tv_sec,
                                      st.st_ctim.tv_nsec};
      entry += '\0';
      entry.append(reinterpret_cast<const char*>(stat_numbers), sizeof stat_numbers);
    } else if (S_ISDIR(st.st_mode)) {
      entry += '/';
    }
    if (S_ISDIR(st.st_mode)) {
      const int sub = ::openat(::dirfd(dir), e->d_name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
      if (sub < 0 || !describe_entries(sub, path + "/", entries, numbers)) {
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

std::optional<std::vector<std::string>> RealDisk::list_folder(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  std::vector<std::string> entries;
  if (fd < 0 || !describe_entries(fd, "", entries, /*numbers=*/false)) return std::nullopt;
  std::sort(entries.begin(), entries.end());
  return entries;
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

}  // namespace weldc
