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

#include "compiler/driver/compile.h"
#include "compiler/driver/output.h"
#include "compiler/front/csv.h"
#include "compiler/front/format.h"
#include "compiler/sema/robots.h"

namespace weldc {
namespace {

// A length in a summary line: to the micrometre, or, for a value no touch could have (a
// typing error of 1e308 in a table), in three digits with an exponent rather than three
// hundred digits.
std::string millimetres(double mm) {
  return std::abs(mm) < 1e9 ? fmt::format("{:.3f}", mm) : fmt::format("{:.3g}", mm);
}

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

const std::vector<std::string> kColumns = {"plane", "value_mm", "j1", "j2", "j3", "j4", "j5", "j6"};
const std::vector<std::string> kJigColumns = {"plane", "value_mm", "x_min", "y_min", "z_min",
                                              "x_max", "y_max", "z_max", "approach"};

std::optional<double> finite_number(const std::string& text) {
  double v = 0;
  const char* first = text.data() + (!text.empty() && text[0] == '+' ? 1 : 0);
  const auto [ptr, ec] = std::from_chars(first, text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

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

double shown(const ParameterEstimate& p, double v) { return p.angle ? to_deg(v) : v; }

Json report_json(const CalibrationResult& r, const std::vector<MeasuredTouch>& touches, const std::string& robot,
                 const std::string& measurements) {
  Json parameters = Json::array();
  for (const ParameterEstimate& p : r.parameters) {
    Json j{{"name", p.name},
           {"unit", p.angle ? "deg" : "mm"},
           {"nominal", shown(p, p.nominal)},
           {"estimate", shown(p, p.estimate)},
           {"status", p.status == ParameterStatus::kEstimated      ? "estimated"
                      : p.status == ParameterStatus::kFixedByModel ? "fixed: model"
                                                                   : "fixed: data"}};
    if (p.status == ParameterStatus::kEstimated) {
      j["standard_error"] = shown(p, p.standard_error);
    } else {
      j["reason"] = p.reason;
    }
    parameters.push_back(j);
  }
  Json outliers = Json::array();
  for (int k : r.outliers) {
    outliers.push_back({{"line", touches[k].line},
                        {"plane", std::string(1, "xyz"[touches[k].touch.axis])},
                        {"value_mm", touches[k].touch.value_mm},
                        {"residual_mm", r.residuals_after[k]}});
  }
  int coverage[3] = {0, 0, 0};
  for (const MeasuredTouch& t : touches) ++coverage[t.touch.axis];
  return Json{{"robot", robot},
              {"measurements", measurements},
              {"touches", touches.size()},
              {"coverage", {{"x", coverage[0]}, {"y", coverage[1]}, {"z", coverage[2]}}},
              {"residual_mm",
               {{"before", {{"rms", r.rms_before_mm}, {"max", r.max_before_mm}}},
                {"after", {{"rms", r.rms_after_mm}, {"max", r.max_after_mm}}}}},
              {"residual_sigma_mm", r.residual_sigma_mm},
              {"condition_number", r.condition_number},
              {"identifiable", r.identifiable},
              {"estimated", r.estimated},
              {"iterations", r.iterations},
              {"converged", r.converged},
              {"parameters", parameters},
              {"outliers", outliers},
              {"warnings", r.warnings}};
}

// The reference jig, or the one --jig gives.
std::optional<std::vector<JigFace>> jig_of(const CalibrateOptions& o, Workspace& ws) {
  if (o.jig.empty()) return reference_jig();
  const int source = ws.read_data(o.jig);
  return source < 0 ? std::nullopt : read_jig(ws.sources(), source, ws.diagnostics());
}

// Touches as the measurement table reads them.
std::string measurement_table(const std::vector<PlaneTouch>& touches) {
  std::string csv = "plane,value_mm,j1,j2,j3,j4,j5,j6\n";
  for (const PlaneTouch& t : touches) {
    csv += fmt::format("{},{:.4f}", "xyz"[t.axis], t.value_mm);
    for (int i = 0; i < kAxes; ++i) csv += fmt::format(",{:.5f}", to_deg(t.joints[i]));
    csv += "\n";
  }
  return csv;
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

// A table of named columns, each once and no others, in any order; rows with the wrong
// number of fields are reported and left out. Cells are read with errors at their place.
class Table {
 public:
  Table(const SourceManager& sources, int source, Diagnostics& diags, std::vector<std::string> columns)
      : source_(source), diags_(diags), columns_(std::move(columns)) {
    const int errors = diags.error_count();
    std::string list;
    for (const std::string& c : columns_) list += (list.empty() ? "" : ",") + c;
    const std::vector<CsvRow> rows = split_csv(sources.file(source), source, diags);
    if (diags.error_count() > errors) return;
    if (rows.empty()) {
      diags.error(DiagId::E0601, {source, 0, 0}, fmt::format("the table is empty: it needs the header {}", list));
      return;
    }
    const CsvRow& header = rows.front();
    for (size_t c = 0; c < header.cells.size(); ++c) {
      const CsvCell& cell = header.cells[c];
      if (std::find(columns_.begin(), columns_.end(), cell.text) == columns_.end()) {
        Diagnostic& d = diags.error(DiagId::E0600, span(cell), fmt::format("'{}' is not a column of this table", cell.text));
        if (auto near = closest(cell.text, columns_)) d.help = fmt::format("did you mean '{}'?", *near);
        d.notes.push_back("the columns are " + list);
      } else if (!column_.emplace(cell.text, c).second) {
        diags.error(DiagId::E0600, span(cell), fmt::format("column '{}' is given twice", cell.text));
      }
    }
    for (const std::string& name : columns_) {
      if (!column_.count(name)) {
        diags.error(DiagId::E0601, {source, header.begin, header.end}, fmt::format("the header has no '{}' column", name))
            .notes.push_back("the columns are " + list);
      }
    }
    if (diags.error_count() > errors) return;
    ok_ = true;
    for (size_t r = 1; r < rows.size(); ++r) {
      if (rows[r].cells.size() == header.cells.size()) {
        rows_.push_back(rows[r]);
      } else {
        diags.error(DiagId::E0600, {source, rows[r].begin, rows[r].end},
                    fmt::format("this row has {} fields; the header has {}", rows[r].cells.size(), header.cells.size()));
      }
    }
  }

  bool ok() const { return ok_; }
  const std::vector<CsvRow>& rows() const { return rows_; }
  const CsvCell& cell(const CsvRow& row, const std::string& name) const { return row.cells[column_.at(name)]; }
  Span span(const CsvCell& c) const { return {source_, c.begin, std::max(c.end, c.begin + 1)}; }

  std::optional<double> number(const CsvRow& row, const std::string& name) {
    const CsvCell& c = cell(row, name);
    const auto v = finite_number(c.text);
    if (!v) diags_.error(DiagId::E0602, span(c), fmt::format("'{}' is not a number ({})", c.text, name));
    return v;
  }
  // x, y or z, as 0, 1, 2.
  std::optional<int> plane(const CsvRow& row) {
    const CsvCell& c = cell(row, "plane");
    if (c.text.size() == 1 && std::string_view("xyz").find(c.text[0]) != std::string_view::npos) return c.text[0] - 'x';
    diags_.error(DiagId::E0602, span(c), fmt::format("the plane must be x, y or z, not '{}'", c.text))
        .notes.push_back("the axis normal to the face: x for a face where the tip's x is known");
    return std::nullopt;
  }

 private:
  int source_;
  Diagnostics& diags_;
  std::vector<std::string> columns_;
  std::map<std::string, size_t> column_;
  std::vector<CsvRow> rows_;
  bool ok_ = false;
};

}  // namespace

std::optional<std::vector<MeasuredTouch>> read_measurements(const SourceManager& sources, int source,
                                                            const RobotModel& robot, Diagnostics& diags) {
  const int errors = diags.error_count();
  Table table(sources, source, diags, kColumns);
  if (!table.ok()) return std::nullopt;
  std::vector<MeasuredTouch> out;
  std::map<std::array<double, kAxes + 2>, const CsvRow*> first_row;
  std::map<const CsvRow*, std::vector<const CsvRow*>> repeats;  // a touch's first row: its repeats
  std::vector<const CsvRow*> repeated;                          // first rows with repeats, in order
  for (const CsvRow& row : table.rows()) {
    MeasuredTouch t;
    t.line = row.line;
    const auto plane = table.plane(row);
    const auto value = table.number(row, "value_mm");
    bool ok = plane && value;
    for (int i = 0; i < kAxes && ok; ++i) {
      const std::string name = fmt::format("j{}", i + 1);
      const auto degrees = table.number(row, name);
      if (!degrees) {
        ok = false;
        break;
      }
      t.touch.joints[i] = deg(*degrees);
      if (!robot.limits[i].contains(t.touch.joints[i])) {
        diags.error(DiagId::E0303, table.span(table.cell(row, name)),
                    fmt::format("joint {} at {:g} deg is outside the range of '{}', {:g} .. {:g} deg", i + 1, *degrees,
                                robot.name, to_deg(robot.limits[i].min), to_deg(robot.limits[i].max)));
        ok = false;
      }
    }
    if (!ok) continue;
    t.touch.axis = *plane;
    t.touch.value_mm = *value;
    // A row copied twice would pass for two measurements and make the fit look surer than it is.
    std::array<double, kAxes + 2> key{static_cast<double>(t.touch.axis), t.touch.value_mm};
    for (int i = 0; i < kAxes; ++i) key[i + 2] = t.touch.joints[i];
    const auto [first, inserted] = first_row.try_emplace(key, &row);
    if (!inserted) {
      auto& again = repeats[first->second];
      if (again.empty()) repeated.push_back(first->second);
      again.push_back(&row);
      continue;
    }
    out.push_back(t);
  }
  // One error a repeated touch, however many times it is pasted.
  for (const CsvRow* row : repeated) {
    const std::vector<const CsvRow*>& again = repeats[row];
    Diagnostic& d = diags.error(DiagId::E0604, table.span(table.cell(*again[0], "plane")),
                                fmt::format("this touch is line {}'s again: the same face, value and joints", row->line));
    d.secondary.push_back({table.span(table.cell(*row, "plane")), "the first"});
    if (again.size() > 1) {
      std::string lines;
      for (size_t i = 0; i < again.size() && i < 5; ++i) lines += fmt::format("{}{}", i ? ", " : "", again[i]->line);
      if (again.size() > 5) lines += fmt::format(" ... {}", again.back()->line);
      d.notes.push_back(fmt::format("it is given {} times in all: on lines {} again", again.size() + 1, lines));
    }
    d.notes.push_back("a repeated row would count as another, independent measurement: remove it, or measure again");
  }
  if (diags.error_count() > errors) return std::nullopt;
  return out;
}

std::optional<std::vector<JigFace>> read_jig(const SourceManager& sources, int source, Diagnostics& diags) {
  const int errors = diags.error_count();
  Table table(sources, source, diags, kJigColumns);
  if (!table.ok()) return std::nullopt;
  std::vector<JigFace> out;
  for (const CsvRow& row : table.rows()) {
    JigFace face;
    const auto plane = table.plane(row);
    const auto value = table.number(row, "value_mm");
    bool ok = plane && value;
    for (int k = 0; k < 3 && ok; ++k) {
      const auto lo = table.number(row, fmt::format("{}_min", "xyz"[k]));
      const auto hi = table.number(row, fmt::format("{}_max", "xyz"[k]));
      ok = lo && hi;
      if (ok) {
        face.lo[k] = *lo;
        face.hi[k] = *hi;
      }
    }
    const CsvCell& approach = table.cell(row, "approach");
    if (approach.text != "+" && approach.text != "-") {
      diags.error(DiagId::E0602, table.span(approach), fmt::format("the approach must be + or -, not '{}'", approach.text))
          .notes.push_back("+: the torch moves toward +plane to touch the face");
      ok = false;
    }
    if (!ok) continue;
    face.axis = *plane;
    face.value_mm = *value;
    face.approach = approach.text == "+" ? 1 : -1;
    out.push_back(face);
  }
  if (out.empty() && diags.error_count() == errors) {
    diags.error(DiagId::E0601, {source, 0, 0}, "the jig has no faces: a row a face");
  }
  if (diags.error_count() > errors) return std::nullopt;
  return out;
}

std::string system_file(const RobotModel& r, const ModelUncertainty& uncertainty, const std::string& name,
                        const std::string& model, const std::string& date, const std::string& data) {
  std::string text = fmt::format(
      "// {}: a {} calibrated by weldc calibrate from the touches in \"{}\".\n\nimport robots/{}\n\n"
      "system {} : {} calibrated {} from \"{}\" {{\n",
      name, model, data, model, name, model, date, data);
  for (int i = 0; i < kAxes; ++i) {
    const HayatiLink& l = r.links[i];
    text += fmt::format("  link {} {{ dtheta = {:.6f} deg, a = {:.6f} mm, d = {:.6f} mm, alpha = {:.6f} deg, beta = {:.6f} deg }}\n",
                        i + 1, to_deg(l.dtheta), l.a, l.d, to_deg(l.alpha), to_deg(l.beta));
  }
  auto pose = [](const XyzZyx& p) {
    return fmt::format("pose({:.6f} mm, {:.6f} mm, {:.6f} mm, {:.6f} deg, {:.6f} deg, {:.6f} deg)", p.x, p.y, p.z,
                       to_deg(p.rz), to_deg(p.ry), to_deg(p.rx));
  };
  text += "\n  base = " + pose(r.base) + "\n";
  text += "  tool = " + pose(r.tool) + "\n";
  if (!uncertainty.parameters.empty()) {
    auto joints = [](const auto& end) {
      std::string list;
      for (int i = 0; i < kAxes; ++i) list += fmt::format("{}{:.3f}", i ? ", " : "", to_deg(end(i)));
      return "joints(" + list + ") deg";
    };
    text += "\n  // What the touches tell of these values, for weldc compile to predict each job's tip error\n"
            "  // (docs/calibration.md): the joints' ranges over the touches, and the covariance of the\n"
            "  // estimates, a row each with its covariances with the rows before it, in mm and deg.\n";
    text += "  touched = " + joints([&](int i) { return uncertainty.touched[i].min; }) + " .. " +
            joints([&](int i) { return uncertainty.touched[i].max; }) + "\n";
    const int n = static_cast<int>(uncertainty.parameters.size());
    for (int row = 0; row < n; ++row) {
      std::string values;
      for (int c = 0; c <= row; ++c) {
        const double in_degrees = (parameter_is_angle(uncertainty.parameters[row]) ? 180 / kPi : 1) *
                                  (parameter_is_angle(uncertainty.parameters[c]) ? 180 / kPi : 1);
        values += fmt::format("{}{:.6e}", c ? ", " : "", uncertainty.covariance(row, c) * in_degrees);
      }
      text += fmt::format("  covariance {} = ({})\n", parameter_key(uncertainty.parameters[row]), values);
    }
  }
  return text + "}\n";
}

// Why `r` is not a calibration to write: it did not converge, or an estimate is not finite.
// How far above the touches' stated noise the fitted residuals may be and the model still be
// said to fit: with the tens of degrees of freedom a calibration has, the residuals' standard
// deviation comes within a few tens of percent of the noise when the model fits.
constexpr double kResidualsOverNoise = 3;

// Why an identification is no calibration, and whether it is that the model does not fit.
struct NotACalibration {
  std::string why;
  bool misfit = false;
};

std::optional<NotACalibration> not_a_calibration(const CalibrationResult& r, double noise_mm) {
  for (const ParameterEstimate& p : r.parameters) {
    if (!std::isfinite(p.estimate)) return NotACalibration{fmt::format("the estimate of {} is not a finite number", p.name)};
  }
  if (!std::isfinite(r.rms_after_mm)) return NotACalibration{"the residuals are not finite numbers"};
  if (!r.converged) return NotACalibration{fmt::format("the identification did not converge in {} iterations", r.iterations)};
  if (r.residual_sigma_mm > kResidualsOverNoise * noise_mm) {
    return NotACalibration{fmt::format("the residuals' standard deviation, {:.3f} mm, is more than {:g} times the "
                                       "touches' noise of {:g} mm (the model does not fit these touches)",
                                       r.residual_sigma_mm, kResidualsOverNoise, noise_mm),
                           true};
  }
  return std::nullopt;
}

std::optional<TouchPlanReport> plan_calibration(Workspace& ws, const std::vector<int>& manifests, const RobotModel& robot,
                                                const std::vector<JigFace>& jig, int count, double noise_mm,
                                                uint64_t seed) {
  // Candidates solved from the welding postures (near them: they teach the model there) and,
  // fewer, from the middle of the ranges (as touches at random are).
  constexpr int kNearCandidates = 2000, kOtherCandidates = 500;
  const WeldingPostures postures = welding_postures(ws, manifests, robot);
  TouchPlanReport report;
  report.sections = postures.sections;
  report.postures = static_cast<int>(postures.joints.size());
  report.refused = postures.refused;
  if (postures.joints.empty()) {
    ws.diagnostics().error(DiagId::E0706, {}, fmt::format("no section of the manifest compiles for '{}': there is no "
                                                          "welding posture to plan the touches for",
                                                          robot.name));
    return std::nullopt;
  }
  const Kinematics kinematics(robot);
  std::vector<PlaneTouch> candidates = candidate_touches(kinematics, jig, postures.joints, kNearCandidates, seed);
  const std::vector<PlaneTouch> others = candidate_touches(kinematics, jig, {}, kOtherCandidates, seed + 1);
  candidates.insert(candidates.end(), others.begin(), others.end());
  report.candidates = static_cast<int>(candidates.size());
  auto predicted = [&](const std::vector<PlaneTouch>& touches) {
    return predicted_tip_error(kinematics, expected_uncertainty(robot, touches, noise_mm), postures.joints);
  };
  auto chosen = [&](PlanCriterion criterion) {
    std::vector<PlaneTouch> touches;
    for (int k : plan_touches(robot, candidates, postures.joints, count, noise_mm, criterion)) touches.push_back(candidates[k]);
    return touches;
  };
  report.touches = chosen(PlanCriterion::kTipError);
  // Face by face, as a technician touches them.
  std::stable_sort(report.touches.begin(), report.touches.end(), [](const PlaneTouch& a, const PlaneTouch& b) {
    return std::pair(a.axis, a.value_mm) < std::pair(b.axis, b.value_mm);
  });
  report.predicted_mm = predicted(report.touches);
  report.observability_mm = predicted(chosen(PlanCriterion::kObservability));
  report.random_mm = predicted(std::vector<PlaneTouch>(others.begin(), others.begin() + std::min<size_t>(count, others.size())));
  return report;
}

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
      write_file_atomically(disk, o.report, report_json(r, *touches, start->robot.name, o.measurements).dump(2) + "\n", &error);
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

  fmt::print(out, "calibrated '{}' from {} touches of {} ({} iterations{})\n", name, touches->size(), o.measurements,
             r.iterations, unfinished ? ", NOT A CALIBRATION" : "");
  fmt::print(out, "  residuals before: {} mm RMS, {} mm max (nominal '{}')\n", millimetres(r.rms_before_mm),
             millimetres(r.max_before_mm), start->robot.name);
  fmt::print(out, "  residuals after:  {} mm RMS, {} mm max\n", millimetres(r.rms_after_mm), millimetres(r.max_after_mm));
  fmt::print(out, "  {} of {} identifiable parameters estimated, condition number {:.1f}\n", r.estimated, r.identifiable,
             r.condition_number);
  for (const ParameterEstimate& p : r.parameters) {
    if (p.status != ParameterStatus::kEstimated) fmt::print(out, "  fixed {}: {}\n", p.name, p.reason);
  }
  for (int k : r.outliers) {
    const double off = r.residuals_after[k];
    fmt::print(out, "  outlier: {}:{}: a touch on {} = {:g} mm is {}{} mm off the model: set aside\n", o.measurements,
               (*touches)[k].line, "xyz"[(*touches)[k].touch.axis], (*touches)[k].touch.value_mm, off >= 0 ? "+" : "",
               millimetres(off));
  }
  fmt::print(out, "wrote {}{}\n", o.output, o.report.empty() ? "" : " and " + o.report);
  return 0;
}

}  // namespace weldc
