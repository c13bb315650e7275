// weldc check FILE...
#include "compiler/driver/commands.h"

#include "compiler/front/workspace.h"
#include "compiler/sema/check.h"

namespace weldc {

int run_check(const std::vector<std::string>& files, const CommonOptions& options, std::ostream& out,
              std::ostream& err) {
  Diagnostics diags;
  Workspace ws(diags, stdlib_of(options));
  std::vector<int> loaded;
  for (const std::string& f : files) loaded.push_back(ws.load(f));
  for (int source : loaded) {
    if (source >= 0) check_file(ws, source);
  }
  return report(diags, ws.sources(), options, out, err);
}

}  // namespace weldc
