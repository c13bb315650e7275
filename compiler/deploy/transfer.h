// A controller's folder by its url, as a deploy uses it: a file read, a file written whole (under
// a temporary name, then renamed to its own), a file removed. ftp://, ftps:// (FTP with AUTH TLS)
// and sftp:// go through libcurl; file:/// is a folder of this machine (a mounted share).
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace weldc {

class ControllerFolder {
 public:
  virtual ~ControllerFolder() = default;
  // The file's bytes; none where it is not there (then `error` stays empty) or it could not be
  // read (then `error` says why).
  virtual std::optional<std::string> read(const std::string& name, std::string* error) = 0;
  // `bytes` as the file `name`: written as `name` + kPartSuffix, then renamed, so that a job
  // under its own name is never a part of one.
  virtual bool write(const std::string& name, const std::string& bytes, std::string* error) = 0;
  virtual bool remove(const std::string& name, std::string* error) = 0;
};

// What a file is called on the controller while it is being written.
inline constexpr const char* kPartSuffix = ".weldc-part";

struct FolderOptions {
  std::optional<std::filesystem::path> netrc;  // the logins, if any
  std::optional<std::filesystem::path> cacert;  // ftps://: a controller's certificate checked against these, not the system's
  long timeout_s = 20;  // to connect, and the longest a transfer may stall
};

// The folder `url` names (it ends with '/'); none, with why, for a url weldc cannot send to.
std::unique_ptr<ControllerFolder> open_controller_folder(const std::string& url, const FolderOptions& options,
                                                         std::string* error);

}  // namespace weldc
