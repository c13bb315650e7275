// Universal Robots URScript (`.script`, e-Series): one `def` per section with the teaching
// points as joint positions in radians, movej/movel/movec to them, set_tcp from the calibrated
// tool, and the arc, touch sensing, weaving and home as calls of the cell's own functions,
// named by the robot system. docs/backends.md lists what is emitted and what the cell must have.
#include "compiler/backends/backend.h"

#include <cctype>
#include <cmath>

#include <fmt/format.h>

namespace weldc {
namespace {

class UrscriptBackend : public Backend {
 public:
  std::string_view name() const override { return "urscript"; }
  std::optional<std::vector<OutputFile>> emit(const job::Job& job, Diagnostics& diags, Span where) const override;
  std::optional<std::vector<Joints>> written_joints(const job::Job& job, const std::vector<OutputFile>& files) const override;
};

// One unit of the file in radians, and the grid the joints are written on (six decimals: the
// tip moves by a thousandth of a millimetre at most, on an arm of a metre's reach).
constexpr std::array<double, kAxes> kRadians = {1, 1, 1, 1, 1, 1};
constexpr std::array<double, kAxes> kMicroradians = {1e-6, 1e-6, 1e-6, 1e-6, 1e-6, 1e-6};
// The accelerations the moves are written with: URScript's own defaults for movej (rad/s²)
// and movel/movec (m/s²).
constexpr double kJointAcceleration = 1.4;
constexpr double kToolAcceleration = 1.2;
// The standard digital inputs and outputs of an e-Series control box: 0 to 7 of each.
constexpr int kDigitalIo = 8;
// The cell's functions a job calls, by purpose, where the robot system names none. Weaving has
// no default: a job that weaves is refused unless the system names its function.
const std::map<std::string, std::string> kDefaultCalls = {
    {"arc_on", "weld_arc_on"}, {"arc_off", "weld_arc_off"}, {"touch", "weld_touch"}, {"home", "weld_home"}};

std::string metres(double mm) { return fixed(mm / 1000, 6); }

// A URScript pose: x, y, z in metres and the rotation vector in radians.
std::string pose(const Frame& f) {
  const Vec3 r = rotation_vector(f.R);
  return fmt::format("p[{}, {}, {}, {}, {}, {}]", metres(f.p.x()), metres(f.p.y()), metres(f.p.z()), fixed(r.x(), 6),
                     fixed(r.y(), 6), fixed(r.z(), 6));
}

class Writer : public JobWriter {
 public:
  Writer(const job::Job& job, Diagnostics& diags, Span where) : JobWriter("urscript", job, diags, where) {}

  std::optional<std::string> write() {
    const std::string name = controller_name(job_.section, false);
    for (const auto& [setting, number] : job_.controller.io) {
      check_frame_number(setting.c_str(), number, 0, kDigitalIo - 1,
                         fmt::format("an e-Series controller's standard digital I/O are 0 to {}", kDigitalIo - 1));
    }
    write_instructions(*this);
    if (failed()) return std::nullopt;

    std::string out = fmt::format("def {}():\n", name);
    out += fmt::format("  # {} on {}, section {} of block {}: written by weldc compile\n", job_.program->name, job_.robot,
                       job_.section, job_.block);
    out += "  # the teaching points: joint positions, rad\n";
    for (const job::Point& p : job_.points) {
      const Joints q = round_for_tip(p, kMicroradians, job_.controller);
      std::string values;
      for (int i = 0; i < kAxes; ++i) values += fmt::format("{}{}", i ? ", " : "", fixed(q[i], 6));
      out += fmt::format("  {} = [{}]\n", p.name, values);
    }
    out += "  # the section's frame [W] in the base frame: touches search along its axes\n";
    out += fmt::format("  section = {}\n", pose(job_.controller.section_in_base));
    out += fmt::format("  set_tcp({})\n", pose(job_.controller.tool));
    for (const std::string& l : lines_) out += fmt::format("  {}\n", l);
    out += "end\n";
    return out;
  }

 private:
  friend class JobWriter;  // write_instructions calls emit

  // The cell's function for `purpose`: the robot system's name for it, or the default.
  std::string call(const std::string& purpose) {
    if (const auto it = job_.controller.calls.find(purpose); it != job_.controller.calls.end()) return it->second;
    if (const auto it = kDefaultCalls.find(purpose); it != kDefaultCalls.end()) return it->second;
    if (!weave_refused_) {  // said once a job
      refuse(fmt::format("a weaving move: URScript has no weaving of its own, and '{}' names no function for it "
                         "(weave_call in the robot system)",
                         job_.robot));
      weave_refused_ = true;
    }
    return "";
  }

  // The I/O the system gives the function of `setting`'s purpose, as its last argument.
  std::string io(const std::string& setting) const {
    const auto it = job_.controller.io.find(setting);
    return it == job_.controller.io.end() ? "" : fmt::format(", {}", it->second);
  }

  // A teaching point by its name (its joints; movel and movec move to their forward
  // kinematics on the controller), a P variable by its (a pose in the base frame).
  std::string target(const job::Target& t) const { return job::target_name(*job_.program, t); }

  // A linear speed, m/s.
  static std::string linear(const job::Speed& s) { return fixed(s.value / 1000, 5); }
  // A percentage of the joints' speed: of the slowest joint's top speed, which every joint
  // can keep (rad/s).
  std::string joint_speed(const job::Speed& s) const {
    const double slowest = *std::min_element(job_.controller.max_speed.begin(), job_.controller.max_speed.end());
    return fixed(s.value * slowest, 5);
  }
  // PL n > 0: a blend of 5 n mm, as PL's levels grow (the same as KRL's C_DIS).
  static std::string blend(int pl) { return pl == 0 ? "" : fmt::format(", r={}", metres(5.0 * pl)); }

  void emit(const job::Home& h) { lines_.push_back(fmt::format("{}({})", call("home"), h.number)); }
  void emit(const job::MoveJ& m) {
    if (!std::holds_alternative<job::TeachRef>(m.target)) {
      refuse(fmt::format("a joint move to '{}', which is not a teaching point: movej to a pose would let the "
                         "controller's inverse kinematics choose the joints",
                         target(m.target)));
      return;
    }
    if (!m.speed.percent) {
      refuse(fmt::format("a joint move to '{}' at a path speed: movej takes a joint speed", target(m.target)));
      return;
    }
    lines_.push_back(fmt::format("movej({}, a={}, v={}{})", target(m.target), fixed(kJointAcceleration, 1),
                                 joint_speed(m.speed), blend(m.pl)));
  }
  void emit(const job::MoveL& m) {
    if (m.weave) lines_.push_back(fmt::format("{}({})", call("weave"), arc_condition().number));
    lines_.push_back(fmt::format("movel({}, a={}, v={}{})", target(m.target), fixed(kToolAcceleration, 1), linear(m.speed),
                                 blend(m.pl)));
    if (m.weave) lines_.push_back(fmt::format("{}(0)", call("weave")));
  }
  void emit(const job::MoveC& m) {
    if (m.weave) lines_.push_back(fmt::format("{}({})", call("weave"), arc_condition().number));
    lines_.push_back(fmt::format("movec({}, {}, a={}, v={}, r=0, mode=0)", target(m.via), target(m.target),
                                 fixed(kToolAcceleration, 1), linear(m.speed)));
    if (m.weave) lines_.push_back(fmt::format("{}(0)", call("weave")));
  }
  void emit(const job::IMov& m) {
    // The offset is in [W]: turned into the base frame exactly, and added to where the tool is,
    // to a tenth of a micrometre (so that a 10 mm offset turns by less than 0.001 deg).
    const Vec3 d = job_.controller.section_in_base.R * m.offset_mm / 1000;
    lines_.push_back(fmt::format("movel(pose_add(get_actual_tcp_pose(), p[{}, {}, {}, 0, 0, 0]), a={}, v={})", fixed(d.x(), 7),
                                 fixed(d.y(), 7), fixed(d.z(), 7), fixed(kToolAcceleration, 1), linear(m.speed)));
  }
  void emit(const job::Touch& t) {
    // The cell's function searches along the axis of the frame it is given and returns the
    // tool's pose where it touched, in the base frame.
    lines_.push_back(fmt::format("{} = {}(section, {}, {}, {}, {}{})", job::variable_name(t.result), call("touch"),
                                 t.axis + 1, t.sign, metres(t.within_mm), linear(t.speed), io("touch_input")));
  }
  void emit(const job::GetP& g) { lines_.push_back(fmt::format("{} = get_actual_tcp_pose()", job::variable_name(g.result))); }
  void emit(const job::ArcOn&) {
    lines_.push_back(fmt::format("{}({}{})", call("arc_on"), arc_condition().number, io("arc_output")));
  }
  void emit(const job::ArcOff& a) { lines_.push_back(fmt::format("{}({}{})", call("arc_off"), a.end, io("arc_output"))); }

  std::vector<std::string> lines_;
  bool weave_refused_ = false;
};

}  // namespace

std::optional<std::vector<OutputFile>> UrscriptBackend::emit(const job::Job& job, Diagnostics& diags, Span where) const {
  auto text = Writer(job, diags, where).write();
  if (!text) return std::nullopt;
  return std::vector<OutputFile>{{job.file_stem + ".script", std::move(*text)}};
}

std::optional<std::vector<Joints>> UrscriptBackend::written_joints(const job::Job& job,
                                                                   const std::vector<OutputFile>& files) const {
  // "  T01 = [j1, ..., j6]" in radians.
  return joints_from_text(
      job, files.at(0).contents, [](size_t, const std::string& name) { return fmt::format("\n  {} = [", name); }, kRadians);
}

const Backend& urscript_backend() {
  static const UrscriptBackend backend;
  return backend;
}

}  // namespace weldc
