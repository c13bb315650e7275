// FANUC TP (`.ls`, the ASCII form of a teach-pendant program): /PROG, /ATTR with its
// LINE_COUNT, /MN with numbered lines, /POS with the teaching points as joint
// representations (J1 .. J6 in degrees), /END. docs/backends.md lists what is emitted and
// what the controller must have.
#pragma once

#include "compiler/backends/backend.h"

namespace weldc {

class TpBackend : public Backend {
 public:
  std::string_view name() const override { return "tp"; }
  std::optional<std::vector<OutputFile>> emit(const job::Job& job, Diagnostics& diags, Span where) const override;
  std::optional<std::vector<Joints>> written_joints(const job::Job& job, const std::vector<OutputFile>& files) const override;
};

}  // namespace weldc
