// The reference job format (SPEC §2.7): the seed paper's Table 3. Numbered program lines,
// ';', then one `Tnn = j1 ... j6` line per teaching point, joints in radians with four
// decimals, and ';'. docs/backends.md describes every line.
#pragma once

#include "compiler/backends/backend.h"

namespace weldc {

class RefBackend : public Backend {
 public:
  std::string_view name() const override { return "ref"; }
  std::optional<std::vector<OutputFile>> emit(const job::Job& job, Diagnostics& diags, Span where) const override;
  std::optional<std::vector<Joints>> written_joints(const job::Job& job, const std::vector<OutputFile>& files) const override;
};

}  // namespace weldc
