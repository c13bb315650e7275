#include "compiler/build/seal.h"

#include <array>
#include <cerrno>
#include <cstdlib>
#include <cstring>

#include <fcntl.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>
// XXH3_generateSecret and the secret's size are of the "experimental" part of the API, which
// xxHash 0.8 keeps behind this (libxxhash.so exports them).
#define XXH_STATIC_LINKING_ONLY
#include <xxhash.h>

namespace weldc {
namespace fs = std::filesystem;

namespace {

constexpr size_t kKeyBytes = 32;
constexpr std::string_view kSealOpen = "\"seal\": \"", kSealClose = "\"}\n";
constexpr size_t kDigestChars = 32;

// The key's bytes, if `path` is a regular file of kKeyBytes that only its owner can read.
std::optional<std::string> read_key(const fs::path& path, std::string* error) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    *error = fmt::format("cannot read '{}': {}", path.string(), std::strerror(errno));
    return std::nullopt;
  }
  struct stat st {};
  std::string key(kKeyBytes, '\0');
  const bool ok = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size == static_cast<off_t>(kKeyBytes) &&
                  (st.st_mode & 077) == 0 && ::read(fd, key.data(), kKeyBytes) == static_cast<ssize_t>(kKeyBytes);
  ::close(fd);
  if (!ok) {
    *error = fmt::format("'{}' is not a key of weldc's: {} random bytes that only their owner can read", path.string(),
                         kKeyBytes);
    return std::nullopt;
  }
  return key;
}

// A new key at `path`, unless another weldc made one first (then that one is used): written
// under a name of its own, then linked into place, so that no run ever reads half a key.
bool make_key(const fs::path& path, std::string* error) {
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  std::array<unsigned char, kKeyBytes> key{};
  if (::getrandom(key.data(), key.size(), 0) != static_cast<ssize_t>(key.size())) {
    *error = "no random bytes for a key";
    return false;
  }
  const fs::path temporary = path.string() + fmt::format(".{}-new", ::getpid());
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) {
    *error = fmt::format("cannot make '{}': {}", path.string(), std::strerror(errno));
    return false;
  }
  const bool written = ::write(fd, key.data(), key.size()) == static_cast<ssize_t>(key.size()) && ::fsync(fd) == 0;
  ::close(fd);
  const bool linked = written && (::link(temporary.c_str(), path.c_str()) == 0 || errno == EEXIST);
  ::unlink(temporary.c_str());
  if (!linked) *error = fmt::format("cannot make '{}'", path.string());
  return linked;
}

}  // namespace

std::optional<Seal> Seal::of_key_file(const fs::path& path, std::string* error) {
  if (!fs::exists(fs::symlink_status(path)) && !make_key(path, error)) return std::nullopt;
  const std::optional<std::string> key = read_key(path, error);
  if (!key) return std::nullopt;
  Seal seal;
  seal.secret_.resize(XXH3_SECRET_DEFAULT_SIZE);
  if (XXH3_generateSecret(seal.secret_.data(), seal.secret_.size(), key->data(), key->size()) != XXH_OK) {
    *error = "the key makes no secret";
    return std::nullopt;
  }
  return seal;
}

std::optional<fs::path> user_cache_folder() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg == '/') return fs::path(xdg) / "weldc";
  if (const char* home = std::getenv("HOME"); home != nullptr && *home == '/') return fs::path(home) / ".cache" / "weldc";
  return std::nullopt;
}

const std::optional<Seal>& Seal::mine() {
  static const std::optional<Seal> seal = []() -> std::optional<Seal> {
    const std::optional<fs::path> cache = user_cache_folder();
    if (!cache) return std::nullopt;
    std::string ignored;  // without a key nothing is reused: slower, never wrong
    return of_key_file(*cache / "key", &ignored);
  }();
  return seal;
}

std::string Seal::digest(std::string_view body) const {
  const XXH128_hash_t h = XXH3_128bits_withSecret(body.data(), body.size(), secret_.data(), secret_.size());
  return fmt::format("{:016x}{:016x}", h.high64, h.low64);
}

std::string Seal::sealed(std::string body) const {
  const std::string seal = digest(body);
  body += kSealOpen;
  body += seal;
  body += kSealClose;
  return body;
}

std::optional<std::string_view> Seal::unsealed(std::string_view text) const {
  const size_t tail = kSealOpen.size() + kDigestChars + kSealClose.size();
  if (text.size() < tail || !text.ends_with(kSealClose)) return std::nullopt;
  const std::string_view body = text.substr(0, text.size() - tail);
  if (text.substr(body.size(), kSealOpen.size()) != kSealOpen) return std::nullopt;
  if (text.substr(body.size() + kSealOpen.size(), kDigestChars) != digest(body)) return std::nullopt;
  return body;
}

}  // namespace weldc
