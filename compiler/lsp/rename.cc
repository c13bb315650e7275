#include "compiler/lsp/rename.h"

#include <algorithm>
#include <map>
#include <memory>
#include <optional>
#include <regex>
#include <set>

#include <fmt/format.h>

#include "compiler/lsp/names.h"
#include "compiler/sema/check.h"

namespace weldc {
namespace {

namespace fs = std::filesystem;

// A file read and checked with what it imports, through `reader`.
struct FileCheck {
  Diagnostics diags;
  Workspace ws;
  int source = -1;

  // A table cannot import: what it names comes from the files given with it (`with`).
  FileCheck(FileReader& reader, const std::vector<fs::path>& stdlib, const fs::path& path, const fs::path& with = {})
      : ws(diags, stdlib, &reader) {
    ws.load(path);
    if (!with.empty() && path.extension() == ".csv") ws.load(with);
    const fs::path identity = reader.identity(path);
    for (int s = 0; s < ws.sources().size(); ++s) {
      if (reader.identity(ws.sources().file(s).path()) == identity) source = s;
      check_file(ws, s);
    }
  }
};

// A declaration as every workspace knows it: its file's real path and where its name starts.
using Identity = std::pair<std::string, uint32_t>;
Identity identity_of(const Workspace& ws, Span declaration) { return {ws.real_path(declaration.file), declaration.begin}; }

// What is named at `offset` of the document's check, if it can be renamed.
std::variant<NameUse, std::string> use_at_offset(const Workspace& ws, int source, uint32_t offset) {
  if (source < 0 || ws.file(source) == nullptr) return std::string("the document does not parse: fix its syntax first");
  const std::optional<NameUse> use = name_at(names_of(ws, source), offset);
  if (!use) return std::string("there is no name here that weldc can rename");
  if (use->declaration->kind == "P variable") {
    return std::string("a P variable is the controller's position variable by its number: renumber it where it is set and used");
  }
  return *use;
}

bool mentions(const std::string& text, const std::string& word) {
  auto name_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
    if ((at == 0 || !name_char(text[at - 1])) && (at + word.size() == text.size() || !name_char(text[at + word.size()]))) return true;
  }
  return false;
}

// The open documents with the renamed texts in front of them.
class Overlay : public FileReader {
 public:
  Overlay(FileReader& under, std::map<fs::path, std::string> texts) : under_(under), texts_(std::move(texts)) {}
  Result read(const fs::path& path, std::uintmax_t max_bytes) override {
    const auto it = texts_.find(under_.identity(path));
    if (it == texts_.end()) return under_.read(path, max_bytes);
    Result r;
    r.status = Status::kRead;
    r.text = it->second;
    return r;
  }
  bool is_file(const fs::path& path) override { return under_.is_file(path); }
  fs::path identity(const fs::path& path) override { return under_.identity(path); }

 private:
  FileReader& under_;
  std::map<fs::path, std::string> texts_;
};

}  // namespace

std::variant<RenameTarget, std::string> rename_target(const Workspace& ws, int source, uint32_t offset) {
  std::variant<NameUse, std::string> use = use_at_offset(ws, source, offset);
  if (const auto* why = std::get_if<std::string>(&use)) return *why;
  const Span span = std::get<NameUse>(use).span;
  return RenameTarget{span.begin, span.end, ws.sources().file(source).text().substr(span.begin, span.end - span.begin)};
}

std::variant<Renaming, std::string> plan_rename(OpenDocuments& documents, const std::vector<fs::path>& stdlib,
                                                const fs::path& document, uint32_t offset, const std::string& new_name,
                                                const std::vector<fs::path>& candidates) {
  const FileCheck here(documents, stdlib, document);
  std::variant<NameUse, std::string> found = use_at_offset(here.ws, here.source, offset);
  if (const auto* why = std::get_if<std::string>(&found)) return *why;
  const NameUse& use = std::get<NameUse>(found);
  const Span declaration = use.declaration->name;
  const SourceFile& declaring = here.ws.sources().file(declaration.file);
  const std::string old_name = declaring.text().substr(declaration.begin, declaration.end - declaration.begin);
  static const std::regex a_name("[A-Za-z_][A-Za-z0-9_]*");
  if (!std::regex_match(new_name, a_name)) {
    return fmt::format("'{}' is not a name: a letter or _, then letters, digits and _", new_name);
  }
  if (new_name == old_name) return Renaming{};
  const Identity target = identity_of(here.ws, declaration);

  // The files to search: the document, the declaring file, and the others that mention the name.
  std::set<fs::path> files = {documents.identity(document), documents.identity(declaring.path())};
  for (const fs::path& candidate : candidates) {
    const fs::path identity = documents.identity(candidate);
    if (files.count(identity)) continue;
    const FileReader::Result read = documents.read(identity, kMaxFileBytes);
    if (read.status == FileReader::Status::kRead && mentions(read.text, old_name)) files.insert(identity);
  }
  Renaming renaming;
  // The errors each file has already, as `id message`: not the rename's to answer for.
  auto errors_of = [](const Diagnostics& diags) {
    std::multiset<std::string> out;
    for (const Diagnostic& d : diags.all()) {
      if (d.severity() == Severity::Error) out.insert(fmt::format("{} {}", info(d.id).id, d.message));
    }
    return out;
  };
  std::map<fs::path, std::multiset<std::string>> errors_before;
  const fs::path declaring_path = documents.identity(declaring.path());
  const fs::path document_identity = documents.identity(document);
  for (const fs::path& path : files) {
    // The document's check is `here`'s; each other file is checked with its own imports.
    std::optional<FileCheck> other;
    if (path != document_identity) other.emplace(documents, stdlib, path, declaring_path);
    const FileCheck& check = other ? *other : here;
    if (check.source < 0) continue;
    Renaming::File file{path, check.ws.sources().file(check.source).text(), {}};
    // Which of this workspace's files declares the target, once a file (a real path is a
    // system call; a block's every section names its type).
    std::map<int, bool> declares;
    for (const NameUse& u : names_of(check.ws, check.source)) {
      const Span d = u.declaration->name;
      if (d.begin != target.second) continue;
      auto [it, added] = declares.try_emplace(d.file, false);
      if (added) it->second = check.ws.real_path(d.file) == target.first;
      if (it->second) file.spans.emplace_back(u.span.begin, u.span.end);
    }
    if (file.spans.empty()) continue;
    // A table's rows all name a parameter by its one header cell.
    std::sort(file.spans.begin(), file.spans.end());
    file.spans.erase(std::unique(file.spans.begin(), file.spans.end()), file.spans.end());
    errors_before[path] = errors_of(check.diags);
    renaming.files.push_back(std::move(file));
  }

  // Each file renamed, then checked again: the new name must be one the language takes and
  // that nothing in those files declares already.
  std::map<fs::path, std::string> renamed;
  for (const Renaming::File& file : renaming.files) {
    std::string text = file.text;
    for (auto it = file.spans.rbegin(); it != file.spans.rend(); ++it) text.replace(it->first, it->second - it->first, new_name);
    renamed[file.path] = std::move(text);
  }
  Overlay overlay(documents, renamed);
  for (const Renaming::File& file : renaming.files) {
    const FileCheck after(overlay, stdlib, file.path, declaring_path);
    std::multiset<std::string>& before = errors_before[file.path];
    for (const Diagnostic& d : after.diags.all()) {
      if (d.severity() != Severity::Error) continue;
      if (const auto known = before.find(fmt::format("{} {}", info(d.id).id, d.message)); known != before.end()) {
        before.erase(known);
        continue;
      }
      const SourceFile& where = after.ws.sources().file(d.span.valid() ? d.span.file : std::max(after.source, 0));
      const std::string place = d.span.valid() ? fmt::format("{}:{}", where.path(), where.line_column(d.span.begin).line) : where.path();
      if (info(d.id).id == std::string_view("E0100")) {
        return fmt::format("'{}' cannot name a {}: it is one of the language's keywords", new_name, use.declaration->kind);
      }
      return fmt::format("renaming '{}' to '{}' would make {}: {} [{}]", old_name, new_name, place, d.message, info(d.id).id);
    }
  }
  return renaming;
}

}  // namespace weldc
