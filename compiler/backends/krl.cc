// KUKA KRL (`.src` + `.dat`): DEF name( ) ... END with PTP/LIN/CIRC, and DEFDAT name ...
// ENDDAT with the teaching points as DECL E6AXIS (A1 .. A6 in degrees). docs/backends.md
// lists what is emitted and what the controller must have.
#include "compiler/backends/backend.h"

#include <cctype>
#include <cmath>
#include <set>

#include <fmt/format.h>

namespace weldc {
namespace {

class KrlBackend : public Backend {
 public:
  std::string_view name() const override { return "krl"; }
  std::optional<std::vector<OutputFile>> emit(const job::Job& job, Diagnostics& diags, Span where) const override;
  std::optional<std::vector<Joints>> written_joints(const job::Job& job, const std::vector<OutputFile>& files) const override;
};

// KRL names: a letter first, then letters, digits and '_', at most 24.
constexpr size_t kMaxName = 24;
// BASE_DATA[1..32] and TOOL_DATA[1..16] on a standard controller.
constexpr int kBases = 32;
constexpr int kTools = 16;

// The routines the controller must have (docs/backends.md), as the job declares them: a
// program calls a routine of another module only through an EXT declaration, unless the
// routine is GLOBAL, which weldc cannot know.
struct Routine {
  const char* name;
  const char* parameters;
};
constexpr Routine kWHome{"WHOME", "INT:IN"}, kWTouch{"WTOUCH", "INT:IN,INT:IN,REAL:IN,REAL:IN,E6POS:OUT"},
    kWArcOn{"WARC_ON", "INT:IN"}, kWArcOff{"WARC_OFF", "INT:IN"}, kWWeaveOn{"WWEAVE_ON", "INT:IN"}, kWWeaveOff{"WWEAVE_OFF", ""};
constexpr const Routine* kRoutines[] = {&kWHome, &kWTouch, &kWArcOn, &kWArcOff, &kWWeaveOn, &kWWeaveOff};

class Writer : public JobWriter {
 public:
  Writer(const job::Job& job, Diagnostics& diags, Span where) : JobWriter("krl", job, diags, where) {}

  bool write(std::string* src, std::string* dat, std::string* name) {
    *name = program_name();
    check_frame_numbers();
    write_instructions(*this);
    if (failed()) return false;

    *src = fmt::format("&ACCESS RVP\n&REL 1\nDEF {}( )\n", *name);
    *src += fmt::format("  ; {} on {}, section {} of block {}: written by weldc compile\n", job_.program->name,
                        job_.robot, job_.section, job_.block);
    for (const Routine* r : kRoutines) {
      if (called_.contains(r)) *src += fmt::format("  EXT {}({})\n", r->name, r->parameters);
    }
    *src += "  BAS(#INITMOV,0)\n";
    // The base n is the section's frame [W] (A, B, C: rotations about z, y, x, as XyzZyx's rz,
    // ry, rx), so that touches, LIN_REL #BASE and $POS_ACT mean [W]'s axes; the tool is the torch.
    const XyzZyx w = xyz_zyx_of(job_.controller.section_in_base);
    *src += fmt::format("  BASE_DATA[{}]={{X {},Y {},Z {},A {},B {},C {}}}\n", base(), fixed(w.x, 3), fixed(w.y, 3),
                        fixed(w.z, 3), fixed(to_deg(w.rz), 4), fixed(to_deg(w.ry), 4), fixed(to_deg(w.rx), 4));
    *src += fmt::format("  BAS(#TOOL,{})\n  BAS(#BASE,{})\n", job_.controller.tool_frame, base());
    for (const std::string& l : lines_) *src += fmt::format("  {}\n", l);
    *src += "END\n";

    *dat = fmt::format("&ACCESS RVP\n&REL 1\nDEFDAT {}\n", *name);
    for (const job::Point& p : job_.points) {
      const Joints q = round_for_tip(p, kFourDecimalDegrees, job_.controller);
      std::string axes;
      for (int i = 0; i < kAxes; ++i) axes += fmt::format("{}A{} {}", i ? "," : "", i + 1, fixed(to_deg(q[i]), 4));
      *dat += fmt::format("  DECL E6AXIS X{}={{{},E1 0.0,E2 0.0,E3 0.0,E4 0.0,E5 0.0,E6 0.0}}\n", p.name, axes);
    }
    for (const int p : positions_) *dat += fmt::format("  DECL E6POS X{}\n", job::variable_name({p}));
    *dat += "ENDDAT\n";
    return true;
  }

 private:
  friend class JobWriter;  // write_instructions calls emit

  int base() const { return job_.controller.user_frame; }
  void check_frame_numbers() {
    check_frame_number("user_frame", base(), 1, kBases,
                       fmt::format("a KUKA controller has BASE_DATA[1] .. BASE_DATA[{}]", kBases));
    check_frame_number("tool_frame", job_.controller.tool_frame, 1, kTools,
                       fmt::format("a KUKA controller has TOOL_DATA[1] .. TOOL_DATA[{}]", kTools));
  }
  // A call of one of the routines the controller must have.
  void call(const Routine& routine, const std::string& arguments) {
    called_.insert(&routine);
    lines_.push_back(fmt::format("{}({})", routine.name, arguments));
  }

  std::string program_name() {
    const std::string name = controller_name(job_.section, false);
    if (name.size() > kMaxName) {
      refuse(fmt::format("the program name '{}' is longer than the {} characters of a KRL name", name, kMaxName));
    }
    return name;
  }

  // XT01 for a teaching point (an E6AXIS), XP30 for a P variable (an E6POS the touch sets).
  std::string target(const job::Target& t) {
    if (const job::Variable* v = std::get_if<job::Variable>(&t)) return variable(*v);
    return fmt::format("X{}", job::target_name(*job_.program, t));
  }
  std::string variable(job::Variable v) {
    positions_.insert(v.number);
    return fmt::format("X{}", job::variable_name(v));
  }
  // The number of the condition the arc is on with: its ArcTech data set.
  int condition_number() const { return arc_condition().number; }

  // LIN and CIRC speeds are $VEL.CP in m/s.
  void path_speed(double mm_s) {
    if (mm_s == cp_speed_) return;
    lines_.push_back(fmt::format("$VEL.CP={}", fixed(mm_s / 1000, 5)));
    cp_speed_ = mm_s;
  }
  // PL n > 0: approximate the point within 5 n mm ($APO.CDIS), as PL's levels grow.
  std::string approximation(int pl) {
    if (pl == 0) return "";
    if (pl * 5.0 != apo_) {
      lines_.push_back(fmt::format("$APO.CDIS={}", pl * 5));
      apo_ = pl * 5.0;
    }
    return " C_DIS";
  }

  void emit(const job::Home& h) { call(kWHome, std::to_string(h.number)); }
  void emit(const job::MoveJ& m) {
    if (m.speed.percent) {
      lines_.push_back(fmt::format("BAS(#VEL_PTP,{})", fixed(m.speed.value * 100, 0)));
    } else {
      refuse(fmt::format("a joint move to '{}' at a path speed: a KRL PTP takes a percentage",
                         job::target_name(*job_.program, m.target)));
    }
    const std::string zone = approximation(m.pl);
    lines_.push_back(fmt::format("PTP {}{}", target(m.target), zone));
  }
  void emit(const job::MoveL& m) {
    if (m.weave) call(kWWeaveOn, std::to_string(condition_number()));
    path_speed(m.speed.value);
    const std::string zone = approximation(m.pl);
    lines_.push_back(fmt::format("LIN {}{}", target(m.target), zone));
    if (m.weave) call(kWWeaveOff, "");
  }
  void emit(const job::MoveC& m) {
    if (m.weave) call(kWWeaveOn, std::to_string(condition_number()));
    path_speed(m.speed.value);
    lines_.push_back(fmt::format("CIRC {},{}", target(m.via), target(m.target)));
    if (m.weave) call(kWWeaveOff, "");
  }
  void emit(const job::IMov& m) {
    path_speed(m.speed.value);
    lines_.push_back(fmt::format("LIN_REL {{X {},Y {},Z {}}} #BASE", fixed(m.offset_mm.x(), 3), fixed(m.offset_mm.y(), 3),
                                 fixed(m.offset_mm.z(), 3)));
  }
  void emit(const job::Touch& t) {
    // It searches along the axis of the active base, [W].
    call(kWTouch, fmt::format("{},{},{},{},{}", t.axis + 1, t.sign, fixed(t.within_mm, 1), fixed(t.speed.value, 1),
                              variable(t.result)));
  }
  void emit(const job::GetP& g) { lines_.push_back(fmt::format("{}=$POS_ACT", variable(g.result))); }
  void emit(const job::ArcOn&) { call(kWArcOn, std::to_string(condition_number())); }
  void emit(const job::ArcOff& a) { call(kWArcOff, std::to_string(a.end)); }

  std::set<const Routine*> called_;
  std::set<int> positions_;  // P variables, declared as E6POS
  std::vector<std::string> lines_;
  double cp_speed_ = -1, apo_ = -1;
};

}  // namespace

std::optional<std::vector<OutputFile>> KrlBackend::emit(const job::Job& job, Diagnostics& diags, Span where) const {
  std::string src, dat, name;
  if (!Writer(job, diags, where).write(&src, &dat, &name)) return std::nullopt;
  // The controller pairs the two files by name, and the name is the program's.
  return std::vector<OutputFile>{{name + ".src", std::move(src)}, {name + ".dat", std::move(dat)}};
}

std::optional<std::vector<Joints>> KrlBackend::written_joints(const job::Job& job, const std::vector<OutputFile>& files) const {
  // "DECL E6AXIS XT01={A1 10.0000,...}" in degrees, in the .dat file.
  return joints_from_text(job, files.at(1).contents, [](size_t, const std::string& name) { return fmt::format("DECL E6AXIS X{}={{", name); },
                          kDegrees);
}

const Backend& krl_backend() {
  static const KrlBackend backend;
  return backend;
}

}  // namespace weldc
