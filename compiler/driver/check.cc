// weldc check FILE...: the files and all they import.
#include "compiler/driver/commands.h"

#include "compiler/front/workspace.h"
#include "compiler/sema/check.h"

namespace weldc {

int run_check(const std::vector<std::string>& files, const CommonOptions& options, std::ostream& out,
              std::ostream& err) {
  Diagnostics diags;
  Workspace ws(diags, stdlib_of(options));
  for (const std::string& f : files) ws.load(f);
  // Everything loaded, imports and the standard library's files among them: what compile
  // would check before it uses them.
  for (int source = 0; source < ws.sources().size(); ++source) check_file(ws, source);
  return report(diags, ws.sources(), options, out, err);
}

}  // namespace weldc
