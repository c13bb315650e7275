// Diagnostics as a SARIF 2.1.0 log (OASIS's Static Analysis Results Interchange Format, what
// code-scanning services read): one run, weldc as its tool with every lint rule described
// (and any other diagnostic id the results use), one result per diagnostic, in the form GitHub
// code scanning takes (every rule with its full description and help; files under the run's
// root as URIs relative to %SRCROOT%).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "compiler/front/diagnostics.h"
#include "compiler/front/source.h"

namespace weldc {

struct SarifRun {
  std::filesystem::path root;  // %SRCROOT%, absolute: the files under it are named relative to it
  std::string version;         // weldc's, the tool's semantic version
  // Where weldc's docs/ are published (a URL), for the rules' helpUri and the tool's
  // informationUri; none given: both left out (a path into a build tree helps no code host).
  std::string docs_url;
  // The root's git repository, where it is the top of one: its URI and the commit checked out.
  struct Repository {
    std::string uri, revision;
  };
  std::optional<Repository> repository;
};

std::string render_sarif(const Diagnostics& diags, const SourceManager& sources, const SarifRun& run);

}  // namespace weldc
