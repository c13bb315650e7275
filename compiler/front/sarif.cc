#include "compiler/front/sarif.h"

#include <cctype>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace weldc {
namespace {

using Json = nlohmann::ordered_json;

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

Json location_of(const SourceManager& sources, Span span) {
  return Json{{"physicalLocation",
               {{"artifactLocation", {{"uri", artifact_uri(sources.file(span.file).path())}}},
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

std::string artifact_uri(const std::string& path) {
  if (!path.empty() && path.front() == '/') return "file://" + percent_encoded(path);
  return percent_encoded(path);
}

std::string render_sarif(const Diagnostics& diags, const SourceManager& sources, const std::string& docs_uri,
                         const std::string& version) {
  // Every lint rule, then the other ids the results use, in the order they appear.
  std::map<DiagId, int> index;
  Json rules = Json::array();
  auto describe = [&](DiagId id) {
    const DiagInfo& i = info(id);
    index[id] = static_cast<int>(rules.size());
    const std::string page = i.lint ? fmt::format("lint.md#{}", i.id) : "language.md#diagnostics";
    rules.push_back(Json{{"id", i.id},
                         {"shortDescription", {{"text", i.summary}}},
                         {"helpUri", docs_uri + "/" + page},
                         {"defaultConfiguration", {{"level", severity_name(i.severity)}}}});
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
      r["locations"] = Json::array({location_of(sources, d.span)});
      Json related = Json::array();
      for (const Label& l : d.secondary) {
        if (!l.span.valid()) continue;
        Json at = location_of(sources, l.span);
        at["id"] = static_cast<int>(related.size());
        at["message"] = {{"text", l.message}};
        related.push_back(at);
      }
      if (!related.empty()) r["relatedLocations"] = related;
    }
    results.push_back(r);
  }
  const Json tool{{"driver",
                   {{"name", "weldc"},
                    {"informationUri", docs_uri + "/lint.md"},
                    {"semanticVersion", version},
                    {"rules", rules}}}};
  const Json log{{"$schema", "https://json.schemastore.org/sarif-2.1.0.json"},
                 {"version", "2.1.0"},
                 {"runs", Json::array({Json{{"tool", tool}, {"results", results}}})}};
  return log.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace weldc
