#include "compiler/driver/urdf.h"

#include <vector>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "compiler/build/disk.h"
#include "compiler/front/file_reader.h"
#include "compiler/front/workspace.h"
#include "compiler/sema/robots.h"

namespace weldc {

int run_import_urdf(const ImportUrdfOptions& o, std::ostream& out, std::ostream& err) {
  Diagnostics diags;
  Workspace ws(diags, stdlib_of(o.common));
  const int source = ws.read_data(o.urdf);
  UrdfImportOptions chain = o.chain;
  for (const std::string& folder : ros_package_path()) chain.package_paths.push_back(folder);
  std::optional<std::string> text;
  if (source >= 0) text = import_urdf(ws.sources(), source, chain, diags);
  if (text) {
    // What it wrote must be a robot the language reads: else a bug here, said before writing.
    MemoryFileReader reader;
    reader.files[o.output] = *text;
    Diagnostics check;
    Workspace written(check, stdlib_of(o.common), &reader);
    if (!robot_from_argument(written, o.output) || check.has_errors()) {
      diags.error(DiagId::E0711, {}, "weldc import-urdf wrote a robot the language does not read (a bug in weldc)")
          .notes.push_back(render_text(check, written.sources()));
      text.reset();
    }
  }
  if (!text) {
    report(diags, ws.sources(), o.common, out, err);
    return 1;
  }
  RealDisk disk;
  std::string error;
  if (!write_file_atomically(disk, o.output, *text, &error)) {
    diags.error(DiagId::E0709, {}, error);
    report(diags, ws.sources(), o.common, out, err);
    return 1;
  }
  fmt::print(out, "wrote {}: robot from {}\n", o.output, o.urdf);
  report(diags, ws.sources(), o.common, out, err);
  return 0;
}

int run_export_urdf(const std::string& robot, const std::string& output, const CommonOptions& options, std::ostream& out,
                    std::ostream& err) {
  Diagnostics diags;
  Workspace ws(diags, stdlib_of(options));
  const std::optional<RobotModel> model = robot_from_argument(ws, robot);
  if (!model) {
    report(diags, ws.sources(), options, out, err);
    return 1;
  }
  RealDisk disk;
  std::string error;
  if (!write_file_atomically(disk, output, export_urdf(*model), &error)) {
    diags.error(DiagId::E0709, {}, error);
    report(diags, ws.sources(), options, out, err);
    return 1;
  }
  fmt::print(out, "wrote {}: robot '{}' as URDF\n", output, model->name);
  return 0;
}

}  // namespace weldc
