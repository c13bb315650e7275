// The fields of one `{ ... }` read against the names they may have.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "compiler/front/ast.h"
#include "compiler/front/diagnostics.h"

namespace weldc {

// Reports unknown fields (with a suggestion) and fields given twice; `get` returns the field
// or null.
class FieldSet {
 public:
  FieldSet(const std::vector<ast::Field>& fields, std::vector<std::string> allowed, std::string_view where,
           Diagnostics& diags);
  const ast::Field* get(const std::string& name) const;

 private:
  const std::vector<ast::Field>& fields_;
};

}  // namespace weldc
