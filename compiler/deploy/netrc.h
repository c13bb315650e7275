// The credentials file a deploy logs in with: the one --netrc or $NETRC names, else ~/.netrc,
// as curl and ftp read it. Refused when others than its owner can read it: a password that
// the whole machine can read is not kept.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace weldc {

struct NetrcChoice {
  std::optional<std::filesystem::path> path;  // none: no file, anonymous logins
  std::string error;                          // why the file named is refused
};
NetrcChoice choose_netrc(const std::optional<std::filesystem::path>& given);

}  // namespace weldc
