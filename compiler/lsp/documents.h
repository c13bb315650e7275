// The documents an editor has open, in front of the file system: what the editor shows is
// what is checked, saved or not.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "compiler/front/file_reader.h"

namespace weldc {

// The open documents' texts, by identity; the files they import are read from disk as usual.
class OpenDocuments : public FileReader {
 public:
  std::map<std::filesystem::path, std::string> text;  // by identity

  Result read(const std::filesystem::path& path, std::uintmax_t max_bytes) override {
    if (const auto it = text.find(disk_.identity(path)); it != text.end()) {
      Result r;
      if (it->second.size() > max_bytes) {
        r.status = Status::kTooLarge;
        r.size = it->second.size();
      } else {
        r.status = Status::kRead;
        r.text = it->second;
      }
      return r;
    }
    return disk_.read(path, max_bytes);
  }
  bool is_file(const std::filesystem::path& path) override { return text.count(disk_.identity(path)) > 0 || disk_.is_file(path); }
  std::filesystem::path identity(const std::filesystem::path& path) override { return disk_.identity(path); }

 private:
  RealFileReader disk_;
};

}  // namespace weldc
