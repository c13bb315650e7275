// Text to syntax tree: PEGTL's parse of grammar/weld.h, turned into compiler/front/ast.h at once,
// so that no later phase sees PEGTL. Syntax errors go to the diagnostics sink.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "compiler/front/ast.h"
#include "compiler/front/diagnostics.h"
#include "compiler/front/source.h"

namespace weldc {

// Parses file `source` of `sources`. On a syntax error: one diagnostic, and no tree. A large
// file is cut before its blocks and the stretches parsed on up to `threads` threads: the tree
// and the messages are the same whatever the count.
std::optional<ast::File> parse(const SourceManager& sources, int source, Diagnostics& diags, int threads = 1);

// A block declaration as the text alone shows it, without parsing: from the word `block` at
// the start of a line to the brace that closes it (strings and comments, which end with their
// line, looked past). What the parser would make of the text is not asked: a block found here
// is only left out of a parse whose other stretches all parse, and only when its text is
// exactly that of a block parsed before (an incremental compile's unchanged blocks).
struct BlockExtent {
  std::string_view name;
  uint32_t begin = 0, end = 0;
};
std::vector<BlockExtent> block_extents(std::string_view text);

// As parse(), with the blocks `leave_out` (from block_extents, in order) left out of the tree:
// the rest of the file is parsed stretch by stretch around them. When a stretch does not
// parse without a message, the whole file is parsed as parse() would, and *left_out is false.
std::optional<ast::File> parse_leaving_out(const SourceManager& sources, int source, Diagnostics& diags, int threads,
                                           const std::vector<BlockExtent>& leave_out, bool* left_out);

// How deep the grammar may nest (parentheses inside parentheses...): far beyond any real
// file, far below what would overflow the stack.
constexpr std::size_t kMaxRuleDepth = 1000;

}  // namespace weldc
