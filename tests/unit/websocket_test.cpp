// The monitor's server (io_adapters/monitor/foxglove_server.h, websocketpp underneath) on
// loopback, seen from raw sockets: the RFC 6455 opening handshake (section 1.3's key and
// accept value), frames both ways, the Foxglove greeting and subscriptions, malformed client
// messages answered and counted, the page and HTTP errors on the same port, a slow client
// that loses messages while another gets them all, the connection limit, and the bound
// address. Foxglove's own client and a browser are tests/integration/monitor_test.cpp.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io_adapters/monitor/foxglove_server.h"

namespace evtol::monitor {
namespace {

using nlohmann::json;

const std::vector<FoxgloveChannel> kServedChannels = {{1, "/a", "json", "A", "{}", "jsonschema"},
                                                {2, "/b", "json", "B", "{}", "jsonschema"}};
const std::string kPage = "<!doctype html><title>monitor</title>";

// A server on 127.0.0.1, any free port, run() on a thread of its own.
struct Running {
  FoxgloveServer server{"127.0.0.1", 0, "test_server", kServedChannels, kPage};
  std::atomic<bool> stop{false};
  std::thread thread{[this] { server.run(stop); }};
  ~Running() {
    stop.store(true);
    thread.join();
  }
};

bool eventually(const std::function<bool()>& f) {
  for (int i = 0; i < 500; ++i) {
    if (f()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return f();
}

// A TCP client; every wait is bounded (5 s) so a broken server fails a test, never hangs it.
class Wire {
 public:
  explicit Wire(int port, const char* ip = "127.0.0.1", int receive_buffer = 0) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    if (receive_buffer > 0) ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &receive_buffer, sizeof receive_buffer);
    const timeval t{5, 0};
    ::setsockopt(fd_, SOL_SOCKET, SO_SNDTIMEO, &t, sizeof t);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    ::inet_pton(AF_INET, ip, &a.sin_addr);
    if (::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) close();
  }
  ~Wire() { close(); }
  Wire(const Wire&) = delete;
  Wire& operator=(const Wire&) = delete;
  bool connected() const { return fd_ >= 0; }
  void close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  void send(const std::string& bytes) {
    for (std::size_t at = 0; at < bytes.size();) {
      const ssize_t n = ::send(fd_, bytes.data() + at, bytes.size() - at, MSG_NOSIGNAL);
      if (n <= 0) return;  // the server closed or stopped reading: what it answered tells
      at += static_cast<std::size_t>(n);
    }
  }
  bool readable_within(int ms) {
    if (!buf_.empty()) return true;
    pollfd p{fd_, POLLIN, 0};
    return ::poll(&p, 1, ms) == 1;
  }
  // n bytes, or false at EOF or after 5 s without any.
  bool take(std::size_t n, std::string& out) {
    while (buf_.size() < n && fill()) {
    }
    if (buf_.size() < n) return false;
    out = buf_.substr(0, n);
    buf_.erase(0, n);
    return true;
  }
  std::string until(const std::string& end) {
    while (buf_.find(end) == std::string::npos && fill()) {
    }
    const std::size_t at = buf_.find(end);
    const std::size_t n = at == std::string::npos ? buf_.size() : at + end.size();
    std::string out = buf_.substr(0, n);
    buf_.erase(0, n);
    return out;
  }
  std::string to_eof() {
    while (fill()) {
    }
    std::string out;
    out.swap(buf_);
    return out;
  }

 private:
  bool fill() {
    if (fd_ < 0 || !readable_within(5000)) return false;
    char b[65536];
    const ssize_t n = ::recv(fd_, b, sizeof b, 0);
    if (n <= 0) return false;
    buf_.append(b, static_cast<std::size_t>(n));
    return true;
  }
  int fd_ = -1;
  std::string buf_;
};

struct Frame {
  int opcode = -1;  // -1: none arrived
  std::string payload;
};

// A server frame: FIN set, unmasked (RFC 6455 5.1), 7-, 16- or 64-bit length.
Frame read_frame(Wire& w) {
  std::string h;
  if (!w.take(2, h)) return {};
  const auto b0 = static_cast<std::uint8_t>(h[0]), b1 = static_cast<std::uint8_t>(h[1]);
  EXPECT_EQ(b0 & 0x80, 0x80) << "FIN";
  EXPECT_EQ(b1 & 0x80, 0) << "a server's frames are not masked";
  std::uint64_t n = b1 & 0x7Fu;
  if (n >= 126) {
    std::string ext;
    if (!w.take(n == 126 ? 2 : 8, ext)) return {};
    n = 0;
    for (const char c : ext) n = (n << 8) | static_cast<std::uint8_t>(c);
  }
  Frame f;
  if (!w.take(static_cast<std::size_t>(n), f.payload)) return {};
  f.opcode = b0 & 0x0F;
  return f;
}

// A client frame, FIN set, masked with RFC 6455 5.7's key 37 fa 21 3d.
std::string client_frame(int opcode, const std::string& payload, bool masked = true) {
  const std::uint8_t mask[4] = {0x37, 0xfa, 0x21, 0x3d};
  std::string f(1, static_cast<char>(0x80 | opcode));
  const std::uint8_t m = masked ? 0x80 : 0;
  if (payload.size() < 126) {
    f.push_back(static_cast<char>(m | payload.size()));
  } else if (payload.size() < 65536) {
    f.push_back(static_cast<char>(m | 126));
    for (int k = 1; k >= 0; --k) f.push_back(static_cast<char>((payload.size() >> (8 * k)) & 0xFF));
  } else {
    f.push_back(static_cast<char>(m | 127));
    for (int k = 7; k >= 0; --k) f.push_back(static_cast<char>((payload.size() >> (8 * k)) & 0xFF));
  }
  if (masked) f.append(reinterpret_cast<const char*>(mask), 4);
  for (std::size_t i = 0; i < payload.size(); ++i) {
    f.push_back(masked ? static_cast<char>(payload[i] ^ mask[i % 4]) : payload[i]);
  }
  return f;
}

const std::string kUpgrade =
    "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: keep-alive, Upgrade\r\n"
    "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n";

// Opens a Foxglove session; returns the 101 head and checks the greeting.
std::string open_session(Wire& w) {
  w.send(kUpgrade + "Sec-WebSocket-Protocol: chat, foxglove.websocket.v1\r\n\r\n");
  const std::string head = w.until("\r\n\r\n");
  const Frame info = read_frame(w), adv = read_frame(w);
  EXPECT_EQ(info.opcode, 1);
  EXPECT_EQ(adv.opcode, 1);
  EXPECT_NE(info.payload.find("\"op\":\"serverInfo\""), std::string::npos) << info.payload;
  EXPECT_NE(adv.payload.find("\"op\":\"advertise\""), std::string::npos) << adv.payload;
  return head;
}

// Sends a message we do not support and waits for its warning: everything sent before it
// has been handled.
void sync(Wire& w) {
  w.send(client_frame(1, R"({"op":"sync"})"));
  const Frame f = read_frame(w);
  ASSERT_EQ(f.opcode, 1);
  EXPECT_NE(f.payload.find("not supported"), std::string::npos) << f.payload;
}

TEST(FoxgloveServer, TheHandshakeIsRfc6455sAndTheGreetingFoxglovesOwn) {
  Running r;
  ASSERT_GT(r.server.port(), 0);
  Wire w(r.server.port());
  w.send(kUpgrade + "Sec-WebSocket-Protocol: chat, foxglove.websocket.v1\r\n\r\n");
  const std::string head = w.until("\r\n\r\n");
  EXPECT_EQ(head.rfind("HTTP/1.1 101 ", 0), 0u) << head;
  // RFC 6455 1.3: key "dGhlIHNhbXBsZSBub25jZQ==" -> accept "s3pPLMBiTxaQ9kYGzzhZRbK+xOo=".
  EXPECT_NE(head.find("Sec-WebSocket-Accept: s3pPLMBiTxaQ9kYGzzhZRbK+xOo=\r\n"), std::string::npos) << head;
  EXPECT_NE(head.find("Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n"), std::string::npos) << head;
  const Frame info = read_frame(w);
  ASSERT_EQ(info.opcode, 1);
  const json i = json::parse(info.payload);
  EXPECT_EQ(i.at("op"), "serverInfo");
  EXPECT_EQ(i.at("name"), "test_server");
  const Frame adv = read_frame(w);
  ASSERT_EQ(adv.opcode, 1);
  const json a = json::parse(adv.payload);
  ASSERT_EQ(a.at("channels").size(), 2u);
  EXPECT_EQ(a.at("channels")[1].at("topic"), "/b");
  // A ping, 16-bit-length text message, then a close: pong, an answer, the close echoed.
  w.send(client_frame(9, "are you there"));
  const Frame pong = read_frame(w);
  EXPECT_EQ(pong.opcode, 10);
  EXPECT_EQ(pong.payload, "are you there");
  w.send(client_frame(1, R"({"op":"nothing","pad":")" + std::string(300, 'x') + "\"}"));
  EXPECT_NE(read_frame(w).payload.find("not supported"), std::string::npos);
  w.send(client_frame(8, std::string("\x03\xE8", 2)));  // 1000, normal closure
  const Frame close = read_frame(w);
  EXPECT_EQ(close.opcode, 8);
  EXPECT_EQ(close.payload.substr(0, 2), std::string("\x03\xE8", 2));
  EXPECT_EQ(w.to_eof(), "");
  EXPECT_TRUE(eventually([&] { return r.server.stats().clients == 1; }));
  EXPECT_EQ(r.server.stats().protocol_errors, 0u);
}

TEST(FoxgloveServer, SubscribedMessagesArriveAsMessageData) {
  Running r;
  Wire w(r.server.port());
  open_session(w);
  w.send(client_frame(1, R"({"op":"subscribe","subscriptions":[{"id":7,"channelId":1}]})"));
  sync(w);
  std::thread publisher([&] {  // publish() from a thread other than run()'s
    r.server.publish(2, 5, "not subscribed");
    r.server.publish(1, 0x0102030405060708ull, "hello");
  });
  publisher.join();
  const Frame m = read_frame(w);
  ASSERT_EQ(m.opcode, 2);
  EXPECT_EQ(m.payload, std::string("\x01\x07\x00\x00\x00\x08\x07\x06\x05\x04\x03\x02\x01hello", 18));
  // Moved to channel 2 under id 8: the next message of channel 1 is not sent, channel 2's is.
  w.send(client_frame(1, R"({"op":"unsubscribe","subscriptionIds":[7]})"));
  w.send(client_frame(1, R"({"op":"subscribe","subscriptions":[{"id":8,"channelId":2}]})"));
  sync(w);
  r.server.publish(1, 1, "dropped by nobody: unsubscribed");
  r.server.publish(2, 2, "b");
  const Frame b = read_frame(w);
  ASSERT_EQ(b.opcode, 2);
  EXPECT_EQ(b.payload[1], '\x08');
  EXPECT_EQ(b.payload.substr(13), "b");
  EXPECT_TRUE(eventually([&] { return r.server.stats().messages_sent == 2; }));
  EXPECT_EQ(r.server.stats().messages_dropped, 0u);
}

TEST(FoxgloveServer, MalformedClientMessagesAreAnsweredAndCounted) {
  Running r;
  {
    Wire w(r.server.port());
    open_session(w);
    w.send(client_frame(1, R"({"op": "subscribe",})"));
    const Frame bad = read_frame(w);
    ASSERT_EQ(bad.opcode, 1);
    EXPECT_EQ(json::parse(bad.payload).at("level"), 2);
    EXPECT_NE(bad.payload.find("bad client message"), std::string::npos) << bad.payload;
    w.send(client_frame(2, "\x07"));
    EXPECT_NE(read_frame(w).payload.find("unknown opcode 7"), std::string::npos);
    EXPECT_TRUE(eventually([&] { return r.server.stats().protocol_errors == 2; }));
    // A text message that is not UTF-8: closed with 1007 (RFC 6455 8.1).
    w.send(client_frame(1, "\xff"));
    const Frame close = read_frame(w);
    EXPECT_EQ(close.opcode, 8);
    EXPECT_EQ(close.payload.substr(0, 2), std::string("\x03\xEF", 2));
  }
  {
    Wire w(r.server.port());
    open_session(w);
    w.send(client_frame(1, R"({"op":"sync"})", /*masked=*/false));  // a client must mask: 1002
    const Frame close = read_frame(w);
    EXPECT_EQ(close.opcode, 8);
    EXPECT_EQ(close.payload.substr(0, 2), std::string("\x03\xEA", 2));
  }
  {
    Wire w(r.server.port());
    open_session(w);
    w.send(client_frame(1, std::string((1u << 20) + 1, ' ')));  // over the 1 MiB limit: 1009
    const Frame close = read_frame(w);
    EXPECT_EQ(close.opcode, 8);
    EXPECT_EQ(close.payload.substr(0, 2), std::string("\x03\xF1", 2));
  }
  EXPECT_TRUE(eventually([&] { return r.server.stats().protocol_errors == 5; })) << r.server.stats().protocol_errors;
}

std::string http(int port, const std::string& request) {
  Wire w(port);
  w.send(request);
  return w.to_eof();
}

TEST(FoxgloveServer, ThePageAndHttpErrorsOnTheSamePort) {
  Running r;
  const int port = r.server.port();
  const std::string page = http(port, "GET / HTTP/1.1\r\nHost: x\r\n\r\n");
  EXPECT_EQ(page.rfind("HTTP/1.1 200 OK\r\n", 0), 0u) << page;
  EXPECT_NE(page.find("Content-Type: text/html; charset=utf-8\r\n"), std::string::npos) << page;
  EXPECT_EQ(page.substr(page.find("\r\n\r\n") + 4), kPage);
  EXPECT_EQ(http(port, "GET /index.html HTTP/1.1\r\nHost: x\r\n\r\n").rfind("HTTP/1.1 200", 0), 0u);
  const std::string missing = http(port, "GET /nope HTTP/1.1\r\nHost: x\r\n\r\n");
  EXPECT_EQ(missing.rfind("HTTP/1.1 404", 0), 0u) << missing;
  EXPECT_NE(missing.find("the monitor page is /"), std::string::npos);
  EXPECT_EQ(http(port, "POST / HTTP/1.1\r\nHost: x\r\nContent-Length: 2\r\n\r\nhi").rfind("HTTP/1.1 405", 0), 0u);
  EXPECT_EQ(http(port, "NONSENSE\r\n\r\n").rfind("HTTP/1.1 400", 0), 0u);
  EXPECT_EQ(http(port, "GET / HTTP/1.1\r\n\r\n").rfind("HTTP/1.1 400", 0), 0u);  // no Host (RFC 9112 3.2)
  const std::string no_protocol = http(port, kUpgrade + "\r\n");
  EXPECT_EQ(no_protocol.rfind("HTTP/1.1 400", 0), 0u) << no_protocol;
  EXPECT_NE(no_protocol.find("expected Sec-WebSocket-Protocol: foxglove.websocket.v1"), std::string::npos);
  // hybi-08, a draft before RFC 6455 that websocketpp speaks and we do not.
  const std::string draft = http(port, "GET / HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                                       "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 8\r\n"
                                       "Sec-WebSocket-Origin: http://x\r\n"
                                       "Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n");
  EXPECT_EQ(draft.rfind("HTTP/1.1 400", 0), 0u) << draft;
  EXPECT_NE(draft.find("Sec-WebSocket-Version: 13\r\n"), std::string::npos) << draft;
  EXPECT_NE(draft.find("expected Sec-WebSocket-Version: 13"), std::string::npos) << draft;
  EXPECT_EQ(http(port, "GET / HTTP/1.1\r\nX: " + std::string(20000, 'a')).rfind("HTTP/1.1 431", 0), 0u);
  EXPECT_EQ(r.server.stats().pages_served, 2u);
  EXPECT_EQ(r.server.stats().clients, 0u);
}

TEST(FoxgloveServer, ASlowClientLosesMessagesTheOthersGetThemAll) {
  Running r;
  Wire slow(r.server.port(), "127.0.0.1", /*receive_buffer=*/4096), fast(r.server.port());
  for (Wire* w : {&slow, &fast}) {
    open_session(*w);
    w->send(client_frame(1, R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":1}]})"));
    sync(*w);
  }
  // 400 messages of 100 kB, each once the fast client has the one before: 40 MB that the
  // slow client, which reads nothing more, cannot take.
  const std::string payload(100000, 'x');
  int received = 0;
  for (std::uint64_t i = 0; i < 400; ++i) {
    r.server.publish(1, i, payload);
    const Frame f = read_frame(fast);
    ASSERT_EQ(f.opcode, 2) << "message " << i;
    ASSERT_EQ(f.payload.size(), 13 + payload.size());
    ASSERT_EQ(static_cast<std::uint8_t>(f.payload[5]), i & 0xFF);
    ++received;
  }
  EXPECT_EQ(received, 400);
  const FoxgloveStats s = r.server.stats();
  EXPECT_GT(s.messages_dropped, 0u);
  EXPECT_EQ(s.messages_sent + s.messages_dropped, 800u);
}

TEST(FoxgloveServer, AtMost64ConnectionsAtOnce) {
  Running r;
  std::vector<std::unique_ptr<Wire>> held;
  for (int i = 0; i < 64; ++i) held.push_back(std::make_unique<Wire>(r.server.port()));
  // The 65th connects (the kernel's backlog) but waits to be accepted ...
  Wire extra(r.server.port());
  ASSERT_TRUE(extra.connected());
  extra.send("GET / HTTP/1.1\r\nHost: x\r\n\r\n");
  EXPECT_FALSE(extra.readable_within(300));
  // ... until one of the 64 goes.
  held[0]->close();
  EXPECT_EQ(extra.to_eof().rfind("HTTP/1.1 200 OK", 0), 0u);
}

TEST(FoxgloveServer, BindsOnlyTheGivenAddressAndNamesItWhenItCannot) {
  Running r;
  EXPECT_TRUE(Wire(r.server.port(), "127.0.0.1").connected());
  EXPECT_FALSE(Wire(r.server.port(), "127.0.0.2").connected()) << "bound 127.0.0.1 only";
  const auto error = [](const std::string& address, int port) {
    try {
      FoxgloveServer s(address, port, "x", {}, "");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("localhost", 0), "monitor: 'localhost' is not an IPv4 address");
  const std::string busy = error("127.0.0.1", r.server.port());
  EXPECT_EQ(busy.rfind("monitor: cannot listen on 127.0.0.1:" + std::to_string(r.server.port()) + ": ", 0), 0u)
      << busy;
}

}  // namespace
}  // namespace evtol::monitor
