// The files of one run: read, parsed, their imports followed, their declarations indexed
// by name. A .csv file is a block manifest as a table (csv_manifest.h). Imports are by path
// (relative to the importing file) or by standard-library name (robots/mini6 is
// <stdlib>/robots/mini6.weld, searched along the stdlib path). Files are read through a
// FileReader (file_reader.h).
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/front/ast.h"
#include "compiler/front/diagnostics.h"
#include "compiler/front/file_reader.h"
#include "compiler/front/parallel.h"
#include "compiler/front/source.h"

namespace weldc {

// Files larger than this are refused (E0003): no real weld file comes near it.
constexpr std::uintmax_t kMaxFileBytes = 16u << 20;

// Where the standard library is searched, first found wins (as -I does): the folders given
// (--stdlib, in order), then those of $WELDC_STDLIB (a ':'-separated list), then the one
// built with weldc, so a folder of one's own adds to the standard library or overrides files
// of it, and never hides the rest.
std::vector<std::filesystem::path> stdlib_search_path(const std::vector<std::string>& given = {});

class Workspace;
// The error for a name no file declares (E0200, at `span`), or, when some file could not be
// read or parsed (it may be the one that declares it), the same error as a follow-on: counted
// but not shown, since it follows from that file's error.
Diagnostic& unknown_declaration(const Workspace& ws, Diagnostics& diags, Span span, std::string message);

// A declaration and the file it is in.
template <typename T>
struct Declared {
  const T* decl = nullptr;
  int file = -1;
  explicit operator bool() const { return decl != nullptr; }
};

class Workspace {
 public:
  // Files are read through `reader`; null: the file system.
  Workspace(Diagnostics& diags, std::vector<std::filesystem::path> stdlib_path, FileReader* reader = nullptr);

  // Loads a file and all it imports. The file's index in sources(), or -1 if it could not
  // be read or parsed (the reason is in the diagnostics).
  int load(const std::filesystem::path& path);
  // Reads a data file (a table of measurements) as a source, checked as text but not
  // parsed; its index in sources(), or -1 (the reason is in the diagnostics).
  int read_data(const std::filesystem::path& path);
  // Loads a standard-library file by name ("robots/mini6"); -1 if there is none.
  int load_stdlib(const std::string& name, Span from = {});

  const SourceManager& sources() const { return sources_; }
  // Where a source is on disk, however the run spelled its path (a link, `..`, relative or
  // absolute followed): what an incremental build keys a file by.
  std::string real_path(int source) const { return reader_->identity(sources_.file(source).path()).string(); }
  Diagnostics& diagnostics() { return diags_; }
  // The files that could not be read or parsed: what they declare and import is unknown, so
  // a name they might have declared is not reported missing (the file's own error is).
  const std::vector<std::string>& unread() const { return unread_; }
  // --strict: a table that lacks the column of a parameter with a default is an error, not a
  // warning (a CAD export that drops a column is a wrong block, not a default one).
  void set_strict_tables(bool strict) { strict_tables_ = strict; }
  bool strict_tables() const { return strict_tables_; }
  // How many threads may parse one large file (a ship's manifest): every core unless set (by
  // compile's -j); files load one after another whatever it is.
  void set_parse_threads(int threads) { parse_threads_ = threads; }
  // Blocks that need no parsing (an incremental compile's unchanged ones): a .weld file given
  // to load() is parsed without each block that `skip` accepts by its name and its text, when
  // the rest of the file parses without them; skipped_blocks() says which were left out.
  using BlockFilter = std::function<bool(std::string_view name, std::string_view text)>;
  void set_block_filter(BlockFilter skip) { block_filter_ = std::move(skip); }
  struct SkippedBlock {
    std::string name;
    Span span;  // the whole declaration
  };
  const std::vector<SkippedBlock>& skipped_blocks(int source) const { return skipped_.at(source); }
  // weldc teach: a bound point not taught yet is what is being taught, not an error.
  void set_teaching(bool teaching) { teaching_ = teaching; }
  bool teaching() const { return teaching_; }
  // The parsed file of a source index; null for files that failed.
  const ast::File* file(int source) const { return files_.at(source).get(); }

  Declared<ast::Robot> robot(const std::string& name) const { return find(robots_, name); }
  Declared<ast::Section> section(const std::string& name) const { return find(sections_, name); }
  Declared<ast::Rules> rules_for(const std::string& section) const { return find(rules_, section); }
  Declared<ast::Program> program(const std::string& name) const { return find(programs_, name); }
  Declared<ast::Block> block(const std::string& name) const { return find(blocks_, name); }

  // Names of a kind, for "did you mean" help.
  std::vector<std::string> robot_names() const;
  std::vector<std::string> section_names() const;
  // Where the standard library has `name` ("sections/boxing"): the first folder of the
  // search path that does; and the search path as a message says it ("a, b").
  std::optional<std::filesystem::path> find_in_stdlib(const std::string& name) const;
  std::string stdlib_searched() const;
  std::vector<const ast::Rules*> all_rules() const;
  std::vector<const ast::Program*> programs_for(const std::string& section) const;

 private:
  template <typename T>
  using Index = std::map<std::string, Declared<T>>;
  template <typename T>
  static Declared<T> find(const Index<T>& index, const std::string& name) {
    const auto it = index.find(name);
    return it == index.end() ? Declared<T>{} : it->second;
  }

  bool strict_tables_ = false;
  bool teaching_ = false;
  int parse_threads_ = threads_or_all(0);
  std::vector<std::string> unread_;

  int unread(const std::filesystem::path& path);  // notes it in unread_; returns -1

  int load_file(const std::filesystem::path& path, Span from);
  void load_what_a_table_names(const ast::File& table);
  void index(int source);
  template <typename T>
  void add(Index<T>& index, const std::string& name, Span span, const T& decl, int source,
           const char* kind);
  std::optional<std::string> read(const std::filesystem::path& path, Span from);
  // Adds a file's text as a source (*source); false after reporting a byte that is not UTF-8.
  bool add_text(const std::filesystem::path& path, std::string text, int* source);

  Diagnostics& diags_;
  std::vector<std::filesystem::path> stdlib_path_;
  FileReader* reader_;
  SourceManager sources_;
  std::vector<std::unique_ptr<ast::File>> files_;  // by source index; they never move
  BlockFilter block_filter_;
  std::vector<std::vector<SkippedBlock>> skipped_;  // by source index
  std::map<std::filesystem::path, int> loaded_;  // canonical path -> source index
  std::vector<std::filesystem::path> loading_;   // the import chain being loaded
  Index<ast::Robot> robots_;
  Index<ast::Section> sections_;
  Index<ast::Rules> rules_;
  Index<ast::Program> programs_;
  Index<ast::Block> blocks_;
};

}  // namespace weldc
