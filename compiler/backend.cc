#include "compiler/backend.h"

#include <cctype>
#include <cmath>

#include <fmt/format.h>

#include "compiler/backend_inform.h"
#include "compiler/backend_krl.h"
#include "compiler/backend_rapid.h"
#include "compiler/backend_ref.h"
#include "compiler/backend_tp.h"

namespace weldc {
namespace {

const std::vector<const Backend*>& backends() {
  static const RefBackend ref;
  static const TpBackend tp;
  static const InformBackend inform;
  static const RapidBackend rapid;
  static const KrlBackend krl;
  static const std::vector<const Backend*> all = {&ref, &inform, &krl, &rapid, &tp};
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

std::string file_stem(std::string_view name) {
  std::string out;
  for (const char c : name) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                      c == '_' || c == '.';
    out += keep ? c : '_';
  }
  // No hidden files, no "." or "..".
  if (out.empty() || out[0] == '.') out.insert(0, "_");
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

}  // namespace weldc
