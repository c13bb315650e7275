// What the checks of every kind of declaration share: dimensions by name, lists of names
// for messages, duplicate-name reports, an evaluator of constants. Internal to sema/.
#pragma once

#include <algorithm>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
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
    const std::optional<Span> first = first_definition(n);
    if (!first) return true;
    Diagnostic& d = diags_.error(DiagId::E0201, n.span, fmt::format("{} '{}' is defined twice", what_, n.text));
    d.secondary.push_back({*first, "first defined here"});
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
  // Where `n`'s name was defined first, or none after noting `n` as its first definition.
  std::optional<Span> first_definition(const ast::Name& n) {
    if (few_.size() < kFew) {
      const auto it = std::lower_bound(few_.begin(), few_.end(), std::string_view(n.text),
                                       [](const Seen& a, std::string_view b) { return a.first < b; });
      if (it != few_.end() && it->first == n.text) return it->second;
      few_.insert(it, {n.text, n.span});
      if (few_.size() == kFew) many_.insert(few_.begin(), few_.end());  // from now on, in many_
      return std::nullopt;
    }
    const auto [it, inserted] = many_.emplace(n.text, n.span);
    if (inserted) return std::nullopt;
    return it->second;
  }

  Diagnostics& diags_;
  const char* what_;
  // A declaration's few dozen names, sorted, found without a node each; past kFew (a
  // generated file's thousands, where inserting into a vector would cost their square) a map.
  using Seen = std::pair<std::string_view, Span>;
  static constexpr size_t kFew = 64;
  std::vector<Seen> few_;
  std::map<std::string_view, Span> many_;
};

// An evaluator of expressions that name nothing.
inline Evaluator constant_evaluator(Diagnostics& diags) {
  return Evaluator(diags, [](const std::string&) { return std::optional<Value>(); });
}

// The names a scope binds, in order.
template <typename Map>
std::vector<std::string> names_of(const Map& scope) {
  std::vector<std::string> out;
  for (const auto& [name, _] : scope) out.push_back(name);
  return out;
}

}  // namespace weldc
