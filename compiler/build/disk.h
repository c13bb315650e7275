// The file system weldc writes through, behind an interface as ninja's DiskInterface is, so
// that tests can make a write fail halfway; and a file written all at once.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace weldc {

// The largest file weldc reads back from an output folder: a block's index.json of ten
// thousand sections is some 40 MB.
inline constexpr std::uintmax_t kMaxOutputFileBytes = 256u << 20;

class Disk {
 public:
  virtual ~Disk() = default;
  // Each returns false and sets *error (a sentence) on failure.
  virtual bool make_dirs(const std::filesystem::path& dir, std::string* error) = 0;
  // Makes the folder `dir` (its parent exists), or takes the one there if it is a folder and
  // not a link to one: a folder of weldc's own inside one the user named, never a way out of it.
  virtual bool make_own_folder(const std::filesystem::path& dir, std::string* error) = 0;
  virtual bool write_file(const std::filesystem::path& path, const std::string& contents, std::string* error) = 0;
  // A file's contents; none if it cannot be read (an incremental build then compiles anew), or
  // is a link, or not a regular file, or larger than kMaxOutputFileBytes.
  virtual std::optional<std::string> read_file(const std::filesystem::path& path) = 0;
  // What the folder `dir` holds as the file system describes it, every file and folder in it
  // (names, kinds, sizes, inodes, modification and change times, to the nanosecond), as one
  // string of bytes to compare, not to read; none if it cannot be listed. Two equal
  // descriptions, one taken after weldc wrote the folder, mean that nothing in it was written,
  // added, removed or renamed meanwhile: the change time is the kernel's, which no tool sets back.
  virtual std::optional<std::string> describe_folder(const std::filesystem::path& dir) = 0;
  // Every file and folder in `dir`, at any depth, by its path relative to `dir` (a folder's with
  // a '/' after it), in byte order; links not followed. None if it cannot be listed.
  virtual std::optional<std::vector<std::string>> list_folder(const std::filesystem::path& dir) = 0;
  // Makes what was written durable, as far as the disk keeps its word: `sync` a file or a
  // folder's entries (fsync), `sync_file_system` everything written to the file system that
  // holds `path` (syncfs), one call for all of a block's files.
  virtual bool sync(const std::filesystem::path& path, std::string* error) = 0;
  virtual bool sync_file_system(const std::filesystem::path& path, std::string* error) = 0;
  virtual bool rename(const std::filesystem::path& from, const std::filesystem::path& to, std::string* error) = 0;
  // A second name `to` for the file `from` (a hard link), only if `from` is a regular file with
  // no other name: a symlink, or a file linked from elsewhere, could change behind weldc's back.
  virtual bool link(const std::filesystem::path& from, const std::filesystem::path& to, std::string* error) = 0;
  // Swaps two existing paths in one step. kUnsupported when the file system cannot (then
  // nothing happened and *error is not set).
  enum class Exchange { kDone, kUnsupported, kFailed };
  virtual Exchange exchange(const std::filesystem::path& a, const std::filesystem::path& b, std::string* error) = 0;
  virtual bool remove_all(const std::filesystem::path& path, std::string* error) = 0;
  virtual bool exists(const std::filesystem::path& path) = 0;
  // Something is at `path` that is not a regular file: a folder, a device, a pipe, a symlink
  // (which replacing would turn into a file).
  virtual bool holds_other_than_a_file(const std::filesystem::path& path) = 0;
  // Holds `dir` for this run alone until the returned handle is dropped, waiting for any other
  // weldc that holds it (after calling `waiting` once). Null, with *error, if it cannot.
  class Hold {
   public:
    virtual ~Hold() = default;
  };
  virtual std::unique_ptr<Hold> hold_folder(const std::filesystem::path& dir, const std::function<void()>& waiting,
                                            std::string* error) = 0;
};

class RealDisk : public Disk {
 public:
  bool make_dirs(const std::filesystem::path& dir, std::string* error) override;
  bool make_own_folder(const std::filesystem::path& dir, std::string* error) override;
  bool write_file(const std::filesystem::path& path, const std::string& contents, std::string* error) override;
  std::optional<std::string> read_file(const std::filesystem::path& path) override;
  std::optional<std::string> describe_folder(const std::filesystem::path& dir) override;
  std::optional<std::vector<std::string>> list_folder(const std::filesystem::path& dir) override;
  bool sync(const std::filesystem::path& path, std::string* error) override;
  bool sync_file_system(const std::filesystem::path& path, std::string* error) override;
  bool rename(const std::filesystem::path& from, const std::filesystem::path& to, std::string* error) override;
  bool link(const std::filesystem::path& from, const std::filesystem::path& to, std::string* error) override;
  Exchange exchange(const std::filesystem::path& a, const std::filesystem::path& b, std::string* error) override;
  bool remove_all(const std::filesystem::path& path, std::string* error) override;
  bool exists(const std::filesystem::path& path) override;
  bool holds_other_than_a_file(const std::filesystem::path& path) override;
  std::unique_ptr<Hold> hold_folder(const std::filesystem::path& dir, const std::function<void()>& waiting,
                                    std::string* error) override;
};

// Keeps nothing and fails nothing: for the fuzzer and the benchmarks, which are after the
// compiler, not the files.
class DiscardingDisk : public Disk {
 public:
  bool make_dirs(const std::filesystem::path&, std::string*) override { return true; }
  bool make_own_folder(const std::filesystem::path&, std::string*) override { return true; }
  bool write_file(const std::filesystem::path&, const std::string&, std::string*) override { return true; }
  std::optional<std::string> read_file(const std::filesystem::path&) override { return std::nullopt; }
  std::optional<std::string> describe_folder(const std::filesystem::path&) override { return std::nullopt; }
  std::optional<std::vector<std::string>> list_folder(const std::filesystem::path&) override { return std::nullopt; }
  bool sync(const std::filesystem::path&, std::string*) override { return true; }
  bool sync_file_system(const std::filesystem::path&, std::string*) override { return true; }
  bool rename(const std::filesystem::path&, const std::filesystem::path&, std::string*) override { return true; }
  bool link(const std::filesystem::path&, const std::filesystem::path&, std::string*) override { return true; }
  Exchange exchange(const std::filesystem::path&, const std::filesystem::path&, std::string*) override {
    return Exchange::kDone;
  }
  bool remove_all(const std::filesystem::path&, std::string*) override { return true; }
  bool exists(const std::filesystem::path&) override { return false; }
  bool holds_other_than_a_file(const std::filesystem::path&) override { return false; }
  std::unique_ptr<Hold> hold_folder(const std::filesystem::path&, const std::function<void()>&, std::string*) override {
    return std::make_unique<Hold>();
  }
};

// Writes `path` all at once: a temporary file beside it (a name of weldc's own, never one a
// user may have), synced, then a rename, its folder synced, so that `path` is the old file or
// the new one, never a part, and the new one once this returns true.
// Refuses a `path` that holds anything but a regular file. On failure nothing is left behind.
bool write_file_atomically(Disk& disk, const std::filesystem::path& path, const std::string& contents,
                           std::string* error);

}  // namespace weldc
