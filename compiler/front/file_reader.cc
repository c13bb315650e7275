#include "compiler/front/file_reader.h"

#include <algorithm>
#include <cerrno>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace weldc {

namespace fs = std::filesystem;
using Result = FileReader::Result;
using Status = FileReader::Status;

FileReader::Result read_regular_file(const fs::path& path, std::uintmax_t max_bytes, bool follow_links) {
  Result r;
  // Non-blocking, so that opening a pipe nobody writes returns at once; fstat then says what
  // was opened, with no gap for the path to change between a check and the read.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | (follow_links ? 0 : O_NOFOLLOW));
  if (fd < 0) {
    r.status = errno == ENOENT || errno == ENOTDIR ? Status::kMissing : errno == ELOOP ? Status::kNotRegular
                                                                                      : Status::kUnreadable;
    return r;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    ::close(fd);
    r.status = Status::kUnreadable;
    return r;
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    r.status = S_ISDIR(st.st_mode) ? Status::kDirectory : Status::kNotRegular;
    return r;
  }
  r.size = static_cast<std::uintmax_t>(st.st_size);
  if (r.size > max_bytes) {
    ::close(fd);
    r.status = Status::kTooLarge;
    return r;
  }
  // To one byte past the limit and no further: a file may grow while it is read.
  std::string text;
  text.reserve(r.size);
  char buffer[1 << 16];
  for (;;) {
    const size_t want = static_cast<size_t>(std::min<std::uintmax_t>(sizeof buffer, max_bytes + 1 - text.size()));
    const ssize_t n = ::read(fd, buffer, want);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      ::close(fd);
      r.status = Status::kUnreadable;
      return r;
    }
    if (n == 0) break;
    text.append(buffer, static_cast<size_t>(n));
    if (text.size() > max_bytes) {
      ::close(fd);
      r.status = Status::kTooLarge;
      r.size = text.size();
      return r;
    }
  }
  ::close(fd);
  r.status = Status::kRead;
  r.text = std::move(text);
  return r;
}

FileReader::Result RealFileReader::read(const fs::path& path, std::uintmax_t max_bytes) {
  return read_regular_file(path, max_bytes);
}

bool RealFileReader::is_file(const fs::path& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

fs::path RealFileReader::identity(const fs::path& path) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(path, ec);
  return ec ? path : canonical;
}

FileReader::Result MemoryFileReader::read(const fs::path& path, std::uintmax_t max_bytes) {
  Result r;
  const auto it = files.find(path.lexically_normal());
  if (it == files.end()) return r;
  r.size = it->second.size();
  r.status = r.size > max_bytes ? Status::kTooLarge : Status::kRead;
  if (r.status == Status::kRead) r.text = it->second;
  return r;
}

bool MemoryFileReader::is_file(const fs::path& path) { return files.count(path.lexically_normal()) > 0; }

fs::path MemoryFileReader::identity(const fs::path& path) { return path.lexically_normal(); }

}  // namespace weldc
