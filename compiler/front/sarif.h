// Diagnostics as a SARIF 2.1.0 log (OASIS's Static Analysis Results Interchange Format, what
// code-scanning services read): one run, weldc as its tool with every lint rule described
// (and any other diagnostic id the results use), one result per diagnostic.
#pragma once

#include <string>

#include "compiler/front/diagnostics.h"
#include "compiler/front/source.h"

namespace weldc {

// `docs_uri`: where docs/ is, as a URI; a rule's help is `docs_uri/lint.md#RULE`. `version`:
// weldc's, the tool's semantic version.
std::string render_sarif(const Diagnostics& diags, const SourceManager& sources, const std::string& docs_uri,
                         const std::string& version);

// A file path as a SARIF artifact URI: relative paths stay relative ('/'-separated,
// percent-encoded), absolute ones become file:// URIs.
std::string artifact_uri(const std::string& path);

}  // namespace weldc
