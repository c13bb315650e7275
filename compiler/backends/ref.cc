// The reference job format: the seed paper's Table 3. Numbered program lines,
// ';', then one `Tnn = j1 ... j6` line per teaching point, joints in radians with four
// decimals, and ';'. docs/backends.md describes every line.
#include "compiler/backends/backend.h"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <iterator>
#include <optional>
#include <string>
#include <variant>

#include <fmt/compile.h>
#include <fmt/format.h>

namespace weldc {
namespace {

class RefBackend : public Backend {
 public:
  std::string_view name() const override { return "ref"; }
  std::optional<std::vector<OutputFile>> emit(const job::Job& job, Diagnostics& diags, Span where) const override;
  std::optional<std::vector<Joints>> written_joints(const job::Job& job, const std::vector<OutputFile>& files) const override;
};

// The format numbers its lines with three digits.
constexpr int kMaxLines = 999;

// A line is written a piece at a time into the job's text, each piece appended as it is: a
// ship writes a hundred thousand jobs, and a string formatted for each field, then copied into
// its line, cost a touch line 1 800 instructions. What each piece looks like is said where it
// is written (Writer::put).
struct SpeedOf {
  const job::Speed& speed;
};
struct Coordinate {
  double mm;
};
struct TargetOf {
  const job::Target& target;
};

// Appends the digits of `n`.
void append_int(std::string& out, long n) {
  char digits[24];
  out.append(digits, static_cast<size_t>(std::to_chars(digits, digits + sizeof digits, n).ptr - digits));
}

// Appends a whole number below a million as itself, and says so: what {:g} and {:.1f} print
// of it before the point. Most of a job's speeds and offsets are such, and are spared a
// float's formatting.
bool append_whole(std::string& out, double v) {
  if (!(std::abs(v) < 1e6) || v != std::trunc(v)) return false;
  append_int(out, static_cast<long>(v));
  return true;
}

// The joints' grid: four decimals of a radian.
constexpr std::array<double, kAxes> kStep = {1e-4, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4};

bool valid_name(const std::string& name, char letter) {
  return name.size() == 3 && name[0] == letter && std::isdigit(static_cast<unsigned char>(name[1])) &&
         std::isdigit(static_cast<unsigned char>(name[2]));
}

class Writer : public JobWriter {
 public:
  Writer(const job::Job& job, Diagnostics& diags, Span where) : JobWriter("ref", job, diags, where) {}

  std::optional<std::string> write() {
    text_.reserve(1024);  // about a job's size: grown once, if at all
    write_instructions(*this);
    if (lines_ > kMaxLines) {
      refuse(fmt::format("the job has {} lines; the reference format numbers at most {}", lines_, kMaxLines));
    }
    text_ += ";\n";
    for (const job::Point& t : job_.points) {
      if (!valid_name(t.name, 'T')) {
        refuse(fmt::format("teaching point '{}' is not named T00 .. T99, as the reference format needs", t.name));
      }
      text_ += t.name;
      text_ += " =";
      const Joints q = round_for_tip(t, kStep, job_.controller);
      // Radians with four decimals, never "-0.0000".
      for (int i = 0; i < kAxes; ++i) {
        text_ += ' ';
        append_fixed(text_, q[i], 4);
      }
      text_ += '\n';
    }
    text_ += ";\n";
    if (failed()) return std::nullopt;
    return std::move(text_);
  }

 private:
  friend class JobWriter;  // write_instructions calls emit

  void emit(const job::Home& h) { line("HOME ", SpeedOf{h.speed}, " HF=", h.number); }
  void emit(const job::MoveJ& m) { line("MOVJ ", TargetOf{m.target}, ' ', SpeedOf{m.speed}, " PL=", m.pl); }
  void emit(const job::MoveL& m) {
    if (m.weave) {
      line("WEAVE ", TargetOf{m.target}, " POS WD0 AD0 WVF", condition().number);
    } else {
      line("MOVL ", TargetOf{m.target}, ' ', SpeedOf{m.speed}, " PL=", m.pl, " D0");
    }
  }
  void emit(const job::MoveC& m) { line("MOVC ", TargetOf{m.via}, ' ', TargetOf{m.target}, ' ', SpeedOf{m.speed}); }
  void emit(const job::IMov& m) {
    line("IMOV ", SpeedOf{m.speed}, " x=", Coordinate{m.offset_mm.x()}, " y=", Coordinate{m.offset_mm.y()}, " z=",
         Coordinate{m.offset_mm.z()});
  }
  void emit(const job::Touch& t) {
    int d[3] = {0, 0, 0};
    d[t.axis] = t.sign;
    line("TOUCH ", SpeedOf{t.speed}, " X", d[0], " Y", d[1], " Z", d[2], " L", Coordinate{t.within_mm}, ' ', t.result);
  }
  void emit(const job::GetP& g) { line("GETP ", g.result); }
  void emit(const job::ArcOn&) {
    const job::Condition& c = condition();
    // The arc sensor tracks the seam while weaving.
    line("WSET MAIN=", c.number, " SENSOR=", c.weave_width_mm ? 1 : 0);
    line("ARCON");
  }
  void emit(const job::ArcOff& a) { line("ARCOF END=", a.end); }

  // The condition the arc is on with, for the instruction being written.
  const job::Condition& condition() const { return arc_condition(); }

  // The next numbered line of the program: its number in three digits (or more), a space,
  // then the pieces.
  template <typename... Pieces>
  void line(const Pieces&... pieces) {
    ++lines_;
    if (lines_ < 1000) {
      const char digits[4] = {static_cast<char>('0' + lines_ / 100), static_cast<char>('0' + lines_ / 10 % 10),
                              static_cast<char>('0' + lines_ % 10), ' '};
      text_.append(digits, 4);
    } else {
      append_int(text_, lines_);
      text_ += ' ';
    }
    (put(pieces), ...);
    text_ += '\n';
  }

  void put(std::string_view text) { text_ += text; }
  void put(char c) { text_ += c; }
  void put(int n) { append_int(text_, n); }
  // 20 % as V=20.0%, 50 mm/s as V=50.0.
  void put(SpeedOf s) {
    const double v = s.speed.percent ? s.speed.value * 100 : s.speed.value;
    text_ += "V=";
    // 0 may be -0: {:.1f} says "-0.0".
    if (v != 0 && append_whole(text_, v)) {
      text_ += ".0";
    } else {
      fmt::format_to(std::back_inserter(text_), FMT_COMPILE("{:.1f}"), v);
    }
    if (s.speed.percent) text_ += '%';
  }
  // A coordinate or offset the way Table 3 writes them: 0, -10, 7.5.
  void put(Coordinate c) {
    const double rounded = std::round(c.mm * 1000) / 1000;
    if (rounded == 0) {
      text_ += '0';
    } else if (!append_whole(text_, rounded)) {
      fmt::format_to(std::back_inserter(text_), FMT_COMPILE("{:g}"), rounded);
    }
  }
  // A target as the format names it: a teaching point Tnn (checked where the points are
  // written), a position variable P00 .. P99.
  void put(TargetOf t) {
    if (const job::Variable* v = std::get_if<job::Variable>(&t.target)) {
      put(*v);
    } else {
      text_ += job::target_name(*job_.program, t.target);
    }
  }
  void put(job::Variable v) {
    if (v.number > 99) {
      refuse(fmt::format("'{}' is beyond P99, the last position variable of the reference format", job::variable_name(v)));
    }
    text_ += job::variable_name(v);
  }

  std::string text_;
  int lines_ = 0;
};

}  // namespace

std::optional<std::vector<OutputFile>> RefBackend::emit(const job::Job& job, Diagnostics& diags, Span where) const {
  auto text = Writer(job, diags, where).write();
  if (!text) return std::nullopt;
  return std::vector<OutputFile>{{job.file_stem + ".job", std::move(*text)}};
}

std::optional<std::vector<Joints>> RefBackend::written_joints(const job::Job& job, const std::vector<OutputFile>& files) const {
  // After the program's ';' line, a line "T01 = j1 ... j6" (radians) per point in the job's
  // order, then ';' and nothing more: read as the format lays it out, a line at a time.
  std::string_view text = files.at(0).contents;
  auto take_line = [&text]() -> std::optional<std::string_view> {
    const size_t end = text.find('\n');
    if (end == std::string_view::npos) return std::nullopt;
    const std::string_view line = text.substr(0, end);
    text.remove_prefix(end + 1);
    return line;
  };
  std::optional<std::string_view> line;
  while ((line = take_line()) && *line != ";") {
  }
  std::vector<Joints> out;
  for (const job::Point& p : job.points) {
    line = take_line();
    if (!line || !line->starts_with(p.name) || !line->substr(p.name.size()).starts_with(" =")) return std::nullopt;
    std::string_view rest = line->substr(p.name.size() + 2);
    Joints q;
    for (int i = 0; i < kAxes; ++i) {
      if (!rest.starts_with(' ')) return std::nullopt;
      const auto [next, error] = std::from_chars(rest.data() + 1, rest.data() + rest.size(), q[i]);
      if (error != std::errc()) return std::nullopt;
      rest.remove_prefix(static_cast<size_t>(next - rest.data()));
    }
    if (!rest.empty()) return std::nullopt;
    out.push_back(job.controller.convention.to_model(q));  // the file's are the controller's
  }
  if (take_line() != ";" || !text.empty()) return std::nullopt;
  return out;
}

const Backend& ref_backend() {
  static const RefBackend backend;
  return backend;
}

}  // namespace weldc
