// weldc calibrate: the command's options checked, and the identification from measured touches;
// its --simulate and --plan modes are in calibrate_plan.cc.
#include "compiler/driver/calibrate.h"

#include <chrono>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "compiler/build/disk.h"
#include "compiler/calibrate/acceptance.h"
#include "compiler/calibrate/measurements.h"
#include "compiler/calibrate/report.h"
#include "compiler/calibrate/system_file.h"
#include "compiler/front/format.h"
#include "compiler/sema/robots.h"

namespace weldc {

std::optional<CalibrationStart> start_robot(Workspace& ws, const std::string& argument) {
  const auto robot = robot_from_argument(ws, argument);
  if (!robot) return std::nullopt;
  const Declared<ast::Robot> decl = ws.robot(robot->name);
  return CalibrationStart{*robot, decl && decl.decl->system ? decl.decl->system->model.text : robot->name};
}

namespace {

namespace fs = std::filesystem;

std::string today() {
  const auto now = std::chrono::floor<std::chrono::days>(std::chrono::system_clock::now());
  const std::chrono::year_month_day ymd{now};
  return fmt::format("{:04}-{:02}-{:02}", static_cast<int>(ymd.year()), static_cast<unsigned>(ymd.month()),
                     static_cast<unsigned>(ymd.day()));
}

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  return true;
}

}  // namespace

int run_calibrate(const CalibrateOptions& o, std::ostream& out, std::ostream& err) {
  auto usage = [&](const std::string& message) {
    fmt::print(err, "weldc calibrate: error: {}\nRun with --help for more information.\n", message);
    return 2;
  };
  if (o.output.empty()) return usage("-o FILE is required");
  if (o.touches < 1 || o.touches > 100000) return usage("--touches must be 1 to 100000");
  if (!(o.noise_mm >= 0 && o.noise_mm < 100)) return usage("--noise must be 0 to 100 mm");
  if (o.simulate.empty() && !(o.noise_mm > 0)) {
    return usage("--noise must be above 0 mm for measured touches: no sensor repeats exactly");
  }
  Diagnostics diags;
  Workspace ws(diags, stdlib_of(o.common));
  RealDisk disk;
  if (!o.plan.empty()) {
    if (o.robot.empty()) return usage("--plan needs --robot MODEL");
    return run_calibrate_plan(o, ws, disk, out, err);
  }
  if (!o.system.empty()) return usage("--system is for --plan: to start a calibration from a system, give it as --robot");
  if (!o.simulate.empty()) return run_calibrate_simulate(o, ws, disk, out, err);
  if (o.robot.empty() || o.measurements.empty()) return usage("--robot MODEL and --measurements FILE.csv are required");
  const std::string name = o.name.empty() ? fs::path(o.output).stem().string() : o.name;
  if (!is_identifier(name)) return usage(fmt::format("'{}' cannot name a system: give --name NAME (letters, digits, _)", name));
  const std::string date = o.date.empty() ? today() : o.date;

  auto fail = [&] {
    if (o.common.format == OutputFormat::kJson) out << render_json(diags, ws.sources());
    else err << render_text(diags, ws.sources());
    return 1;
  };
  const auto start = start_robot(ws, o.robot);
  if (!start) return fail();
  const int source = ws.read_data(o.measurements);
  if (source < 0) return fail();
  const auto touches = read_measurements(ws.sources(), source, start->robot, diags);
  if (!touches) return fail();
  std::vector<PlaneTouch> plain;
  for (const MeasuredTouch& t : *touches) plain.push_back(t.touch);
  CalibrationOptions options;
  options.max_iterations = o.max_iterations;
  const CalibrationResult r = calibrate(start->robot, plain, options);
  if (r.estimated == 0) {
    Diagnostic& d = diags.error(DiagId::E0710, {source, 0, 0},
                                fmt::format("{} touches are fewer than the {} parameters the model leaves to identify",
                                            touches->size(), r.identifiable));
    d.help = fmt::format("touch the jig at least {} times, better {}: docs/calibration.md", r.identifiable, 3 * r.identifiable);
    return fail();
  }

  const std::optional<NotACalibration> unfinished = not_a_calibration(r, o.noise_mm);
  if (unfinished) {
    Diagnostic& d = o.force ? diags.warning(DiagId::W0710, {source, 0, 0}, fmt::format("{}: written as asked (--force), marked as such", unfinished->why))
                            : diags.error(DiagId::E0712, {source, 0, 0}, fmt::format("{}: no system file written", unfinished->why));
    if (std::isfinite(r.rms_after_mm)) {
      d.notes.push_back(fmt::format("after {} iterations the residuals are {:.3f} mm RMS", r.iterations, r.rms_after_mm));
    }
    if (!o.force) {
      d.help = fmt::format("check the table (joints in degrees, the faces' values in [W]){}; --force writes the "
                           "estimate anyway, marked",
                           unfinished->misfit ? " and, if the touch sensor repeats less well, give its noise with --noise MM" : "");
      return fail();
    }
  }

  std::string system = system_file(r.model, r.uncertainty, name, start->model, date, o.measurements);
  if (unfinished) system = fmt::format("// NOT A CALIBRATION: {}; written with --force.\n", unfinished->why) + system;
  {
    // In weldc fmt's layout, as a file a person keeps.
    SourceManager sources;
    Diagnostics ignored;
    if (std::optional<std::string> formatted = format_source(sources, sources.add(o.output, system), ignored)) {
      system = std::move(*formatted);
    }
  }
  // The report first: a system file is only written once its report is, and a report whose
  // system file could not be written is taken back, so the two never disagree.
  std::string error;
  const bool reported =
      o.report.empty() ||
      write_file_atomically(disk, o.report, calibration_report(r, *touches, start->robot.name, o.measurements).dump(2) + "\n", &error);
  if (!reported || !write_file_atomically(disk, o.output, system, &error)) {
    std::string ignored;
    if (reported && !o.report.empty()) disk.remove_all(o.report, &ignored);
    diags.error(DiagId::E0709, {}, error);
    return fail();
  }
  for (const std::string& w : r.warnings) diags.warning(DiagId::W0711, {source, 0, 0}, w);
  if (o.common.format == OutputFormat::kJson) {
    out << render_json(diags, ws.sources());  // the numbers are in --report
    return 0;
  }
  err << render_text(diags, ws.sources());

  out << calibration_summary(r, *touches, name, o.measurements, start->robot.name, unfinished.has_value());
  fmt::print(out, "wrote {}{}\n", o.output, o.report.empty() ? "" : " and " + o.report);
  return 0;
}

}  // namespace weldc
