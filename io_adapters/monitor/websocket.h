#pragma once
// The HTTP/1.1 request head and the WebSocket protocol (RFC 6455) as far as a server needs
// them: the opening handshake's accept key, frames to send (unmasked), and a stream parser
// for the client's frames (masked, RFC 6455 5.1/5.2), with a payload limit. No sockets here.

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace evtol::monitor {

class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct HttpRequest {
  std::string method, path, version;
  std::map<std::string, std::string> headers;  // names lower-cased, values trimmed
  std::string header(const std::string& lower_name) const {
    const auto it = headers.find(lower_name);
    return it == headers.end() ? std::string() : it->second;
  }
  // Whether a comma-separated header holds `token` (case-insensitive), e.g. Connection: Upgrade.
  bool header_has(const std::string& lower_name, const std::string& token) const;
};

// Parses the head (through the blank line). Throws ProtocolError saying what is wrong.
HttpRequest parse_http_request(const std::string& head);

// base64(SHA-1(key + "258EAFA5-E914-47DA-95CA-C5AB0DC85B11")), RFC 6455 4.2.2.
std::string websocket_accept(const std::string& key);

enum class WsOpcode : std::uint8_t { kContinuation = 0, kText = 1, kBinary = 2, kClose = 8, kPing = 9, kPong = 10 };

// One unmasked frame (FIN set) as a server sends it.
std::vector<std::uint8_t> websocket_frame(WsOpcode op, const std::uint8_t* payload, std::size_t size);
inline std::vector<std::uint8_t> websocket_frame(WsOpcode op, const std::string& payload) {
  return websocket_frame(op, reinterpret_cast<const std::uint8_t*>(payload.data()), payload.size());
}

struct WsMessage {
  WsOpcode op;            // kText, kBinary, kClose, kPing or kPong (fragments reassembled)
  std::string payload;
};

// The client's side of the stream: push bytes, take whole messages. Throws ProtocolError
// on an unmasked frame, a reserved bit or opcode, an oversized or fragmented control frame,
// or a message over max_payload.
class WsParser {
 public:
  explicit WsParser(std::size_t max_payload = 1 << 20) : max_(max_payload) {}
  std::vector<WsMessage> push(const std::uint8_t* data, std::size_t size);

 private:
  std::size_t max_;
  std::vector<std::uint8_t> buf_;
  std::optional<WsOpcode> fragment_op_;
  std::string fragment_;
};

}  // namespace evtol::monitor
