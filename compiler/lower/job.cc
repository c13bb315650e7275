#include "compiler/lower/job.h"

#include <fmt/compile.h>
#include <fmt/format.h>

namespace weldc::job {

std::string variable_name(Variable v) { return fmt::format(FMT_COMPILE("P{:02}"), v.number); }

std::string target_name(const Program& program, const Target& target) {
  if (const TeachRef* t = std::get_if<TeachRef>(&target)) return program.teach[t->index].name;
  return variable_name(std::get<Variable>(target));
}

namespace {
const char* axis_name(int axis) { return axis == 0 ? "x" : axis == 1 ? "y" : "z"; }

}  // namespace

std::string describe(const Program& p, const Instruction& in) {
  return std::visit(
      [&](const auto& op) -> std::string {
        using T = std::decay_t<decltype(op)>;
        if constexpr (std::is_same_v<T, Home>) return fmt::format("home {}", op.number);
        if constexpr (std::is_same_v<T, MoveJ>) return "movej " + target_name(p, op.target);
        if constexpr (std::is_same_v<T, MoveL>) return "movel " + target_name(p, op.target);
        if constexpr (std::is_same_v<T, MoveC>) {
          return fmt::format("movec {} {}", target_name(p, op.via), target_name(p, op.target));
        }
        if constexpr (std::is_same_v<T, IMov>) {
          return fmt::format("imov ({:g}, {:g}, {:g}) mm", op.offset_mm.x(), op.offset_mm.y(), op.offset_mm.z());
        }
        if constexpr (std::is_same_v<T, Touch>) return fmt::format("touch {}{}", op.sign > 0 ? '+' : '-', axis_name(op.axis));
        if constexpr (std::is_same_v<T, GetP>) return "getp " + variable_name(op.result);
        if constexpr (std::is_same_v<T, ArcOn>) return "arc on " + p.conditions[op.condition].name;
        if constexpr (std::is_same_v<T, ArcOff>) return "arc off";
      },
      in.op);
}

}  // namespace weldc::job
