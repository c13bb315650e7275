// JSON read from a file or a client weldc does not control (an output folder's lists, the
// language server's messages): nested no deeper than a bound, so that a hostile text cannot
// take the stack (nlohmann's parser is iterative, but copying or comparing a value recurses).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace weldc {

// The value `text` holds, or none, with *error saying why: not JSON, or nested deeper than
// `max_depth` arrays and objects (a deeper value is not built: the parse stays shallow).
// `Json` is nlohmann::json or nlohmann::ordered_json.
template <class Json>
std::optional<Json> read_json(std::string_view text, int max_depth, std::string* error) {
  bool too_deep = false;
  // Called as each value is read: one deeper than the bound is dropped, and so everything after.
  const typename Json::parser_callback_t keep = [&](int depth, typename Json::parse_event_t event, Json&) {
    if ((event == Json::parse_event_t::object_start || event == Json::parse_event_t::array_start) && depth >= max_depth) {
      too_deep = true;
    }
    return !too_deep;
  };
  Json value = Json::parse(text, keep, /*allow_exceptions=*/false);
  if (too_deep) {
    *error = "nested more than " + std::to_string(max_depth) + " deep";
    return std::nullopt;
  }
  if (value.is_discarded()) {
    *error = "not JSON";
    return std::nullopt;
  }
  return value;
}

}  // namespace weldc
