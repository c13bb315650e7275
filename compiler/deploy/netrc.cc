#include "compiler/deploy/netrc.h"

#include <sys/stat.h>

#include <cstdlib>

#include <fmt/format.h>

namespace weldc {

NetrcChoice choose_netrc(const std::optional<std::filesystem::path>& given) {
  NetrcChoice choice;
  std::filesystem::path path;
  const bool named = given.has_value() || std::getenv("NETRC") != nullptr;
  if (given) path = *given;
  else if (const char* env = std::getenv("NETRC")) path = env;
  else if (const char* home = std::getenv("HOME")) path = std::filesystem::path(home) / ".netrc";
  struct stat st {};
  if (path.empty() || ::stat(path.c_str(), &st) != 0) {
    if (named) choice.error = fmt::format("the credentials file '{}' cannot be read", path.string());
    return choice;  // no ~/.netrc: logins are anonymous
  }
  if (!S_ISREG(st.st_mode)) {
    choice.error = fmt::format("the credentials file '{}' is not a regular file", path.string());
  } else if ((st.st_mode & (S_IRWXG | S_IRWXO)) != 0) {
    choice.error = fmt::format("the credentials file '{}' can be read by others than its owner (mode {:o}): "
                               "chmod 600 it, as curl and ftp want",
                               path.string(), st.st_mode & 0777);
  } else {
    choice.path = path;
  }
  return choice;
}

}  // namespace weldc
