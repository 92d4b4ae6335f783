#pragma once
// A server of the Foxglove WebSocket protocol (foxglove.websocket.v1, as Foxglove Studio and
// @foxglove/ws-protocol speak it): on connect, serverInfo and the advertised channels; the
// client subscribes to channels; each published message goes to each subscription as a
// binary MESSAGE_DATA frame (opcode 0x01, subscription id uint32 LE, timestamp uint64 LE
// ns, payload). The same port serves a page of our own over plain HTTP (GET /), which talks
// the same protocol from the browser. One thread runs the sockets (run()); publish() may be
// called from any thread. A client that falls more than 8 MB behind loses messages (counted),
// never blocks the others; one that sends without reading is closed; at most 64 clients.
// No DDS here.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "io_adapters/monitor/websocket.h"

namespace evtol::monitor {

inline constexpr const char* kFoxgloveSubprotocol = "foxglove.websocket.v1";

struct FoxgloveChannel {
  std::uint32_t id = 0;
  std::string topic, encoding, schema_name, schema, schema_encoding;
};

struct FoxgloveStats {
  std::uint64_t clients = 0, pages_served = 0, messages_sent = 0, messages_dropped = 0, protocol_errors = 0;
};

class FoxgloveServer {
 public:
  // Binds and listens on address:port (port 0: any free port, see port()). Throws
  // std::runtime_error naming the address.
  FoxgloveServer(const std::string& address, int port, std::string name, std::vector<FoxgloveChannel> channels,
                 std::string page_html);
  ~FoxgloveServer();
  FoxgloveServer(const FoxgloveServer&) = delete;
  FoxgloveServer& operator=(const FoxgloveServer&) = delete;

  int port() const { return port_; }
  void publish(std::uint32_t channel_id, std::uint64_t timestamp_ns, std::string payload);
  // Serves until `stop` is set (checked every 50 ms).
  void run(const std::atomic<bool>& stop);
  FoxgloveStats stats() const;

 private:
  struct Client;
  struct Outgoing {
    std::uint32_t channel;
    std::uint64_t t_ns;
    std::string payload;
  };
  void accept_clients();
  bool on_readable(Client& c);  // false: close it
  void feed(Client& c, const std::uint8_t* data, std::size_t n);  // WebSocket bytes from the client
  bool on_http(Client& c);
  bool on_ws_message(Client& c, const WsMessage& m);
  void send_text(Client& c, const std::string& text);
  void send_status(Client& c, int level, const std::string& message);
  bool flush(Client& c);  // false: the peer is gone
  void deliver(const Outgoing& m);

  int listen_fd_ = -1, wake_r_ = -1, wake_w_ = -1, port_ = 0;
  std::chrono::steady_clock::time_point accept_paused_until_{};
  std::string name_, page_;
  std::vector<FoxgloveChannel> channels_;
  std::vector<std::unique_ptr<Client>> clients_;
  std::mutex queue_mutex_;
  std::deque<Outgoing> queue_;
  mutable std::mutex stats_mutex_;
  FoxgloveStats stats_;
};

}  // namespace evtol::monitor
