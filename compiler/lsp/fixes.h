// The language server's code actions: the edits that fix a diagnostic (its "did you mean",
// the unit a bare number lacks, a lint finding allowed with a reason) and the rewrite that
// writes out the parameters a block's section leaves to their defaults.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "compiler/front/file_reader.h"
#include "compiler/front/workspace.h"

namespace weldc {

struct TextEdit {
  Span span;  // in the document: replaced, or an empty one inserted at
  std::string text;
};

struct CodeAction {
  std::string title;
  std::string kind;       // "quickfix" or "refactor.rewrite"
  int diagnostic = -1;    // the index in `diags` of the diagnostic it fixes, if one
  bool preferred = false;  // the fix an editor applies on its own ("did you mean")
  std::vector<TextEdit> edits;
  std::string disabled;   // why it cannot be applied (no edits then), shown by the editor
};

// The parameters `section` leaves to their defaults, as `name = value` (the value as the type
// writes it when it is a number), in the type's order.
std::vector<std::string> defaults_not_given(const Workspace& ws, const ast::BlockSection& section);

// The actions for the range [begin, end] of `source`, a document checked in `ws` with `diags`.
std::vector<CodeAction> code_actions(const Workspace& ws, const Diagnostics& diags, int source, uint32_t begin, uint32_t end);

// The quick fix that teaches the bound points not taught yet of the program in `document` whose
// teach holds [begin, end], as `weldc teach` would: each jogged on the robot the program is
// taught on from the point before it to its H-point at the standard member, with the torch of
// the taught bound point before it (or, for the first, after it), its joints inserted after its
// `at H1`. The points taught already are kept as written. None where no point of the range is
// untaught; disabled, with the reason, where no torch is known or a point is out of reach.
std::optional<CodeAction> teach_untaught(FileReader& reader, const std::vector<std::filesystem::path>& stdlib,
                                         const std::filesystem::path& document, uint32_t begin, uint32_t end);

}  // namespace weldc
