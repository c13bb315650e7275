// What the language server reads off a document's text alone, parsed or not (an editor asks
// for both while the text is being typed): the ranges an editor folds, and the call the cursor
// is in for signature help.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace weldc {

// A range of lines (0-based, both included) that folds: a brace's body, a run of comment
// lines ("comment"), a run of imports ("imports").
struct FoldingRange {
  int start_line;
  int end_line;
  std::string kind;  // "", "comment" or "imports"
  bool operator==(const FoldingRange&) const = default;
};
std::vector<FoldingRange> folding_ranges(std::string_view text);

// The innermost call the cursor at `offset` is inside, on its line (a list inside a call is
// the call's argument), and which of its arguments it is in (0-based).
struct CallAt {
  std::string function;
  int argument;
};
std::optional<CallAt> call_at(std::string_view text, size_t offset);

}  // namespace weldc
