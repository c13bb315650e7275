// What the language server lays over a checked document: semantic tokens (what each name is,
// declared or used, and the units), and inlay hints (an H-point's place at the standard member,
// a block section's defaulted parameters, the kind of value a let holds).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "compiler/front/workspace.h"

namespace weldc {

// The legend the server announces: a token's type and modifiers are indices into these.
const std::vector<std::string>& semantic_token_types();
const std::vector<std::string>& semantic_token_modifiers();

struct SemanticToken {
  uint32_t begin, end;  // on one line
  int type;
  int modifiers;  // a bit per modifier
};
// In file order, none overlapping.
std::vector<SemanticToken> semantic_tokens(const Workspace& ws, int source);

struct InlayHint {
  uint32_t at;        // the hint is shown just after this offset
  std::string label;
  int kind;           // the protocol's InlayHintKind: 1 type, 2 parameter
};
// The hints in [begin, end] of `source`, in file order.
std::vector<InlayHint> inlay_hints(const Workspace& ws, int source, uint32_t begin, uint32_t end);

}  // namespace weldc
