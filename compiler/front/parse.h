// Text to syntax tree: PEGTL's parse of grammar/weld.h, turned into compiler/front/ast.h at once,
// so that no later phase sees PEGTL. Syntax errors go to the diagnostics sink.
#pragma once

#include <optional>

#include "compiler/front/ast.h"
#include "compiler/front/diagnostics.h"
#include "compiler/front/source.h"

namespace weldc {

// Parses file `source` of `sources`. On a syntax error: one diagnostic, and no tree. A large
// file is cut before its blocks and the stretches parsed on up to `threads` threads: the tree
// and the messages are the same whatever the count.
std::optional<ast::File> parse(const SourceManager& sources, int source, Diagnostics& diags, int threads = 1);

// How deep the grammar may nest (parentheses inside parentheses...): far beyond any real
// file, far below what would overflow the stack.
constexpr std::size_t kMaxRuleDepth = 1000;

}  // namespace weldc
