#include "compiler/front/diagnostics.h"

#include <algorithm>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace weldc {
namespace {

const std::vector<DiagInfo> kDiagnostics = {
#define DIAGNOSTIC(id, severity, summary) {#id, Severity::severity, summary},
#include "compiler/front/diagnostic_ids.def"
#undef DIAGNOSTIC
#define LINT_RULE(enumerator, id, severity, summary, fix) {id, Severity::severity, summary, true, fix},
#include "compiler/front/lint_rules.def"
#undef LINT_RULE
};

// Columns a code point takes in a terminal: 2 for East Asian wide and fullwidth forms.
int display_width(char32_t c) {
  const bool wide = (c >= 0x1100 && c <= 0x115F) || (c >= 0x2E80 && c <= 0xA4CF) ||
                    (c >= 0xAC00 && c <= 0xD7A3) || (c >= 0xF900 && c <= 0xFAFF) ||
                    (c >= 0xFE30 && c <= 0xFE4F) || (c >= 0xFF00 && c <= 0xFF60) ||
                    (c >= 0xFFE0 && c <= 0xFFE6) || (c >= 0x1F300 && c <= 0x1F64F) ||
                    (c >= 0x20000 && c <= 0x3FFFD);
  return wide ? 2 : 1;
}

// A source line made safe to print, with the display column of every byte offset.
struct DisplayLine {
  std::string text;
  std::vector<int> column;  // column[i]: display column (0-based) where byte i starts
};

DisplayLine display(std::string_view line) {
  DisplayLine out;
  out.column.assign(line.size() + 1, 0);
  int col = 0;
  size_t i = 0;
  while (i < line.size()) {
    const unsigned char b = line[i];
    size_t length = b < 0x80 ? 1 : (b >> 5) == 0x6 ? 2 : (b >> 4) == 0xE ? 3 : (b >> 3) == 0x1E ? 4 : 0;
    bool valid = length > 0 && i + length <= line.size();
    char32_t c = 0;
    if (valid) {
      c = length == 1 ? b : (b & (0xFF >> (length + 1)));
      for (size_t k = 1; k < length; ++k) {
        const unsigned char cont = line[i + k];
        if ((cont & 0xC0) != 0x80) valid = false;
        c = (c << 6) | (cont & 0x3F);
      }
    }
    if (!valid) length = 1;
    for (size_t k = 0; k < length; ++k) out.column[i + k] = col;
    if (!valid || c == 0 || (c < 0x20 && c != '\t') || c == 0x7F) {
      out.text += "\xEF\xBF\xBD";  // U+FFFD: the bytes are not shown as they would garble
      col += 1;
    } else if (c == '\t') {
      const int to = (col / 4 + 1) * 4;
      out.text.append(to - col, ' ');
      col = to;
    } else {
      out.text.append(line.substr(i, length));
      col += display_width(c);
    }
    i += length;
  }
  out.column[line.size()] = col;
  return out;
}

// Lines longer than this many columns are shown as a window around the span.
constexpr int kLongLine = 100;

// The first byte of a line shown at or after a display column.
size_t byte_at_column(const DisplayLine& shown, int column) {
  size_t i = 0;
  while (i + 1 < shown.column.size() && shown.column[i] < column) ++i;
  return i;
}

int edit_distance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

int digits(int n) { return static_cast<int>(fmt::format("{}", n).size()); }

// "  3 |   let x = ..." then the marker line for [begin, end) with `mark` and its label.
void render_snippet(std::string& out, const SourceFile& file, Span span, char mark,
                    const std::string& label, int gutter, bool show_line) {
  const LineColumn at = file.line_column(span.begin);
  const uint32_t line_start = file.line_start(at.line);
  const std::string_view line = file.line(at.line);
  const DisplayLine shown = display(line);
  const uint32_t begin = std::min<uint32_t>(span.begin - line_start, line.size());
  const uint32_t end = std::clamp<uint32_t>(span.end > line_start ? span.end - line_start : 0,
                                            begin, line.size());
  int from = shown.column[begin];
  int width = std::max(1, shown.column[end] - from);
  std::string text = shown.text;
  if (shown.column[line.size()] > kLongLine) {
    // Show a window of the line around the span, marked with "...".
    const int first_column = std::max(0, from - kLongLine / 2);
    const DisplayLine window = display(line.substr(byte_at_column(shown, first_column),
                                                   byte_at_column(shown, first_column + kLongLine) -
                                                       byte_at_column(shown, first_column)));
    text = (first_column > 0 ? "..." : "") + window.text + "...";
    from = from - first_column + (first_column > 0 ? 3 : 0);
    width = std::min(width, kLongLine);
  }
  if (show_line) out += fmt::format("{:>{}} | {}\n", at.line, gutter, text);
  out += fmt::format("{:>{}} | {}{}", "", gutter, std::string(from, ' '), std::string(width, mark));
  if (!label.empty()) out += " " + label;
  out += "\n";
}

}  // namespace

std::optional<std::string> closest(const std::string& word, const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  int best_distance = 3;
  for (const std::string& c : candidates) {
    const int d = edit_distance(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

const char* severity_name(Severity s) {
  switch (s) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    case Severity::Note: return "note";
  }
  return "error";
}

const DiagInfo& info(DiagId id) { return kDiagnostics[static_cast<size_t>(id)]; }

const std::vector<DiagInfo>& all_diagnostics() { return kDiagnostics; }

namespace {

// A message quoting a megabyte-long name from a hostile file stays readable.
constexpr size_t kMaxMessage = 300;

void shorten(std::string& message) {
  if (message.size() <= kMaxMessage) return;
  size_t cut = kMaxMessage;
  while (cut > 0 && (static_cast<unsigned char>(message[cut]) & 0xC0) == 0x80) --cut;  // not inside a character
  message = message.substr(0, cut) + "...";
}

}  // namespace

bool Diagnostics::keep(const Diagnostic& d) {
  const bool error = d.severity() == Severity::Error, warning = d.severity() == Severity::Warning;
  errors_ += error;
  warnings_ += warning;
  // One mistake met twice (a declaration checked, then checked again where it is used) is
  // shown once; it is still counted, so that whatever met it again knows it failed.
  if (!seen_.insert({static_cast<int>(d.id), d.span.file, d.span.begin, d.message}).second) {
    repeated_errors_ += error;
    repeated_warnings_ += warning;
    return false;
  }
  if (!error) return true;
  if (shown_errors_ >= kMaxShown) return false;
  ++shown_errors_;
  return true;
}

Diagnostic& Diagnostics::follow_on_error(DiagId id, Span span, std::string message) {
  ++errors_;
  ++follow_on_errors_;
  discarded_ = Diagnostic();
  discarded_.id = id;
  discarded_.span = span;
  discarded_.message = std::move(message);
  return discarded_;
}

void Diagnostics::report(Diagnostic d) {
  shorten(d.message);
  if (keep(d)) list_.push_back(std::move(d));
}

Diagnostic& Diagnostics::add(DiagId id, Span span, std::string message) {
  Diagnostic d;
  d.id = id;
  d.span = span;
  d.message = std::move(message);
  shorten(d.message);
  if (!keep(d)) {
    discarded_ = std::move(d);
    return discarded_;
  }
  list_.push_back(std::move(d));
  return list_.back();
}

std::string render_text(const Diagnostic& d, const SourceManager& sources) {
  std::string out;
  const char* severity = severity_name(d.severity());
  if (!d.span.valid()) {
    out = fmt::format("weldc: {}: {} [{}]\n", severity, d.message, info(d.id).id);
  } else {
    const SourceFile& file = sources.file(d.span.file);
    const LineColumn at = file.line_column(d.span.begin);
    out = fmt::format("{}:{}:{}: {}: {} [{}]\n", file.path(), at.line, at.column, severity,
                      d.message, info(d.id).id);
    int gutter = digits(at.line);
    for (const Label& l : d.secondary) {
      if (l.span.valid()) gutter = std::max(gutter, digits(sources.file(l.span.file).line_column(l.span.begin).line));
    }
    // A file that could not be read has no text to show.
    if (!file.text().empty()) render_snippet(out, file, d.span, '^', d.primary_label, gutter, true);
    int shown_line = at.line;
    for (const Label& l : d.secondary) {
      if (!l.span.valid()) continue;
      const SourceFile& other = sources.file(l.span.file);
      const LineColumn where = other.line_column(l.span.begin);
      const bool same_line = l.span.file == d.span.file && where.line == shown_line;
      if (!same_line) {
        if (l.span.file != d.span.file) {
          out += fmt::format("{:>{}} --> {}:{}:{}\n", "", gutter, other.path(), where.line, where.column);
        }
        shown_line = where.line;
      }
      render_snippet(out, other, l.span, '-', l.message, gutter, !same_line);
    }
    for (const std::string& note : d.notes) out += fmt::format("{:>{}} = note: {}\n", "", gutter, note);
    if (!d.help.empty()) out += fmt::format("{:>{}} = help: {}\n", "", gutter, d.help);
    return out;
  }
  for (const std::string& note : d.notes) out += fmt::format("  = note: {}\n", note);
  if (!d.help.empty()) out += fmt::format("  = help: {}\n", d.help);
  return out;
}

std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = text[i];
    if ((c < 0x20 && c != '\n' && c != '\t') || c == 0x7f) {
      out += fmt::format("\\x{:02x}", c);
    } else if (c == 0xc2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) >= 0x80 &&
               static_cast<unsigned char>(text[i + 1]) <= 0x9f) {
      out += fmt::format("\\u00{:02x}", static_cast<unsigned char>(text[++i]));
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

std::string render_text(const Diagnostics& diags, const SourceManager& sources) {
  std::string out;
  for (const Diagnostic& d : diags.all()) out += printable(render_text(d, sources));
  if (diags.not_shown() > 0) out += fmt::format("weldc: note: {} more errors not shown\n", diags.not_shown());
  const int errors = diags.distinct_error_count(), warnings = diags.distinct_warning_count();
  auto count = [](int n, const char* what) { return fmt::format("{} {}{}", n, what, n == 1 ? "" : "s"); };
  if (errors > 0 && warnings > 0) out += fmt::format("{}, {}\n", count(errors, "error"), count(warnings, "warning"));
  else if (errors > 0) out += count(errors, "error") + "\n";
  else if (warnings > 0) out += count(warnings, "warning") + "\n";
  return out;
}

std::string render_json(const Diagnostics& diags, const SourceManager& sources) {
  auto where = [&](Span span, nlohmann::ordered_json& j) {
    if (!span.valid()) return;
    const SourceFile& file = sources.file(span.file);
    const LineColumn begin = file.line_column(span.begin);
    const LineColumn end = file.line_column(span.end);
    j["file"] = file.path();
    j["line"] = begin.line;
    j["column"] = begin.column;
    j["end_line"] = end.line;
    j["end_column"] = end.column;
  };
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const Diagnostic& d : diags.all()) {
    nlohmann::ordered_json j;
    j["id"] = info(d.id).id;
    j["severity"] = severity_name(d.severity());
    j["message"] = d.message;
    where(d.span, j);
    nlohmann::ordered_json labels = nlohmann::ordered_json::array();
    if (!d.primary_label.empty()) {
      nlohmann::ordered_json l;
      where(d.span, l);
      l["message"] = d.primary_label;
      l["primary"] = true;
      labels.push_back(l);
    }
    for (const Label& label : d.secondary) {
      nlohmann::ordered_json l;
      where(label.span, l);
      l["message"] = label.message;
      l["primary"] = false;
      labels.push_back(l);
    }
    j["labels"] = labels;
    j["notes"] = d.notes;
    if (!d.help.empty()) j["help"] = d.help;
    list.push_back(j);
  }
  nlohmann::ordered_json out;
  out["diagnostics"] = list;
  out["errors"] = diags.distinct_error_count();
  out["warnings"] = diags.distinct_warning_count();
  // Invalid UTF-8 in a message (a name quoted from a bad file) must not throw.
  return out.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace weldc
