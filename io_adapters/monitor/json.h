#pragma once
// JSON text for values written by hand into larger JSON texts (evtol_monitor's channel
// payloads and schemas), by nlohmann::json's serializer.

#include <string>
#include <string_view>

namespace evtol::monitor {

// A JSON string literal (quoted, escaped); bytes that are not UTF-8 become U+FFFD.
std::string json_string(std::string_view s);
// A JSON number in the shortest form that reads back to the same double; NaN and
// infinities (no JSON form) are written as null.
std::string json_number(double v);

}  // namespace evtol::monitor
