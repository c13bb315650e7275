#include "compiler/lower/simulate_job.h"

#include <cmath>
#include <map>
#include <variant>

#include <fmt/format.h>

namespace weldc {
namespace {

DiagId id_of(PathFaultKind kind) {
  switch (kind) {
    case PathFaultKind::kJointLimit: return DiagId::E0720;
    case PathFaultKind::kJointSpeed: return DiagId::E0721;
    case PathFaultKind::kSingular: return DiagId::E0722;
    case PathFaultKind::kWristFlip:
    case PathFaultKind::kJointTurnsBack:
    case PathFaultKind::kJointJump: return DiagId::E0723;
    case PathFaultKind::kCollision: return DiagId::E0724;
    case PathFaultKind::kTouchMissed:
    case PathFaultKind::kTouchStartsInside: return DiagId::E0705;
    case PathFaultKind::kUnreachable:
    case PathFaultKind::kDegenerateCircle:
    case PathFaultKind::kWeaveTooLong: return DiagId::E0725;
  }
  return DiagId::E0725;
}

std::string help_for(const PathFault& f) {
  switch (f.kind) {
    case PathFaultKind::kJointSpeed: return fmt::format("give the move {:.0f} mm/s or less", std::floor(f.slower_mm_s));
    case PathFaultKind::kSingular:
    case PathFaultKind::kWristFlip:
    case PathFaultKind::kJointTurnsBack:
    case PathFaultKind::kJointJump: return "teach a point between that keeps the wrist away from its singularity";
    case PathFaultKind::kCollision: return "teach the standard program so that the part keeps clear, or check the section's dimensions";
    case PathFaultKind::kWeaveTooLong: return "check the move's speed and the weave's frequency";
    default: return {};
  }
}

// What stops a job: where, why, and what would help.
struct Failure {
  DiagId id = DiagId::E0725;
  size_t instruction = 0;
  std::string message;  // "movel T03 (line 54), 40% along: ..."
  std::optional<Vec3> tip;  // none: the arm is nowhere weldc knows yet
  std::string help;
};

// Runs a job's program on one simulator, instruction by instruction.
class JobRun {
 public:
  JobRun(const job::Job& job, const Kinematics& robot, const std::vector<Obstacle>& plates,
         const SimulationLimits& limits, std::vector<PathSample>* trace, std::vector<TraceSegment>* segments)
      : job_(job), p_(*job.program), sim_(robot, plates, limits), trace_(trace), segments_(segments) {
    sim_.record(trace);
  }

  // The whole path's run keeps its moves' ends; the placement's runs compare theirs to them.
  JobRun& keep_ends(std::vector<MoveEnd>* ends) {
    sim_.keep_ends(ends);
    return *this;
  }
  JobRun& compare_to(const std::vector<MoveEnd>* ends) {
    sim_.compare_to(ends);
    return *this;
  }
  JobRun& seed_by(DisplacedSeeds* seeds) {
    sim_.seed_by(seeds);
    return *this;
  }

  std::variant<job::Simulation, Failure> run() {
    for (size_t k = 0; k < p_.body.size(); ++k) {
      const job::Instruction& in = p_.body[k];
      const size_t first = trace_ != nullptr ? trace_->size() : 0;
      std::optional<Failure> failed = std::visit([&](const auto& op) { return step(k, in, op); }, in.op);
      if (segments_ != nullptr && trace_ != nullptr && trace_->size() > first) segments_->push_back({first, trace_->size(), k});
      if (failed) return *failed;
    }
    result_.least_singular_value = least_sigma_;
    return result_;
  }

 private:
  std::string place(size_t k, double fraction) const {
    const job::Instruction& in = p_.body[k];
    return fmt::format("{} (line {}), {:.0f}% along", job::describe(p_, in), in.line, 100 * fraction);
  }

  Failure fail(size_t k, DiagId id, std::string why, std::string help = {}) const {
    std::optional<Vec3> tip;
    if (sim_.placed()) tip = sim_.tip().p;
    return {id, k, fmt::format("{} (line {}): {}", job::describe(p_, p_.body[k]), p_.body[k].line, why), tip, std::move(help)};
  }

  // Books a move's time and clearance; its fault, if any, as the job's failure.
  std::optional<Failure> book(size_t k, const MoveReport& r) {
    const job::Instruction& in = p_.body[k];
    result_.cycle_s += r.seconds;
    if (in.arc) result_.arc_time_s += r.seconds;
    result_.samples += r.samples;
    least_sigma_ = std::min(least_sigma_, r.least_singular_value);
    if (r.nearest.measured() && (!result_.nearest.measured() || r.nearest.mm < result_.nearest.mm)) {
      result_.nearest = r.nearest;
      result_.nearest_tip = r.nearest_tip;
      result_.nearest_at = place(k, r.nearest_fraction);
    }
    if (!r.fault) return std::nullopt;
    return Failure{id_of(r.fault->kind), k, fmt::format("{}: {}", place(k, r.fault->fraction), r.fault->describe()),
                   r.fault->tip, help_for(*r.fault)};
  }

  // The pose a target stands for: a teaching point's joints as this robot reaches them (the
  // controller runs the joints), a variable's pose as it was set.
  std::optional<Frame> pose_of(const job::Target& t) const {
    if (const job::TeachRef* r = std::get_if<job::TeachRef>(&t)) return sim_.robot().tip(job_.points[r->index].joints);
    const auto it = variables_.find(std::get<job::Variable>(t).number);
    if (it == variables_.end()) return std::nullopt;
    return it->second;
  }

  // The joints a target stands for, if it is a teaching point.
  const Joints* taught_joints(const job::Target& t) const {
    const job::TeachRef* r = std::get_if<job::TeachRef>(&t);
    return r != nullptr ? &job_.points[r->index].joints : nullptr;
  }

  std::optional<Failure> not_placed(size_t k) const {
    return fail(k, DiagId::E0725, "weldc cannot know where the arm starts this move",
                "start the program with a home move or a joint move to a teaching point");
  }

  std::optional<Weave> weave_of(const job::Instruction& in, bool weave) const {
    if (!weave || !in.arc) return std::nullopt;
    const job::Condition& c = p_.conditions[*in.arc];
    if (!c.weave_width_mm || !c.weave_frequency_hz) return std::nullopt;
    return Weave{*c.weave_width_mm, *c.weave_frequency_hz};
  }

  // The tip zone may touch while touch-sensing, welding, and leaving a touch's contact.
  bool tip_may_touch(const job::Instruction& in) {
    const bool leaving = leaving_contact_;
    leaving_contact_ = false;
    return leaving || in.arc.has_value();
  }

  std::optional<Failure> joint_move(size_t k, const Joints& to, const job::Speed& speed) {
    if (!sim_.placed()) {
      sim_.place(to);
      return std::nullopt;
    }
    leaving_contact_ = false;
    return book(k, speed.percent ? sim_.joint_move(to, speed.value) : sim_.joint_move_at(to, speed.value));
  }

  std::optional<Failure> step(size_t k, const job::Instruction&, const job::Home& op) {
    const auto& homes = sim_.robot().robot().homes;
    const auto it = homes.find(op.number);
    if (it == homes.end()) {
      return fail(k, DiagId::E0726, fmt::format("'{}' gives no home {}", job_.robot, op.number),
                  fmt::format("give the robot system `home {} = joints(...) deg`", op.number));
    }
    return joint_move(k, it->second, op.speed);
  }

  std::optional<Failure> step(size_t k, const job::Instruction&, const job::MoveJ& op) {
    if (const job::TeachRef* r = std::get_if<job::TeachRef>(&op.target)) {
      return joint_move(k, job_.points[r->index].joints, op.speed);
    }
    const std::optional<Frame> to = pose_of(op.target);
    if (!to || !sim_.placed()) return not_placed(k);
    const IkResult ik = solve_ik(sim_.robot(), *to, sim_.joints());
    if (!ik.ok()) return fail(k, DiagId::E0725, "no joints reach the variable's pose: " + ik.describe());
    return joint_move(k, ik.joints, op.speed);
  }

  std::optional<Failure> step(size_t k, const job::Instruction& in, const job::MoveL& op) {
    const std::optional<Frame> to = pose_of(op.target);
    if (!to || !sim_.placed()) return not_placed(k);
    return book(k, sim_.linear_move(*to, op.speed.value, weave_of(in, op.weave), tip_may_touch(in), taught_joints(op.target)));
  }

  std::optional<Failure> step(size_t k, const job::Instruction& in, const job::MoveC& op) {
    const std::optional<Frame> via = pose_of(op.via), to = pose_of(op.target);
    if (!via || !to || !sim_.placed()) return not_placed(k);
    return book(k, sim_.circular_move(via->p, *to, op.speed.value, weave_of(in, op.weave), tip_may_touch(in),
                                      taught_joints(op.target)));
  }

  std::optional<Failure> step(size_t k, const job::Instruction& in, const job::IMov& op) {
    if (!sim_.placed()) return not_placed(k);
    Frame to = sim_.tip();
    to.p += op.offset_mm;
    return book(k, sim_.linear_move(to, op.speed.value, std::nullopt, tip_may_touch(in)));
  }

  std::optional<Failure> step(size_t k, const job::Instruction&, const job::Touch& op) {
    if (!sim_.placed()) return not_placed(k);
    leaving_contact_ = false;
    std::optional<Failure> failed = book(k, sim_.touch(op.direction(), op.speed.value, op.within_mm));
    if (failed) return failed;
    variables_[op.result.number] = sim_.tip();
    leaving_contact_ = true;
    return std::nullopt;
  }

  std::optional<Failure> step(size_t k, const job::Instruction&, const job::GetP& op) {
    if (!sim_.placed()) return not_placed(k);
    variables_[op.result.number] = sim_.tip();
    return std::nullopt;
  }

  std::optional<Failure> step(size_t, const job::Instruction&, const job::ArcOn&) { return std::nullopt; }
  std::optional<Failure> step(size_t, const job::Instruction&, const job::ArcOff&) { return std::nullopt; }

  const job::Job& job_;
  const job::Program& p_;
  PathSimulator sim_;
  std::vector<PathSample>* trace_;
  std::vector<TraceSegment>* segments_;
  std::map<int, Frame> variables_;  // P variables set so far, by number
  bool leaving_contact_ = false;    // the last move was a touch: the tip starts in contact
  job::Simulation result_;
  double least_sigma_ = std::numeric_limits<double>::infinity();
};

// With its sign always, and never "-0".
std::string signed_value(double v, int decimals) {
  const double unit = std::pow(10.0, -decimals);
  return fmt::format("{:+.{}f}", std::abs(v) < 0.5 * unit ? 0.0 : v, decimals);
}

// Robust, or the first displacement within the tolerance that breaks the job, and why.
std::string check_placement(const job::Job& job, const Kinematics& robot, const std::vector<Obstacle>& plates,
                            const SimulationOptions& options, const std::vector<MoveEnd>& whole_path_ends) {
  SimulationLimits limits = options.limits;
  limits.whole_path = false;
  std::vector<Joints> whole_path;
  for (const MoveEnd& e : whole_path_ends) whole_path.push_back(e.q);
  const std::vector<Displacement> runs = placement_samples(*options.placement);
  DisplacedSeeds seeds(std::move(whole_path), runs);
  Kinematics moved = robot;  // one copy of the model, its base set for each run
  for (size_t run = 0; run < runs.size(); ++run) {
    const Displacement& d = runs[run];
    moved.set_base(displaced_base(robot.robot(), d));
    seeds.begin(run);
    const auto outcome =
        JobRun(job, moved, plates, limits, nullptr, nullptr).compare_to(&whole_path_ends).seed_by(&seeds).run();
    if (const Failure* f = std::get_if<Failure>(&outcome)) {
      return fmt::format("fails: with the cart off by ({}, {}, {}) mm and {} deg, {}", signed_value(d.offset_mm.x(), 0),
                         signed_value(d.offset_mm.y(), 0), signed_value(d.offset_mm.z(), 0),
                         signed_value(to_deg(d.turn_rad), 1), f->message);
    }
  }
  return "robust";
}

}  // namespace

std::optional<job::Simulation> simulate_job(const job::Job& job, const Kinematics& robot,
                                            const std::vector<Obstacle>& plates, const SimulationOptions& options,
                                            Span section, Diagnostics& diags) {
  PathRecord* record = options.record;
  std::vector<MoveEnd> ends;
  auto outcome = JobRun(job, robot, plates, options.limits, record ? &record->trace : nullptr,
                        record ? &record->segments : nullptr)
                     .keep_ends(options.placement ? &ends : nullptr)
                     .run();
  if (const Failure* f = std::get_if<Failure>(&outcome)) {
    if (record != nullptr) {
      record->refusal = f->message;
      record->refused_at = f->tip;
    }
    Diagnostic& d = diags.error(f->id, section, fmt::format("section '{}': {}", job.section, f->message));
    d.primary_label = fmt::format("welded by '{}'", job.robot);
    d.secondary.push_back({job.program->body[f->instruction].span, fmt::format("in '{}'", job.program->name)});
    if (f->tip) {
      d.notes.push_back(fmt::format("the tip is at ({:.1f}, {:.1f}, {:.1f}) mm in [W] there", f->tip->x(), f->tip->y(), f->tip->z()));
    }
    d.help = f->help;
    return std::nullopt;
  }
  job::Simulation sim = std::get<job::Simulation>(std::move(outcome));
  if (options.placement) {
    sim.placement = check_placement(job, robot, plates, options, ends);
    if (sim.placement != "robust") {
      Diagnostic& d = diags.warning(DiagId::W0720, section, fmt::format("section '{}': {}", job.section, sim.placement));
      d.primary_label = fmt::format("welded by '{}'", job.robot);
      d.notes.push_back(fmt::format("the placement tolerance is {:g} mm along each axis and {:g} deg about the vertical",
                                    options.placement->offset_mm, to_deg(options.placement->turn_rad)));
    }
  }
  return sim;
}

}  // namespace weldc
