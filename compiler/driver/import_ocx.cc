#include "compiler/driver/import_ocx.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>
#include <set>

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include "compiler/build/disk.h"
#include "compiler/driver/ocx_manifest.h"
#include "compiler/front/workspace.h"
#include "compiler/ocx/curves.h"
#include "compiler/ocx/read.h"
#include "compiler/ocx/seams.h"
#include "compiler/ocx/sections.h"

namespace weldc {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using ocx::Point;

struct Region {
  Point lo, hi;
  bool holds(const Point& p) const { return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all(); }
};

// "x0..x1,y0..y1,z0..z1", mm.
std::optional<Region> region_from(const std::string& text, std::string* why) {
  const std::regex form(R"(\s*(-?[0-9.]+)\s*\.\.\s*(-?[0-9.]+)\s*,\s*(-?[0-9.]+)\s*\.\.\s*(-?[0-9.]+)\s*,\s*(-?[0-9.]+)\s*\.\.\s*(-?[0-9.]+)\s*)");
  std::smatch m;
  if (!std::regex_match(text, m, form)) {
    *why = fmt::format("'{}' is not x0..x1,y0..y1,z0..z1 (mm)", text);
    return std::nullopt;
  }
  Region r;
  for (int axis = 0; axis < 3; ++axis) {
    std::string ignored;
    const auto a = numbers(m[1 + 2 * axis], 1, &ignored), b = numbers(m[2 + 2 * axis], 1, &ignored);
    if (!a || !b) {
      *why = fmt::format("'{}' is not x0..x1,y0..y1,z0..z1 (mm)", text);
      return std::nullopt;
    }
    r.lo[axis] = std::min((*a)[0], (*b)[0]);
    r.hi[axis] = std::max((*a)[0], (*b)[0]);
  }
  return r;
}

// The model with only the parts of `panels` (their names or ids), or why not.
bool keep_panels(ocx::Model& model, const std::vector<std::string>& panels, std::string* why) {
  if (panels.empty()) return true;
  std::set<std::string> known;
  for (const ocx::Plate& p : model.plates) known.insert(p.panel);
  for (const ocx::Stiffener& s : model.stiffeners) known.insert(s.panel);
  for (const std::string& name : panels) {
    if (!known.count(name)) {
      const std::optional<std::string> near = closest(name, std::vector<std::string>(known.begin(), known.end()));
      *why = fmt::format("--panel: the model has no panel '{}'{}", name, near ? fmt::format(" (did you mean '{}'?)", *near) : "");
      return false;
    }
  }
  const std::set<std::string> wanted(panels.begin(), panels.end());
  std::erase_if(model.plates, [&](const ocx::Plate& p) { return !wanted.count(p.panel); });
  std::erase_if(model.stiffeners, [&](const ocx::Stiffener& s) { return !wanted.count(s.panel); });
  std::erase_if(model.seams, [&](const ocx::DeclaredSeam& s) { return !wanted.count(s.panel); });
  return true;
}

std::string csv_of(const std::vector<ocx::Seam>& seams) {
  std::string text = "seam,kind,length_mm,part_a,part_b,thickness_a_mm,thickness_b_mm,x0_mm,y0_mm,z0_mm,x1_mm,y1_mm,z1_mm\n";
  // Ids are the file's (XML IDs: no commas or quotes); names are in the report, not here.
  for (const ocx::Seam& s : seams) {
    const Point &a = s.path.points.front(), &b = s.path.points.back();
    text += fmt::format("{},{},{:.1f},{},{},{:g},{:g},{:.1f},{:.1f},{:.1f},{:.1f},{:.1f},{:.1f}\n", s.id, s.butt ? "butt" : s.kind,
                        s.length_mm, s.part_a, s.part_b, s.thickness_a_mm, s.thickness_b_mm, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
  }
  return text;
}

const char* const kKinds[] = {"vertical", "horizontal", "overhead", "inclined", "butt"};

// The sections by type, and what no section welds by why.
void print_sections(const ocx::Recognised& found, std::ostream& out) {
  std::map<std::string, int> by_type;
  for (const ocx::FoundSection& s : found.sections) ++by_type[s.type];
  fmt::print(out, "{} sections in {} cells\n", found.sections.size(), found.cells.size());
  for (const auto& [type, count] : by_type) fmt::print(out, "  {:<24} {:>5}\n", type, count);
  std::map<std::string, std::pair<int, double>> by_why;
  double open = 0;
  for (const ocx::NotCovered& n : found.not_covered) {
    auto& [count, length] = by_why[n.reason];
    ++count;
    length += n.to_mm - n.from_mm;
    open += n.to_mm - n.from_mm;
  }
  fmt::print(out, "not covered: {} pieces of seam (each fillet of a joint apart), {:.1f} m\n", found.not_covered.size(), open / 1000);
  for (const auto& [why, total] : by_why) fmt::print(out, "  {:>5} {:>8.1f} m  {}\n", total.first, total.second / 1000, why);
}

}  // namespace

int run_import_ocx(const ImportOcxOptions& o, std::ostream& out, std::ostream& err) {
  Diagnostics diags;
  Workspace ws(diags, stdlib_of(o.common));
  std::string why;
  const std::optional<std::vector<double>> gravity = numbers(o.gravity, 3, &why);
  if (!gravity || Point((*gravity)[0], (*gravity)[1], (*gravity)[2]).norm() == 0) {
    return usage_error(err, "import-ocx", fmt::format("--gravity: {}", gravity ? "a direction cannot be zero" : why));
  }
  std::optional<Region> region;
  if (!o.region.empty() && !(region = region_from(o.region, &why))) return usage_error(err, "import-ocx", "--region: " + why);

  const int source = ws.read_data(o.model);
  std::optional<ocx::Model> model;
  if (source >= 0) model = ocx::read_ocx(ws.sources(), source, diags);
  if (model && !keep_panels(*model, o.panels, &why)) {
    diags.error(DiagId::E0900, {}, why);
    model.reset();
  }
  if (!model) {
    report(diags, ws.sources(), o.common, out, err);
    return 1;
  }
  ocx::SeamSettings settings;
  settings.gravity = Point((*gravity)[0], (*gravity)[1], (*gravity)[2]).normalized();
  std::vector<ocx::Seam> seams = ocx::find_seams(*model, settings);
  if (region) std::erase_if(seams, [&](const ocx::Seam& s) { return !region->holds(ocx::middle_of(s.path)); });

  SectionTypes types(ws);
  const ocx::Recognised found = ocx::recognise_sections(
      *model, seams, settings, [&](const std::string& type, const std::vector<ocx::Parameter>& values) { return types.check(type, values); },
      [&](const std::string& type, const std::string& parameter) { return types.range(type, parameter); });
  std::optional<std::string> manifest;
  if (!o.output.empty()) {
    ManifestHeader header{o.block.empty() ? fs::path(o.output).stem().string() : o.block, "", o.robot, fs::path(o.model).filename().string()};
    header.title = fmt::format("from {}", header.model);
    manifest = manifest_of(found, header, diags);
  }
  // Both files or neither: a manifest that does not format, or a file that cannot be written,
  // leaves nothing behind.
  RealDisk disk;
  const auto write = [&](const std::string& path, const std::string& text) {
    if (write_file_atomically(disk, path, text, &why)) return true;
    diags.error(DiagId::E0709, {}, why);
    return false;
  };
  if ((!o.output.empty() && (!manifest || !write(o.output, *manifest))) || (!o.seams.empty() && !write(o.seams, csv_of(seams)))) {
    if (!o.output.empty() && manifest) std::filesystem::remove(o.output);
    report(diags, ws.sources(), o.common, out, err);
    return 1;
  }
  std::map<std::string, std::pair<int, double>> totals;
  for (const ocx::Seam& s : seams) {
    auto& [count, length] = totals[s.butt ? "butt" : s.kind];
    ++count;
    length += s.length_mm;
  }
  double total = 0;
  for (const ocx::Seam& s : seams) total += s.length_mm;
  if (o.common.format == OutputFormat::kJson) {
    Json report_json{{"model", o.model},
                     {"schema_version", model->schema_version},
                     {"originating_system", model->originating_system},
                     {"plates", model->plates.size()},
                     {"stiffeners", model->stiffeners.size()},
                     {"declared_seams", model->seams.size()},
                     {"reference_planes", {{"x", model->x_planes.size()}, {"y", model->y_planes.size()}, {"z", model->z_planes.size()}}}};
    Json non_planar = Json::array();
    for (const ocx::NonPlanar& n : model->non_planar) non_planar.push_back({{"id", n.id}, {"name", n.name}, {"off_mm", n.off_mm}, {"line", n.line}});
    report_json["not_flat"] = non_planar;
    Json by_kind = Json::object();
    for (const char* kind : kKinds) {
      if (totals.count(kind)) by_kind[kind] = {{"seams", totals[kind].first}, {"length_mm", std::round(totals[kind].second * 10) / 10}};
    }
    report_json["totals"] = {{"seams", seams.size()}, {"length_mm", std::round(total * 10) / 10}, {"by_kind", by_kind}};
    Json list = Json::array();
    for (const ocx::Seam& s : seams) {
      const Point &a = s.path.points.front(), &b = s.path.points.back();
      list.push_back({{"seam", s.id},
                      {"kind", s.butt ? "butt" : s.kind},
                      {"length_mm", std::round(s.length_mm * 10) / 10},
                      {"straight", s.path.straight},
                      {"part_a", {{"id", s.part_a}, {"name", s.name_a}, {"thickness_mm", s.thickness_a_mm}}},
                      {"part_b", {{"id", s.part_b}, {"name", s.name_b}, {"thickness_mm", s.thickness_b_mm}}},
                      {"from_mm", {a.x(), a.y(), a.z()}},
                      {"to_mm", {b.x(), b.y(), b.z()}}});
    }
    report_json["seams"] = list;
    Json sections = Json::array();
    for (const ocx::FoundSection& f : found.sections) {
      Json values = Json::object();
      for (const ocx::Parameter& p : f.parameters) values[p.name] = value_text(p);
      sections.push_back({{"id", f.id}, {"type", f.type}, {"cell", f.cell}, {"values", values}, {"seams", f.seams}});
    }
    report_json["sections"] = sections;
    Json open = Json::array();
    for (const ocx::NotCovered& n : found.not_covered) {
      open.push_back({{"seam", n.seam}, {"side", n.side}, {"from_mm", std::round(n.from_mm * 10) / 10},
                      {"to_mm", std::round(n.to_mm * 10) / 10}, {"why", n.why}});
    }
    report_json["not_covered"] = open;
    report_json["diagnostics"] = Json::parse(render_json(diags, ws.sources()))["diagnostics"];
    out << report_json.dump(2) << "\n";
    return diags.has_errors() ? 1 : 0;
  } else {
    fmt::print(out, "{}: OCX {} from {}: {} plates, {} stiffeners, {} declared seams\n", o.model, model->schema_version,
               model->originating_system.empty() ? "an unnamed system" : model->originating_system, model->plates.size(),
               model->stiffeners.size(), model->seams.size());
    fmt::print(out, "{} seams, {:.1f} m\n", seams.size(), total / 1000);
    for (const char* kind : kKinds) {
      if (totals.count(kind)) fmt::print(out, "  {:<10} {:>5} seams {:>10.1f} m\n", kind, totals[kind].first, totals[kind].second / 1000);
    }
    for (const ocx::NonPlanar& n : model->non_planar) {
      fmt::print(out, "plate '{}' (line {}) is not flat ({:.1f} mm off its plane): its seams were not looked for\n",
                 n.name.empty() ? n.id : n.name, n.line, n.off_mm);
    }
    print_sections(found, out);
    if (!o.output.empty()) fmt::print(out, "wrote {}\n", o.output);
    if (!o.seams.empty()) fmt::print(out, "wrote {}\n", o.seams);
  }
  return report(diags, ws.sources(), o.common, out, err);
}

}  // namespace weldc
