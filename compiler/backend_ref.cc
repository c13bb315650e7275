#include "compiler/backend_ref.h"

#include <cmath>
#include <cctype>

#include <fmt/format.h>

namespace weldc {
namespace {

// The format numbers its lines with three digits.
constexpr int kMaxLines = 999;

// 20 % as 20.0%, 50 mm/s as 50.0.
std::string speed(const job::Speed& s) {
  return s.percent ? fmt::format("V={:.1f}%", s.value * 100) : fmt::format("V={:.1f}", s.value);
}

// A coordinate or offset the way Table 3 writes them: 0, -10, 7.5.
std::string number(double v) {
  const double rounded = std::round(v * 1000) / 1000;
  return fmt::format("{:g}", rounded == 0 ? 0.0 : rounded);
}

// Radians with four decimals, never "-0.0000".
std::string radians(double v) { return fixed(v, 4); }

bool valid_name(const std::string& name, char letter) {
  return name.size() == 3 && name[0] == letter && std::isdigit(static_cast<unsigned char>(name[1])) &&
         std::isdigit(static_cast<unsigned char>(name[2]));
}

class Writer {
 public:
  Writer(const job::Job& job, Diagnostics& diags, Span where) : job_(job), diags_(diags), where_(where) {}

  std::optional<std::string> write() {
    const job::Program& p = *job_.program;
    for (const job::Op& op : p.ops) std::visit([&](const auto& o) { line(o); }, op);
    if (lines_.size() > kMaxLines) {
      refuse(fmt::format("the job has {} lines; the reference format numbers at most {}", lines_.size(), kMaxLines));
    }
    std::string out;
    for (size_t i = 0; i < lines_.size(); ++i) out += fmt::format("{:03} {}\n", i + 1, lines_[i]);
    out += ";\n";
    for (const job::Point& t : job_.points) {
      if (!valid_name(t.name, 'T')) {
        refuse(fmt::format("teaching point '{}' is not named T00 .. T99, as the reference format needs", t.name));
      }
      out += fmt::format("{} =", t.name);
      for (int i = 0; i < kAxes; ++i) out += fmt::format(" {}", radians(t.joints[i]));
      out += '\n';
    }
    out += ";\n";
    if (failed_) return std::nullopt;
    return out;
  }

 private:
  void refuse(std::string why) {
    failed_ = true;
    diags_.error(DiagId::E0707, where_, fmt::format("section '{}': {}", job_.section, why)).primary_label = "target 'ref'";
  }

  void variable(const std::string& name) {
    if (!valid_name(name, 'T') && !valid_name(name, 'P')) {
      refuse(fmt::format("'{}' is not named Tnn or Pnn, as the reference format needs", name));
    }
  }

  void line(const job::Home& h) { lines_.push_back(fmt::format("HOME {} HF={}", speed(h.speed), h.number)); }
  void line(const job::MoveJ& m) {
    variable(m.target);
    lines_.push_back(fmt::format("MOVJ {} {} PL={}", m.target, speed(m.speed), m.pl));
  }
  void line(const job::MoveL& m) {
    variable(m.target);
    if (m.speed) {
      lines_.push_back(fmt::format("MOVL {} {} PL={} D0", m.target, speed(*m.speed), m.pl));
    } else {
      lines_.push_back(fmt::format("WEAVE {} POS WD0 AD0 WVF{}", m.target, weave_file_));
    }
  }
  void line(const job::MoveC& m) {
    variable(m.via);
    variable(m.target);
    const job::Speed s = m.speed ? *m.speed : job::Speed{weld_speed_, false};
    lines_.push_back(fmt::format("MOVC {} {} {}", m.via, m.target, speed(s)));
  }
  void line(const job::IMov& m) {
    lines_.push_back(fmt::format("IMOV {} x={} y={} z={}", speed(m.speed), number(m.offset_mm.x()), number(m.offset_mm.y()),
                                 number(m.offset_mm.z())));
  }
  void line(const job::Touch& t) {
    variable(t.result);
    int d[3] = {0, 0, 0};
    d[t.axis] = t.sign;
    lines_.push_back(fmt::format("TOUCH {} X{} Y{} Z{} L{} {}", speed(t.speed), d[0], d[1], d[2], number(t.within_mm), t.result));
  }
  void line(const job::GetP& g) {
    variable(g.result);
    lines_.push_back(fmt::format("GETP {}", g.result));
  }
  void line(const job::ArcOn& a) {
    const job::Condition& c = job_.program->conditions[a.condition];
    weave_file_ = c.number;
    weld_speed_ = c.speed_mm_s.value_or(0);
    // The arc sensor tracks the seam while weaving (SPEC §2.4).
    lines_.push_back(fmt::format("WSET MAIN={} SENSOR={}", c.number, c.weave_width_mm ? 1 : 0));
    lines_.push_back("ARCON");
  }
  void line(const job::ArcOff& a) { lines_.push_back(fmt::format("ARCOF END={}", a.end)); }

  const job::Job& job_;
  Diagnostics& diags_;
  Span where_;
  std::vector<std::string> lines_;
  int weave_file_ = 1;
  double weld_speed_ = 0;
  bool failed_ = false;
};

}  // namespace

std::optional<std::vector<OutputFile>> RefBackend::emit(const job::Job& job, Diagnostics& diags, Span where) const {
  auto text = Writer(job, diags, where).write();
  if (!text) return std::nullopt;
  return std::vector<OutputFile>{{file_stem(job.section) + ".job", std::move(*text)}};
}

}  // namespace weldc
