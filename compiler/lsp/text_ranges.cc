#include "compiler/lsp/text_ranges.h"

#include <algorithm>
#include <cctype>

namespace weldc {
namespace {

bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// A line without its comment and strings: what braces and parentheses it has.
std::string code_of(std::string_view line) {
  std::string code;
  bool in_string = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_string) {
      if (c == '\\' && i + 1 < line.size()) ++i;
      else if (c == '"') in_string = false;
      code += ' ';
      continue;
    }
    if (c == '/' && i + 1 < line.size() && line[i + 1] == '/') break;
    if (c == '"') in_string = true;
    code += in_string ? ' ' : c;
  }
  return code;
}

std::string_view trimmed(std::string_view line) {
  const size_t start = line.find_first_not_of(" \t\r");
  return start == std::string_view::npos ? std::string_view() : line.substr(start);
}

}  // namespace

std::vector<FoldingRange> folding_ranges(std::string_view text) {
  std::vector<FoldingRange> out;
  std::vector<int> open;  // the lines of the braces not closed yet
  int comments_from = -1, imports_from = -1, last_import = -1;
  auto close_run = [&](int& from, int last, const char* kind) {
    if (from >= 0 && last > from) out.push_back({from, last, kind});
    from = -1;
  };
  int line = 0;
  for (size_t at = 0; at <= text.size(); ++line) {
    const size_t end = std::min(text.find('\n', at), text.size());
    const std::string_view whole = text.substr(at, end - at);
    const std::string_view start = trimmed(whole);
    if (start.starts_with("//")) {
      if (comments_from < 0) comments_from = line;
    } else {
      close_run(comments_from, line - 1, "comment");
    }
    // Imports with blank lines or comments between them are one run.
    if (start.starts_with("import") && (start.size() == 6 || !name_char(start[6]))) {
      if (imports_from < 0) imports_from = line;
      last_import = line;
    } else if (!start.empty() && !start.starts_with("//")) {
      close_run(imports_from, last_import, "imports");
    }
    for (const char c : code_of(whole)) {
      if (c == '{') {
        open.push_back(line);
      } else if (c == '}' && !open.empty()) {
        // Folded up to the line before the closing brace, which stays in sight.
        const int from = open.back();
        open.pop_back();
        const int to = trimmed(whole).starts_with("}") ? line - 1 : line;
        if (to > from) out.push_back({from, to, ""});
      }
    }
    at = end + 1;
  }
  close_run(comments_from, line - 1, "comment");
  close_run(imports_from, last_import, "imports");
  std::sort(out.begin(), out.end(), [](const FoldingRange& a, const FoldingRange& b) {
    return a.start_line != b.start_line ? a.start_line < b.start_line : a.end_line > b.end_line;
  });
  return out;
}

std::optional<CallAt> call_at(std::string_view text, size_t offset) {
  offset = std::min(offset, text.size());
  const size_t line_start = offset == 0 ? 0 : text.rfind('\n', offset - 1) + 1;  // npos + 1 is 0
  const std::string code = code_of(text.substr(line_start, offset - line_start));
  if (code.size() < offset - line_start) return std::nullopt;  // the cursor is in a comment
  // Each open parenthesis: the function before it (none for a list), and its commas so far.
  std::vector<CallAt> open;
  for (size_t i = 0; i < code.size(); ++i) {
    if (code[i] == '(') {
      size_t begin = i;
      while (begin > 0 && name_char(code[begin - 1])) --begin;
      open.push_back({code.substr(begin, i - begin), 0});
    } else if (code[i] == ')' && !open.empty()) {
      open.pop_back();
    } else if (code[i] == ',' && !open.empty()) {
      ++open.back().argument;
    }
  }
  // Inside a list that is an argument (box_at's size), the call's.
  while (!open.empty() && open.back().function.empty()) open.pop_back();
  if (open.empty()) return std::nullopt;
  return open.back();
}

}  // namespace weldc
