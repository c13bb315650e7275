#include "compiler/front/sarif.h"

#include <cctype>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace weldc {
namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

std::string percent_encoded(const std::string& path) {
  std::string out;
  for (const unsigned char c : path) {
    const bool plain = std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~';
    out += plain ? std::string(1, static_cast<char>(c)) : fmt::format("%{:02X}", c);
  }
  return out;
}

Json region_of(const SourceManager& sources, Span span) {
  const SourceFile& file = sources.file(span.file);
  const LineColumn begin = file.line_column(span.begin), end = file.line_column(span.end);
  return Json{{"startLine", begin.line}, {"startColumn", begin.column}, {"endLine", end.line}, {"endColumn", end.column}};
}

// A file as SARIF names it: relative to %SRCROOT% where it is under the run's root (as a code
// host maps results to its repository's files), else an absolute file:// URI.
Json artifact_location(const std::string& path, const fs::path& root) {
  const fs::path absolute = fs::absolute(path).lexically_normal();
  const fs::path relative = absolute.lexically_relative(root);
  if (!relative.empty() && *relative.begin() != "..") {
    return Json{{"uri", percent_encoded(relative.generic_string())}, {"uriBaseId", "%SRCROOT%"}};
  }
  return Json{{"uri", "file://" + percent_encoded(absolute.generic_string())}};
}

Json location_of(const SourceManager& sources, Span span, const fs::path& root) {
  return Json{{"physicalLocation",
               {{"artifactLocation", artifact_location(sources.file(span.file).path(), root)},
                {"region", region_of(sources, span)}}}};
}

// The text of a result: the message, then its notes and help, as a person reads them.
std::string text_of(const Diagnostic& d) {
  std::string text = d.message;
  for (const std::string& note : d.notes) text += "\nnote: " + note;
  if (!d.help.empty()) text += "\nhelp: " + d.help;
  return text;
}

}  // namespace

std::string render_sarif(const Diagnostics& diags, const SourceManager& sources, const SarifRun& run) {
  const fs::path root = fs::absolute(run.root).lexically_normal();
  // Every lint rule, then the other ids the results use, in the order they appear.
  std::map<DiagId, int> index;
  Json rules = Json::array();
  auto describe = [&](DiagId id) {
    const DiagInfo& i = info(id);
    index[id] = static_cast<int>(rules.size());
    std::string summary = i.summary;
    if (!summary.empty()) summary[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(summary[0])));
    // A lint rule's fix is its own; another diagnostic's is in its message's help, where weldc knows one.
    const std::string full = i.lint ? fmt::format("{}: a rule of weldc lint ({} by default).", summary, severity_name(i.severity))
                                    : fmt::format("{}: a diagnostic of the weld language's checker ({}).", summary,
                                                  severity_name(i.severity));
    const std::string help =
        i.lint ? fmt::format("Fix: {}.", i.fix)
               : std::string("The message says what is wrong and, where weldc knows, what to do (its help line).");
    const std::string where = i.lint ? fmt::format("docs/lint.md, `{}`", i.id) : "docs/language.md, the table of diagnostics";
    Json rule{{"id", i.id},
              {"shortDescription", {{"text", i.summary}}},
              {"fullDescription", {{"text", full}}},
              {"help", {{"text", help + " See " + where + "."}, {"markdown", fmt::format("{}\n\nSee {}.", help, where)}}},
              {"defaultConfiguration", {{"level", severity_name(i.severity)}}}};
    if (!run.docs_url.empty()) {
      rule["helpUri"] = run.docs_url + "/" + (i.lint ? fmt::format("lint.md#{}", i.id) : "language.md#diagnostics");
    }
    rules.push_back(std::move(rule));
  };
  const auto& all = all_diagnostics();
  for (size_t k = 0; k < all.size(); ++k) {
    if (all[k].lint) describe(static_cast<DiagId>(k));
  }
  for (const Diagnostic& d : diags.all()) {
    if (!index.count(d.id)) describe(d.id);
  }
  Json results = Json::array();
  for (const Diagnostic& d : diags.all()) {
    Json r{{"ruleId", info(d.id).id}, {"ruleIndex", index[d.id]}, {"level", severity_name(d.severity())},
           {"message", {{"text", text_of(d)}}}};
    if (d.span.valid()) {
      r["locations"] = Json::array({location_of(sources, d.span, root)});
      Json related = Json::array();
      for (const Label& l : d.secondary) {
        if (!l.span.valid()) continue;
        Json at = location_of(sources, l.span, root);
        at["id"] = static_cast<int>(related.size());
        at["message"] = {{"text", l.message}};
        related.push_back(at);
      }
      if (!related.empty()) r["relatedLocations"] = related;
    }
    results.push_back(r);
  }
  Json driver{{"name", "weldc"}, {"semanticVersion", run.version}};
  if (!run.docs_url.empty()) driver["informationUri"] = run.docs_url + "/lint.md";
  driver["rules"] = rules;
  const Json tool{{"driver", driver}};
  // The root as a directory URI: its path, then a '/'.
  std::string root_uri = "file://" + percent_encoded(root.generic_string());
  if (!root_uri.ends_with('/')) root_uri += '/';
  Json sarif_run{{"tool", tool}, {"originalUriBaseIds", {{"%SRCROOT%", {{"uri", root_uri}}}}}};
  if (run.repository) {
    sarif_run["versionControlProvenance"] = Json::array(
        {Json{{"repositoryUri", run.repository->uri}, {"revisionId", run.repository->revision}, {"mappedTo", {{"uriBaseId", "%SRCROOT%"}}}}});
  }
  sarif_run["results"] = results;
  const Json log{{"$schema", "https://json.schemastore.org/sarif-2.1.0.json"},
                 {"version", "2.1.0"},
                 {"runs", Json::array({sarif_run})}};
  return log.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace weldc
