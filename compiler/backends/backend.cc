#include "compiler/backends/backend.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <iterator>
#include <limits>

#include <fmt/format.h>

namespace weldc {

#define BACKEND(name) const Backend& name##_backend();
#include "compiler/backends/backends.def"
#undef BACKEND

namespace {

const std::vector<const Backend*>& backends() {
  static const std::vector<const Backend*> all = {
#define BACKEND(name) &name##_backend(),
#include "compiler/backends/backends.def"
#undef BACKEND
  };
  return all;
}

}  // namespace

const Backend* backend_named(std::string_view name) {
  for (const Backend* b : backends()) {
    if (b->name() == name) return b;
  }
  return nullptr;
}

std::vector<std::string> backend_names() {
  std::vector<std::string> out;
  for (const Backend* b : backends()) out.emplace_back(b->name());
  return out;
}

void JobWriter::refuse(const std::string& why) {
  failed_ = true;
  diags_.error(DiagId::E0707, where_, fmt::format("section '{}': {}", job_.section, why)).primary_label =
      fmt::format("target '{}'", target_);
}

void JobWriter::check_frame_number(const char* setting, int value, int least, int most, const std::string& controller_has) {
  if (value < least || value > most) refuse(fmt::format("'{}' has {} = {}; {}", job_.robot, setting, value, controller_has));
}

void JobWriter::warn(const std::string& what) {
  diags_.warning(DiagId::W0700, where_, fmt::format("section '{}': {}", job_.section, what)).primary_label =
      fmt::format("target '{}'", target_);
}

std::string controller_name(std::string_view section, bool upper) {
  std::string name;
  for (const char c : section) {
    const unsigned char u = static_cast<unsigned char>(c);
    name += std::isalnum(u) ? (upper ? static_cast<char>(std::toupper(u)) : c) : '_';
  }
  if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0]))) return fmt::format("S_{}", name);
  return name;
}

std::string fixed(double v, int decimals) {
  std::string out;
  append_fixed(out, v, decimals);
  return out;
}

void append_fixed(std::string& out, double v, int decimals) {
  static constexpr double kScales[] = {1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
  const bool tabled = decimals >= 0 && decimals < static_cast<int>(std::size(kScales));
  const double scale = tabled ? kScales[decimals] : std::pow(10.0, decimals);
  const double units = std::round(v * scale);  // v in units of the last decimal
  // Below 2^53 units every one is a double exactly, and the decimals printed of units / scale
  // are the digits of units: written from the integer, as printf would, a job's thousand
  // numbers cost no format string each.
  if (!tabled || !(std::abs(units) < 0x1p53)) {
    const double rounded = units / scale;
    fmt::format_to(std::back_inserter(out), "{:.{}f}", rounded == 0 ? 0.0 : rounded, decimals);
    return;
  }
  char buffer[24];
  const auto magnitude = static_cast<unsigned long long>(std::abs(units));
  const std::string_view digits(buffer, static_cast<size_t>(std::to_chars(buffer, buffer + sizeof buffer, magnitude).ptr - buffer));
  const auto whole = static_cast<ptrdiff_t>(digits.size()) - decimals;  // digits before the point
  if (units < 0) out += '-';  // -0.4 units rounds to -0: no sign
  if (whole <= 0) {
    out.append("0.").append(static_cast<size_t>(-whole), '0').append(digits);
  } else {
    out.append(digits.substr(0, static_cast<size_t>(whole)));
    if (decimals > 0) out.append(1, '.').append(digits.substr(static_cast<size_t>(whole)));
  }
}

Joints round_for_tip(const job::Point& point, const std::array<double, kAxes>& step, const job::Controller& controller) {
  // Rounded as the controller counts them: the values, how the tip moves with each, their ranges.
  const JointConvention& convention = controller.convention;
  const Joints value = convention.to_controller(point.joints);
  const Eigen::Matrix<double, 3, kAxes> jacobian =
      convention.identity() ? point.tip_jacobian : Eigen::Matrix<double, 3, kAxes>(point.tip_jacobian * convention.inverse());
  const std::array<JointRange, kAxes>& limits = controller.limits;
  Joints low, high, nearest;
  // Each joint rounded down and up ([0], [1]): how the tip moves with it, and whether it stays
  // within its limits (a joint whose range is not known always does).
  std::array<std::array<Eigen::Vector3d, 2>, kAxes> moves;
  std::array<std::array<bool, 2>, kAxes> allowed;
  for (int i = 0; i < kAxes; ++i) {
    const double in_steps = value[i] / step[i];
    low[i] = std::floor(in_steps) * step[i];
    high[i] = std::ceil(in_steps) * step[i];  // = low on the grid: a value written is kept
    nearest[i] = std::round(in_steps) * step[i];
    for (int up = 0; up < 2; ++up) {
      const double q = up ? high[i] : low[i];
      moves[i][up] = jacobian.col(i) * (q - value[i]);
      allowed[i][up] = limits[i].max <= limits[i].min || limits[i].contains(q);
    }
  }
  // The tip moves by the sum of each joint's move: the first three joints' 8 ways to round
  // and the last three's summed once each, then 64 sums of two, laid out by coordinate so
  // that the 64 are a loop the compiler vectorises.
  struct Half {
    std::array<double, 8> x, y, z;
    std::array<bool, 8> inside;
  };
  auto half = [&](int first) {
    Half h;
    for (int ups = 0; ups < 8; ++ups) {
      const int a = ups & 1, b = (ups >> 1) & 1, c = ups >> 2;
      const Eigen::Vector3d moved = moves[first][a] + moves[first + 1][b] + moves[first + 2][c];
      h.inside[ups] = allowed[first][a] && allowed[first + 1][b] && allowed[first + 2][c];
      h.x[ups] = moved.x();
      h.y[ups] = moved.y();
      h.z[ups] = moved.z();
    }
    return h;
  };
  const Half wrist_side = half(3), base_side = half(0);
  std::array<double, 1 << kAxes> errors;  // by ups: bit i set where joint i rounds up
  for (int wrist = 0; wrist < 8; ++wrist) {
    for (int base = 0; base < 8; ++base) {
      const double dx = base_side.x[base] + wrist_side.x[wrist], dy = base_side.y[base] + wrist_side.y[wrist],
                   dz = base_side.z[base] + wrist_side.z[wrist];
      errors[wrist * 8 + base] = dx * dx + dy * dy + dz * dz;
    }
  }
  // The nearest grid point unless one moves the tip less, or it is beyond a limit that
  // another is within (a limit less than a step from the joint: rounding to the nearest
  // would cross it). A grid cell with no corner within the limits keeps the nearest.
  Joints best = nearest;
  bool nearest_inside = true;
  for (int i = 0; i < kAxes; ++i) nearest_inside = nearest_inside && allowed[i][nearest[i] == high[i] ? 1 : 0];
  double best_error = nearest_inside ? (jacobian * (nearest - value)).squaredNorm() : INFINITY;
  for (int ups = 0; ups < (1 << kAxes); ++ups) {
    if (errors[ups] < best_error && base_side.inside[ups & 7] && wrist_side.inside[ups >> 3]) {
      for (int i = 0; i < kAxes; ++i) best[i] = (ups >> i) & 1 ? high[i] : low[i];
      best_error = errors[ups];
    }
  }
  return best;
}

std::vector<double> numbers_in(std::string_view text) {
  std::vector<double> out;
  size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    const bool starts = (c >= '0' && c <= '9') ||
                        ((c == '-' || c == '+' || c == '.') && i + 1 < text.size() && text[i + 1] >= '0' && text[i + 1] <= '9');
    // A digit inside a name (T01, A1, J2) is not a number.
    const bool in_name = i > 0 && (std::isalpha(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '_');
    if (!starts || in_name) {
      ++i;
      continue;
    }
    double v = 0;
    const char* first = text.data() + i + (c == '+' ? 1 : 0);
    const auto [end, ec] = std::from_chars(first, text.data() + text.size(), v);
    if (ec != std::errc()) {
      ++i;
      continue;
    }
    out.push_back(v);
    i = static_cast<size_t>(end - text.data());
  }
  return out;
}

std::optional<std::vector<Joints>> joints_from_text(const job::Job& job, std::string_view text,
                                                    const std::function<std::string(size_t, const std::string&)>& start_of,
                                                    const std::array<double, kAxes>& radians_per_unit,
                                                    std::string_view end, size_t skip, const std::array<double, kAxes>& zero) {
  std::vector<Joints> out;
  for (size_t i = 0; i < job.points.size(); ++i) {
    const std::string prefix = start_of(i, job.points[i].name);
    const size_t at = text.find(prefix);
    if (at == std::string_view::npos || text.find(prefix, at + 1) != std::string_view::npos) return std::nullopt;
    const size_t begin = at + prefix.size();
    const size_t stop = text.find(end, begin);
    const std::vector<double> v = numbers_in(text.substr(begin, stop == std::string_view::npos ? std::string_view::npos : stop - begin));
    if (v.size() < skip + kAxes) return std::nullopt;
    Joints c;
    for (int k = 0; k < kAxes; ++k) c[k] = (v[skip + k] - zero[k]) * radians_per_unit[k];
    out.push_back(job.controller.convention.to_model(c));
  }
  return out;
}

}  // namespace weldc
