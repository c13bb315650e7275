// Yaskawa INFORM (`.JBI`, the job files of DX100/YRC1000 controllers): /JOB, //NAME, //POS
// with the teaching points as pulse positions (C00000=...), //INST with its attributes,
// NOP ... END, CRLF line endings. docs/backends.md lists what is emitted and what the
// controller must have.
#include "compiler/backends/backend.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <fmt/format.h>

namespace weldc {
namespace {

// The unit of `V=`, a parameter of the controller (not of the job): mm/s by default, cm/min
// where the controller is set so. mm/s is the safe default: read as cm/min by a controller set
// so, every path speed is 6 times slower, never faster.
enum class SpeedUnit { kMmPerS, kCmPerMin };

class InformBackend : public Backend {
 public:
  explicit InformBackend(SpeedUnit unit) : unit_(unit) {}
  std::string_view name() const override { return unit_ == SpeedUnit::kMmPerS ? "inform" : "inform:cm_min"; }
  std::optional<std::vector<OutputFile>> emit(const job::Job& job, Diagnostics& diags, Span where) const override;
  std::optional<std::vector<Joints>> written_joints(const job::Job& job, const std::vector<OutputFile>& files) const override;

 private:
  SpeedUnit unit_;
};

// //NAME on older controllers (XRC, NX100): at most 8 characters.
constexpr size_t kMaxNameLength = 8;
// Position variables P000..P127 on a standard controller.
constexpr int kPositionVariables = 128;
// The position variables weldc sets: the offset of incremental moves, and the three points
// that define the user frame (its origin, a point on its x axis, one on its xy plane's +y
// side). The integer and double variables it passes to the touch-sensing job are in
// docs/backends.md.
constexpr int kOffsetVariable = 90;
constexpr int kFrameVariables[] = {91, 92, 93};
// How far from the origin the frame's x and xy points are: the farther, the less the µm of a
// position variable turn the axes (1 µm in 1 m: 0.00006 deg).
constexpr double kFrameLegMm = 1000;
// User frames UF#(1..23) and tools 0..23 on older controllers (NX100's job format; DX100 and
// later have 63 of each): the limits //NAME's 8 characters are held to as well.
constexpr int kUserFrames = 23;
constexpr int kTools = 23;

std::string variable(job::Variable v) { return fmt::format("P{:03}", v.number); }

class Writer : public JobWriter {
 public:
  Writer(const job::Job& job, Diagnostics& diags, Span where, std::string_view target, SpeedUnit unit)
      : JobWriter(target, job, diags, where), unit_(unit) {}

  std::optional<std::string> write() {
    const std::string name = job_name();
    check_frame_numbers();
    define_user_frame();
    std::vector<std::string> positions;
    for (size_t i = 0; i < job_.points.size(); ++i) positions.push_back(pulses(static_cast<int>(i)));
    write_instructions(*this);
    if (failed()) return std::nullopt;

    std::vector<std::string> out = {"/JOB", fmt::format("//NAME {}", name), "//POS",
                                    fmt::format("///NPOS {},0,0,0,0,0", job_.points.size()),
                                    fmt::format("///TOOL {}", job_.controller.tool_frame),
                                    "///POSTYPE PULSE", "///PULSE"};
    out.insert(out.end(), positions.begin(), positions.end());
    out.push_back("//INST");
    out.push_back("///DATE 2000/01/01 00:00");
    out.push_back(fmt::format("///COMM {}", comment()));
    out.push_back("///ATTR SC,RW");
    out.push_back("///GROUP1 RB1");
    out.push_back("NOP");
    // Which unit the V= values are in: the controller's parameter must say the same.
    out.push_back(unit_ == SpeedUnit::kMmPerS ? "'V= IN MM/S" : "'V= IN CM/MIN");
    out.insert(out.end(), lines_.begin(), lines_.end());
    out.push_back("END");
    std::string text;
    for (const std::string& l : out) {
      text += l;
      text += "\r\n";
    }
    return text;
  }

 private:
  friend class JobWriter;  // write_instructions calls emit

  std::string job_name() {
    std::string name;
    for (const char c : job_.section) {
      name += std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : '_';
    }
    if (name.size() > kMaxNameLength) {
      refuse(fmt::format("the job name '{}' is longer than the {} characters of //NAME on older controllers", name,
                         kMaxNameLength));
    }
    return name;
  }

  void check_frame_numbers() {
    check_frame_number("user_frame", user_frame(), 1, kUserFrames,
                       fmt::format("older Yaskawa controllers have UF#(1) .. UF#({})", kUserFrames));
    check_frame_number("tool_frame", job_.controller.tool_frame, 0, kTools,
                       fmt::format("older Yaskawa controllers have tools 0 .. {}", kTools));
  }
  int user_frame() const { return job_.controller.user_frame; }

  // The user frame n is the section's frame [W], defined by MFRAME from three base-frame
  // points, so that touches, incremental moves and the found positions mean [W]'s axes.
  void define_user_frame() {
    const Frame& w = job_.controller.section_in_base;
    const Vec3 points[] = {w.p, w * Vec3(kFrameLegMm, 0, 0), w * Vec3(0, kFrameLegMm, 0)};
    for (int k = 0; k < 3; ++k) set_position(kFrameVariables[k], points[k]);
    lines_.push_back(fmt::format("MFRAME UF#({}) PX{:03} PX{:03} PX{:03}", user_frame(), kFrameVariables[0], kFrameVariables[1],
                                 kFrameVariables[2]));
  }
  // Position variables are global, and the type one holds (pulses, base frame, robot frame)
  // is whatever was last put in it, by this job or another: so P`number` is set whole, its
  // type by GETS (the current position, in the base frame), then its x, y, z (µm) and its
  // three rotations (0) by SETE.
  void set_position(int number, const Vec3& mm) {
    lines_.push_back(fmt::format("GETS PX{:03} $PX001", number));
    for (int k = 0; k < 6; ++k) {
      const long value = k < 3 ? std::lround(mm[k] * 1000) : 0;
      lines_.push_back(fmt::format("SETE P{:03} ({}) {}", number, k + 1, value));
    }
  }

  // The program's name and robot, in the characters a comment may hold (32 of them).
  std::string comment() const {
    std::string c = fmt::format("{} {}", job_.program->name, job_.robot);
    for (char& ch : c) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    return c.substr(0, 32);
  }

  // Pulses = zero pulse + pulses per degree * the controller's value in degrees.
  std::string pulses(int i) {
    std::array<double, kAxes> pulse{};  // in radians of the controller's value, either sign
    for (int k = 0; k < kAxes; ++k) {
      const double per_degree = job_.controller.pulses_per_degree[k];
      if (per_degree == 0) {
        refuse(fmt::format("'{}' gives no pulses_per_degree for joint {}: INFORM writes joint targets in encoder pulses",
                           job_.robot, k + 1));
        return "";
      }
      pulse[k] = kDegrees[k] / per_degree;
    }
    std::array<double, kAxes> grid{};
    for (int k = 0; k < kAxes; ++k) grid[k] = std::abs(pulse[k]);
    const Joints c = round_for_tip(job_.points[i], grid, job_.controller);
    std::string values;
    for (int k = 0; k < kAxes; ++k) {
      values += fmt::format("{}{}", k ? "," : "", std::lround(job_.controller.zero_pulse[k] + c[k] / pulse[k]));
    }
    return fmt::format("C{:05}={}", i, values);
  }

  // C00001 for a teaching point, P030 for a P variable.
  std::string position(const job::Target& t) {
    if (const job::TeachRef* r = std::get_if<job::TeachRef>(&t)) return fmt::format("C{:05}", r->index);
    return variable_checked(std::get<job::Variable>(t));
  }
  std::string variable_checked(job::Variable v) {
    if (v.number >= kPositionVariables) {
      refuse(fmt::format("'{}' needs position variable {}; a controller has P000 .. P{:03}", job::variable_name(v),
                         variable(v), kPositionVariables - 1));
    } else if (v.number == kOffsetVariable) {
      refuse(fmt::format("'{}' is P{:03}, which the INFORM back-end sets for incremental moves", job::variable_name(v),
                         kOffsetVariable));
    } else if (std::find(std::begin(kFrameVariables), std::end(kFrameVariables), v.number) != std::end(kFrameVariables)) {
      refuse(fmt::format("'{}' is P{:03}, which the INFORM back-end sets to define the user frame", job::variable_name(v),
                         v.number));
    }
    return variable(v);
  }

  std::string speed(const job::Speed& s) const {
    if (s.percent) return fmt::format("VJ={:.2f}", s.value * 100);
    return fmt::format("V={:.1f}", unit_ == SpeedUnit::kMmPerS ? s.value : s.value * 6);
  }
  // The weaving schedule: the number of the condition the arc is on with.
  int weave_number() const { return arc_condition().number; }

  void emit(const job::Home& h) { lines_.push_back(fmt::format("CALL JOB:HOME{}", h.number)); }
  void emit(const job::MoveJ& m) {
    lines_.push_back(fmt::format("MOVJ {} {} PL={}", position(m.target), speed(m.speed), m.pl));
    last_ = m.target;
  }
  void emit(const job::MoveL& m) {
    if (m.weave) lines_.push_back(fmt::format("WVON WEV#({})", weave_number()));
    lines_.push_back(fmt::format("MOVL {} {} PL={}", position(m.target), speed(m.speed), m.pl));
    if (m.weave) lines_.push_back("WVOF");
    last_ = m.target;
  }
  void emit(const job::MoveC& m) {
    // INFORM's arc is three consecutive MOVC points: where it starts, a point on it, its end.
    if (!last_) {
      refuse("a circular move must follow a move to a point: INFORM's MOVC needs its start point");
      return;
    }
    if (m.weave) lines_.push_back(fmt::format("WVON WEV#({})", weave_number()));
    for (const job::Target& p : {*last_, m.via, m.target}) {
      lines_.push_back(fmt::format("MOVC {} {}", position(p), speed(m.speed)));
    }
    if (m.weave) lines_.push_back("WVOF");
    last_ = m.target;
  }
  void emit(const job::IMov& m) {
    // The offset, in the user frame [W].
    set_position(kOffsetVariable, m.offset_mm);
    lines_.push_back(fmt::format("IMOV P{:03} {} UF#({})", kOffsetVariable, speed(m.speed), user_frame()));
    last_.reset();
  }
  void emit(const job::Touch& t) {
    // The touch-sensing job the controller must have reads these (docs/backends.md).
    variable_checked(t.result);
    lines_.push_back(fmt::format("SET I090 {}", t.axis + 1));
    lines_.push_back(fmt::format("SET I091 {}", t.sign));
    lines_.push_back(fmt::format("SET D090 {}", std::lround(t.within_mm * 1000)));
    lines_.push_back(fmt::format("SET D091 {}", std::lround(t.speed.value * 10)));
    lines_.push_back(fmt::format("SET I092 {}", t.result.number));
    lines_.push_back(fmt::format("SET I093 {}", user_frame()));
    lines_.push_back("CALL JOB:WTOUCH");
    last_.reset();
  }
  void emit(const job::GetP& g) {
    variable_checked(g.result);
    lines_.push_back(fmt::format("GETS PX{:03} $PX001", g.result.number));
  }
  void emit(const job::ArcOn&) { lines_.push_back(fmt::format("ARCON ASF#({})", weave_number())); }
  void emit(const job::ArcOff& a) { lines_.push_back(fmt::format("ARCOF AEF#({})", a.end)); }

  std::vector<std::string> lines_;
  std::optional<job::Target> last_;  // where the last move went; none after an incremental move or a touch
  SpeedUnit unit_;
};

}  // namespace

std::optional<std::vector<OutputFile>> InformBackend::emit(const job::Job& job, Diagnostics& diags, Span where) const {
  auto text = Writer(job, diags, where, name(), unit_).write();
  if (!text) return std::nullopt;
  return std::vector<OutputFile>{{job.file_stem + ".JBI", std::move(*text)}};
}

std::optional<std::vector<Joints>> InformBackend::written_joints(const job::Job& job, const std::vector<OutputFile>& files) const {
  // "C00001=p1,...,p6" in encoder pulses, a point's index in its name.
  std::array<double, kAxes> per_pulse{};
  for (int k = 0; k < kAxes; ++k) per_pulse[k] = kDegrees[k] / job.controller.pulses_per_degree[k];
  return joints_from_text(
      job, files.at(0).contents, [](size_t index, const std::string&) { return fmt::format("\nC{:05}=", index); }, per_pulse,
      "\n", 0, job.controller.zero_pulse);
}

const Backend& inform_backend() {
  static const InformBackend backend(SpeedUnit::kMmPerS);
  return backend;
}

const Backend& inform_cm_min_backend() {
  static const InformBackend backend(SpeedUnit::kCmPerMin);
  return backend;
}

}  // namespace weldc
