// Yaskawa INFORM (`.JBI`, the job files of DX100/YRC1000 controllers): /JOB, //NAME, //POS
// with the teaching points as pulse positions (C00000=...), //INST with its attributes,
// NOP ... END, CRLF line endings. docs/backends.md lists what is emitted and what the
// controller must have.
#pragma once

#include "compiler/backends/backend.h"

namespace weldc {

class InformBackend : public Backend {
 public:
  std::string_view name() const override { return "inform"; }
  std::optional<std::vector<OutputFile>> emit(const job::Job& job, Diagnostics& diags, Span where) const override;
  std::optional<std::vector<Joints>> written_joints(const job::Job& job, const std::vector<OutputFile>& files) const override;
};

}  // namespace weldc
