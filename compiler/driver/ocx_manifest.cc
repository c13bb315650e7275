#include "compiler/driver/ocx_manifest.h"

#include <cmath>
#include <set>

#include <fmt/format.h>

#include "compiler/front/format.h"
#include "compiler/front/parse.h"
#include "compiler/sema/scope.h"

namespace weldc {
namespace {

std::string fields_of(const std::vector<ocx::Parameter>& values) {
  std::string text;
  for (const ocx::Parameter& p : values) text += fmt::format("{}{} = {}", text.empty() ? "" : ", ", p.name, value_text(p));
  return text;
}

}  // namespace

std::string value_text(const ocx::Parameter& p) {
  std::string number = fmt::format("{:.2f}", std::round(p.value * 100) / 100);
  while (number.back() == '0') number.pop_back();
  if (number.back() == '.') number.pop_back();
  if (number == "-0") number = "0";
  return number + (p.angle ? " deg" : " mm");
}

const ast::Section* SectionTypes::section(const std::string& type) {
  if (!ws_.section(type) && ws_.load_stdlib("sections/" + type) < 0) return nullptr;
  return ws_.section(type).decl;
}

std::string SectionTypes::check(const std::string& type, const std::vector<ocx::Parameter>& values) {
  const ast::Section* s = section(type);
  if (!s) return fmt::format("the stdlib has no section type '{}'", type);
  // The values as a manifest gives them, read and checked as the compiler reads and checks a
  // section's: the same ranges, requirements and messages.
  SourceManager sources;
  const int source = sources.add("<measured>", fmt::format("block B {{\n  section S : {} {{ {} }} robot R\n}}\n", type, fields_of(values)));
  Diagnostics diags;
  const std::optional<ast::File> file = parse(sources, source, diags);
  if (!file) return "the measured values do not read: " + fmt::format("{}", diags.all().empty() ? "" : diags.all().front().message);
  const ast::Fields& fields = std::get<ast::Block>(file->declarations.front()).sections.front().values;
  const std::optional<Scope> scope = parameter_values(diags, *s, fields, "the measured values");
  if (scope) section_scope(diags, *s, *scope, fields.span);
  for (const Diagnostic& d : diags.all()) {
    if (d.severity() == Severity::Error) return d.message;
  }
  return "";
}

std::optional<std::pair<double, double>> SectionTypes::range(const std::string& type, const std::string& parameter) {
  const ast::Section* s = section(type);
  if (!s) return std::nullopt;
  Diagnostics diags;
  const auto ranges = parameter_ranges(diags, *s);
  if (!ranges) return std::nullopt;
  for (const ParameterRange& r : *ranges) {
    if (r.name == parameter && r.low && r.high) return std::pair(*r.low, *r.high);
  }
  return std::nullopt;
}

std::optional<std::string> manifest_of(const ocx::Recognised& found, const ManifestHeader& header, Diagnostics& diags) {
  std::set<std::string> types;
  for (const ocx::FoundSection& s : found.sections) types.insert(s.type);
  std::string text = fmt::format(
      "// {}: written by weldc import-ocx from {}. Every section's dimensions are measured from\n"
      "// the model; what is not geometry (fillet legs, welding values) is its type's and program's default.\n\n",
      header.block, weldc::quoted(header.model));
  for (const std::string& type : types) text += fmt::format("import programs/{}\n", type);
  text += fmt::format("import robots/{}\n\nblock {} {} {{\n", header.robot, header.block, weldc::quoted(header.title));
  for (const ocx::FoundCell& c : found.cells) {
    text += fmt::format("  cell {} {{ x = {}, y = {} }}\n", c.name, value_text({"x", c.x_mm}), value_text({"y", c.y_mm}));
  }
  for (const ocx::FoundSection& s : found.sections) {
    text += fmt::format("  section {} : {} {{ {} }} robot {} cell {}\n", s.id, s.type, fields_of(s.parameters), header.robot, s.cell);
  }
  text += "}\n";
  SourceManager sources;
  const int source = sources.add(header.block + ".weld", text);
  return format_source(sources, source, diags);
}

}  // namespace weldc
