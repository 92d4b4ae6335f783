#pragma once
// Just enough JSON (RFC 8259) for the Foxglove WebSocket protocol's client messages: a value
// tree and a strict parser (errors name the byte), and string/number writing for ours.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "io_adapters/monitor/websocket.h"

namespace evtol::monitor {

struct JsonValue {
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject } kind = Kind::kNull;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<JsonValue> array;
  std::map<std::string, JsonValue> object;

  // The member `key` of an object, or nullptr.
  const JsonValue* get(const std::string& key) const {
    if (kind != Kind::kObject) return nullptr;
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &it->second;
  }
};

// Throws ProtocolError("JSON at byte N: ...").
JsonValue parse_json(const std::string& text);

// A JSON string literal (quoted, escaped).
std::string json_string(const std::string& s);
// A JSON number; NaN and infinities (no JSON form) are written as null.
std::string json_number(double v);

}  // namespace evtol::monitor
