#include "compiler/build/names.h"

#include <unistd.h>

namespace weldc {

std::string file_stem(std::string_view name) {
  std::string out;
  for (const char c : name) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                      c == '_' || c == '.';
    out += keep ? c : '_';
  }
  // No hidden files, no "." or "..".
  if (out.empty() || out[0] == '.') out = "_" + out;
  return out;
}

NameLimits name_limits(const std::string& dir) {
  NameLimits limits;
  if (const long n = ::pathconf(dir.c_str(), _PC_NAME_MAX); n > 0) limits.name = static_cast<size_t>(n);
  if (const long n = ::pathconf(dir.c_str(), _PC_PATH_MAX); n > 0) limits.path = static_cast<size_t>(n) - 1;
  return limits;
}

std::string shortened(const std::string& name) {
  return name.size() <= 40 ? name : name.substr(0, 24) + "..." + name.substr(name.size() - 8);
}

}  // namespace weldc
