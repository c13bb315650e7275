#include "compiler/driver/options.h"
#include "compiler/front/numbers.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string_view>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "compiler/front/units.h"
#include "compiler/front/workspace.h"
#include "compiler/sema/check.h"

namespace weldc {

// Writes the run's diagnostics; returns 1 if there were errors, else 0.
int report(const Diagnostics& diags, const SourceManager& sources, const CommonOptions& options,
           std::ostream& out, std::ostream& err) {
  if (options.format == OutputFormat::kJson) {
    out << render_json(diags, sources);
  } else {
    err << render_text(diags, sources);
  }
  return diags.has_errors() ? 1 : 0;
}

// "1.5,-2,3": exactly `count` finite numbers, or why not.
const ast::Program* checked_program(Workspace& ws, const std::vector<std::string>& files, const std::string& name) {
  Diagnostics& diags = ws.diagnostics();
  for (const std::string& f : files) {
    if (const int source = ws.load(f); source >= 0) check_file(ws, source);
  }
  const Declared<ast::Program> program = ws.program(name);
  if (!diags.has_errors() && !program) {
    diags.error(DiagId::E0200, {}, fmt::format("no standard program '{}' in the files given", name));
  }
  return diags.has_errors() ? nullptr : program.decl;
}

std::optional<Placement> placement_from(const std::string& text, std::string* why) {
  const size_t comma = text.find(',');
  if (comma == std::string::npos) {
    *why = fmt::format("'{}' is not OFFSET,TURN (such as 8mm,1deg)", text);
    return std::nullopt;
  }
  // One quantity: a number and its unit, which must be of `dimension`.
  auto quantity = [&](std::string item, const Dimension& dimension, const char* what) -> std::optional<double> {
    item.erase(std::remove(item.begin(), item.end(), ' '), item.end());
    double v = 0;
    const auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
    const std::optional<Unit> unit = find_unit(std::string_view(ptr, item.data() + item.size() - ptr));
    if (ec != std::errc() || !std::isfinite(v) || v < 0 || !unit || unit->dimension != dimension) {
      *why = fmt::format("'{}' is not {} (a number of 0 or more and its unit: {})", item, what,
                         dimension == Dimension::of(Dimension::kLength) ? "8mm" : "1deg");
      return std::nullopt;
    }
    return to_canonical(v, *unit);
  };
  const auto offset = quantity(text.substr(0, comma), Dimension::of(Dimension::kLength), "an offset");
  if (!offset) return std::nullopt;
  const auto turn = quantity(text.substr(comma + 1), Dimension::of(Dimension::kAngle), "a turn");
  if (!turn) return std::nullopt;
  return Placement{*offset, *turn};
}

std::optional<std::vector<double>> numbers(const std::string& text, size_t count, std::string* why) {
  std::vector<double> out;
  size_t begin = 0;
  while (begin <= text.size()) {
    const size_t end = std::min(text.find(',', begin), text.size());
    std::string item = text.substr(begin, end - begin);
    item.erase(0, item.find_first_not_of(' '));
    item.erase(item.find_last_not_of(' ') + 1);
    const std::optional<double> v = read_number(item, why);
    if (!v) return std::nullopt;
    out.push_back(*v);
    begin = end + 1;
  }
  if (out.size() != count) {
    *why = fmt::format("{} numbers, not {}", count, out.size());
    return std::nullopt;
  }
  return out;
}

int usage_error(std::ostream& err, const std::string& command, const std::string& message) {
  fmt::print(err, "weldc {}: error: {}\nRun with --help for more information.\n", command, message);
  return 2;
}

Joints joints_from(const std::vector<double>& v, bool radians) {
  Joints q;
  for (int i = 0; i < kAxes; ++i) q[i] = radians ? v[i] : deg(v[i]);
  return q;
}

std::vector<std::string> ros_package_path() {
  std::vector<std::string> folders;
  const char* path = std::getenv("ROS_PACKAGE_PATH");
  for (std::string_view rest = path ? path : ""; !rest.empty();) {
    const size_t colon = rest.find(':');
    if (colon != 0) folders.emplace_back(rest.substr(0, colon));
    rest = colon == std::string_view::npos ? std::string_view() : rest.substr(colon + 1);
  }
  return folders;
}

}  // namespace weldc
