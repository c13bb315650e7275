// weldc lint: the files' standard programs (and reference-format jobs) against the lint rules,
// as text, JSON or SARIF.
#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "compiler/backends/ref_reader.h"
#include "compiler/driver/commands.h"
#include "compiler/front/sarif.h"
#include "compiler/front/workspace.h"
#include "compiler/lint/lint.h"

namespace weldc {

namespace fs = std::filesystem;

int run_lint(const std::vector<std::string>& files, const LintCommandOptions& options, std::ostream& out,
             std::ostream& err) {
  LintOptions lint;
  for (const std::string& rule : options.rules) {
    const auto& all = all_diagnostics();
    const bool known = std::any_of(all.begin(), all.end(), [&](const DiagInfo& i) { return i.lint && rule == i.id; });
    if (!known) return usage_error(err, "lint", fmt::format("--rule: '{}' is no lint rule (docs/lint.md lists them)", rule));
    lint.rules.push_back(rule);
  }
  lint.range.margins = options.margins;
  lint.range.threads = options.threads;
  // A reference job does not say which robot system runs it: --robots names it.
  std::vector<std::string> jobs, sources;
  for (const std::string& f : files) (fs::path(f).extension() == ".job" ? jobs : sources).push_back(f);
  if (!jobs.empty() && options.robots.size() != 1) {
    return usage_error(err, "lint",
                       fmt::format("--robots: a reference job does not say which robot system runs it: name that one "
                                   "system (--robots SYS){}",
                                   options.robots.empty() ? "" : fmt::format(", not {}", options.robots.size())));
  }
  Diagnostics diags;
  Workspace ws(diags, stdlib_of(options.common));
  for (const std::string& f : sources) ws.load(f);
  for (const std::string& robot : options.robots) {
    // A name the files do not declare: the standard library's, if it has one.
    if (!ws.robot(robot) && ws.load_stdlib("robots/" + robot) < 0) {
      return usage_error(err, "lint", fmt::format("--robots: no robot system '{}' in the files or the standard library", robot));
    }
    lint.robots.push_back(robot);
  }
  lint_programs(ws, lint);
  for (const std::string& f : jobs) {
    const int source = ws.read_data(f);
    if (source < 0) continue;  // reported: the file cannot be read
    std::optional<RefJob> job = read_ref_job(ws.sources(), source, diags);
    if (!job) continue;
    job->program.name = fs::path(f).stem().string();
    lint_job(ws, std::move(job->program), options.robots.front(), lint);
  }
  const bool failed = diags.has_errors() || (options.deny_warnings && diags.warning_count() > 0);
  if (options.sarif) {
    out << render_sarif(diags, ws.sources(), artifact_uri(WELDC_DOCS_DIR), WELDC_VERSION);
  } else {
    report(diags, ws.sources(), options.common, out, err);
  }
  return failed ? 1 : 0;
}

}  // namespace weldc
