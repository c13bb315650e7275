#include "compiler/lint/allow.h"

#include <optional>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace weldc {
namespace {

constexpr std::string_view kMarker = "// lint:";

struct Allow {
  Span span;          // the comment
  int line = 0;       // the line it stands on
  int target = 0;     // the line it is for: the next that is not an allow itself
  std::string rule;   // empty: unreadable
  std::string problem;  // why it is not a valid allow, if it is not
  bool used = false;
};

std::optional<DiagId> lint_rule(const std::string& id) {
  const auto& all = all_diagnostics();
  for (size_t i = 0; i < all.size(); ++i) {
    if (all[i].lint && id == all[i].id) return static_cast<DiagId>(i);
  }
  return std::nullopt;
}

// The allow a line holds, if it is a `// lint:` comment line.
std::optional<Allow> allow_on(const SourceFile& file, int file_id, int line) {
  const std::string_view text = file.line(line);
  const size_t start = text.find_first_not_of(" \t");
  if (start == std::string_view::npos || text.substr(start, kMarker.size()) != kMarker) return std::nullopt;
  Allow a;
  a.line = line;
  const uint32_t begin = file.line_start(line) + static_cast<uint32_t>(start);
  a.span = {file_id, begin, file.line_start(line) + static_cast<uint32_t>(text.size())};
  std::string_view rest = text.substr(start + kMarker.size());
  auto skip_blanks = [&] { rest.remove_prefix(std::min(rest.size(), rest.find_first_not_of(" \t"))); };
  skip_blanks();
  if (!rest.starts_with("allow ")) {
    a.problem = "a lint comment reads `// lint: allow RULE \"why\"`";
    return a;
  }
  rest.remove_prefix(6);
  skip_blanks();
  const size_t rule_end = std::min(rest.size(), rest.find_first_of(" \t"));
  a.rule = std::string(rest.substr(0, rule_end));
  rest.remove_prefix(rule_end);
  skip_blanks();
  if (!lint_rule(a.rule)) {
    a.problem = fmt::format("'{}' is no lint rule", a.rule);
    return a;
  }
  const bool quoted = rest.size() >= 2 && rest.front() == '"' && rest.find('"', 1) == rest.size() - 1;
  if (!quoted || rest.find_first_not_of(" \t\"") == std::string_view::npos) {
    a.problem = fmt::format("the allow of '{}' gives no reason", a.rule);
  }
  return a;
}

}  // namespace

std::vector<Diagnostic> apply_allows(const SourceManager& sources, const std::vector<int>& files,
                                     std::vector<Diagnostic> findings) {
  std::vector<Allow> allows;
  for (const int f : files) {
    const SourceFile& file = sources.file(f);
    for (int line = 1; line <= file.line_count(); ++line) {
      if (std::optional<Allow> a = allow_on(file, f, line)) allows.push_back(std::move(*a));
    }
  }
  // Allows on consecutive lines are all for the line after the last of them.
  for (size_t i = allows.size(); i-- > 0;) {
    const bool stacked = i + 1 < allows.size() && allows[i + 1].span.file == allows[i].span.file &&
                         allows[i + 1].line == allows[i].line + 1;
    allows[i].target = stacked ? allows[i + 1].target : allows[i].line + 1;
  }
  std::vector<Diagnostic> kept;
  for (Diagnostic& d : findings) {
    bool silenced = false;
    if (d.span.valid() && info(d.id).lint) {
      const int line = sources.file(d.span.file).line_column(d.span.begin).line;
      for (Allow& a : allows) {
        if (a.problem.empty() && a.span.file == d.span.file && a.target == line && a.rule == info(d.id).id) {
          a.used = silenced = true;
        }
      }
    }
    if (!silenced) kept.push_back(std::move(d));
  }
  for (const Allow& a : allows) {
    if (a.problem.empty() && a.used) continue;
    Diagnostic d;
    d.id = DiagId::LintAllow;
    d.span = a.span;
    if (!a.problem.empty()) {
      d.message = a.problem;
      d.help = "write `// lint: allow RULE \"why\"` on the line before the finding, with the rule's id and a reason";
    } else {
      d.message = fmt::format("the allow of '{}' silences nothing", a.rule);
      d.primary_label = "no such finding on the next line";
      d.help = "remove it: what it was for is gone";
    }
    kept.push_back(std::move(d));
  }
  return kept;
}

}  // namespace weldc
