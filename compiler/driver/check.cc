// weldc check FILE...: the files and all they import.
#include "compiler/driver/commands.h"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>

#include "compiler/front/workspace.h"
#include "compiler/sema/check.h"

namespace weldc {

int run_check(const std::vector<std::string>& files, const CommonOptions& options, std::ostream& out,
              std::ostream& err) {
  Diagnostics diags;
  Workspace ws(diags, stdlib_of(options));
  ws.set_strict_tables(options.strict);
  for (const std::string& f : files) ws.load(f);
  // Everything loaded, imports and the standard library's files among them: what compile
  // would check before it uses them.
  for (int source = 0; source < ws.sources().size(); ++source) check_file(ws, source);
  if (options.verbose) {
    // On stderr, as the diagnostics are: what a user who wonders where a name came from needs.
    std::vector<std::string> dirs;
    for (const auto& dir : stdlib_of(options)) dirs.push_back(dir.string());
    fmt::print(err, "weldc check: the standard library is searched in {}\n", fmt::join(dirs, ", "));
    for (int source = 0; source < ws.sources().size(); ++source) {
      fmt::print(err, "weldc check: read {}\n", ws.sources().file(source).path());
    }
  }
  return report(diags, ws.sources(), options, out, err);
}

}  // namespace weldc
