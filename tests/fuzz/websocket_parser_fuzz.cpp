// libFuzzer target: any bytes into the monitor's client-side parsers (io_adapters/monitor):
// the WebSocket frame parser, split at a point taken from the input, the HTTP request head
// parser and the JSON parser. Each returns or throws ProtocolError; nothing else.
#include <cstdint>
#include <string>

#include "io_adapters/monitor/json.h"
#include "io_adapters/monitor/websocket.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace evtol::monitor;
  const std::size_t cut = size ? data[0] % (size + 1) : 0;
  try {
    WsParser p(4096);
    p.push(data, cut);
    for (const WsMessage& m : p.push(data + cut, size - cut)) {
      if (m.op == WsOpcode::kText) {
        try {
          parse_json(m.payload);
        } catch (const ProtocolError&) {
        }
      }
    }
  } catch (const ProtocolError&) {
  }
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    parse_http_request(text);
  } catch (const ProtocolError&) {
  }
  try {
    parse_json(text);
  } catch (const ProtocolError&) {
  }
  return 0;
}
