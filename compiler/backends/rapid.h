// ABB RAPID (`.mod`): a MODULE with the teaching points as jointtarget constants, a PROC
// main with MoveAbsJ for joint moves and the arc instructions (ArcLStart / ArcL / ArcLEnd,
// ArcC) with seam, weld and weave data. docs/backends.md lists what is emitted and what
// the controller must have.
#pragma once

#include "compiler/backends/backend.h"

namespace weldc {

class RapidBackend : public Backend {
 public:
  std::string_view name() const override { return "rapid"; }
  std::optional<std::vector<OutputFile>> emit(const job::Job& job, Diagnostics& diags, Span where) const override;
  std::optional<std::vector<Joints>> written_joints(const job::Job& job, const std::vector<OutputFile>& files) const override;
};

}  // namespace weldc
