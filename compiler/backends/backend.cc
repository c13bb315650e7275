#include "compiler/backends/backend.h"

#include <cctype>
#include <charconv>
#include <cmath>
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

void JobWriter::warn(const std::string& what) {
  diags_.warning(DiagId::W0700, where_, fmt::format("section '{}': {}", job_.section, what)).primary_label =
      fmt::format("target '{}'", target_);
}

std::string file_stem(std::string_view name) {
  std::string out;
  for (const char c : name) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                      c == '_' || c == '.';
    out += keep ? c : '_';
  }
  // No hidden files, no "." or "..".
  if (out.empty() || out[0] == '.') out = "_" + out;
  return out;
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
  const double scale = std::pow(10.0, decimals);
  const double rounded = std::round(v * scale) / scale;
  return fmt::format("{:.{}f}", rounded == 0 ? 0.0 : rounded, decimals);
}

Joints round_for_tip(const job::Point& point, const std::array<double, kAxes>& step,
                     const std::array<JointRange, kAxes>& limits) {
  Joints low, high, nearest;
  for (int i = 0; i < kAxes; ++i) {
    low[i] = std::floor(point.joints[i] / step[i]) * step[i];
    high[i] = std::ceil(point.joints[i] / step[i]) * step[i];  // = low on the grid: a value written is kept
    nearest[i] = std::round(point.joints[i] / step[i]) * step[i];
  }
  auto tip_error = [&](const Joints& q) { return (point.tip_jacobian * (q - point.joints)).squaredNorm(); };
  Joints best = nearest;
  double best_error = tip_error(nearest);
  for (int up = 0; up < (1 << kAxes); ++up) {
    Joints q;
    bool inside = true;
    for (int i = 0; i < kAxes; ++i) {
      q[i] = (up >> i) & 1 ? high[i] : low[i];
      inside = inside && (limits[i].max <= limits[i].min || limits[i].contains(q[i]));
    }
    const double error = tip_error(q);
    if (inside && error < best_error) {
      best = q;
      best_error = error;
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
                                                    std::string_view end, size_t skip) {
  std::vector<Joints> out;
  for (size_t i = 0; i < job.points.size(); ++i) {
    const std::string prefix = start_of(i, job.points[i].name);
    const size_t at = text.find(prefix);
    if (at == std::string_view::npos || text.find(prefix, at + 1) != std::string_view::npos) return std::nullopt;
    const size_t begin = at + prefix.size();
    const size_t stop = text.find(end, begin);
    const std::vector<double> v = numbers_in(text.substr(begin, stop == std::string_view::npos ? std::string_view::npos : stop - begin));
    if (v.size() < skip + kAxes) return std::nullopt;
    Joints q;
    for (int k = 0; k < kAxes; ++k) q[k] = v[skip + k] * radians_per_unit[k];
    out.push_back(q);
  }
  return out;
}

}  // namespace weldc
