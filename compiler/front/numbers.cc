#include "compiler/front/numbers.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <system_error>

#include <fmt/format.h>

namespace weldc {

std::optional<ReadNumber> read_number_prefix(std::string_view text, std::string* why) {
  const size_t sign = !text.empty() && text[0] == '+' ? 1 : 0;
  double value = 0;
  const auto [ptr, ec] = std::from_chars(text.data() + sign, text.data() + text.size(), value);
  const size_t length = static_cast<size_t>(ptr - text.data());
  if (ec == std::errc::result_out_of_range) {
    // Which way: strtod says, of the same characters (from_chars leaves the value unset).
    const std::string number(text.substr(sign, length - sign));
    const double rounded = std::strtod(number.c_str(), nullptr);
    *why = std::abs(rounded) < 1
               ? fmt::format("'{}' is nearer to zero than a number weldc holds (about 2.2e-308): write 0", number)
               : fmt::format("'{}' is larger than a number weldc holds (about 1.8e308)", number);
    return std::nullopt;
  }
  if (ec != std::errc() || !std::isfinite(value)) {
    *why = fmt::format("'{}' is not a number", text);
    return std::nullopt;
  }
  return ReadNumber{value, length};
}

std::optional<double> read_number(std::string_view text, std::string* why) {
  const std::optional<ReadNumber> n = read_number_prefix(text, why);
  if (n && n->length != text.size()) {
    *why = fmt::format("'{}' is not a number", text);
    return std::nullopt;
  }
  if (!n) return std::nullopt;
  return n->value;
}

}  // namespace weldc
