// weldc lint: the files' standard programs (and reference-format jobs) against the lint rules,
// as text, JSON or SARIF.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "compiler/backends/ref_reader.h"
#include "compiler/driver/commands.h"
#include "compiler/front/sarif.h"
#include "compiler/front/workspace.h"
#include "compiler/lint/lint.h"

namespace weldc {

namespace fs = std::filesystem;

namespace {

// What `git -C DIR ARGS` prints on its first line, if git runs and succeeds.
std::optional<std::string> git_line(const fs::path& dir, const std::string& args) {
  std::string quoted = "'";
  for (const char c : dir.string()) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  quoted += "'";
  FILE* pipe = ::popen(fmt::format("git -C {} {} 2>/dev/null", quoted, args).c_str(), "r");
  if (pipe == nullptr) return std::nullopt;
  std::string out;
  char buffer[4096];
  while (const size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  if (::pclose(pipe) != 0 || out.empty()) return std::nullopt;
  return out.substr(0, out.find('\n'));
}

// A git remote as an absolute URI, as SARIF wants one: `https://...` as it is, a path as a file
// URI, and the scp-like `git@host:owner/repo.git` as `ssh://git@host/owner/repo.git`.
std::string remote_uri(const std::string& remote) {
  if (remote.find("://") != std::string::npos) return remote;
  if (remote.starts_with('/')) return "file://" + remote;
  if (const size_t colon = remote.find(':'); colon != std::string::npos) {
    return "ssh://" + remote.substr(0, colon) + "/" + remote.substr(colon + 1);
  }
  return "file://" + fs::absolute(remote).lexically_normal().generic_string();
}

// The SARIF log's run: its root, and the git repository whose top it is (its remote's URI, or
// the repository's own folder as a file:// URI, and the commit checked out), where it is one.
SarifRun sarif_run(const std::string& given_root) {
  SarifRun run;
  run.root = fs::absolute(given_root.empty() ? fs::current_path() : fs::path(given_root)).lexically_normal();
  run.version = WELDC_VERSION;
  run.docs_url = WELDC_DOCS_URL;
  const std::optional<std::string> top = git_line(run.root, "rev-parse --show-toplevel");
  const std::optional<std::string> head = git_line(run.root, "rev-parse HEAD");
  std::error_code ec;
  if (top && head && fs::equivalent(*top, run.root, ec)) {
    const std::optional<std::string> remote = git_line(run.root, "config --get remote.origin.url");
    run.repository = SarifRun::Repository{remote ? remote_uri(*remote) : "file://" + fs::path(*top).generic_string(), *head};
  }
  return run;
}

}  // namespace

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
    out << render_sarif(diags, ws.sources(), sarif_run(options.sarif_root));
  } else {
    report(diags, ws.sources(), options.common, out, err);
  }
  return failed ? 1 : 0;
}

}  // namespace weldc
