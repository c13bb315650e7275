// The functions of the weld language's expressions, as a user calls them: the evaluator says
// them in its "unknown function" note, the language server in its signature help.
#pragma once

#include <string_view>
#include <vector>

namespace weldc {

struct FunctionSignature {
  std::string_view name;
  std::vector<std::string_view> parameters;  // as the docs name them
  std::string_view value;                    // what the call gives, and of what
};

const std::vector<FunctionSignature>& language_functions();

}  // namespace weldc
