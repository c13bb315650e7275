#include "compiler/driver/options.h"

#include <charconv>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "compiler/front/workspace.h"

namespace weldc {

std::vector<std::filesystem::path> stdlib_of(const CommonOptions& options) {
  if (options.stdlib.empty()) return default_stdlib_path();
  return {options.stdlib.begin(), options.stdlib.end()};
}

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
std::optional<std::vector<double>> numbers(const std::string& text, size_t count, std::string* why) {
  std::vector<double> out;
  size_t begin = 0;
  while (begin <= text.size()) {
    const size_t end = std::min(text.find(',', begin), text.size());
    std::string item = text.substr(begin, end - begin);
    item.erase(0, item.find_first_not_of(' '));
    item.erase(item.find_last_not_of(' ') + 1);
    double v = 0;
    const char* first = item.data();
    if (!item.empty() && item[0] == '+') ++first;
    const auto [ptr, ec] = std::from_chars(first, item.data() + item.size(), v);
    if (item.empty() || ec != std::errc() || ptr != item.data() + item.size() || !std::isfinite(v)) {
      *why = fmt::format("'{}' is not a number", item);
      return std::nullopt;
    }
    out.push_back(v);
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

}  // namespace weldc
