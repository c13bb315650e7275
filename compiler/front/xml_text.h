// Text as it may stand in XML (an SVG's text and its attributes' values).
#pragma once

#include <string>

namespace weldc {

// `text` with & < > " written as XML's entities.
std::string xml_escaped(const std::string& text);

}  // namespace weldc
