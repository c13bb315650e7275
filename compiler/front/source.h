// Source files as the diagnostics see them: text, line starts, and spans into it.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace weldc {

// A byte range [begin, end) in one source file. file < 0: no location.
struct Span {
  int file = -1;
  uint32_t begin = 0;
  uint32_t end = 0;
  bool valid() const { return file >= 0; }
};

// 1-based line and column; columns count characters (UTF-8 code points), as editors do.
struct LineColumn {
  int line = 1;
  int column = 1;
};

class SourceFile {
 public:
  SourceFile(std::string path, std::string text);

  const std::string& path() const { return path_; }
  const std::string& text() const { return text_; }
  int line_count() const { return static_cast<int>(line_starts_.size()); }
  LineColumn line_column(uint32_t offset) const;
  // The line's text without its end-of-line characters.
  std::string_view line(int line) const;
  // The offset at which a 1-based line starts.
  uint32_t line_start(int line) const { return line_starts_[line - 1]; }

 private:
  std::string path_;
  std::string text_;
  std::vector<uint32_t> line_starts_;
};

// Owns every file read in one run; a Span's `file` indexes it.
class SourceManager {
 public:
  int add(std::string path, std::string text);
  const SourceFile& file(int id) const { return *files_[id]; }
  int size() const { return static_cast<int>(files_.size()); }

 private:
  // unique_ptr: a SourceFile stays put while more are added, so views into it stay valid.
  std::vector<std::unique_ptr<SourceFile>> files_;
};

}  // namespace weldc
