// Silencing a lint finding where it is: a comment line
//
//   // lint: allow RULE "why it is right here"
//
// on the line just before the finding's line silences that rule's findings there. The
// reason is required. An allow without one, naming no lint rule, or silencing nothing is
// itself a finding (lint-allow), so that allows do not outlive what they were for.
#pragma once

#include <vector>

#include "compiler/front/diagnostics.h"
#include "compiler/front/source.h"

namespace weldc {

// The findings that no allow in `files` (source indexes) silences, then the lint-allow
// findings of those files, in file order.
std::vector<Diagnostic> apply_allows(const SourceManager& sources, const std::vector<int>& files,
                                     std::vector<Diagnostic> findings);

}  // namespace weldc
