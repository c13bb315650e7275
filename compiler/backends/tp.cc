// FANUC TP (`.ls`, the ASCII form of a teach-pendant program): /PROG, /ATTR with its
// LINE_COUNT, /MN with numbered lines, /POS with the teaching points as joint
// representations (J1 .. J6 in degrees), /END. docs/backends.md lists what is emitted and
// what the controller must have.
#include "compiler/backends/backend.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

#include <fmt/format.h>

namespace weldc {
namespace {

// The controller generation, for the one instruction that differs: how the arc is switched.
// R-30iA ArcTool writes `Arc Start[schedule]` / `Arc End[schedule]`; R-30iB ArcTool
// `Weld Start[procedure,schedule]` / `Weld End[procedure,schedule]`.
enum class Generation { kR30iA, kR30iB };

class TpBackend : public Backend {
 public:
  explicit TpBackend(Generation generation) : generation_(generation) {}
  std::string_view name() const override { return generation_ == Generation::kR30iA ? "tp" : "tp:r30ib"; }
  std::optional<std::vector<OutputFile>> emit(const job::Job& job, Diagnostics& diags, Span where) const override;
  std::optional<std::vector<Joints>> written_joints(const job::Job& job, const std::vector<OutputFile>& files) const override;

 private:
  Generation generation_;
};

// A TP header's COMMENT holds 16 characters.
constexpr size_t kCommentLength = 16;

// R-30iB program names: a letter first, then letters, digits and '_', at most 36.
constexpr size_t kMaxNameLength = 36;
// Position registers PR[1..100] on a standard controller hold the touched positions; the last
// carries the user frame's values into UFRAME[n], which only a register can set.
constexpr int kPositionRegisters = 100;
constexpr int kFrameRegister = kPositionRegisters;
// UFRAME[1..9] and UTOOL[1..10] on a controller without the extended frames option.
constexpr int kUserFrames = 9;
constexpr int kTools = 10;

std::string fixed3(double v) { return fixed(v, 3); }

// The joints' grid: three decimals of a degree.
constexpr std::array<double, kAxes> kThousandthDegrees = {kDegrees[0] / 1000, kDegrees[1] / 1000, kDegrees[2] / 1000,
                                                          kDegrees[3] / 1000, kDegrees[4] / 1000, kDegrees[5] / 1000};

class Writer : public JobWriter {
 public:
  Writer(const job::Job& job, Diagnostics& diags, Span where, std::string_view target, Generation generation)
      : JobWriter(target, job, diags, where), generation_(generation) {}

  std::optional<std::string> write(std::string* program) {
    *program = program_name();
    check_frame_numbers();
    // The user frame n is the section's frame [W]: set from the frame's position (the last of
    // /POS) through PR[100], then selected, so that touches, offsets and LPOS mean [W]'s axes.
    assign(fmt::format("PR[{}]=P[{}]", kFrameRegister, frame_position()));
    line(fmt::format("UFRAME[{}]=PR[{}]", user_frame(), kFrameRegister));
    line(fmt::format("UFRAME_NUM={}", user_frame()));
    line(fmt::format("UTOOL_NUM={}", job_.controller.tool_frame));
    write_instructions(*this);
    if (failed()) return std::nullopt;

    std::string out = fmt::format("/PROG  {}\n/ATTR\n", *program);
    out += "OWNER\t\t= MNEDITOR;\n";
    out += fmt::format("COMMENT\t\t= \"{}\";\n", comment());
    out += "PROG_SIZE\t= 0;\nCREATE\t\t= DATE 00-01-01  TIME 00:00:00;\nMODIFIED\t= DATE 00-01-01  TIME 00:00:00;\n";
    out += fmt::format("FILE_NAME\t= ;\nVERSION\t\t= 0;\nLINE_COUNT\t= {};\nMEMORY_SIZE\t= 0;\n", lines_.size());
    out += "PROTECT\t\t= READ_WRITE;\n";
    out += "TCD:  STACK_SIZE\t= 0,\n      TASK_PRIORITY\t= 50,\n      TIME_SLICE\t= 0,\n      BUSY_LAMP_OFF\t= 0,\n"
           "      ABORT_REQUEST\t= 0,\n      PAUSE_REQUEST\t= 0;\n";
    out += "DEFAULT_GROUP\t= 1,*,*,*,*;\nCONTROL_CODE\t= 00000000 00000000;\n";
    // What an ArcTool program declares: that it uses the arc, and on which welding equipment.
    if (welds_) out += "/APPL\n  ARC : TRUE ;\n  ARC Welding Equipment : 1,*,*,*,*;\n";
    out += "/MN\n";
    for (size_t i = 0; i < lines_.size(); ++i) out += fmt::format("{:>4}:{}\n", i + 1, lines_[i]);
    out += "/POS\n";
    for (size_t i = 0; i < job_.points.size(); ++i) {
      const Joints q = round_for_tip(job_.points[i], kThousandthDegrees, job_.controller);
      out += fmt::format("P[{}:\"{}\"]{{\n   GP1:\n\t{},\n", i + 1, job_.points[i].name, frames());
      out += fmt::format("\tJ1= {:>10} deg,\tJ2= {:>10} deg,\tJ3= {:>10} deg,\n", fixed3(to_deg(q[0])), fixed3(to_deg(q[1])),
                         fixed3(to_deg(q[2])));
      out += fmt::format("\tJ4= {:>10} deg,\tJ5= {:>10} deg,\tJ6= {:>10} deg\n}};\n", fixed3(to_deg(q[3])), fixed3(to_deg(q[4])),
                         fixed3(to_deg(q[5])));
    }
    for (size_t k = 0; k < offsets_.size(); ++k) {
      out += cartesian(job_.points.size() + k + 1, frames(), {offsets_[k].x(), offsets_[k].y(), offsets_[k].z(), 0, 0, 0});
    }
    // The user frame's values, in the world frame (UF 0): [W] in the robot's base frame.
    out += cartesian(frame_position(), fmt::format("UF : 0, UT : {}", job_.controller.tool_frame),
                     xyz_zyx_of(job_.controller.section_in_base));
    out += "/END\n";
    return out;
  }

 private:
  friend class JobWriter;  // write_instructions calls emit

  std::string program_name() {
    const std::string name = controller_name(job_.section, true);
    if (name.size() > kMaxNameLength) {
      refuse(fmt::format("the program name '{}' is longer than the {} characters a FANUC controller takes", name,
                         kMaxNameLength));
    }
    return name;
  }

  // The robot system whole (which machine the job is for), then as much of the program's name
  // as fits in the 16 characters.
  std::string comment() const {
    const std::string& robot = job_.robot;
    if (robot.size() + 2 > kCommentLength) return robot.substr(0, kCommentLength);
    return job_.program->name.substr(0, kCommentLength - robot.size() - 1) + " " + robot;
  }

  // Every frame number the job names within the controller's.
  void check_frame_numbers() {
    check_frame_number("user_frame", user_frame(), 1, kUserFrames,
                       fmt::format("a FANUC controller has UFRAME[1] .. UFRAME[{}]", kUserFrames));
    check_frame_number("tool_frame", job_.controller.tool_frame, 1, kTools,
                       fmt::format("a FANUC controller has UTOOL[1] .. UTOOL[{}]", kTools));
  }
  int user_frame() const { return job_.controller.user_frame; }
  std::string frames() const { return fmt::format("UF : {}, UT : {}", user_frame(), job_.controller.tool_frame); }
  // The position after the teaching points and the incremental moves' offsets (one each):
  // the user frame's values.
  size_t frame_position() const {
    const auto offsets = std::count_if(job_.program->body.begin(), job_.program->body.end(),
                                       [](const job::Instruction& in) { return std::holds_alternative<job::IMov>(in.op); });
    return job_.points.size() + static_cast<size_t>(offsets) + 1;
  }

  // A Cartesian position of /POS: x, y, z in mm, w, p, r (fixed-axis rotations about x, y, z,
  // as XyzZyx's rx, ry, rz) in degrees.
  static std::string cartesian(size_t number, const std::string& frames, const XyzZyx& pose) {
    std::string out = fmt::format("P[{}]{{\n   GP1:\n\t{},\t\tCONFIG : 'N U T, 0, 0, 0',\n", number, frames);
    out += fmt::format("\tX = {:>10}  mm,\tY = {:>10}  mm,\tZ = {:>10}  mm,\n", fixed3(pose.x), fixed3(pose.y), fixed3(pose.z));
    out += fmt::format("\tW = {:>10} deg,\tP = {:>10} deg,\tR = {:>10} deg\n}};\n", fixed3(to_deg(pose.rx)),
                       fixed3(to_deg(pose.ry)), fixed3(to_deg(pose.rz)));
    return out;
  }

  // The pendant writes an instruction's end one of two ways: a motion, a register assignment
  // and a call without arguments end in four spaces before the ';' (where options would go),
  // every other instruction in one. Exported programs show both; a controller loads either.
  void line(const std::string& text) { lines_.push_back(fmt::format("  {} ;", text)); }
  void assign(const std::string& text) { lines_.push_back(fmt::format("  {}    ;", text)); }
  void move(char kind, const std::string& text) { lines_.push_back(fmt::format("{} {}    ;", kind, text)); }
  // A call's argument as the pendant writes a constant: a negative one in parentheses.
  static std::string argument(const std::string& value) { return value.starts_with('-') ? "(" + value + ")" : value; }
  static std::string argument(int value) { return argument(std::to_string(value)); }

  // P[n] for a teaching point, PR[n] for a P variable.
  std::string position(const job::Target& t) {
    if (const job::TeachRef* r = std::get_if<job::TeachRef>(&t)) return fmt::format("P[{}]", r->index + 1);
    return register_of(std::get<job::Variable>(t));
  }
  std::string register_of(job::Variable v) {
    if (v.number < 1 || v.number > kPositionRegisters) {
      refuse(fmt::format("'{}' needs position register PR[{}]; a FANUC controller has PR[1] .. PR[{}]", job::variable_name(v),
                         v.number, kPositionRegisters));
    } else if (v.number == kFrameRegister) {
      refuse(fmt::format("'{}' is PR[{}], which the TP back-end sets to define the user frame", job::variable_name(v),
                         kFrameRegister));
    }
    return fmt::format("PR[{}]", v.number);
  }

  static std::string termination(int pl) { return pl == 0 ? "FINE" : fmt::format("CNT{}", std::min(100, pl * 12)); }
  // TP speeds are whole numbers. Slow (welding) speeds go in cm/min, where a whole number
  // is closer (38 cm/min, not 6 mm/sec); a speed that no whole number of its unit holds is
  // written rounded and said so, once per speed, as a warning.
  std::string speed(const job::Speed& s) {
    if (s.percent) return whole(s.value * 100, "%", s);
    if (s.value < 20) return whole(s.value * 6, "cm/min", s);
    return whole(s.value, "mm/sec", s);
  }
  std::string whole(double value, const char* unit, const job::Speed& s) {
    const long rounded = std::lround(value);
    if (std::abs(value - static_cast<double>(rounded)) > 1e-9 && rounded_.insert(value).second) {
      warn(fmt::format("speed {} is written as {}{}: TP speeds are whole numbers",
                       s.percent ? fmt::format("{:g} %", s.value * 100) : fmt::format("{:g} mm/s", s.value), rounded, unit));
    }
    return fmt::format("{}{}", rounded, unit);
  }
  std::string linear_speed(const job::MoveL& m) { return m.weave ? "WELD_SPEED" : speed(m.speed); }
  // The arc and weave schedule: the number of the condition the arc is on with.
  int schedule() const { return arc_condition().number; }

  void emit(const job::Home& h) {
    if (!h.speed.percent) {
      refuse(fmt::format("'home {}' at {:g} mm/s: the controller's HOME program takes a percentage of the robot's speed",
                         h.number, h.speed.value));
      return;
    }
    line(fmt::format("CALL HOME({},{})", argument(h.number), argument(whole(h.speed.value * 100, "", h.speed))));
  }
  void emit(const job::MoveJ& m) { move('J', fmt::format("{} {} {}", position(m.target), speed(m.speed), termination(m.pl))); }
  void emit(const job::MoveL& m) {
    if (m.weave) line(fmt::format("Weave Sine[{}]", schedule()));
    move('L', fmt::format("{} {} {}", position(m.target), linear_speed(m), termination(m.pl)));
    if (m.weave) line("Weave End");
  }
  void emit(const job::MoveC& m) {
    if (m.weave) line(fmt::format("Weave Sine[{}]", schedule()));
    // One numbered line, continued on the next: C via, then the end point and speed.
    lines_.push_back(fmt::format("C {}    \n    :  {} {} FINE    ;", position(m.via), position(m.target),
                                 m.weave ? "WELD_SPEED" : speed(m.speed)));
    if (m.weave) line("Weave End");
  }
  void emit(const job::IMov& m) {
    offsets_.push_back(m.offset_mm);
    move('L', fmt::format("P[{}] {} FINE INC", job_.points.size() + offsets_.size(), speed(m.speed)));
  }
  void emit(const job::Touch& t) {
    // The touch-sensing program the controller must have (docs/backends.md): it searches
    // along the axis of the active user frame and leaves the found position in the register.
    register_of(t.result);
    line(fmt::format("CALL TOUCH({},{},{},{},{})", argument(t.axis + 1), argument(t.sign), argument(fixed3(t.within_mm)),
                     argument(fixed3(t.speed.value)), argument(t.result.number)));
  }
  void emit(const job::GetP& g) { assign(fmt::format("{}=LPOS", register_of(g.result))); }
  // R-30iB: the condition is the weld procedure, its schedule 1 the weld, `end` the crater's.
  void emit(const job::ArcOn&) {
    welds_ = true;
    line(generation_ == Generation::kR30iA ? fmt::format("Arc Start[{}]", schedule())
                                           : fmt::format("Weld Start[{},1]", schedule()));
  }
  void emit(const job::ArcOff& a) {
    line(generation_ == Generation::kR30iA ? fmt::format("Arc End[{}]", a.end)
                                           : fmt::format("Weld End[{},{}]", schedule(), a.end));
  }

  std::vector<std::string> lines_;
  std::vector<Eigen::Vector3d> offsets_;  // incremental moves, P[n] after the teaching points
  std::set<double> rounded_;  // speeds already warned of
  Generation generation_;
  bool welds_ = false;  // the arc is switched on: an ArcTool program
};

}  // namespace

std::optional<std::vector<OutputFile>> TpBackend::emit(const job::Job& job, Diagnostics& diags, Span where) const {
  std::string program;
  auto text = Writer(job, diags, where, name(), generation_).write(&program);
  if (!text) return std::nullopt;
  return std::vector<OutputFile>{{job.file_stem + ".ls", std::move(*text)}};
}

std::optional<std::vector<Joints>> TpBackend::written_joints(const job::Job& job, const std::vector<OutputFile>& files) const {
  // P[n:"T01"]{ GP1: UF : 0, UT : 1, J1= 10.000 deg, ... }; in degrees, after UF and UT.
  return joints_from_text(
      job, files.at(0).contents, [](size_t, const std::string& name) { return fmt::format(":\"{}\"]{{", name); }, kDegrees, "};", 2);
}

const Backend& tp_backend() {
  static const TpBackend backend(Generation::kR30iA);
  return backend;
}

const Backend& tp_r30ib_backend() {
  static const TpBackend backend(Generation::kR30iB);
  return backend;
}

}  // namespace weldc
