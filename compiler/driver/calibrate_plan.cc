// weldc calibrate --simulate and --plan: touches simulated on a known system, and the touches
// planned for where a robot welds a manifest.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "compiler/build/build.h"
#include "compiler/calibrate/acceptance.h"
#include "compiler/calibrate/measurements.h"
#include "compiler/calibrate/touch_plan.h"
#include "compiler/driver/calibrate.h"
#include "compiler/sema/robots.h"

namespace weldc {
namespace {

// The noise a simulation's calibration is judged against when the touches have none.
constexpr double kLeastStatedNoiseMm = 0.01;

// The reference jig, or the one --jig gives.
std::optional<std::vector<JigFace>> jig_of(const CalibrateOptions& o, Workspace& ws) {
  if (o.jig.empty()) return reference_jig();
  const int source = ws.read_data(o.jig);
  return source < 0 ? std::nullopt : read_jig(ws.sources(), source, ws.diagnostics());
}

}  // namespace

int run_calibrate_simulate(const CalibrateOptions& o, Workspace& ws, Disk& disk, std::ostream& out, std::ostream& err) {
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
  // What a calibration from them would give: the plan a technician wants. Worked out before the
  // table is written, since one that makes the tip worse than the nominal model, or that is no
  // calibration at all, says the simulation went wrong: nothing is written then.
  const auto nominal = robot_model(ws, truth->model);
  if (!nominal) {
    err << render_text(diags, ws.sources());
    return 1;
  }
  const CalibrationResult r = calibrate(*nominal, touches);
  const TipError before = tip_error(kinematics, Kinematics(*nominal), 300, o.seed + 1);
  const TipError after = tip_error(kinematics, Kinematics(r.model), 300, o.seed + 1);
  // Noise-free touches still leave residuals of the solver's tolerance.
  const auto refused = not_a_calibration(r, std::max(o.noise_mm, kLeastStatedNoiseMm));
  if (refused || !(after.rms_mm <= before.rms_mm)) {
    Diagnostic& d = diags.error(
        DiagId::E0712, {},
        fmt::format("a calibration of '{}' from {} simulated touches of '{}' would not be one: {}", truth->model, touches.size(),
                    truth->robot.name,
                    refused ? refused->why
                            : fmt::format("its tip error over the working region, {:.3f} mm RMS, is above the nominal "
                                          "model's {:.3f} mm",
                                          after.rms_mm, before.rms_mm)));
    d.notes.push_back(fmt::format("no measurement table was written to {}", o.output));
    d.help = "check that the system is a calibration of the model, and that the jig's faces are where the robot reaches";
    err << render_text(diags, ws.sources());
    return 1;
  }
  const std::string csv = measurement_table(touches, truth->robot.controller);
  std::string error;
  if (!write_file_atomically(disk, o.output, csv, &error)) {
    diags.error(DiagId::E0709, {}, error);
    err << render_text(diags, ws.sources());
    return 1;
  }
  fmt::print(out, "wrote {} simulated touches of '{}' on {} (noise {} mm) to {}\n", touches.size(),
             truth->robot.name, o.jig.empty() ? "the reference jig" : "the jig of " + o.jig, o.noise_mm, o.output);
  fmt::print(out,
             "calibrating '{}' from them: tip error over the working region {:.3f} mm RMS, {:.3f} mm max "
             "(nominal: {:.3f} mm RMS); {} parameters estimated, condition number {:.0f}\n",
             truth->model, after.rms_mm, after.max_mm, before.rms_mm, r.estimated, r.condition_number);
  for (const std::string& w : r.warnings) diags.warning(DiagId::W0711, {}, w);
  err << render_text(diags, ws.sources());
  return 0;
}

int run_calibrate_plan(const CalibrateOptions& o, Workspace& ws, Disk& disk, std::ostream& out, std::ostream& err) {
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
  if (!write_file_atomically(disk, o.output, measurement_table(report->touches, robot->robot.controller), &error)) {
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

}  // namespace weldc
