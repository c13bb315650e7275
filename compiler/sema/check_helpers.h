// What the checks of every kind of declaration share: dimensions by name, lists of names
// for messages, duplicate-name reports. Internal to sema/.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "compiler/sema/eval.h"

namespace weldc {

inline const Dimension kLength = Dimension::of(Dimension::kLength);
inline const Dimension kAngle = Dimension::of(Dimension::kAngle);
inline const Dimension kTime = Dimension::of(Dimension::kTime);
inline const Dimension kSpeed = kLength / kTime;

// 'a', 'b', 'c' (or "none"): names in a message.
inline std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "'" : ", '") + n + "'";
  return out.empty() ? "none" : out;
}

// Reports E0201 for a name seen before in the same declaration.
class NameSet {
 public:
  NameSet(Diagnostics& diags, const char* what) : diags_(diags), what_(what) {}
  // `n` must outlive the set: its text is kept as a view (the names are the syntax tree's).
  bool add(const ast::Name& n) {
    const auto [it, inserted] = seen_.emplace(n.text, n.span);
    if (inserted) return true;
    Diagnostic& d = diags_.error(DiagId::E0201, n.span, fmt::format("{} '{}' is defined twice", what_, n.text));
    d.secondary.push_back({it->second, "first defined here"});
    return false;
  }
  // As add, where the names `outer` binds are taken too: the scope of `kind` `owner` (a
  // section type) that these names add to, named in a note.
  template <typename Map>
  bool add(const ast::Name& n, const Map& outer, std::string_view kind, std::string_view owner) {
    if (outer.count(n.text) == 0) return add(n);
    diags_.error(DiagId::E0201, n.span, fmt::format("{} '{}' is defined twice", what_, n.text))
        .notes.push_back(fmt::format("{} '{}' defines '{}'", kind, owner, n.text));
    return false;
  }

 private:
  Diagnostics& diags_;
  const char* what_;
  std::map<std::string_view, Span, NameOrder> seen_;  // views of the syntax tree's names, not copies
};

// The names a scope binds, in order.
template <typename Map>
std::vector<std::string> names_of(const Map& scope) {
  std::vector<std::string> out;
  for (const auto& [name, _] : scope) out.push_back(name);
  return out;
}

}  // namespace weldc
