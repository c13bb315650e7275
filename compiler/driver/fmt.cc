// weldc fmt FILE... [--check] [--diff]: weld files in their canonical layout (docs/fmt.md).
#include "compiler/driver/fmt.h"

#include <algorithm>
#include <sstream>

#include <dtl/dtl.hpp>
#include <fmt/format.h>
#include <fmt/ostream.h>

#include "compiler/build/disk.h"
#include "compiler/front/format.h"

namespace weldc {
namespace fs = std::filesystem;

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(std::move(line));
  return lines;
}

// The weld files a folder holds, at any depth, in a stable order.
std::vector<fs::path> weld_files_in(const fs::path& dir) {
  std::vector<fs::path> found;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it->is_regular_file(ec) && it->path().extension() == ".weld") found.push_back(it->path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace

std::string unified_diff(const std::string& path, const std::string& before, const std::string& after) {
  dtl::Diff<std::string> diff(lines_of(before), lines_of(after));
  diff.onHuge();
  diff.compose();
  diff.composeUnifiedHunks();
  std::ostringstream out;
  out << "--- " << path << "\n+++ " << path << "\n";
  diff.printUnifiedFormat(out);
  return out.str();
}

int run_fmt(const std::vector<std::string>& given, const FmtOptions& fmt_options, const CommonOptions& options,
            Disk& disk, std::ostream& out, std::ostream& err) {
  std::vector<fs::path> files;
  for (const std::string& g : given) {
    const fs::path path(g);
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
      const std::vector<fs::path> in_dir = weld_files_in(path);
      files.insert(files.end(), in_dir.begin(), in_dir.end());
    } else if (path.extension() == ".csv") {
      return usage_error(err, "fmt", fmt::format("'{}' is a table (a CSV manifest): weldc fmt formats weld files", g));
    } else {
      files.push_back(path);
    }
  }
  Diagnostics diags;
  Workspace ws(diags, stdlib_of(options));
  bool changes = false;
  bool failed = false;
  for (const fs::path& path : files) {
    const int source = ws.read_data(path);
    if (source < 0) continue;
    const std::optional<std::string> formatted = format_source(ws.sources(), source, diags);
    const std::string& text = ws.sources().file(source).text();
    if (!formatted || *formatted == text) continue;
    changes = true;
    if (fmt_options.diff) fmt::print(out, "{}", unified_diff(path.string(), text, *formatted));
    if (fmt_options.check && !fmt_options.diff) fmt::print(out, "{}\n", path.string());
    if (fmt_options.check || fmt_options.diff) continue;
    std::string why;
    if (!write_file_atomically(disk, path, *formatted, &why)) {
      fmt::print(err, "weldc fmt: cannot write '{}': {}\n", path.string(), why);
      failed = true;
    }
  }
  const int status = report(diags, ws.sources(), options, out, err);
  if (status != 0 || failed) return 1;
  return fmt_options.check && changes ? 1 : 0;
}

}  // namespace weldc
