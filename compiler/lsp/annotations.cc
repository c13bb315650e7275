#include "compiler/lsp/annotations.h"

#include <algorithm>
#include <map>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "compiler/front/units.h"
#include "compiler/lsp/fixes.h"
#include "compiler/lsp/names.h"
#include "compiler/sema/scope.h"

namespace weldc {
namespace {

// The legend's order: the indices below.
enum TokenType { kNamespace, kType, kClass, kFunction, kParameter, kVariable, kEnumMember, kEvent, kUnitToken };
enum TokenModifier { kDeclaration = 1 };

// A declaration's kind (names.h) as a token type.
int token_type(const std::string& kind) {
  if (kind == "section type") return kType;
  if (kind == "robot model" || kind == "robot system") return kClass;
  if (kind == "standard program") return kFunction;
  if (kind == "param") return kParameter;
  if (kind == "teaching point" || kind == "H-point") return kEnumMember;
  if (kind == "welding condition") return kEvent;
  if (kind == "block" || kind.starts_with("section of block")) return kNamespace;
  return kVariable;  // a let, a plate, a P variable
}

bool unit_char(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '/' || c == '%'; }

// The units written in `text`: a unit's word after a number or a list's `)`, outside comments
// and strings.
std::vector<SemanticToken> units_in(const std::string& text) {
  std::vector<SemanticToken> out;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"' || c == '\n') in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
      i = std::min(text.find('\n', i), text.size());
    } else if (unit_char(c) && (i == 0 || !(std::isalnum(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '_'))) {
      size_t end = i;
      while (end < text.size() && unit_char(text[end])) ++end;
      if (end < text.size() && (std::isdigit(static_cast<unsigned char>(text[end])) || text[end] == '_')) {
        while (end < text.size() && (std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '_')) ++end;
        i = end - 1;  // a name with digits, not a unit
        continue;
      }
      size_t before = i;
      while (before > 0 && (text[before - 1] == ' ' || text[before - 1] == '\t')) --before;
      const bool after_value = before > 0 && (std::isdigit(static_cast<unsigned char>(text[before - 1])) || text[before - 1] == ')');
      if (after_value && find_unit(std::string_view(text).substr(i, end - i))) {
        out.push_back({static_cast<uint32_t>(i), static_cast<uint32_t>(end), kUnitToken, 0});
      }
      i = end - 1;
    }
  }
  return out;
}

// What kind of value a let holds, as a hint says it: `length`, `point (mm)`, ...
std::string kind_of(const Value& v) {
  if (v.kind == Value::Kind::kNumber) return dimension_name(v.dimension);
  if (v.kind == Value::Kind::kVector) return v.dimension.dimensionless() ? "point" : fmt::format("point ({})", canonical_unit(v.dimension));
  std::string described = describe(v);
  return described.substr(described.find(' ') + 1);  // without its article
}

}  // namespace

const std::vector<std::string>& semantic_token_types() {
  static const std::vector<std::string> types = {"namespace", "type", "class", "function", "parameter",
                                                 "variable", "enumMember", "event", "unit"};
  return types;
}
const std::vector<std::string>& semantic_token_modifiers() {
  static const std::vector<std::string> modifiers = {"declaration"};
  return modifiers;
}

std::vector<SemanticToken> semantic_tokens(const Workspace& ws, int source) {
  std::vector<SemanticToken> out;
  for (const NameUse& use : names_of(ws, source)) {
    const Span d = use.declaration->name;
    const bool declaration = d.file == use.span.file && d.begin == use.span.begin;
    out.push_back({use.span.begin, use.span.end, token_type(use.declaration->kind), declaration ? kDeclaration : 0});
  }
  const std::vector<SemanticToken> units = units_in(ws.sources().file(source).text());
  out.insert(out.end(), units.begin(), units.end());
  std::stable_sort(out.begin(), out.end(), [](const SemanticToken& a, const SemanticToken& b) { return a.begin < b.begin; });
  // A name is never a unit too (a parameter named `m` after a number is the checker's to say).
  out.erase(std::unique(out.begin(), out.end(), [](const SemanticToken& a, const SemanticToken& b) { return a.begin == b.begin; }),
            out.end());
  return out;
}

std::vector<InlayHint> inlay_hints(const Workspace& ws, int source, uint32_t begin, uint32_t end) {
  std::vector<InlayHint> out;
  const ast::File* file = ws.file(source);
  if (file == nullptr) return out;
  auto in_range = [&](Span s) { return s.end >= begin && s.begin <= end; };
  Diagnostics ignored;  // the checker says what is wrong; a hint that cannot be worked out is not shown
  auto let_hints = [&](const auto& items, const Scope& names) {
    for (const auto& item : items) {
      const auto* let = std::get_if<ast::Let>(&item);
      if (let == nullptr || !in_range(let->name.span)) continue;
      if (const auto it = names.find(let->name.text); it != names.end()) out.push_back({let->name.span.end, ": " + kind_of(it->second), 1});
    }
  };
  for (const ast::Declaration& decl : file->declarations) {
    if (const auto* section = std::get_if<ast::Section>(&decl)) {
      if (const auto scope = section_scope(ignored, *section)) let_hints(section->items, *scope);
    } else if (const auto* rules = std::get_if<ast::Rules>(&decl)) {
      const auto type = ws.section(rules->section.text);
      const auto scope = type ? section_scope(ignored, *type.decl) : std::nullopt;
      Scope names;
      if (scope && rule_points(ignored, *rules, *scope, &names)) let_hints(rules->items, names);
    } else if (const auto* program = std::get_if<ast::Program>(&decl)) {
      const auto type = ws.section(program->section.text);
      const auto rules = ws.rules_for(program->section.text);
      if (!type || !rules || !program->proven_on) continue;
      const auto member = standard_member_points(ignored, *type.decl, *rules.decl, *program->proven_on);
      if (!member) continue;
      for (const ast::TeachPoint& t : program->teach) {
        if (!t.at || !in_range(t.at->span)) continue;
        if (const auto it = member->find(t.at->text); it != member->end()) out.push_back({t.at->span.end, " = " + value_text(it->second), 1});
      }
    } else if (const auto* block = std::get_if<ast::Block>(&decl)) {
      if (block->header) continue;  // a table shows every value in its cells
      for (const ast::BlockSection& section : block->sections) {
        if (!in_range(section.values.span)) continue;
        const std::vector<std::string> defaults = defaults_not_given(ws, section);
        if (!defaults.empty()) out.push_back({section.values.span.end, fmt::format("{}", fmt::join(defaults, ", ")), 2});
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const InlayHint& a, const InlayHint& b) { return a.at < b.at; });
  return out;
}

}  // namespace weldc
