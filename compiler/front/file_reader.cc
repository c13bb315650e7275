#include "compiler/front/file_reader.h"

#include <algorithm>
#include <fstream>

namespace weldc {

namespace fs = std::filesystem;

FileReader::Result RealFileReader::read(const fs::path& path, std::uintmax_t max_bytes) {
  Result r;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) return r;
  if (fs::is_directory(status)) {
    r.status = Status::kDirectory;
    return r;
  }
  r.regular = fs::is_regular_file(status);
  if (r.regular) {
    r.size = fs::file_size(path, ec);
    if (!ec && r.size > max_bytes) {
      r.status = Status::kTooLarge;
      return r;
    }
  }
  // At most one byte past the limit, whatever the file is: a device (/dev/zero) or a pipe has
  // no size to check first, and a regular file may grow while it is read.
  std::ifstream in(path, std::ios::binary);
  std::string text;
  char buffer[1 << 16];
  while (in && text.size() <= max_bytes) {
    in.read(buffer, static_cast<std::streamsize>(std::min<std::uintmax_t>(sizeof buffer, max_bytes + 1 - text.size())));
    text.append(buffer, static_cast<size_t>(in.gcount()));
  }
  if (text.size() > max_bytes) {
    r.status = Status::kTooLarge;
    r.size = text.size();
    return r;
  }
  r.status = (in.bad() || (!in && !in.eof())) ? Status::kUnreadable : Status::kRead;
  r.text = std::move(text);
  return r;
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
