// The block manifest weldc import-ocx writes: the sections recognised in the model, each type's
// values checked as the compiler checks a section's (its ranges and requirements, read from the
// section types themselves), formatted as weldc fmt writes it.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "compiler/front/workspace.h"
#include "compiler/ocx/sections.h"

namespace weldc {

// The section types of a workspace (the stdlib's, loaded as asked for) as import-ocx needs them.
class SectionTypes {
 public:
  explicit SectionTypes(Workspace& ws) : ws_(ws) {}
  // Why `type` does not take `values` (the compiler's own message), or empty.
  std::string check(const std::string& type, const std::vector<ocx::Parameter>& values);
  // Its range of a parameter, in mm or deg.
  std::optional<std::pair<double, double>> range(const std::string& type, const std::string& parameter);

 private:
  const ast::Section* section(const std::string& type);
  Workspace& ws_;
};

// "309 mm", "27.5 deg": a measured value as a manifest writes it, to 0.01.
std::string value_text(const ocx::Parameter& p);

struct ManifestHeader {
  std::string block, title, robot, model;  // the block's name and title, its robot, the model's file
};
// The manifest's text, formatted; nothing if the formatter refuses it (`diags` say why).
std::optional<std::string> manifest_of(const ocx::Recognised& found, const ManifestHeader& header, Diagnostics& diags);

}  // namespace weldc
