// weldc fmt's canonical layout of a weld file (docs/fmt.md): the syntax tree and its trivia
// (comments and empty lines) printed back, whatever the layout they were written in.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "compiler/front/ast.h"
#include "compiler/front/diagnostics.h"
#include "compiler/front/source.h"

namespace weldc {

// The canonical text of `file`, parsed from `source` (whose lines say which comments trail
// a line of code and which stand on their own).
std::string format(const ast::File& file, const SourceFile& source);

// `value` as the language writes a string: in quotes, a quote or a backslash in it after a
// backslash.
std::string quoted(std::string_view value);

// Parses file `source` of `sources` and formats it; nothing on a syntax error (reported).
std::optional<std::string> format_source(const SourceManager& sources, int source, Diagnostics& diags);

}  // namespace weldc
