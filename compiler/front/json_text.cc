#include "compiler/front/json_text.h"

#include <array>
#include <charconv>
#include <cmath>

#include <nlohmann/json.hpp>

namespace weldc {
namespace {

// Whether dump() writes the byte as it is inside a string: printable ASCII but '"' and '\\'.
constexpr std::array<bool, 256> kPlainBytes = [] {
  std::array<bool, 256> plain{};
  for (int c = 0x20; c < 0x7f; ++c) plain[c] = c != '"' && c != '\\';
  return plain;
}();

// A string as dump() writes it: quoted as it is where nothing in it needs escaping, in one
// copy; nlohmann's own escaping otherwise. A ship's index.json and cache files quote a
// hundred names and keys a section: the test is a table, not four comparisons a byte.
void append_quoted(std::string& out, std::string_view text) {
  for (const char c : text) {
    if (!kPlainBytes[static_cast<unsigned char>(c)]) {
      out += nlohmann::json(text).dump();
      return;
    }
  }
  out += '"';
  out += text;
  out += '"';
}

}  // namespace

void JsonText::separate(bool comma) {
  if (compact_) {
    if (comma) text_ += ',';
    return;
  }
  // The comma, the line end and the indentation in one copy, most often: a ship's index.json
  // entries put a hundred numbers a section on lines of their own. A string built at run time,
  // not a constant: of a copy whose length it can bound GCC makes an inline `rep movsq`, slow
  // to start for a few bytes (it was 5 % of a ship's compile); of this one, a call to memcpy.
  static const std::string kCommaLineAndIndent = ",\n" + std::string(64, ' ');
  const size_t spaces = 2 * static_cast<size_t>(depth_);
  if (spaces + 2 <= kCommaLineAndIndent.size()) {
    text_.append(kCommaLineAndIndent.data() + (comma ? 0 : 1), (comma ? 2 : 1) + spaces);
  } else {
    if (comma) text_ += ',';
    text_ += '\n';
    text_.append(spaces, ' ');
  }
}

void JsonText::before_value() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (empty_.empty()) return;  // the document's own value
  separate(!empty_.back());
  empty_.back() = false;
}

void JsonText::open(char bracket) {
  before_value();
  text_ += bracket;
  empty_.push_back(true);
  ++depth_;
}

void JsonText::close(char bracket) {
  --depth_;
  if (!empty_.back()) separate(false);
  text_ += bracket;
  empty_.pop_back();
}

void JsonText::key(std::string_view name) {
  before_value();
  append_quoted(text_, name);
  text_ += compact_ ? std::string_view(":") : std::string_view(": ");
  after_key_ = true;
}

void JsonText::value(std::string_view text) {
  before_value();
  append_quoted(text_, text);
}

void JsonText::value(double number) {
  before_value();
  if (!std::isfinite(number)) {
    text_ += "null";
    return;
  }
  std::array<char, 64> digits;
  // A whole number below 10^15 is its own digits and ".0", as dump() writes it: no shorter
  // digits read back as it, and these are where Grisu2 ends. Rule-placed coordinates in mm
  // are often whole: they are spared the float's conversion.
  if (std::abs(number) < 1e15 && number == std::trunc(number)) {
    if (std::signbit(number)) text_ += '-';
    const auto whole = static_cast<long long>(std::abs(number));
    char* end = std::to_chars(digits.data(), digits.data() + digits.size(), whole).ptr;
    text_.append(digits.data(), static_cast<size_t>(end - digits.data())).append(".0");
    return;
  }
  // What dump() writes a double with (its serializer's dump_float): the shortest digits that
  // read back as the same double, by Grisu2. Called directly, it spares a json value and a
  // serializer per number; the tests hold the two texts equal.
  char* end = nlohmann::detail::to_chars(digits.data(), digits.data() + digits.size(), number);
  text_.append(digits.data(), static_cast<size_t>(end - digits.data()));
}

void JsonText::null() {
  before_value();
  text_ += "null";
}

void JsonText::boolean(bool b) {
  before_value();
  text_ += b ? "true" : "false";
}

void JsonText::count(std::uint64_t n) {
  before_value();
  text_ += std::to_string(n);
}

void JsonText::dumped(std::string_view json) {
  before_value();
  text_ += json;
}

}  // namespace weldc
