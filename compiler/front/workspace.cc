#include "compiler/front/workspace.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>

#include <fmt/format.h>

#include "compiler/front/csv_manifest.h"
#include "compiler/front/parse.h"

#ifndef WELDC_STDLIB_DIR
#error "WELDC_STDLIB_DIR must name the standard library built with weldc"
#endif

namespace weldc {
namespace fs = std::filesystem;

namespace {

// The offset of the first byte that is not UTF-8 text (or is NUL), if any.
std::optional<size_t> first_bad_byte(const std::string& text) {
  size_t i = 0;
  while (i < text.size()) {
    // Eight bytes of plain ASCII at a time: none with its top bit set, none zero.
    if (i + 8 <= text.size()) {
      constexpr uint64_t kOnes = 0x0101010101010101, kTops = 0x8080808080808080;
      uint64_t v = 0;
      std::memcpy(&v, text.data() + i, sizeof v);
      if (((v | ((v - kOnes) & ~v)) & kTops) == 0) {
        i += 8;
        continue;
      }
    }
    const unsigned char b = text[i];
    size_t length = b < 0x80 ? 1 : (b >> 5) == 0x6 ? 2 : (b >> 4) == 0xE ? 3 : (b >> 3) == 0x1E ? 4 : 0;
    if (b == 0 || length == 0 || i + length > text.size()) return i;
    for (size_t k = 1; k < length; ++k) {
      if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) return i;
    }
    // Overlong forms and surrogates are not text either.
    if (length == 2 && b < 0xC2) return i;
    if (length == 3) {
      const unsigned char b1 = text[i + 1];
      if ((b == 0xE0 && b1 < 0xA0) || (b == 0xED && b1 >= 0xA0)) return i;
    }
    if (length == 4) {
      const unsigned char b1 = text[i + 1];
      if ((b == 0xF0 && b1 < 0x90) || b > 0xF4 || (b == 0xF4 && b1 >= 0x90)) return i;
    }
    i += length;
  }
  return std::nullopt;
}

}  // namespace

std::vector<fs::path> stdlib_search_path(const std::vector<std::string>& given) {
  std::vector<fs::path> path, seen;  // as given, and where each is (a folder given twice is searched once)
  auto add = [&](const fs::path& dir) {
    std::error_code ec;
    const fs::path where = fs::weakly_canonical(dir, ec);
    if (dir.empty() || std::find(seen.begin(), seen.end(), ec ? dir : where) != seen.end()) return;
    path.push_back(dir);
    seen.push_back(ec ? dir : where);
  };
  for (const std::string& dir : given) add(dir);
  if (const char* env = std::getenv("WELDC_STDLIB"); env != nullptr) {
    std::string_view list = env;
    while (!list.empty()) {
      const size_t colon = std::min(list.find(':'), list.size());
      add(fs::path(list.substr(0, colon)));
      list.remove_prefix(std::min(colon + 1, list.size()));
    }
  }
  add(fs::path(WELDC_STDLIB_DIR));
  return path;
}

Workspace::Workspace(Diagnostics& diags, std::vector<fs::path> stdlib_path, FileReader* reader)
    : diags_(diags), stdlib_path_(std::move(stdlib_path)), reader_(reader) {
  static RealFileReader real;
  if (reader_ == nullptr) reader_ = &real;
}

std::optional<std::string> Workspace::read(const fs::path& path, Span from) {
  // Where to point: the import that asked for the file, or the file itself.
  auto fail = [&](DiagId id, std::string message, uint32_t at = 0) -> std::optional<std::string> {
    Span where = from;
    if (!where.valid()) {
      const int source = sources_.add(path.string(), "");
      files_.emplace_back();
      skipped_.emplace_back();
      where = {source, at, at};
    }
    diags_.error(id, where, std::move(message));
    return std::nullopt;
  };
  FileReader::Result file = reader_->read(path, kMaxFileBytes);
  switch (file.status) {
    case FileReader::Status::kRead:
      // A UTF-8 byte-order mark (spreadsheets write one before a CSV) is not part of the text.
      if (file.text.starts_with("\xEF\xBB\xBF")) file.text.erase(0, 3);
      return std::move(file.text);
    case FileReader::Status::kMissing:
      return fail(DiagId::E0001, fmt::format("cannot read '{}': no such file", path.string()));
    case FileReader::Status::kDirectory:
      return fail(DiagId::E0001, fmt::format("cannot read '{}': it is a directory", path.string()));
    case FileReader::Status::kNotRegular:
      return fail(DiagId::E0001, fmt::format("cannot read '{}': it is not a regular file (a pipe, a device or a socket)",
                                             path.string()));
    case FileReader::Status::kTooLarge:
      return fail(DiagId::E0003, fmt::format("'{}' is {:.1f} MB, more than the {} MB a weld file may have",
                                             path.string(), file.size / 1e6, kMaxFileBytes >> 20));
    case FileReader::Status::kUnreadable:
      break;
  }
  return fail(DiagId::E0001, fmt::format("cannot read '{}'", path.string()));
}

int Workspace::load(const fs::path& path) { return load_file(path, {}); }

int Workspace::read_data(const fs::path& given) {
  const fs::path path = given.lexically_normal();
  std::optional<std::string> text = read(path, {});
  if (!text) return -1;
  int source = -1;
  return add_text(path, std::move(*text), &source) ? source : -1;
}

bool Workspace::add_text(const fs::path& path, std::string text, int* source) {
  *source = sources_.add(path.string(), std::move(text));
  files_.emplace_back();
  skipped_.emplace_back();
  if (const auto bad = first_bad_byte(sources_.file(*source).text())) {
    const uint32_t at = static_cast<uint32_t>(*bad);
    const unsigned char b = sources_.file(*source).text()[at];
    diags_.error(DiagId::E0002, {*source, at, at + 1},
                 b == 0 ? std::string("a NUL byte: this is not a text file")
                        : fmt::format("byte 0x{:02X} is not UTF-8 text", b));
    return false;
  }
  return true;
}

std::optional<fs::path> Workspace::find_in_stdlib(const std::string& name) const {
  for (const fs::path& dir : stdlib_path_) {
    const fs::path candidate = dir / (name + ".weld");
    if (reader_->is_file(candidate)) return candidate;
  }
  return std::nullopt;
}

std::string Workspace::stdlib_searched() const {
  std::string searched;
  for (const fs::path& dir : stdlib_path_) searched += (searched.empty() ? "" : ", ") + dir.string();
  return searched;
}

int Workspace::load_stdlib(const std::string& name, Span from) {
  if (const std::optional<fs::path> found = find_in_stdlib(name)) return load_file(*found, from);
  const std::string searched = stdlib_searched();
  if (from.valid()) {
    Diagnostic& d = diags_.error(DiagId::E0202, from, fmt::format("no '{}' in the standard library", name));
    d.notes.push_back("searched " + searched);
  } else {
    diags_.error(DiagId::E0202, {}, fmt::format("no '{}' in the standard library (searched {})", name, searched));
  }
  return -1;
}

// A table cannot import: the section types and robots it names come from the standard
// library when it has them (and otherwise from the other files of the run).
void Workspace::load_what_a_table_names(const ast::File& table) {
  for (const ast::Declaration& decl : table.declarations) {
    const ast::Block* block = std::get_if<ast::Block>(&decl);
    if (block == nullptr) continue;
    std::set<std::string> wanted;
    for (const ast::BlockSection& s : block->sections) {
      // The section type, its rules and its standard programs, where the stdlib has them.
      for (const char* kind : {"sections", "rules", "programs"}) wanted.insert(fmt::format("{}/{}", kind, s.type.text));
      wanted.insert("robots/" + s.robot.text);
    }
    for (const std::string& name : wanted) {
      if (const std::optional<fs::path> found = find_in_stdlib(name)) load_file(*found, {});
    }
  }
}

Diagnostic& unknown_declaration(const Workspace& ws, Diagnostics& diags, Span span, std::string message) {
  if (!ws.unread().empty()) return diags.follow_on_error(DiagId::E0200, span, std::move(message));
  return diags.error(DiagId::E0200, span, std::move(message));
}

int Workspace::unread(const fs::path& path) {
  unread_.push_back(path.string());
  return -1;
}

int Workspace::load_file(const fs::path& given, Span from) {
  // a/b/../c.weld prints as a/c.weld.
  const fs::path path = given.lexically_normal();
  const fs::path key = reader_->identity(path);
  for (size_t i = 0; i < loading_.size(); ++i) {
    if (loading_[i] != key) continue;
    std::string chain;
    for (size_t k = i; k < loading_.size(); ++k) chain += loading_[k].filename().string() + " imports ";
    chain += key.filename().string();
    Diagnostic& d = diags_.error(DiagId::E0203, from, fmt::format("import cycle: {}", chain));
    d.help = "move what both files need into a third one that imports neither";
    return -1;
  }
  if (const auto it = loaded_.find(key); it != loaded_.end()) return it->second;

  std::optional<std::string> text = read(path, from);
  if (!text) return unread(path);
  int source = -1;
  const bool text_ok = add_text(path, std::move(*text), &source);
  loaded_[key] = source;
  if (!text_ok) return unread(path);
  const bool table = path.extension() == ".csv";
  std::optional<ast::File> parsed;
  if (table) {
    parsed = parse_csv_manifest(sources_, source, diags_);
  } else if (block_filter_ && !from.valid()) {
    std::vector<BlockExtent> skip = block_extents(sources_.file(source).text());
    std::erase_if(skip, [&](const BlockExtent& b) {
      return !block_filter_(b.name, sources_.file(source).text().substr(b.begin, b.end - b.begin));
    });
    bool left_out = false;
    parsed = parse_leaving_out(sources_, source, diags_, parse_threads_, skip, &left_out);
    if (left_out) {
      for (const BlockExtent& b : skip) skipped_[source].push_back({std::string(b.name), {source, b.begin, b.end}});
    }
  } else {
    parsed = parse(sources_, source, diags_, parse_threads_);
  }
  if (!parsed) return unread(path);
  files_[source] = std::make_unique<ast::File>(std::move(*parsed));
  if (table) load_what_a_table_names(*files_[source]);

  loading_.push_back(key);
  for (const ast::Import& import : files_[source]->imports) {
    if (import.stdlib) {
      load_stdlib(import.target, import.span);
    } else {
      load_file(fs::path(path).parent_path() / import.target, import.span);
    }
  }
  loading_.pop_back();
  index(source);
  return source;
}

template <typename T>
void Workspace::add(Index<T>& index, const std::string& name, Span span, const T& decl, int source,
                    const char* kind) {
  const auto [it, inserted] = index.emplace(name, Declared<T>{&decl, source});
  if (inserted) return;
  Diagnostic& d = diags_.error(DiagId::E0201, span, fmt::format("{} '{}' is declared twice", kind, name));
  d.primary_label = "declared again here";
  const T& first = *it->second.decl;
  Span first_span;
  if constexpr (std::is_same_v<T, ast::Rules>) first_span = first.section.span;
  else first_span = first.name.span;
  d.secondary.push_back({first_span, "first declared here"});
}

void Workspace::index(int source) {
  for (const ast::Declaration& decl : files_[source]->declarations) {
    std::visit(
        [&](const auto& d) {
          using T = std::decay_t<decltype(d)>;
          if constexpr (std::is_same_v<T, ast::Robot>) {
            add(robots_, d.name.text, d.name.span, d, source, d.system ? "robot system" : "robot");
          } else if constexpr (std::is_same_v<T, ast::Section>) {
            add(sections_, d.name.text, d.name.span, d, source, "section type");
          } else if constexpr (std::is_same_v<T, ast::Rules>) {
            add(rules_, d.section.text, d.section.span, d, source, "rules for section type");
          } else if constexpr (std::is_same_v<T, ast::Program>) {
            add(programs_, d.name.text, d.name.span, d, source, "program");
          } else {
            static_assert(std::is_same_v<T, ast::Block>);
            add(blocks_, d.name.text, d.name.span, d, source, "block");
          }
        },
        decl);
  }
}

std::vector<std::string> Workspace::robot_names() const {
  std::vector<std::string> out;
  for (const auto& [name, _] : robots_) out.push_back(name);
  return out;
}

std::vector<std::string> Workspace::section_names() const {
  std::vector<std::string> out;
  for (const auto& [name, _] : sections_) out.push_back(name);
  return out;
}

std::vector<const ast::Rules*> Workspace::all_rules() const {
  std::vector<const ast::Rules*> out;
  for (const auto& [_, r] : rules_) out.push_back(r.decl);
  return out;
}

std::vector<const ast::Program*> Workspace::programs_for(const std::string& section) const {
  std::vector<const ast::Program*> out;
  for (const auto& [_, p] : programs_) {
    if (p.decl->section.text == section) out.push_back(p.decl);
  }
  return out;
}

}  // namespace weldc
