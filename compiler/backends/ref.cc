// The reference job format: the seed paper's Table 3. Numbered program lines,
// ';', then one `Tnn = j1 ... j6` line per teaching point, joints in radians with four
// decimals, and ';'. docs/backends.md describes every line.
#include "compiler/backends/backend.h"

#include <charconv>
#include <cmath>
#include <cctype>
#include <optional>
#include <string>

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

// A whole number below a million as itself: what {:g} and {:.1f} print of it before the
// point. Most of a job's speeds and offsets are such, and are spared a float's formatting.
std::optional<std::string> whole(double v) {
  if (!(std::abs(v) < 1e6) || v != std::trunc(v)) return std::nullopt;
  return std::to_string(static_cast<long>(v));
}

// 20 % as 20.0%, 50 mm/s as 50.0.
std::string speed(const job::Speed& s) {
  const double v = s.percent ? s.value * 100 : s.value;
  const std::optional<std::string> w = v == 0 ? std::nullopt : whole(v);  // 0 may be -0: {:.1f} says "-0.0"
  const std::string digits = w ? *w + ".0" : fmt::format(FMT_COMPILE("{:.1f}"), v);
  return "V=" + digits + (s.percent ? "%" : "");
}

// A coordinate or offset the way Table 3 writes them: 0, -10, 7.5.
std::string number(double v) {
  const double rounded = std::round(v * 1000) / 1000;
  if (rounded == 0) return "0";
  if (std::optional<std::string> w = whole(rounded)) return *w;
  return fmt::format(FMT_COMPILE("{:g}"), rounded);
}

// The joints' grid: four decimals of a radian.
constexpr std::array<double, kAxes> kStep = {1e-4, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4};

// Radians with four decimals, never "-0.0000".
std::string radians(double v) { return fixed(v, 4); }

bool valid_name(const std::string& name, char letter) {
  return name.size() == 3 && name[0] == letter && std::isdigit(static_cast<unsigned char>(name[1])) &&
         std::isdigit(static_cast<unsigned char>(name[2]));
}

class Writer : public JobWriter {
 public:
  Writer(const job::Job& job, Diagnostics& diags, Span where) : JobWriter("ref", job, diags, where) {}

  std::optional<std::string> write() {
    write_instructions(*this);
    if (lines_ > kMaxLines) {
      refuse(fmt::format("the job has {} lines; the reference format numbers at most {}", lines_, kMaxLines));
    }
    std::string out = fmt::to_string(text_);
    out += ";\n";
    for (const job::Point& t : job_.points) {
      if (!valid_name(t.name, 'T')) {
        refuse(fmt::format("teaching point '{}' is not named T00 .. T99, as the reference format needs", t.name));
      }
      out += t.name;
      out += " =";
      const Joints q = round_for_tip(t, kStep, job_.controller.limits);
      for (int i = 0; i < kAxes; ++i) out.append(1, ' ').append(radians(q[i]));
      out += '\n';
    }
    out += ";\n";
    if (failed()) return std::nullopt;
    return out;
  }

 private:
  friend class JobWriter;  // write_instructions calls emit

  // A target as the format names it: a teaching point Tnn (checked where the points are
  // written), a position variable P00 .. P99.
  std::string name(const job::Target& t) {
    if (const job::Variable* v = std::get_if<job::Variable>(&t)) return variable(*v);
    return job::target_name(*job_.program, t);
  }
  std::string variable(job::Variable v) {
    if (v.number > 99) {
      refuse(fmt::format("'{}' is beyond P99, the last position variable of the reference format", job::variable_name(v)));
    }
    return job::variable_name(v);
  }

  void emit(const job::Home& h) { line(FMT_COMPILE("HOME {} HF={}"), speed(h.speed), h.number); }
  void emit(const job::MoveJ& m) { line(FMT_COMPILE("MOVJ {} {} PL={}"), name(m.target), speed(m.speed), m.pl); }
  void emit(const job::MoveL& m) {
    if (m.weave) {
      line(FMT_COMPILE("WEAVE {} POS WD0 AD0 WVF{}"), name(m.target), condition().number);
    } else {
      line(FMT_COMPILE("MOVL {} {} PL={} D0"), name(m.target), speed(m.speed), m.pl);
    }
  }
  void emit(const job::MoveC& m) {
    line(FMT_COMPILE("MOVC {} {} {}"), name(m.via), name(m.target), speed(m.speed));
  }
  void emit(const job::IMov& m) {
    line(FMT_COMPILE("IMOV {} x={} y={} z={}"), speed(m.speed), number(m.offset_mm.x()),
         number(m.offset_mm.y()), number(m.offset_mm.z()));
  }
  void emit(const job::Touch& t) {
    int d[3] = {0, 0, 0};
    d[t.axis] = t.sign;
    line(FMT_COMPILE("TOUCH {} X{} Y{} Z{} L{} {}"), speed(t.speed), d[0], d[1], d[2], number(t.within_mm), variable(t.result));
  }
  void emit(const job::GetP& g) { line(FMT_COMPILE("GETP {}"), variable(g.result)); }
  void emit(const job::ArcOn&) {
    const job::Condition& c = condition();
    // The arc sensor tracks the seam while weaving.
    line(FMT_COMPILE("WSET MAIN={} SENSOR={}"), c.number, c.weave_width_mm ? 1 : 0);
    line(FMT_COMPILE("ARCON"));
  }
  void emit(const job::ArcOff& a) { line(FMT_COMPILE("ARCOF END={}"), a.end); }

  // The condition the arc is on with, for the instruction being written.
  const job::Condition& condition() const { return arc_condition(); }

  // The next numbered line of the program: its number, then `format` of `args`.
  template <typename Format, typename... Args>
  void line(const Format& format, const Args&... args) {
    fmt::format_to(fmt::appender(text_), FMT_COMPILE("{:03} "), ++lines_);
    fmt::format_to(fmt::appender(text_), format, args...);
    text_.push_back('\n');
  }

  fmt::memory_buffer text_;
  int lines_ = 0;
};

}  // namespace

std::optional<std::vector<OutputFile>> RefBackend::emit(const job::Job& job, Diagnostics& diags, Span where) const {
  auto text = Writer(job, diags, where).write();
  if (!text) return std::nullopt;
  return std::vector<OutputFile>{{file_stem(job.section) + ".job", std::move(*text)}};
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
    out.push_back(q);
  }
  if (take_line() != ";" || !text.empty()) return std::nullopt;
  return out;
}

const Backend& ref_backend() {
  static const RefBackend backend;
  return backend;
}

}  // namespace weldc
