// How the front end reads files: behind an interface, as ninja's DiskInterface, so that
// tests and a language server can hand it files from memory (an editor's unsaved buffer).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

namespace weldc {

class FileReader {
 public:
  // kNotRegular: a pipe, a device or a socket, which weldc does not read (a pipe with no
  // writer would hang the read; a device need not end).
  enum class Status { kRead, kMissing, kDirectory, kNotRegular, kTooLarge, kUnreadable };
  struct Result {
    Status status = Status::kMissing;
    std::string text;        // kRead
    std::uintmax_t size = 0;  // kTooLarge: how large it is
  };

  virtual ~FileReader() = default;
  // The whole file, unless it is larger than `max_bytes`.
  virtual Result read(const std::filesystem::path& path, std::uintmax_t max_bytes) = 0;
  // A file that read() would read (not a folder).
  virtual bool is_file(const std::filesystem::path& path) = 0;
  // The name under which a file is loaded once and a cycle of imports is seen.
  virtual std::filesystem::path identity(const std::filesystem::path& path) = 0;
};

// The regular file at `path` (links followed, or not with `follow_links` false), whole, if it
// holds at most `max_bytes`: never a read that blocks (a pipe is refused before it is opened
// for reading) or that does not end.
FileReader::Result read_regular_file(const std::filesystem::path& path, std::uintmax_t max_bytes, bool follow_links = true);

// The file system.
class RealFileReader : public FileReader {
 public:
  Result read(const std::filesystem::path& path, std::uintmax_t max_bytes) override;
  bool is_file(const std::filesystem::path& path) override;
  std::filesystem::path identity(const std::filesystem::path& path) override;
};

// Files held in memory, by path; anything else is missing.
class MemoryFileReader : public FileReader {
 public:
  std::map<std::filesystem::path, std::string> files;

  Result read(const std::filesystem::path& path, std::uintmax_t max_bytes) override;
  bool is_file(const std::filesystem::path& path) override;
  std::filesystem::path identity(const std::filesystem::path& path) override;
};

}  // namespace weldc
