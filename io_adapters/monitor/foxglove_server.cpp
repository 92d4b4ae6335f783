#include "io_adapters/monitor/foxglove_server.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

#include "io_adapters/monitor/json.h"

namespace evtol::monitor {

namespace {
constexpr std::size_t kMaxHead = 16 * 1024;
constexpr std::size_t kMaxBehind = 8u << 20;
constexpr std::size_t kMaxClients = 64;

// A client-chosen JSON number as a uint32 id, or false (negative, fractional, too big, not a number).
bool as_id(const JsonValue* v, std::uint32_t& out) {
  if (!v || v->kind != JsonValue::Kind::kNumber) return false;
  const double d = v->number;
  if (!(d >= 0.0 && d <= 4294967295.0) || d != static_cast<double>(static_cast<std::uint64_t>(d))) return false;
  out = static_cast<std::uint32_t>(d);
  return true;
}

void nonblocking(int fd) { ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK); }

// Text for a status or close reason: printable ASCII only (the protocol's text frames must
// be valid UTF-8, and a client's bytes are not).
std::string ascii(const std::string& s) {
  std::string out;
  for (const char ch : s) out.push_back(ch >= 0x20 && ch < 0x7F ? ch : '?');
  return out;
}
}  // namespace

struct FoxgloveServer::Client {
  int fd = -1;
  bool websocket = false, closing = false;
  std::string head;
  WsParser parser;
  std::string out;     // bytes to send, from out[sent]
  std::size_t sent = 0;
  std::map<std::uint32_t, std::uint32_t> subscriptions;  // subscription id -> channel id
};

FoxgloveServer::FoxgloveServer(const std::string& address, int port, std::string name,
                               std::vector<FoxgloveChannel> channels, std::string page_html)
    : name_(std::move(name)), page_(std::move(page_html)), channels_(std::move(channels)) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  if (::inet_pton(AF_INET, address.c_str(), &a.sin_addr) != 1) {
    throw std::runtime_error("monitor: '" + address + "' is not an IPv4 address");
  }
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) throw std::runtime_error("monitor: socket: " + std::string(std::strerror(errno)));
  const int one = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(listen_fd_, 16) != 0) {
    const std::string e = std::strerror(errno);
    ::close(listen_fd_);
    throw std::runtime_error("monitor: cannot listen on " + address + ":" + std::to_string(port) + ": " + e);
  }
  socklen_t len = sizeof a;
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
  nonblocking(listen_fd_);
  int p[2];
  if (::pipe2(p, O_CLOEXEC | O_NONBLOCK) != 0) {
    const std::string e = std::strerror(errno);
    ::close(listen_fd_);
    throw std::runtime_error("monitor: pipe: " + e);
  }
  wake_r_ = p[0];
  wake_w_ = p[1];
}

FoxgloveServer::~FoxgloveServer() {
  for (auto& c : clients_) ::close(c->fd);
  ::close(listen_fd_);
  ::close(wake_r_);
  ::close(wake_w_);
}

FoxgloveStats FoxgloveServer::stats() const {
  std::lock_guard<std::mutex> lock(stats_mutex_);
  return stats_;
}

void FoxgloveServer::publish(std::uint32_t channel_id, std::uint64_t timestamp_ns, std::string payload) {
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    if (queue_.size() > 4096) {  // the socket thread is stalled: newest wins
      queue_.pop_front();
      std::lock_guard<std::mutex> stats(stats_mutex_);
      ++stats_.messages_dropped;
    }
    queue_.push_back({channel_id, timestamp_ns, std::move(payload)});
  }
  const char b = 1;
  [[maybe_unused]] const auto n = ::write(wake_w_, &b, 1);  // a full pipe is already a wake-up
}

void FoxgloveServer::run(const std::atomic<bool>& stop) {
  while (!stop.load()) {
    // The listening socket is left out while the client table is full or accept() ran out of
    // descriptors (it would report readable on every loop and spin).
    const bool accepting = clients_.size() < kMaxClients && std::chrono::steady_clock::now() >= accept_paused_until_;
    std::vector<pollfd> fds{{listen_fd_, static_cast<short>(accepting ? POLLIN : 0), 0}, {wake_r_, POLLIN, 0}};
    for (const auto& c : clients_) {
      fds.push_back({c->fd, static_cast<short>(POLLIN | (c->out.empty() ? 0 : POLLOUT)), 0});
    }
    if (::poll(fds.data(), fds.size(), 50) < 0 && errno != EINTR) throw std::runtime_error("monitor: poll failed");
    if (fds[0].revents & POLLIN) accept_clients();
    if (fds[1].revents & POLLIN) {
      char buf[256];
      while (::read(wake_r_, buf, sizeof buf) > 0) {
      }
    }
    std::deque<Outgoing> batch;
    {
      std::lock_guard<std::mutex> lock(queue_mutex_);
      batch.swap(queue_);
    }
    for (const auto& m : batch) deliver(m);
    // Clients as they were when polled (accept_clients may have added some after them).
    for (std::size_t i = 2; i < fds.size(); ++i) {
      Client& c = *clients_[i - 2];
      bool keep = true;
      if (fds[i].revents & (POLLIN | POLLHUP | POLLERR)) keep = on_readable(c);
      if (keep) keep = flush(c) && !(c.closing && c.out.empty());
      if (!keep) {
        ::close(c.fd);
        c.fd = -1;
      }
    }
    for (std::size_t i = 0; i < clients_.size();) {
      if (clients_[i]->fd < 0) {
        clients_.erase(clients_.begin() + static_cast<std::ptrdiff_t>(i));
      } else {
        ++i;
      }
    }
  }
}

void FoxgloveServer::accept_clients() {
  for (;;) {
    if (clients_.size() >= kMaxClients) return;
    const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);
    if (fd < 0) {
      if (errno == EMFILE || errno == ENFILE || errno == ENOBUFS || errno == ENOMEM) {
        accept_paused_until_ = std::chrono::steady_clock::now() + std::chrono::seconds(1);
      }
      return;
    }
    const int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    auto c = std::make_unique<Client>();
    c->fd = fd;
    clients_.push_back(std::move(c));
  }
}

bool FoxgloveServer::on_readable(Client& c) {
  char buf[8192];
  for (;;) {
    const ssize_t n = ::recv(c.fd, buf, sizeof buf, 0);
    if (n == 0) return false;
    if (n < 0) return errno == EAGAIN || errno == EWOULDBLOCK;
    if (c.closing) continue;
    if (!c.websocket) {
      c.head.append(buf, static_cast<std::size_t>(n));
      if (c.head.find("\r\n\r\n") == std::string::npos) {
        if (c.head.size() > kMaxHead) {
          c.out += "HTTP/1.1 431 Request Header Fields Too Large\r\nContent-Length: 0\r\nConnection: close\r\n\r\n";
          c.closing = true;
        }
        continue;
      }
      if (!on_http(c)) return true;  // answered; closing after the flush
      continue;
    }
    feed(c, reinterpret_cast<const std::uint8_t*>(buf), static_cast<std::size_t>(n));
    // A client that sends (pings, bad messages) but does not read what it is answered.
    if (c.out.size() - c.sent > kMaxBehind) return false;
  }
}

void FoxgloveServer::feed(Client& c, const std::uint8_t* data, std::size_t n) {
  try {
    for (const WsMessage& m : c.parser.push(data, n)) {
      if (!on_ws_message(c, m)) break;
    }
  } catch (const ProtocolError& e) {
    {
      std::lock_guard<std::mutex> lock(stats_mutex_);
      ++stats_.protocol_errors;
    }
    const std::string reason = std::string("\x03\xEA", 2) + ascii(e.what()).substr(0, 120);  // 1002
    const auto f = websocket_frame(WsOpcode::kClose, reason);
    c.out.append(f.begin(), f.end());
    c.closing = true;
  }
}

bool FoxgloveServer::on_http(Client& c) {
  const std::size_t end = c.head.find("\r\n\r\n") + 4;
  HttpRequest r;
  auto reply = [&](const std::string& status, const std::string& type, const std::string& body) {
    c.out += "HTTP/1.1 " + status + "\r\nContent-Type: " + type + "\r\nContent-Length: " + std::to_string(body.size()) +
             "\r\nCache-Control: no-store\r\nConnection: close\r\n\r\n" + body;
    c.closing = true;
    return false;
  };
  try {
    r = parse_http_request(c.head.substr(0, end));
  } catch (const ProtocolError& e) {
    return reply("400 Bad Request", "text/plain", std::string(e.what()) + "\n");
  }
  if (r.method != "GET") return reply("405 Method Not Allowed", "text/plain", "only GET\n");
  if (r.header("upgrade").empty()) {
    if (r.path == "/" || r.path == "/index.html") {
      {
        std::lock_guard<std::mutex> lock(stats_mutex_);
        ++stats_.pages_served;
      }
      return reply("200 OK", "text/html; charset=utf-8", page_);
    }
    return reply("404 Not Found", "text/plain", "no " + r.path + " here: the monitor page is /\n");
  }
  if (!r.header_has("upgrade", "websocket") || !r.header_has("connection", "upgrade")) {
    return reply("400 Bad Request", "text/plain", "expected Upgrade: websocket and Connection: Upgrade\n");
  }
  if (r.header("sec-websocket-version") != "13" || r.header("sec-websocket-key").empty()) {
    return reply("400 Bad Request", "text/plain", "expected Sec-WebSocket-Version: 13 and a Sec-WebSocket-Key\n");
  }
  if (!r.header_has("sec-websocket-protocol", kFoxgloveSubprotocol)) {
    return reply("400 Bad Request", "text/plain", std::string("expected Sec-WebSocket-Protocol: ") + kFoxgloveSubprotocol + "\n");
  }
  c.out += "HTTP/1.1 101 Switching Protocols\r\nUpgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Accept: " +
           websocket_accept(r.header("sec-websocket-key")) + "\r\nSec-WebSocket-Protocol: " + kFoxgloveSubprotocol +
           "\r\n\r\n";
  c.websocket = true;
  const std::string rest = c.head.substr(end);
  c.head.clear();
  {
    std::lock_guard<std::mutex> lock(stats_mutex_);
    ++stats_.clients;
  }
  send_text(c, "{\"op\":\"serverInfo\",\"name\":" + json_string(name_) +
                   ",\"capabilities\":[],\"supportedEncodings\":[],\"metadata\":{},\"sessionId\":" +
                   json_string(std::to_string(::getpid())) + "}");
  std::string adv = "{\"op\":\"advertise\",\"channels\":[";
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    const auto& ch = channels_[i];
    adv += (i ? "," : "") + std::string("{\"id\":") + std::to_string(ch.id) + ",\"topic\":" + json_string(ch.topic) +
           ",\"encoding\":" + json_string(ch.encoding) + ",\"schemaName\":" + json_string(ch.schema_name) +
           ",\"schema\":" + json_string(ch.schema) + ",\"schemaEncoding\":" + json_string(ch.schema_encoding) + "}";
  }
  send_text(c, adv + "]}");
  if (!rest.empty()) feed(c, reinterpret_cast<const std::uint8_t*>(rest.data()), rest.size());
  return true;
}

bool FoxgloveServer::on_ws_message(Client& c, const WsMessage& m) {
  switch (m.op) {
    case WsOpcode::kClose: {
      // Echo a valid status code (RFC 6455 7.4); anything else is answered 1002.
      std::string code = "\x03\xEA";
      if (m.payload.size() >= 2) {
        const int v = (static_cast<std::uint8_t>(m.payload[0]) << 8) | static_cast<std::uint8_t>(m.payload[1]);
        if ((v >= 1000 && v <= 1003) || (v >= 1007 && v <= 1014) || (v >= 3000 && v <= 4999)) code = m.payload.substr(0, 2);
      } else if (m.payload.empty()) {
        code.clear();
      }
      const auto f = websocket_frame(WsOpcode::kClose, code);
      c.out.append(f.begin(), f.end());
      c.closing = true;
      return false;
    }
    case WsOpcode::kPing: {
      const auto f = websocket_frame(WsOpcode::kPong, m.payload);
      c.out.append(f.begin(), f.end());
      return true;
    }
    case WsOpcode::kText: break;
    default: return true;  // pongs; client binary messages (client publishing) are not a capability we offer
  }
  JsonValue j;
  try {
    j = parse_json(m.payload);
  } catch (const ProtocolError& e) {
    send_status(c, 2, std::string("bad client message: ") + ascii(e.what()));
    return true;
  }
  const JsonValue* op = j.get("op");
  if (!op || op->kind != JsonValue::Kind::kString) {
    send_status(c, 2, "client message without an \"op\" string");
    return true;
  }
  if (op->string == "subscribe") {
    const JsonValue* subs = j.get("subscriptions");
    if (!subs || subs->kind != JsonValue::Kind::kArray) {
      send_status(c, 2, "subscribe: expected \"subscriptions\": [{\"id\", \"channelId\"}, ...]");
      return true;
    }
    for (const JsonValue& s : subs->array) {
      std::uint32_t id = 0, channel = 0;
      if (!as_id(s.get("id"), id) || !as_id(s.get("channelId"), channel)) {
        send_status(c, 2, "subscribe: each subscription needs \"id\" and \"channelId\" as integers 0-4294967295");
        continue;
      }
      bool known = false;
      for (const auto& k : channels_) known = known || k.id == channel;
      if (!known) {
        send_status(c, 2, "subscribe: no channel " + std::to_string(channel));
        continue;
      }
      c.subscriptions[id] = channel;
    }
  } else if (op->string == "unsubscribe") {
    const JsonValue* ids = j.get("subscriptionIds");
    if (ids && ids->kind == JsonValue::Kind::kArray) {
      for (const JsonValue& v : ids->array) {
        std::uint32_t id = 0;
        if (as_id(&v, id)) c.subscriptions.erase(id);
      }
    }
  } else {
    send_status(c, 1, "operation '" + ascii(op->string.substr(0, 60)) + "' is not supported by this server");
  }
  return true;
}

void FoxgloveServer::send_text(Client& c, const std::string& text) {
  const auto f = websocket_frame(WsOpcode::kText, text);
  c.out.append(f.begin(), f.end());
}

void FoxgloveServer::send_status(Client& c, int level, const std::string& message) {
  send_text(c, "{\"op\":\"status\",\"level\":" + std::to_string(level) + ",\"message\":" + json_string(message) + "}");
}

void FoxgloveServer::deliver(const Outgoing& m) {
  for (auto& cp : clients_) {
    Client& c = *cp;
    if (!c.websocket || c.closing) continue;
    for (const auto& [sub, channel] : c.subscriptions) {
      if (channel != m.channel) continue;
      if (c.out.size() - c.sent > kMaxBehind) {
        std::lock_guard<std::mutex> lock(stats_mutex_);
        ++stats_.messages_dropped;
        continue;
      }
      std::string body(13, '\0');
      body[0] = 0x01;
      for (int k = 0; k < 4; ++k) body[1 + k] = static_cast<char>((sub >> (8 * k)) & 0xFFu);
      for (int k = 0; k < 8; ++k) body[5 + k] = static_cast<char>((m.t_ns >> (8 * k)) & 0xFFu);
      body += m.payload;
      const auto f = websocket_frame(WsOpcode::kBinary, body);
      c.out.append(f.begin(), f.end());
      std::lock_guard<std::mutex> lock(stats_mutex_);
      ++stats_.messages_sent;
    }
  }
}

// Sends what it can; the buffer is compacted only once its sent part is large (no
// quadratic moves for a slow client).
bool FoxgloveServer::flush(Client& c) {
  bool ok = true;
  while (c.sent < c.out.size()) {
    const ssize_t n = ::send(c.fd, c.out.data() + c.sent, c.out.size() - c.sent, MSG_NOSIGNAL);
    if (n < 0) {
      ok = errno == EAGAIN || errno == EWOULDBLOCK;
      break;
    }
    c.sent += static_cast<std::size_t>(n);
  }
  if (c.sent == c.out.size()) {
    c.out.clear();
    c.sent = 0;
  } else if (c.sent > (1u << 20)) {
    c.out.erase(0, c.sent);
    c.sent = 0;
  }
  return ok;
}

}  // namespace evtol::monitor
