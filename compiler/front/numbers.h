// Decimal numbers as weldc reads them everywhere (the language, tables, measurements, the
// command line): finite, and within what a double holds. One that is not says why.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace weldc {

struct ReadNumber {
  double value = 0;
  size_t length = 0;  // the characters of `text` the number took
};

// The number `text` starts with (a '+' allowed before it), or none with *why: "'x' is not a
// number", "'1e-400' is nearer to zero than a number weldc holds (about 2.2e-308): write 0",
// "'1e400' is larger than a number weldc holds (about 1.8e308)".
std::optional<ReadNumber> read_number_prefix(std::string_view text, std::string* why);

// The same of a whole text: nothing may follow the number.
std::optional<double> read_number(std::string_view text, std::string* why);

}  // namespace weldc
