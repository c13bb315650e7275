// ABB RAPID (`.mod`): a MODULE with the teaching points as LOCAL jointtarget constants, a
// PROC named after the section (so that a task can load a block's modules at once) with MoveAbsJ for joint moves and the arc instructions (ArcLStart / ArcL / ArcLEnd,
// ArcC) with seam, weld and weave data. docs/backends.md lists what is emitted and what
// the controller must have.
#include "compiler/backends/backend.h"

#include <cctype>
#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>

namespace weldc {
namespace {

class RapidBackend : public Backend {
 public:
  std::string_view name() const override { return "rapid"; }
  std::optional<std::vector<OutputFile>> emit(const job::Job& job, Diagnostics& diags, Span where) const override;
  std::optional<std::vector<Joints>> written_joints(const job::Job& job, const std::vector<OutputFile>& files) const override;
};

// RAPID identifiers: a letter first, then letters, digits and '_', at most 32.
constexpr size_t kMaxIdentifier = 32;
// PL n as the predefined zone data nearest to it (PL 0 is fine).
constexpr const char* kZones[] = {"fine", "z5", "z10", "z15", "z20", "z30", "z40", "z50", "z60"};
constexpr const char* kTool = "tWeld";
// The work object every Cartesian datum of the module is in: the section's frame [W]
// (LOCAL, so that each section's module in a task has its own).
constexpr const char* kWObj = "wSection";
// A robtarget's or a Cartesian move's tool and work object: kTool and kWObj.
constexpr const char* kToolAndWObj = "tWeld\\WObj:=wSection";

class Writer : public JobWriter {
 public:
  Writer(const job::Job& job, Diagnostics& diags, Span where) : JobWriter("rapid", job, diags, where) {}

  std::optional<std::string> write() {
    const std::string module = module_name();
    const std::string routine = routine_name(module);
    write_instructions(*this);
    if (failed()) return std::nullopt;

    std::string out = fmt::format("MODULE {}\n", module);
    out += fmt::format("  ! {} on {}, section {} of block {}: written by weldc compile\n", job_.program->name, job_.robot,
                       job_.section, job_.block);
    for (const job::Point& p : job_.points) {
      const Joints q = round_for_tip(p, kFourDecimalDegrees, job_.controller);
      std::string joints;
      for (int i = 0; i < kAxes; ++i) joints += fmt::format("{}{}", i ? "," : "", fixed(to_deg(q[i]), 4));
      out += fmt::format("  LOCAL CONST jointtarget j{} := [[{}],[9E9,9E9,9E9,9E9,9E9,9E9]];\n", p.name, joints);
    }
    for (const int p : robtargets_) out += fmt::format("  LOCAL VAR robtarget p{};\n", job::variable_name({p}));
    out += work_object();
    for (const auto& [mm_s, name] : speeds_) {
      out += fmt::format("  LOCAL CONST speeddata {} := [{},500,5000,1000];\n", name, fixed(mm_s, 1));
    }
    out += fmt::format("\n  PROC {}()\n", routine);
    for (const std::string& l : lines_) out += fmt::format("    {}\n", l);
    out += "  ENDPROC\nENDMODULE\n";
    return out;
  }

 private:
  friend class JobWriter;  // write_instructions calls emit

  // [W] in the robot's base frame, as the user frame of the work object (the world frame is
  // the base frame, the controller's default); the object frame is the user frame itself.
  std::string work_object() const {
    const Frame& w = job_.controller.section_in_base;
    Eigen::Quaterniond q(w.R);
    if (q.w() < 0) q.coeffs() = -q.coeffs();  // the same rotation; RAPID writes q1 >= 0
    return fmt::format("  LOCAL PERS wobjdata {} := [FALSE,TRUE,\"\",[[{},{},{}],[{},{},{},{}]],[[0,0,0],[1,0,0,0]]];\n", kWObj,
                       fixed(w.p.x(), 3), fixed(w.p.y(), 3), fixed(w.p.z(), 3), fixed(q.w(), 9), fixed(q.x(), 9),
                       fixed(q.y(), 9), fixed(q.z(), 9));
  }

  std::string module_name() {
    const std::string name = controller_name(job_.section, false);
    if (name.size() > kMaxIdentifier) {
      refuse(fmt::format("the module name '{}' is longer than the {} characters of a RAPID identifier", name,
                         kMaxIdentifier));
    }
    return name;
  }

  // The one global name a module declares: the routine a cell's main program calls, after the
  // section (its data are LOCAL, so two sections' modules in one task never clash).
  std::string routine_name(const std::string& module) {
    const std::string name = "weld_" + module;
    if (!failed() && name.size() > kMaxIdentifier) {  // a module name too long is said once
      refuse(fmt::format("the routine name '{}' is longer than the {} characters of a RAPID identifier", name,
                         kMaxIdentifier));
    }
    return name;
  }

  // A teaching point as the robtarget its joints give on the controller; a P variable as is.
  std::string target(const job::Target& t) {
    if (const job::Variable* v = std::get_if<job::Variable>(&t)) return variable(*v);
    return fmt::format("CalcRobT(j{},{})", job::target_name(*job_.program, t), kToolAndWObj);
  }
  std::string variable(job::Variable v) {
    robtargets_.insert(v.number);
    return fmt::format("p{}", job::variable_name(v));
  }

  std::string speed(const job::Speed& s) {
    const auto [it, inserted] = speeds_.try_emplace(s.value, fmt::format("vw{}", speeds_.size() + 1));
    return it->second;
  }

  static const char* zone(int pl) { return kZones[std::clamp(pl, 0, 8)]; }

  void emit(const job::Home& h) { lines_.push_back(fmt::format("WHome {};", h.number)); }
  void emit(const job::MoveJ& m) {
    const std::string name = job::target_name(*job_.program, m.target);
    if (!std::holds_alternative<job::TeachRef>(m.target)) {
      refuse(fmt::format("a joint move to '{}', which is not a teaching point: MoveAbsJ needs a joint target", name));
      return;
    }
    // A percentage of the robot's speed: the speed override around a move at full speed.
    if (m.speed.percent) lines_.push_back(fmt::format("VelSet {},5000;", fixed(m.speed.value * 100, 0)));
    lines_.push_back(fmt::format("MoveAbsJ j{},{},{},{};", name, m.speed.percent ? "vmax" : speed(m.speed),
                                 zone(m.pl), kTool));
    if (m.speed.percent) lines_.push_back("VelSet 100,5000;");
  }
  void emit(const job::MoveL& m) {
    if (current().arc) {
      const int n = condition_number();
      weld_move(fmt::format("ArcL {},v10,seam{},weld{}{},fine,{};", target(m.target), n, n,
                            m.weave ? fmt::format("\\Weave:=weave{}", n) : "", kToolAndWObj));
      return;
    }
    lines_.push_back(fmt::format("MoveL {},{},{},{};", target(m.target), speed(m.speed), zone(m.pl), kToolAndWObj));
  }
  void emit(const job::MoveC& m) {
    if (current().arc) {
      const int n = condition_number();
      weld_move(fmt::format("ArcC {},{},v10,seam{},weld{}{},fine,{};", target(m.via), target(m.target), n, n,
                            m.weave ? fmt::format("\\Weave:=weave{}", n) : "", kToolAndWObj));
      return;
    }
    lines_.push_back(fmt::format("MoveC {},{},{},fine,{};", target(m.via), target(m.target), speed(m.speed), kToolAndWObj));
  }
  void emit(const job::IMov& m) {
    // Offs adds the offset in the robtarget's frame: the work object's, [W].
    lines_.push_back(fmt::format("MoveL Offs({},{},{},{}),{},fine,{};", current_position(), fixed(m.offset_mm.x(), 3),
                                 fixed(m.offset_mm.y(), 3), fixed(m.offset_mm.z(), 3), speed(m.speed), kToolAndWObj));
  }
  void emit(const job::Touch& t) {
    // The routine searches along the axis of the work object it is given.
    lines_.push_back(fmt::format("WTouch {},{},{},{},{},{};", t.axis + 1, t.sign, fixed(t.within_mm, 1),
                                 fixed(t.speed.value, 1), variable(t.result), kWObj));
  }
  void emit(const job::GetP& g) { lines_.push_back(fmt::format("{} := {};", variable(g.result), current_position())); }
  // Where the torch is, in the work object.
  static std::string current_position() { return fmt::format("CRobT(\\Tool:={}\\WObj:={})", kTool, kWObj); }
  void emit(const job::ArcOn&) {
    const int n = condition_number();
    // The arc starts where the torch is.
    lines_.push_back(fmt::format("ArcLStart {},v10,seam{},weld{},fine,{};", current_position(), n, n, kToolAndWObj));
    last_weld_ = -1;
  }
  void emit(const job::ArcOff&) {
    // The last weld move ends the arc: ArcL becomes ArcLEnd, ArcC ArcCEnd.
    if (last_weld_ < 0) {
      const int n = condition_number();
      lines_.push_back(fmt::format("ArcLEnd {},v10,seam{},weld{},fine,{};", current_position(), n, n, kToolAndWObj));
    } else {
      std::string& l = lines_[last_weld_];
      l.insert(l.find(' '), "End");
    }
  }
  // The number of the condition the arc is on with: its seam, weld and weave data.
  int condition_number() const { return arc_condition().number; }

  void weld_move(std::string line) {
    lines_.push_back(std::move(line));
    last_weld_ = static_cast<int>(lines_.size()) - 1;
  }

  std::set<int> robtargets_;                   // P variables, declared as robtargets
  std::map<double, std::string> speeds_;       // mm/s -> speeddata name
  std::vector<std::string> lines_;
  int last_weld_ = -1;
};

}  // namespace

std::optional<std::vector<OutputFile>> RapidBackend::emit(const job::Job& job, Diagnostics& diags, Span where) const {
  auto text = Writer(job, diags, where).write();
  if (!text) return std::nullopt;
  return std::vector<OutputFile>{{job.file_stem + ".mod", std::move(*text)}};
}

std::optional<std::vector<Joints>> RapidBackend::written_joints(const job::Job& job, const std::vector<OutputFile>& files) const {
  // "CONST jointtarget jT01 := [[j1,...,j6],[9E9,...]];" in degrees.
  return joints_from_text(job, files.at(0).contents,
                          [](size_t, const std::string& name) { return fmt::format("CONST jointtarget j{} := [[", name); }, kDegrees);
}

const Backend& rapid_backend() {
  static const RapidBackend backend;
  return backend;
}

}  // namespace weldc
