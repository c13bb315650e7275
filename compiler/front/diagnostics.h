// Diagnostics: one sink that every phase appends to, and never exits (STYLE: rustc, clang).
//
//   path:3:11: error: cannot add a length and an angle [E0301]
//       3 |   let x = 10 mm + 2 deg
//         |           ^^^^^ length
//         |                   ----- angle
//         = help: convert one side, or fix the unit
#pragma once

#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "compiler/front/source.h"

namespace weldc {

enum class Severity { Error, Warning, Note };

enum class DiagId {
#define DIAGNOSTIC(id, severity, summary) id,
#include "compiler/front/diagnostic_ids.def"
#undef DIAGNOSTIC
#define LINT_RULE(enumerator, id, severity, summary, fix) enumerator,
#include "compiler/front/lint_rules.def"
#undef LINT_RULE
};

struct DiagInfo {
  const char* id;
  Severity severity;
  const char* summary;
  bool lint = false;  // a rule of `weldc lint` (compiler/front/lint_rules.def)
  const char* fix = nullptr;  // a lint rule's: what to do about a finding
};
const DiagInfo& info(DiagId id);
// "error", "warning", "note".
const char* severity_name(Severity s);
const std::vector<DiagInfo>& all_diagnostics();

struct Label {
  Span span;
  std::string message;
};

struct Diagnostic {
  DiagId id;
  Span span;  // the primary location: the caret goes under it
  std::string message;
  std::string primary_label;      // text beside the caret, may be empty
  std::vector<Label> secondary;   // other spans that explain it
  std::vector<std::string> notes;
  std::string help;               // how to fix it, when we know
  // An edit that fixes it, where weldc is sure of one: `replacement` in place of `span` (an
  // empty span inserts there). The language server offers each as a quick fix.
  struct Fix {
    std::string title;
    Span span;
    std::string replacement;
  };
  std::vector<Fix> fixes;

  Severity severity() const { return info(id).severity; }
};

class Diagnostics {
 public:
  // As compilers do: past this many, errors are counted but not kept or shown.
  static constexpr int kMaxShown = 100;

  // Adds a diagnostic; an exact repeat of one before (the same id, place and message) is
  // counted but not kept.
  void report(Diagnostic d);
  // Adds an error and returns it, to add labels, notes and help to.
  Diagnostic& error(DiagId id, Span span, std::string message) { return add(id, span, std::move(message)); }
  // The same for a warning: shown and counted, but it fails nothing.
  Diagnostic& warning(DiagId id, Span span, std::string message) { return add(id, span, std::move(message)); }
  // An error that follows from one already shown (a name unknown because the file that may
  // declare it did not parse): counted, so that the step that met it fails, but not shown.
  // What it returns is not kept.
  Diagnostic& follow_on_error(DiagId id, Span span, std::string message);
  // And for a note: what was found, asked for, that is no fault.
  Diagnostic& note(DiagId id, Span span, std::string message) { return add(id, span, std::move(message)); }

  const std::vector<Diagnostic>& all() const { return list_; }
  // Every error and warning reported, repeats included: what a step compares before and
  // after to know whether it failed.
  int error_count() const { return errors_; }
  int warning_count() const { return warnings_; }
  bool has_errors() const { return errors_ > 0; }
  // Without the repeats: what a person is told there were.
  int distinct_error_count() const { return errors_ - repeated_errors_ - follow_on_errors_; }
  int distinct_warning_count() const { return warnings_ - repeated_warnings_; }
  // Errors counted beyond kMaxShown.
  int not_shown() const { return distinct_error_count() - shown_errors_; }

 private:
  bool keep(const Diagnostic& d);
  Diagnostic& add(DiagId id, Span span, std::string message);

  std::vector<Diagnostic> list_;
  int errors_ = 0;
  int warnings_ = 0;
  int shown_errors_ = 0;
  int repeated_errors_ = 0, repeated_warnings_ = 0, follow_on_errors_ = 0;
  std::set<std::tuple<int, int, uint32_t, std::string>> seen_;  // id, file, begin, message
  Diagnostic discarded_;  // what error() returns for an error past the limit
};

// The closest of `candidates` to `word` within two edits: what a "did you mean" help offers.
std::optional<std::string> closest(const std::string& word, const std::vector<std::string>& candidates);

// The text form above, ending in a newline.
std::string render_text(const Diagnostic& d, const SourceManager& sources);
// All of them, then a count line ("2 errors", "1 error, 3 warnings") when there are any.
std::string render_text(const Diagnostics& diags, const SourceManager& sources);

// `text` safe to print on a terminal: every control character but the line end and the tab
// (ESC, CR, a backspace, DEL, the C1 controls) written as \xHH or \u00HH, so that a name (a
// CSV file's, a section's) cannot move the cursor, recolour or rewrite what weldc printed.
std::string printable(std::string_view text);
// {"diagnostics": [...], "errors": N, "warnings": N}: positions 1-based, columns in characters.
std::string render_json(const Diagnostics& diags, const SourceManager& sources);

}  // namespace weldc
