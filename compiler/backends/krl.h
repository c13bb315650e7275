// KUKA KRL (`.src` + `.dat`): DEF name( ) ... END with PTP/LIN/CIRC, and DEFDAT name ...
// ENDDAT with the teaching points as DECL E6AXIS (A1 .. A6 in degrees). docs/backends.md
// lists what is emitted and what the controller must have.
#pragma once

#include "compiler/backends/backend.h"

namespace weldc {

class KrlBackend : public Backend {
 public:
  std::string_view name() const override { return "krl"; }
  std::optional<std::vector<OutputFile>> emit(const job::Job& job, Diagnostics& diags, Span where) const override;
  std::optional<std::vector<Joints>> written_joints(const job::Job& job, const std::vector<OutputFile>& files) const override;
};

}  // namespace weldc
