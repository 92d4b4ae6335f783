#include "io_adapters/monitor/websocket.h"

#include <algorithm>
#include <cctype>
#include <sstream>

#include "io_adapters/monitor/sha1.h"

namespace evtol::monitor {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return {};
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

}  // namespace

bool HttpRequest::header_has(const std::string& lower_name, const std::string& token) const {
  std::stringstream ss(header(lower_name));
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (lower(trim(item)) == lower(token)) return true;
  }
  return false;
}

HttpRequest parse_http_request(const std::string& head) {
  HttpRequest r;
  std::size_t i = head.find("\r\n");
  if (i == std::string::npos) throw ProtocolError("HTTP request line not terminated by CRLF");
  const std::string line = head.substr(0, i);
  std::stringstream ss(line);
  if (!(ss >> r.method >> r.path >> r.version) || r.version.rfind("HTTP/1.", 0) != 0) {
    throw ProtocolError("bad HTTP request line '" + line.substr(0, 80) + "' (expected METHOD PATH HTTP/1.x)");
  }
  i += 2;
  while (i < head.size()) {
    const std::size_t e = head.find("\r\n", i);
    if (e == std::string::npos) throw ProtocolError("HTTP header line not terminated by CRLF");
    if (e == i) break;  // the blank line
    const std::string h = head.substr(i, e - i);
    const std::size_t colon = h.find(':');
    if (colon == std::string::npos || colon == 0) throw ProtocolError("bad HTTP header line '" + h.substr(0, 80) + "'");
    const std::string name = lower(h.substr(0, colon));
    const std::string value = trim(h.substr(colon + 1));
    auto& slot = r.headers[name];
    slot = slot.empty() ? value : slot + ", " + value;
    i = e + 2;
  }
  return r;
}

std::string websocket_accept(const std::string& key) {
  return base64(sha1(key + "258EAFA5-E914-47DA-95CA-C5AB0DC85B11"));
}

std::vector<std::uint8_t> websocket_frame(WsOpcode op, const std::uint8_t* payload, std::size_t size) {
  std::vector<std::uint8_t> f;
  f.reserve(size + 10);
  f.push_back(static_cast<std::uint8_t>(0x80u | static_cast<std::uint8_t>(op)));
  if (size < 126) {
    f.push_back(static_cast<std::uint8_t>(size));
  } else if (size <= 0xFFFF) {
    f.push_back(126);
    f.push_back(static_cast<std::uint8_t>(size >> 8));
    f.push_back(static_cast<std::uint8_t>(size));
  } else {
    f.push_back(127);
    for (int i = 7; i >= 0; --i) f.push_back(static_cast<std::uint8_t>(static_cast<std::uint64_t>(size) >> (8 * i)));
  }
  f.insert(f.end(), payload, payload + size);
  return f;
}

std::vector<WsMessage> WsParser::push(const std::uint8_t* data, std::size_t size) {
  buf_.insert(buf_.end(), data, data + size);
  std::vector<WsMessage> out;
  std::size_t i = 0;
  for (;;) {
    if (buf_.size() - i < 2) break;
    const std::uint8_t b0 = buf_[i], b1 = buf_[i + 1];
    if (b0 & 0x70u) throw ProtocolError("WebSocket frame with a reserved bit set (no extension was negotiated)");
    const auto op = static_cast<WsOpcode>(b0 & 0x0Fu);
    const bool fin = b0 & 0x80u;
    const bool control = (b0 & 0x08u) != 0;
    const std::uint8_t code = b0 & 0x0Fu;
    if (code != 0 && code != 1 && code != 2 && code != 8 && code != 9 && code != 10) {
      throw ProtocolError("WebSocket frame with reserved opcode " + std::to_string(code));
    }
    if (!(b1 & 0x80u)) throw ProtocolError("unmasked WebSocket frame from a client (RFC 6455 5.1)");
    std::uint64_t len = b1 & 0x7Fu;
    std::size_t head = 2;
    if (len == 126) {
      if (buf_.size() - i < 4) break;
      len = (static_cast<std::uint64_t>(buf_[i + 2]) << 8) | buf_[i + 3];
      head = 4;
    } else if (len == 127) {
      if (buf_.size() - i < 10) break;
      len = 0;
      for (int k = 0; k < 8; ++k) len = (len << 8) | buf_[i + 2 + static_cast<std::size_t>(k)];
      head = 10;
    }
    if (control && (!fin || len > 125)) throw ProtocolError("fragmented or oversized WebSocket control frame");
    if (len > max_ || fragment_.size() + len > max_) {
      throw ProtocolError("WebSocket message over " + std::to_string(max_) + " bytes");
    }
    if (buf_.size() - i < head + 4 + len) break;
    const std::uint8_t* mask = &buf_[i + head];
    std::string payload(static_cast<std::size_t>(len), '\0');
    for (std::size_t k = 0; k < len; ++k) payload[k] = static_cast<char>(buf_[i + head + 4 + k] ^ mask[k % 4]);
    i += head + 4 + static_cast<std::size_t>(len);
    if (control) {
      out.push_back({op, std::move(payload)});
    } else if (op == WsOpcode::kContinuation) {
      if (!fragment_op_) throw ProtocolError("WebSocket continuation frame without a message to continue");
      fragment_ += payload;
      if (fin) {
        out.push_back({*fragment_op_, std::move(fragment_)});
        fragment_.clear();
        fragment_op_.reset();
      }
    } else {
      if (fragment_op_) throw ProtocolError("new WebSocket message before the last one's final fragment");
      if (fin) {
        out.push_back({op, std::move(payload)});
      } else {
        fragment_op_ = op;
        fragment_ = std::move(payload);
      }
    }
  }
  buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(i));
  return out;
}

}  // namespace evtol::monitor
