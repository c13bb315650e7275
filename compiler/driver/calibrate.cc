#include "compiler/driver/calibrate.h"

#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include "compiler/build/build.h"
#include "compiler/build/disk.h"
#include "compiler/calibrate/acceptance.h"
#include "compiler/calibrate/measurements.h"
#include "compiler/calibrate/report.h"
#include "compiler/calibrate/system_file.h"
#include "compiler/calibrate/touch_plan.h"
#include "compiler/front/format.h"
#include "compiler/sema/robots.h"

namespace weldc {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;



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

// The robot the command line names, and the model a system of it is declared on.
struct Start {
  RobotModel robot;
  std::string model;
};
std::optional<Start> start_robot(Workspace& ws, const std::string& argument) {
  const auto robot = robot_from_argument(ws, argument);
  if (!robot) return std::nullopt;
  const Declared<ast::Robot> decl = ws.robot(robot->name);
  return Start{*robot, decl && decl.decl->system ? decl.decl->system->model.text : robot->name};
}

// The reference jig, or the one --jig gives.
std::optional<std::vector<JigFace>> jig_of(const CalibrateOptions& o, Workspace& ws) {
  if (o.jig.empty()) return reference_jig();
  const int source = ws.read_data(o.jig);
  return source < 0 ? std::nullopt : read_jig(ws.sources(), source, ws.diagnostics());
}


int simulate(const CalibrateOptions& o, Workspace& ws, Disk& disk, std::ostream& out, std::ostream& err) {
  Diagnostics& diags = ws.diagnostics();
  const auto truth = start_robot(ws, o.simulate);
  const auto jig = truth ? jig_of(o, ws) : std::nullopt;
  if (!jig) {
    err << render_text(diags, ws.sources());
    return 1;
  }
  const Kinematics kinematics(truth->robot);
  const std::vector<PlaneTouch> touches = simulate_touches(kinematics, *jig, o.touches, o.noise_mm, o.seed);
  if (touches.size() < static_cast<size_t>(o.touches)) {
    diags.warning(DiagId::W0711, {}, fmt::format("only {} of {} touches could be made: the jig's faces are out of reach "
                                                 "in many postures", touches.size(), o.touches));
  }
  const std::string csv = measurement_table(touches);
  std::string error;
  if (!write_file_atomically(disk, o.output, csv, &error)) {
    diags.error(DiagId::E0709, {}, error);
    err << render_text(diags, ws.sources());
    return 1;
  }
  fmt::print(out, "wrote {} simulated touches of '{}' on {} (noise {} mm) to {}\n", touches.size(),
             truth->robot.name, o.jig.empty() ? "the reference jig" : "the jig of " + o.jig, o.noise_mm, o.output);
  // What a calibration from them would give: the plan a technician wants.
  const auto nominal = robot_model(ws, truth->model);
  if (!nominal) return 0;
  const CalibrationResult r = calibrate(*nominal, touches);
  const TipError before = tip_error(kinematics, Kinematics(*nominal), 300, o.seed + 1);
  const TipError after = tip_error(kinematics, Kinematics(r.model), 300, o.seed + 1);
  fmt::print(out,
             "calibrating '{}' from them: tip error over the working region {:.3f} mm RMS, {:.3f} mm max "
             "(nominal: {:.3f} mm RMS); {} parameters estimated, condition number {:.0f}\n",
             truth->model, after.rms_mm, after.max_mm, before.rms_mm, r.estimated, r.condition_number);
  for (const std::string& w : r.warnings) diags.warning(DiagId::W0711, {}, w);
  err << render_text(diags, ws.sources());
  return 0;
}

}  // namespace

namespace {

int plan(const CalibrateOptions& o, Workspace& ws, Disk& disk, std::ostream& out, std::ostream& err) {
  Diagnostics& diags = ws.diagnostics();
  auto fail = [&] {
    if (o.common.format == OutputFormat::kJson) out << render_json(diags, ws.sources());
    else err << render_text(diags, ws.sources());
    return 1;
  };
  const auto robot = start_robot(ws, o.system.empty() ? o.robot : o.system);
  if (!robot) return fail();
  if (!o.system.empty() && robot->model != o.robot) {
    diags.error(DiagId::E0900, {}, fmt::format("--system '{}' is a calibration of '{}', not of '{}'", o.system, robot->model, o.robot));
    return fail();
  }
  const auto jig = jig_of(o, ws);
  const int manifest = jig ? ws.load(o.plan) : -1;
  if (manifest < 0) return fail();
  const auto report = plan_calibration(ws, {manifest}, robot->robot, *jig, o.touches, o.noise_mm, o.seed);
  if (!report) return fail();
  if (!report->refused.empty()) {
    diags.warning(DiagId::W0711, {}, fmt::format("{} of the {} sections do not compile for '{}' (the first: '{}'): the "
                                                 "plan leaves their postures out",
                                                 report->refused.size(), report->sections, robot->robot.name,
                                                 report->refused.front()));
  }
  if (static_cast<int>(report->touches.size()) < o.touches) {
    diags.warning(DiagId::W0711, {}, fmt::format("only {} of {} touches could be planned: the jig's faces are out of "
                                                 "reach in many postures", report->touches.size(), o.touches));
  }
  std::string error;
  if (!write_file_atomically(disk, o.output, measurement_table(report->touches), &error)) {
    diags.error(DiagId::E0709, {}, error);
    return fail();
  }
  if (o.common.format == OutputFormat::kJson) {
    out << render_json(diags, ws.sources());
    return 0;
  }
  err << render_text(diags, ws.sources());
  fmt::print(out, "planned {} touches of '{}' on {} for the {} sections of {} ({} points), from {} candidates\n",
             report->touches.size(), robot->robot.name, o.jig.empty() ? "the reference jig" : "the jig of " + o.jig,
             report->sections - report->refused.size(), o.plan, report->postures, report->candidates);
  fmt::print(out, "  predicted tip error at those points: {:.3f} mm RMS (1 sigma, touch noise {:g} mm)\n",
             report->predicted_mm, o.noise_mm);
  fmt::print(out, "  as many touches at random on the jig: {:.3f} mm; chosen for the observability index O1: {:.3f} mm\n",
             report->random_mm, report->observability_mm);
  if (!o.simulate.empty()) {
    // What the plan gives on a known system: its touches made by it, and a calibration from them.
    const auto truth = start_robot(ws, o.simulate);
    if (!truth) return fail();
    const Kinematics true_robot(truth->robot);
    const CalibrationResult r = calibrate(robot->robot, touch_as_planned(true_robot, report->touches, o.noise_mm, o.seed));
    const WeldingPostures postures = welding_postures(ws, {manifest}, r.model);
    const Kinematics calibrated(r.model);
    double sum = 0;
    for (const Joints& q : postures.joints) sum += (true_robot.tip(q).p - calibrated.tip(q).p).squaredNorm();
    fmt::print(out, "  made by '{}' (simulated, noise {:g} mm) and calibrated from: its true tip error at the points {:.3f} mm RMS\n",
               truth->robot.name, o.noise_mm, std::sqrt(sum / static_cast<double>(std::max<size_t>(1, postures.joints.size()))));
  }
  fmt::print(out, "wrote the plan to {}: touch each row's face from its joints and send the table back with the joints "
                  "measured at contact\n", o.output);
  return 0;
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
    return plan(o, ws, disk, out, err);
  }
  if (!o.system.empty()) return usage("--system is for --plan: to start a calibration from a system, give it as --robot");
  if (!o.simulate.empty()) return simulate(o, ws, disk, out, err);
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
