// Renaming a declaration everywhere it is named: the files that name it (the document, the
// file that declares it, and every other file given that mentions the old name, each checked
// with its own imports), and a refusal with the reason where the new name is not a name, is
// taken, or would make any of those files wrong.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "compiler/front/source.h"
#include "compiler/front/workspace.h"
#include "compiler/lsp/documents.h"

namespace weldc {

struct Renaming {
  struct File {
    std::filesystem::path path;  // as read
    std::string text;            // as it is now
    std::vector<std::pair<uint32_t, uint32_t>> spans;  // [begin, end) of each use, in order
  };
  std::vector<File> files;  // by path
};

// The name at `offset` of `source` (a document checked in `ws`) that a rename would change: its span there and its text,
// or why it cannot be renamed.
struct RenameTarget {
  uint32_t begin, end;
  std::string name;
};
std::variant<RenameTarget, std::string> rename_target(const Workspace& ws, int source, uint32_t offset);

// Every use of that name renamed `new_name`, searched in `document`, the declaring file and
// `candidates` (the open documents, the workspace's files), or why not.
std::variant<Renaming, std::string> plan_rename(OpenDocuments& documents, const std::vector<std::filesystem::path>& stdlib,
                                                const std::filesystem::path& document, uint32_t offset,
                                                const std::string& new_name,
                                                const std::vector<std::filesystem::path>& candidates);

}  // namespace weldc
