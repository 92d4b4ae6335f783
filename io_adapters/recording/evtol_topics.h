#pragma once
// What a recording holds for each topic of the contract (idl/dds_context.h): the topic,
// the MCAP schema (the IDL text itself, encoding "omgidl", so Foxglove and other MCAP
// tools decode the messages without our code) and the message encoding "cdr".

#include <string>

#include "evtol_msgs/idl_text.h"

namespace evtol::recording {

inline constexpr const char* kProfile = "";  // no MCAP well-known profile: plain DDS topics
inline constexpr const char* kSchemaEncoding = "omgidl";
inline constexpr const char* kMessageEncoding = "cdr";

// The IDL text of one file of the contract with its includes expanded (all files include
// only common.idl, so the schema is common.idl followed by the file).
inline std::string omgidl_schema(const char* file_text) {
  std::string out(evtol_msgs::idl_text::common);
  out += "\n";
  const std::string s(file_text);
  std::size_t i = 0;
  while (i < s.size()) {
    std::size_t e = s.find('\n', i);
    if (e == std::string::npos) e = s.size();
    const std::string line = s.substr(i, e - i);
    if (line.rfind("#include", 0) != 0) out += line + "\n";
    i = e + 1;
  }
  return out;
}

}  // namespace evtol::recording
