#include "compiler/backends/ref_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

namespace weldc {
namespace {

struct Token {
  std::string_view text;
  uint32_t begin = 0;  // offset in the file
};

std::vector<Token> tokens(std::string_view line, uint32_t start) {
  std::vector<Token> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && line[i] == ' ') ++i;
    const size_t begin = i;
    while (i < line.size() && line[i] != ' ') ++i;
    if (i > begin) out.push_back({line.substr(begin, i - begin), start + static_cast<uint32_t>(begin)});
  }
  return out;
}

std::optional<double> number(std::string_view s) {
  double v = 0;
  const char* first = s.data() + (!s.empty() && s[0] == '+' ? 1 : 0);
  const auto [ptr, ec] = std::from_chars(first, s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

bool is_variable(std::string_view s) {
  return s.size() == 3 && (s[0] == 'T' || s[0] == 'P') && std::isdigit(static_cast<unsigned char>(s[1])) &&
         std::isdigit(static_cast<unsigned char>(s[2]));
}

// The number of a variable is_variable accepts: P30 -> 30.
int number_of(std::string_view s) { return (s[1] - '0') * 10 + (s[2] - '0'); }

class Reader {
 public:
  Reader(const SourceFile& file, int source, Diagnostics& diags) : file_(file), source_(source), diags_(diags) {}

  std::optional<RefJob> read() {
    int part = 0;  // 0: program lines, 1: teaching points, 2: after the last ';'
    int expected_number = 1;
    for (int n = 1; n <= file_.line_count(); ++n) {
      const std::string_view line = file_.line(n);
      const uint32_t start = file_.line_start(n);
      if (line.find_first_not_of(' ') == std::string_view::npos) continue;
      if (line == ";") {
        ++part;
        continue;
      }
      const std::vector<Token> t = tokens(line, start);
      if (part == 0) {
        const auto numbered = t[0].text.size() == 3 ? number(t[0].text) : std::nullopt;
        if (!numbered) {
          fail(t[0], fmt::format("expected the line number {:03}", expected_number));
          continue;
        }
        if (static_cast<int>(*numbered) != expected_number) {
          fail(t[0], fmt::format("expected the line number {:03}", expected_number));
        }
        expected_number = static_cast<int>(*numbered) + 1;
        if (t.size() < 2) {
          fail(t[0], "a numbered line without an instruction");
          continue;
        }
        program_lines_.push_back(t);
      } else if (part == 1) {
        point(t);
      } else {
        fail(t[0], "text after the job's last ';'");
      }
    }
    // The teaching points come after the program: its lines are read once their names are known.
    for (const std::vector<Token>& t : program_lines_) instruction(t);
    if (part < 2 && !found_.has_errors()) {
      found_.error(DiagId::E0800, {source_, static_cast<uint32_t>(file_.text().size()), static_cast<uint32_t>(file_.text().size())},
                   "the job ends before its two ';' lines (after the program, after the teaching points)");
    }
    if (arc_ >= 0 && !found_.has_errors()) {
      found_.error(DiagId::E0800, {source_, 0, 0}, "the job ends with the arc on");
    }
    // In the file's order, though the program's lines were read after the points.
    std::vector<Diagnostic> all = found_.all();
    std::stable_sort(all.begin(), all.end(), [](const Diagnostic& a, const Diagnostic& b) { return a.span.begin < b.span.begin; });
    for (Diagnostic& d : all) diags_.report(std::move(d));
    if (found_.has_errors()) return std::nullopt;
    return std::move(job_);
  }

 private:
  void fail(const Token& at, std::string message) {
    found_.error(DiagId::E0800, {source_, at.begin, at.begin + static_cast<uint32_t>(std::max<size_t>(at.text.size(), 1))},
                 std::move(message));
  }

  // V=20.0% or V=50.0
  std::optional<job::Speed> speed(const Token& t) {
    std::string_view s = t.text;
    if (!s.starts_with("V=")) return fail(t, "expected a speed V=..."), std::nullopt;
    s.remove_prefix(2);
    const bool percent = s.ends_with('%');
    if (percent) s.remove_suffix(1);
    const auto v = number(s);
    if (!v || *v <= 0) return fail(t, "expected a speed above 0"), std::nullopt;
    return job::Speed{percent ? *v / 100 : *v, percent};
  }

  // KEY=<integer>, or KEY<integer> when `equals` is false.
  std::optional<int> field(const Token& t, std::string_view key, bool equals = true) {
    const std::string prefix = std::string(key) + (equals ? "=" : "");
    if (!t.text.starts_with(prefix)) return fail(t, fmt::format("expected {}n", prefix)), std::nullopt;
    const auto v = number(t.text.substr(prefix.size()));
    if (!v || *v != std::floor(*v)) return fail(t, fmt::format("expected {}n, n a whole number", prefix)), std::nullopt;
    return static_cast<int>(*v);
  }

  // A move's target: a teaching point of the job, or a position variable.
  std::optional<job::Target> target(const Token& t) {
    if (!is_variable(t.text)) return fail(t, "expected a teaching point Tnn or a position variable Pnn"), std::nullopt;
    if (t.text[0] == 'P') return job::Variable{number_of(t.text)};
    for (size_t i = 0; i < job_.program.teach.size(); ++i) {
      if (job_.program.teach[i].name == t.text) return job::TeachRef{static_cast<int>(i)};
    }
    return fail(t, fmt::format("'{}' is not among the job's teaching points", t.text)), std::nullopt;
  }

  std::optional<job::Variable> variable(const Token& t) {
    if (!is_variable(t.text) || t.text[0] != 'P') return fail(t, "expected a position variable Pnn"), std::nullopt;
    return job::Variable{number_of(t.text)};
  }

  // The instruction of the line being read: its span from the operation to the last field.
  void push(job::Op op) {
    const std::vector<Token>& t = *line_;
    job::Instruction in;
    in.op = std::move(op);
    in.span = {source_, t[1].begin, t.back().begin + static_cast<uint32_t>(t.back().text.size())};
    in.line = file_.line_column(t[0].begin).line;
    if (arc_ >= 0) in.arc = arc_;
    job_.program.body.push_back(std::move(in));
  }

  bool count(const std::vector<Token>& t, size_t n) {
    if (t.size() == n) return true;
    fail(t.size() > n ? t[n] : t.back(), fmt::format("'{}' takes {} fields", t[1].text, n - 2));
    return false;
  }

  void instruction(const std::vector<Token>& t) {
    line_ = &t;
    const std::string_view op = t[1].text;
    if (op == "HOME" && count(t, 4)) {
      const auto s = speed(t[2]);
      const auto hf = field(t[3], "HF");
      if (s && hf) push(job::Home{*hf, *s});
    } else if (op == "MOVJ" && count(t, 5)) {
      const auto to = target(t[2]);
      const auto s = speed(t[3]);
      const auto pl = field(t[4], "PL");
      if (to && s && pl) push(job::MoveJ{*to, *s, *pl});
    } else if (op == "MOVL" && count(t, 6)) {
      const auto to = target(t[2]);
      const auto s = speed(t[3]);
      const auto pl = field(t[4], "PL");
      if (t[5].text != "D0") fail(t[5], "expected D0");
      if (to && s && pl) push(job::MoveL{*to, *s, false, *pl});
    } else if (op == "WEAVE" && count(t, 7)) {
      const auto to = target(t[2]);
      for (size_t k = 3; k < 6; ++k) {
        const char* want = k == 3 ? "POS" : k == 4 ? "WD0" : "AD0";
        if (t[k].text != want) fail(t[k], fmt::format("expected {}", want));
      }
      const auto file = field(t[6], "WVF", false);
      if (file && (arc_ < 0 || job_.program.conditions[arc_].number != *file)) {
        fail(t[6], "a weaving move's weave file is the number of the condition the arc is on with");
        return;
      }
      // The format does not say the welding speed: the condition's, unknown here.
      if (to && arc_ >= 0) push(job::MoveL{*to, job::Speed{job_.program.conditions[arc_].speed_mm_s.value_or(0), false}, true, 0});
    } else if (op == "MOVC" && count(t, 5)) {
      const auto via = target(t[2]);
      const auto to = target(t[3]);
      const auto s = speed(t[4]);
      if (via && to && s) push(job::MoveC{*via, *to, *s, false});
    } else if (op == "IMOV" && count(t, 6)) {
      const auto s = speed(t[2]);
      Eigen::Vector3d offset;
      bool ok = true;
      for (int k = 0; k < 3; ++k) {
        const std::string key = std::string(1, "xyz"[k]) + "=";
        const auto v = t[3 + k].text.starts_with(key) ? number(t[3 + k].text.substr(2)) : std::nullopt;
        if (!v) {
          fail(t[3 + k], fmt::format("expected {}<mm>", key));
          ok = false;
        } else {
          offset[k] = *v;
        }
      }
      if (s && ok) push(job::IMov{offset, *s});
    } else if (op == "TOUCH" && count(t, 8)) {
      const auto s = speed(t[2]);
      int axis = -1, sign = 0;
      for (int k = 0; k < 3; ++k) {
        const auto d = field(t[3 + k], std::string(1, "XYZ"[k]), false);
        if (!d) return;
        if (*d != 0 && (axis >= 0 || (*d != 1 && *d != -1))) {
          fail(t[3 + k], "a touch searches along one axis: one of X, Y, Z is 1 or -1, the others 0");
          return;
        }
        if (*d != 0) axis = k, sign = *d;
      }
      double length = 0;
      if (const auto v = t[6].text.starts_with("L") ? number(t[6].text.substr(1)) : std::nullopt; v && *v > 0) {
        length = *v;
      } else {
        fail(t[6], "expected the search length L<mm>");
      }
      const auto result = variable(t[7]);
      if (axis < 0) fail(t[3], "a touch needs a direction: one of X, Y, Z is 1 or -1");
      if (s && axis >= 0 && length > 0 && result) push(job::Touch{axis, sign, *s, length, *result});
    } else if (op == "GETP" && count(t, 3)) {
      if (const auto to = variable(t[2])) push(job::GetP{*to});
    } else if (op == "WSET" && count(t, 4)) {
      const auto main = field(t[2], "MAIN");
      const auto sensor = field(t[3], "SENSOR");
      if (main && sensor) wset_ = {*main, *sensor != 0};
    } else if (op == "ARCON" && count(t, 2)) {
      if (!wset_) {
        fail(t[1], "ARCON without the WSET before it that names its condition");
        return;
      }
      if (arc_ >= 0) {
        fail(t[1], "ARCON while the arc is on");
        return;
      }
      arc_ = condition(wset_->first, wset_->second);
      wset_.reset();
      push(job::ArcOn{arc_});
    } else if (op == "ARCOF" && count(t, 3)) {
      const auto end = field(t[2], "END");
      if (arc_ < 0) fail(t[1], "ARCOF while the arc is off");
      if (end && arc_ >= 0) push(job::ArcOff{*end});
      arc_ = -1;
    } else if (op != "HOME" && op != "MOVJ" && op != "MOVL" && op != "WEAVE" && op != "MOVC" && op != "IMOV" &&
               op != "TOUCH" && op != "GETP" && op != "WSET" && op != "ARCON" && op != "ARCOF") {
      fail(t[1], fmt::format("'{}' is not an instruction of the reference format", op));
    }
  }

  // The condition with this number, made on first use.
  int condition(int number, bool weaving) {
    std::vector<job::Condition>& all = job_.program.conditions;
    for (size_t i = 0; i < all.size(); ++i) {
      if (all[i].number == number) return static_cast<int>(i);
    }
    job::Condition c;
    c.name = fmt::format("c{}", number);
    c.number = number;
    if (weaving) c.weave_width_mm = 0;  // weaves; by how much the format does not say
    all.push_back(c);
    return static_cast<int>(all.size()) - 1;
  }

  // T00 = j1 j2 j3 j4 j5 j6 (radians)
  void point(const std::vector<Token>& t) {
    if (t.size() != 8 || t[1].text != "=" || !is_variable(t[0].text) || t[0].text[0] != 'T') {
      fail(t[0], "expected a teaching point: Tnn = j1 j2 j3 j4 j5 j6 (radians)");
      return;
    }
    job::Point p;
    p.name = std::string(t[0].text);
    for (int i = 0; i < kAxes; ++i) {
      const auto v = number(t[2 + i].text);
      if (!v) {
        fail(t[2 + i], "expected a joint value in radians");
        return;
      }
      p.joints[i] = *v;
    }
    job::TaughtPoint taught;
    taught.name = p.name;
    taught.joints = p.joints;
    taught.span = {source_, t[0].begin, t[0].begin + static_cast<uint32_t>(t[0].text.size())};
    job_.program.teach.push_back(taught);
    job_.points.push_back(p);
  }

  const SourceFile& file_;
  int source_;
  Diagnostics& diags_;
  Diagnostics found_;  // what this file has, reported to diags_ in the file's order
  RefJob job_;
  std::vector<std::vector<Token>> program_lines_;  // read after the teaching points
  const std::vector<Token>* line_ = nullptr;       // the program line being read
  std::optional<std::pair<int, bool>> wset_;  // condition number and arc sensor of the last WSET
  int arc_ = -1;                              // the condition the arc is on with
};

}  // namespace

std::optional<RefJob> read_ref_job(const SourceManager& sources, int source, Diagnostics& diags) {
  return Reader(sources.file(source), source, diags).read();
}

}  // namespace weldc
