#include "compiler/sema/field_set.h"

#include <algorithm>

#include <fmt/format.h>

namespace weldc {

FieldSet::FieldSet(const std::vector<ast::Field>& fields, std::vector<std::string> allowed, std::string_view where,
                   Diagnostics& diags)
    : fields_(fields) {
  for (size_t i = 0; i < fields.size(); ++i) {
    const ast::Field& f = fields[i];
    if (std::find(allowed.begin(), allowed.end(), f.key.text) == allowed.end()) {
      Diagnostic& d = diags.error(DiagId::E0400, f.key.span, fmt::format("{} has no field '{}'", where, f.key.text));
      if (auto near = closest(f.key.text, allowed)) d.help = fmt::format("did you mean '{}'?", *near);
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      d.notes.push_back(fmt::format("the fields of {} are {}", where, list));
      continue;
    }
    for (size_t k = 0; k < i; ++k) {
      if (fields[k].key.text != f.key.text) continue;
      Diagnostic& d = diags.error(DiagId::E0402, f.key.span, fmt::format("'{}' is given twice", f.key.text));
      d.secondary.push_back({fields[k].key.span, "first given here"});
    }
  }
}

const ast::Field* FieldSet::get(const std::string& name) const {
  for (const ast::Field& f : fields_) {
    if (f.key.text == name) return &f;
  }
  return nullptr;
}

}  // namespace weldc
