// weldc lsp: a language server (the Language Server Protocol, JSON-RPC over stdio). Today it
// publishes check's diagnostics as a document is opened and changed (incremental sync) and
// gives a document's outline (its declarations); docs/editors.md says how to use it.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace weldc {

// The largest message weldc lsp reads; a larger one is skipped, with an error reply.
inline constexpr size_t kMaxLspMessage = 64u << 20;
// How deep a message may nest: an editor's deepest (its capabilities in `initialize`) are some
// ten; deeper is refused unread.
inline constexpr int kMaxLspMessageDepth = 64;

// Serves one client on `in`/`out` until `exit` or the end of `in`. Exit code 0 after a
// `shutdown` request, 1 otherwise (as the protocol says). `stdlib` is where the standard
// library is searched.
int run_lsp(std::istream& in, std::ostream& out, const std::vector<std::filesystem::path>& stdlib);

}  // namespace weldc
