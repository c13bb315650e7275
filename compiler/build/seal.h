// What vouches for weldc's lists in an output folder (a block's cache file, the folder's block
// list): a keyed hash of each list's text, with a key of the user's own, kept outside the
// output folder. A list the next run reads is one this user's weldc wrote, to the byte: a job
// edited by hand together with its hash in a list, a cycle time forged, or a list copied from
// someone else's folder, no longer matches its seal, and the block is compiled again.
//
// The hash is XXH3 with a secret made from the key: it keeps anyone who cannot read the key
// from writing a list weldc takes, which is what the lists need; it is not a signature to show
// a third party.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace weldc {

// weldc's folder in the user's cache: $XDG_CACHE_HOME/weldc, else ~/.cache/weldc (none
// where neither is an absolute path). Its key, and what weldc plan remembers, are kept there.
std::optional<std::filesystem::path> user_cache_folder();

class Seal {
 public:
  // The user's key: $XDG_CACHE_HOME/weldc/key, else ~/.cache/weldc/key, made on first use (32
  // random bytes, readable by the user alone). None where there is no such folder, or the key
  // cannot be made or read, or others can read it: then nothing is reused (every section is
  // compiled), and nothing else changes. Read once a process.
  static const std::optional<Seal>& mine();
  // The key in `path`, made there if there is none; none with *error if it cannot be.
  static std::optional<Seal> of_key_file(const std::filesystem::path& path, std::string* error);

  // `body` with its seal after it: a list's text ends `"seal": "<32 hex digits>"}` and a line end,
  // `body` being everything before (so it ends ",\n" after a list's last member).
  std::string sealed(std::string body) const;
  // The text before the seal, if `text` ends in the seal of it; none otherwise.
  std::optional<std::string_view> unsealed(std::string_view text) const;

 private:
  std::string digest(std::string_view body) const;
  std::string secret_;
};

}  // namespace weldc
