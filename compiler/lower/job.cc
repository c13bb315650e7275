#include "compiler/lower/job.h"

#include <fmt/format.h>

namespace weldc::job {

std::string variable_name(Variable v) { return fmt::format("P{:02}", v.number); }

std::string target_name(const Program& program, const Target& target) {
  if (const TeachRef* t = std::get_if<TeachRef>(&target)) return program.teach[t->index].name;
  return variable_name(std::get<Variable>(target));
}

}  // namespace weldc::job
