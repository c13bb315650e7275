#include "compiler/lint/program_rules.h"

#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "compiler/lint/welding_data.h"

namespace weldc {
namespace {

constexpr double kCmPerMinute = 10.0 / 60.0;  // 1 cm/min in mm/s
// How far from a plate a weld's tip may be: its wire's stick-out in the corner it fills.
constexpr double kSeamReach_mm = 10;

const ast::Field* field_of(const ast::Condition& c, const std::string& key) {
  for (const ast::Field& f : c.fields.items) {
    if (f.key.text == key && f.value) return &f;
  }
  return nullptr;
}

// The span of a condition's field, or of its name when it has none.
Span span_of(const ast::Condition& c, const std::string& key) {
  const ast::Field* f = field_of(c, key);
  return f != nullptr ? f->value->span : c.name.span;
}

std::string band_text(const Band& b, const char* unit) { return fmt::format("{:g}-{:g} {}", b.low, b.high, unit); }

bool is_motion(const job::Op& op) {
  return !std::holds_alternative<job::GetP>(op) && !std::holds_alternative<job::ArcOn>(op) &&
         !std::holds_alternative<job::ArcOff>(op);
}

// The line of the instruction that switched the arc on before `k`.
const job::Instruction* arc_switched_on(const job::Program& p, size_t k) {
  for (size_t i = k + 1; i-- > 0;) {
    if (std::holds_alternative<job::ArcOn>(p.body[i].op)) return &p.body[i];
  }
  return nullptr;
}

}  // namespace

void lint_unused_points(const ProgramFacts& facts, Diagnostics& findings) {
  const job::Program& p = facts.program;
  std::set<int> used;
  for (const job::Instruction& in : p.body) {
    auto use = [&](const job::Target& t) {
      if (const job::TeachRef* r = std::get_if<job::TeachRef>(&t)) used.insert(r->index);
    };
    if (const auto* m = std::get_if<job::MoveJ>(&in.op)) use(m->target);
    if (const auto* m = std::get_if<job::MoveL>(&in.op)) use(m->target);
    if (const auto* m = std::get_if<job::MoveC>(&in.op)) {
      use(m->via);
      use(m->target);
    }
  }
  for (size_t i = 0; i < p.teach.size(); ++i) {
    if (used.count(static_cast<int>(i))) continue;
    Diagnostic& d = findings.warning(DiagId::LintUnusedPoint, p.teach[i].span,
                                     fmt::format("teaching point '{}' is never moved to", p.teach[i].name));
    d.primary_label = "taught, but no instruction uses it";
    d.help = "remove it, or add the move it was taught for";
  }
}

void lint_unused_conditions(const ProgramFacts& facts, Diagnostics& findings) {
  std::set<int> used;
  for (const job::Instruction& in : facts.program.body) {
    if (const auto* on = std::get_if<job::ArcOn>(&in.op)) used.insert(on->condition);
  }
  if (facts.source == nullptr) return;  // a job's conditions are those it switches to
  for (size_t i = 0; i < facts.source->conditions.size(); ++i) {
    if (used.count(static_cast<int>(i))) continue;
    const ast::Condition& c = facts.source->conditions[i];
    Diagnostic& d = findings.warning(DiagId::LintUnusedCondition, c.name.span,
                                     fmt::format("condition '{}' is never switched on", c.name.text));
    d.primary_label = "no 'arc on' names it";
    d.help = fmt::format("remove it, or weld with it: 'arc on {}'", c.name.text);
  }
}

void lint_untaught(const ProgramFacts& facts, double tolerance_mm, Diagnostics& findings) {
  if (facts.hpoints == nullptr) return;
  for (const job::TaughtPoint& t : facts.program.teach) {
    if (t.hpoint.empty()) continue;
    const auto h = facts.hpoints->find(t.hpoint);
    if (h == facts.hpoints->end()) continue;  // the checker reports an unknown H-point
    const Vec3 at(h->second.x[0], h->second.x[1], h->second.x[2]);
    const double off = (t.tip.p - at).norm();
    if (off <= tolerance_mm) continue;
    Diagnostic& d = findings.error(DiagId::LintUntaught, t.span,
                                   fmt::format("'{}' is taught {:.1f} mm from '{}' of the standard member", t.name, off,
                                               t.hpoint));
    d.primary_label = fmt::format("its joints put the tip at ({:.1f}, {:.1f}, {:.1f}) mm on '{}'", t.tip.p.x(),
                                  t.tip.p.y(), t.tip.p.z(), facts.program.taught_on);
    d.notes.push_back(fmt::format("'{}' is at ({:.1f}, {:.1f}, {:.1f}) mm; a taught point keeps within {:g} mm of it",
                                  t.hpoint, at.x(), at.y(), at.z(), tolerance_mm));
    d.notes.push_back("retargeting keeps the taught orientation and moves the tip from there: joints taught elsewhere "
                      "(never taught, or taught for older rules) give an orientation nobody chose");
    d.help = fmt::format("teach it again: weldc teach FILE... --program {} --torch {}=rz,ry,rx", facts.program.name, t.name);
  }
}

void lint_arc_on_air_moves(const ProgramFacts& facts, Diagnostics& findings) {
  const job::Program& p = facts.program;
  for (size_t k = 0; k < p.body.size(); ++k) {
    const job::Instruction& in = p.body[k];
    if (!in.arc || !is_motion(in.op)) continue;
    std::string why;
    if (std::holds_alternative<job::Home>(in.op)) why = "a home move";
    if (std::holds_alternative<job::MoveJ>(in.op)) why = "a joint move: its tip follows no line along a seam";
    if (std::holds_alternative<job::Touch>(in.op)) why = "a touch: the wire senses with the arc off";
    if (std::holds_alternative<job::IMov>(in.op)) why = "a move by an offset, off the seam";
    // A move to a teaching point off the seam: a fixed one, or one whose H-point stands off
    // every plate of the standard member (a weld keeps the tip in the corner it fills).
    auto off_seam = [&](const job::Target& t) -> std::string {
      const job::TeachRef* r = std::get_if<job::TeachRef>(&t);
      if (r == nullptr) return {};  // a touch's or getp's position: where the section puts it
      const job::TaughtPoint& point = p.teach[r->index];
      if (facts.source == nullptr) return {};  // a job: which of its points are on a seam it does not say
      if (point.hpoint.empty()) return fmt::format("'{}' is a fixed point, off the seam", point.name);
      if (facts.hpoints == nullptr || facts.plates.empty()) return {};
      const auto h = facts.hpoints->find(point.hpoint);
      if (h == facts.hpoints->end()) return {};
      const Vec3 at(h->second.x[0], h->second.x[1], h->second.x[2]);
      double nearest = std::numeric_limits<double>::infinity();
      for (const Obstacle& plate : facts.plates) nearest = std::min(nearest, distance(at, plate.box));
      if (nearest <= kSeamReach_mm) return {};
      return fmt::format("'{}' stands {:.0f} mm from the nearest plate at the standard member, off the seam",
                         point.name, nearest);
    };
    if (const auto* m = std::get_if<job::MoveL>(&in.op)) why = off_seam(m->target);
    if (const auto* m = std::get_if<job::MoveC>(&in.op)) why = off_seam(m->target);
    if (why.empty()) continue;
    Diagnostic& d = findings.error(DiagId::LintArcOnAirMove, in.span,
                                   fmt::format("the arc is on through '{}', {}", job::describe(p, in), why));
    d.primary_label = fmt::format("welding with '{}'", p.conditions[*in.arc].name);
    if (const job::Instruction* on = arc_switched_on(p, k)) d.secondary.push_back({on->span, "the arc switched on here"});
    d.help = "switch it off before the torch leaves the seam: 'arc off' at the seam's end";
  }
}

void lint_weld_without_touch(const ProgramFacts& facts, Diagnostics& findings) {
  const job::Program& p = facts.program;
  // Whether the tip stands where a touch put it (or an offset from there), and each
  // variable whether it was set so.
  bool corrected = false;
  std::map<int, bool> variable_corrected;
  auto to = [&](const job::Target& t) {
    if (const job::Variable* v = std::get_if<job::Variable>(&t)) {
      corrected = variable_corrected[v->number];
    } else {
      corrected = false;
    }
  };
  for (const job::Instruction& in : p.body) {
    std::visit(
        [&](const auto& op) {
          using T = std::decay_t<decltype(op)>;
          if constexpr (std::is_same_v<T, job::Home>) corrected = false;
          if constexpr (std::is_same_v<T, job::MoveJ> || std::is_same_v<T, job::MoveL> || std::is_same_v<T, job::MoveC>) {
            to(op.target);
          }
          if constexpr (std::is_same_v<T, job::Touch>) {
            corrected = true;
            variable_corrected[op.result.number] = true;
          }
          if constexpr (std::is_same_v<T, job::GetP>) variable_corrected[op.result.number] = corrected;
          if constexpr (std::is_same_v<T, job::ArcOn>) {
            if (corrected) return;
            Diagnostic& d = findings.warning(DiagId::LintWeldWithoutTouch, in.span,
                                             fmt::format("the seam welded with '{}' starts where no touch has corrected it",
                                                         p.conditions[op.condition].name));
            d.primary_label = "the arc strikes at a taught position";
            d.notes.push_back("a cart set by crane stands some millimetres from where the program assumes it; "
                              "touching the plates is what finds the seam there");
            d.help = "touch the walls at the seam's start, 'getp' the corner found, and move there before 'arc on'";
          }
        },
        in.op);
  }
}

void lint_degenerate_arcs(const ProgramFacts& facts, Diagnostics& findings) {
  const job::Program& p = facts.program;
  // Where the tip is, where weldc knows it without a section (the teaching points as taught,
  // offsets from them, positions got there); touches find what only a section says.
  std::optional<Vec3> at;
  std::map<int, std::optional<Vec3>> variables;
  auto position = [&](const job::Target& t) -> std::optional<Vec3> {
    if (const job::TeachRef* r = std::get_if<job::TeachRef>(&t)) return p.teach[r->index].tip.p;
    const auto it = variables.find(std::get<job::Variable>(t).number);
    return it == variables.end() ? std::nullopt : it->second;
  };
  constexpr double kLongestRadius_mm = 10000;  // beyond it the circle is a line, as far as a controller can tell
  constexpr double kNearest_mm = 1;
  for (const job::Instruction& in : p.body) {
    std::visit(
        [&](const auto& op) {
          using T = std::decay_t<decltype(op)>;
          if constexpr (std::is_same_v<T, job::Home> || std::is_same_v<T, job::Touch>) at.reset();
          if constexpr (std::is_same_v<T, job::MoveJ> || std::is_same_v<T, job::MoveL>) at = position(op.target);
          if constexpr (std::is_same_v<T, job::IMov>) {
            if (at) *at += op.offset_mm;
          }
          if constexpr (std::is_same_v<T, job::GetP>) variables[op.result.number] = at;
          if constexpr (std::is_same_v<T, job::MoveC>) {
            const std::optional<Vec3> via = position(op.via), end = position(op.target);
            std::string why;
            if (op.via == op.target) {
              why = fmt::format("its via and its end are the same point, '{}'", job::target_name(p, op.target));
            } else if (at && via && end) {
              const Vec3 u = *via - *at, v = *end - *at, w = u.cross(v);
              const double a = u.norm(), b = v.norm(), c = (*end - *via).norm();
              if (std::min({a, b, c}) < kNearest_mm) {
                why = fmt::format("two of its three points are within {:g} mm of each other", kNearest_mm);
              } else if (w.norm() == 0 || a * b * c / (2 * w.norm()) > kLongestRadius_mm) {
                why = fmt::format("its three points lie in a line (a radius over {:g} m)", kLongestRadius_mm / 1000);
              }
            }
            at = end;
            if (why.empty()) return;
            Diagnostic& d = findings.error(DiagId::LintDegenerateArc, in.span,
                                           fmt::format("'{}' is no circle: {}", job::describe(p, in), why));
            d.help = "give it a via point on the arc between its start and its end, or make it a 'movel'";
          }
        },
        in.op);
  }
}

void lint_speeds(const ProgramFacts& facts, Diagnostics& findings) {
  const job::Program& p = facts.program;
  const MotionLimits& limits = facts.taught_on.motion;
  const std::string robot = facts.program.taught_on;
  // Each condition: whether it welds weaving (vertical-up), straight along a line
  // (horizontal fillets), and at which speeds.
  struct Use {
    bool weaving = false, straight = false;
  };
  std::map<int, Use> uses;
  for (const job::Instruction& in : p.body) {
    if (!is_motion(in.op)) continue;
    const job::Speed* speed = std::visit(
        [](const auto& op) -> const job::Speed* {
          using T = std::decay_t<decltype(op)>;
          if constexpr (std::is_same_v<T, job::GetP> || std::is_same_v<T, job::ArcOn> || std::is_same_v<T, job::ArcOff>) {
            return nullptr;
          } else {
            return &op.speed;
          }
        },
        in.op);
    if (speed == nullptr || speed->percent) continue;
    const std::string what = job::describe(p, in);
    if (std::holds_alternative<job::Touch>(in.op)) {
      if (speed->value <= limits.max_touch_speed_mm_s) continue;
      Diagnostic& d = findings.error(DiagId::LintSpeed, in.span,
                                     fmt::format("'{}' searches at {:g} mm/s, faster than touch sensing on '{}' allows, "
                                                 "{:g} mm/s",
                                                 what, speed->value, robot, limits.max_touch_speed_mm_s));
      d.notes.push_back("the wire must stop on contact before it bends or pushes the torch off");
      d.help = fmt::format("give the touch {:g} mm/s or less", limits.max_touch_speed_mm_s);
      continue;
    }
    const bool welding = in.arc && (std::holds_alternative<job::MoveL>(in.op) || std::holds_alternative<job::MoveC>(in.op));
    // A reference job's weave: its travel speed is its weave file's, which the job does not hold.
    if (welding && speed->value == 0 && facts.source == nullptr) continue;
    if (welding) {
      const job::MoveL* l = std::get_if<job::MoveL>(&in.op);
      const job::MoveC* c = std::get_if<job::MoveC>(&in.op);
      Use& use = uses[*in.arc];
      if ((l && l->weave) || (c && c->weave)) use.weaving = true;
      else if (l) use.straight = true;
      const double cm_min = speed->value / kCmPerMinute;
      if (kAnyWeldSpeed_cm_min.holds(cm_min)) continue;
      Diagnostic& d = findings.error(DiagId::LintSpeed, in.span,
                                     fmt::format("'{}' welds at {:g} cm/min, outside what a CO2 weld runs at, {}", what,
                                                 cm_min, band_text(kAnyWeldSpeed_cm_min, "cm/min")));
      d.primary_label = fmt::format("with '{}'", p.conditions[*in.arc].name);
      d.help = "give the weld its condition's travel speed";
      continue;
    }
    if (speed->value <= limits.max_tip_speed_mm_s) continue;
    Diagnostic& d = findings.error(DiagId::LintSpeed, in.span,
                                   fmt::format("'{}' moves at {:g} mm/s, above the top tip speed of '{}', {:g} mm/s", what,
                                               speed->value, robot, limits.max_tip_speed_mm_s));
    d.help = fmt::format("give it {:g} mm/s or less (or max_tip_speed in the robot's file, if it is faster)",
                         limits.max_tip_speed_mm_s);
  }
  // The conditions against the welding data, by how they are used; a job's conditions are
  // numbers only, their values in the controller's files.
  if (facts.source == nullptr) return;
  for (const auto& [index, use] : uses) {
    const job::Condition& c = p.conditions[index];
    const ast::Condition& written = facts.source->conditions[index];
    auto outside = [&](const std::string& key, double value, const char* unit, const std::string& envelope,
                       const std::string& of) {
      Diagnostic& d = findings.error(DiagId::LintSpeed, span_of(written, key),
                                     fmt::format("condition '{}' asks {:g} {} of '{}', outside {}", c.name, value, unit, key,
                                                 envelope));
      d.primary_label = of;
      d.help = "check the condition against the welding procedure for this joint";
    };
    if (use.weaving) {
      const std::string of = "a vertical-up weave";
      const std::string env = "the vertical-up envelope";
      if (c.current_a && !kVerticalUpCurrent_a.holds(*c.current_a)) {
        outside("current", *c.current_a, "A", fmt::format("{} ({})", env, band_text(kVerticalUpCurrent_a, "A")), of);
      }
      if (c.voltage_v && !kVerticalUpVoltage_v.holds(*c.voltage_v)) {
        outside("voltage", *c.voltage_v, "V", fmt::format("{} ({})", env, band_text(kVerticalUpVoltage_v, "V")), of);
      }
      if (c.speed_mm_s && !kVerticalUpSpeed_cm_min.holds(*c.speed_mm_s / kCmPerMinute)) {
        outside("speed", *c.speed_mm_s / kCmPerMinute, "cm/min",
                fmt::format("{} ({})", env, band_text(kVerticalUpSpeed_cm_min, "cm/min")), of);
      }
    } else if (use.straight && c.current_a) {
      const std::string of = "a horizontal fillet";
      const auto& table = horizontal_fillet_rows();
      const auto rows = rows_for_current(table, *c.current_a);
      if (rows.empty()) {
        outside("current", *c.current_a, "A",
                fmt::format("the horizontal fillet table ({:g}-{:g} A)", table.front().current_a.low,
                            table.back().current_a.high),
                of);
        continue;
      }
      auto check = [&](const std::string& key, std::optional<double> value, double scale, const char* unit,
                       Band WeldingRow::*band) {
        if (!value) return;
        const double v = *value / scale;
        std::string bands;
        for (const WeldingRow* r : rows) {
          if ((r->*band).holds(v)) return;
          bands += fmt::format("{}{} for {}", bands.empty() ? "" : ", ", band_text(r->*band, unit), r->what);
        }
        outside(key, v, unit, fmt::format("the horizontal fillet table at {:g} A: {}", *c.current_a, bands), of);
      };
      check("voltage", c.voltage_v, 1, "V", &WeldingRow::voltage_v);
      check("speed", c.speed_mm_s, kCmPerMinute, "cm/min", &WeldingRow::speed_cm_min);
    }
  }
  // Weaving as the condition writes it.
  for (size_t i = 0; i < p.conditions.size(); ++i) {
    const job::Condition& c = p.conditions[i];
    const ast::Condition& written = facts.source->conditions[i];
    const std::pair<const char*, std::pair<std::optional<double>, std::pair<Band, const char*>>> weave[] = {
        {"weave_frequency", {c.weave_frequency_hz, {kWeaveFrequency_hz, "Hz"}}},
        {"weave_width", {c.weave_width_mm, {kWeaveWidth_mm, "mm"}}},
    };
    for (const auto& [key, value_band] : weave) {
      const auto& [value, band_unit] = value_band;
      if (!value || band_unit.first.holds(*value)) continue;
      Diagnostic& d = findings.error(DiagId::LintSpeed, span_of(written, key),
                                     fmt::format("condition '{}' weaves with '{}' = {:g} {}, outside {}", c.name, key,
                                                 *value, band_unit.second, band_text(band_unit.first, band_unit.second)));
      d.help = "controllers weave at about 2 Hz, 2.5 mm each side";
    }
  }
}

void lint_wrist_swings(const ProgramFacts& facts, double max_rad, Diagnostics& findings) {
  const job::Program& p = facts.program;
  // The joints the arm stands at, where they are the taught ones of a teaching point.
  std::optional<int> at;
  for (const job::Instruction& in : p.body) {
    std::optional<int> next;
    bool linear = false;
    const job::Target* target = nullptr;
    if (const auto* m = std::get_if<job::MoveJ>(&in.op)) target = &m->target;
    if (const auto* m = std::get_if<job::MoveL>(&in.op)) target = &m->target, linear = true;
    if (const auto* m = std::get_if<job::MoveC>(&in.op)) target = &m->target, linear = true;
    if (target != nullptr) {
      if (const job::TeachRef* r = std::get_if<job::TeachRef>(target)) next = r->index;
    }
    if (linear && at && next) {
      const job::TaughtPoint &from = p.teach[*at], &to = p.teach[*next];
      // The wrist's joints: the arm's own (1-3) swing far on any long line, as they must.
      const Eigen::Vector3d swing = (to.joints - from.joints).tail<3>();
      Eigen::Index wrist = 0;
      const double widest = swing.cwiseAbs().maxCoeff(&wrist);
      const Eigen::Index joint = wrist + 3;
      // A joint may turn as far as the torch itself turns between the two, and `max_rad` more.
      const double torch_turn = rotation_vector(from.tip.R.transpose() * to.tip.R).norm();
      if (widest > max_rad + torch_turn) {
        Diagnostic& d = findings.warning(DiagId::LintWristSwing, in.span,
                                         fmt::format("joint {} turns {:.1f} deg on '{}', from '{}' to '{}' as taught", joint + 1,
                                                     to_deg(widest), job::describe(p, in), from.name, to.name));
        d.primary_label = fmt::format("{:.0f} deg more than the torch turns, {:.1f} deg, while the tip moves on a line",
                                      to_deg(widest - torch_turn), to_deg(torch_turn));
        d.notes.push_back("the arm turns over its wrist on the way: cables and hoses wind, and the torch sweeps round");
        d.help = "teach the two points with the wrist the same way round, or go between them with a joint move";
      }
    }
    if (is_motion(in.op)) at = next;
  }
}

}  // namespace weldc
