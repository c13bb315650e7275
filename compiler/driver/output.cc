#include "compiler/driver/output.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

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
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (out) out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  if (out) out.close();
  if (!out) {
    *error = fmt::format("cannot write '{}': {}", path.string(), std::strerror(errno));
    return false;
  }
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

bool write_file_atomically(Disk& disk, const fs::path& path, const std::string& contents, std::string* error) {
  const fs::path temporary = path.string() + ".tmp";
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
