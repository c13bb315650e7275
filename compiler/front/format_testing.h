// For tests of weldc fmt: a weld file with its layout scrambled and its meaning kept.
#pragma once

#include <cctype>
#include <cstdint>
#include <random>
#include <string>
#include <string_view>

namespace weldc::format_testing {

// `text` (a weld file that parses) with its layout scrambled, the same for the same seed:
// indentation and the spaces between tokens changed, spaces added and taken away beside
// punctuation, lines broken between tokens, lines ends made CRLF, empty lines doubled.
// Comments, strings and empty lines stay where they were relative to the code: a line that
// holds a comment is not broken (its comment would come to stand on a line of its own).
inline std::string mangled(std::string_view text, uint32_t seed) {
  std::minstd_rand rng(seed);
  auto chance = [&](uint32_t percent) { return rng() % 100 < percent; };
  auto spaces = [&] { return std::string(rng() % 4, ' ') + (chance(30) ? "\t" : ""); };
  std::string out;
  size_t line_begin = 0;
  while (line_begin < text.size()) {
    size_t line_end = text.find('\n', line_begin);
    if (line_end == std::string_view::npos) line_end = text.size();
    const std::string_view line = text.substr(line_begin, line_end - line_begin);
    // Where the line's comment starts, outside any string.
    size_t comment = std::string_view::npos;
    bool in_string = false;
    for (size_t i = 0; i < line.size(); ++i) {
      if (in_string) {
        if (line[i] == '\\') ++i;
        else if (line[i] == '"') in_string = false;
      } else if (line[i] == '"') {
        in_string = true;
      } else if (line.substr(i, 2) == "//") {
        comment = i;
        break;
      }
    }
    const bool may_break = comment == std::string_view::npos;
    const std::string_view code = line.substr(0, comment);
    size_t i = 0;
    while (i < code.size() && code[i] == ' ') ++i;
    out += spaces();  // the indentation
    auto punctuation = [](char c) { return c == ',' || c == '(' || c == ')' || c == '{' || c == '}' || c == '='; };
    in_string = false;
    for (; i < code.size(); ++i) {
      const char c = code[i];
      if (in_string) {
        out += c;
        if (c == '\\' && i + 1 < code.size()) out += code[++i];
        else if (c == '"') in_string = false;
        continue;
      }
      if (c == '"') in_string = true;
      if (c != ' ') {
        out += c;
        const bool opens = c == ',' || c == '(' || c == '{';
        if (opens && i + 1 < code.size() && code[i + 1] != ' ' && chance(30)) out += ' ';
        continue;
      }
      size_t end = i;
      while (end < code.size() && code[end] == ' ') ++end;
      const bool beside_punctuation = punctuation(code[i - 1]) || (end < code.size() && punctuation(code[end]));
      // A unit stays on the line of its number: `20 %`, `(0, 10, 0) mm`.
      const bool before_unit = (std::isdigit(static_cast<unsigned char>(code[i - 1])) || code[i - 1] == ')') &&
                               end < code.size() && (std::isalpha(static_cast<unsigned char>(code[end])) || code[end] == '%');
      if (end == code.size()) {
        out += std::string(end - i, ' ');  // the spaces before the comment
      } else if (beside_punctuation && chance(25)) {
        // taken away
      } else if (may_break && !before_unit && chance(20)) {
        out += '\n' + spaces() + ' ';
      } else {
        out += ' ' + spaces();
      }
      i = end - 1;
    }
    out += line.substr(code.size());
    if (chance(20)) out += "  ";  // spaces at the end of the line
    if (line_end < text.size()) {
      out += chance(20) ? "\r\n" : "\n";
      if (line.empty() && chance(50)) out += "\n";  // an empty line doubled
    }
    line_begin = line_end + 1;
  }
  return out;
}

}  // namespace weldc::format_testing
