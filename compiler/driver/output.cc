#include "compiler/driver/output.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <system_error>

#include <fcntl.h>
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

bool RealDisk::rename(const fs::path& from, const fs::path& to, std::string* error) {
  std::error_code ec;
  fs::rename(from, to, ec);
  return !failed(ec, "rename", from, error);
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
  if (disk.write_file(temporary, contents, error) && disk.rename(temporary, path, error)) return true;
  std::string ignored;
  disk.remove_all(temporary, &ignored);
  return false;
}

bool replace_folder(Disk& disk, const fs::path& parent, const std::string& folder,
                    const std::map<std::string, std::string>& files, std::string* error) {
  const fs::path target = parent / folder;
  const fs::path staged = parent / ("." + folder + ".new");
  const fs::path previous = parent / ("." + folder + ".old");
  std::string ignored;
  // Leftovers of a run that was killed between two renames.
  if (disk.exists(staged) && !disk.remove_all(staged, error)) return false;
  if (disk.exists(previous) && !disk.remove_all(previous, error)) return false;

  auto abandon = [&] {
    disk.remove_all(staged, &ignored);
    return false;
  };
  if (!disk.make_dirs(staged, error)) return abandon();
  for (const auto& [name, contents] : files) {
    const fs::path path = staged / name;
    if (!disk.make_dirs(path.parent_path(), error) || !disk.write_file(path, contents, error)) return abandon();
  }
  const bool had_previous = disk.exists(target);
  if (had_previous && !disk.rename(target, previous, error)) return abandon();
  if (!disk.rename(staged, target, error)) {
    if (had_previous) disk.rename(previous, target, &ignored);
    return abandon();
  }
  if (had_previous) disk.remove_all(previous, &ignored);
  return true;
}

}  // namespace weldc
